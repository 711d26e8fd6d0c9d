# OpenGL 4.5 core windows through GLFW, with a GL device on the window's context: for interactive hosts such
# as dermis-view.
add_library(dermis_glfw STATIC src/glfw_window.cpp)
add_library(dermis::glfw ALIAS dermis_glfw)
target_include_directories(dermis_glfw PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
# glfw is public: hosts drive the window (events, buffer swaps) through Window::handle().
target_link_libraries(dermis_glfw PUBLIC dermis::rhi_gl dermis::dermis glfw)
dermis_set_warnings(dermis_glfw)
