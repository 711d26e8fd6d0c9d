# Headless OpenGL through EGL (an EGL device, or Mesa's surfaceless platform): no X server, no window.
add_library(dermis_egl STATIC src/egl_context.cpp src/egl_display.cpp src/message_id.cpp)
add_library(dermis::egl ALIAS dermis_egl)
target_include_directories(dermis_egl
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(dermis_egl PUBLIC dermis::foundation dermis::rhi_gl PRIVATE OpenGL::EGL)
dermis_set_warnings(dermis_egl)
