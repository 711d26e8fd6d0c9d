# Adopting a host's OpenGL context: its colour/depth textures as Dermis's frame target, and a named GL state
# snapshot for checking that a context is left as it was found.
add_library(dermis_gl_host STATIC src/gl_host.cpp src/gl_state.cpp)
add_library(dermis::gl_host ALIAS dermis_gl_host)
target_include_directories(dermis_gl_host PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(dermis_gl_host PUBLIC dermis::rhi_gl dermis::dermis PRIVATE dermis::glad)
dermis_set_warnings(dermis_gl_host)
