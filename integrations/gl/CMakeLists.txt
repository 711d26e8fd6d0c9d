# Adopting a host's OpenGL context: its colour/depth textures as Dermis's frame target, and a named GL state
# snapshot for checking that a context is left as it was found.
add_library(dermis_gl_host STATIC src/gl_host.cpp src/gl_state.cpp src/message_id.cpp)
add_library(dermis::gl_host ALIAS dermis_gl_host)
# HostFrameTarget::frameTarget() fills the plugin's FrameTarget, a plain struct of RHI handles declared in
# dermis/frame.h: the plugin's headers are on the include path, but no plugin library is linked.
target_include_directories(dermis_gl_host PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>")
target_link_libraries(dermis_gl_host PUBLIC dermis::foundation dermis::rhi_gl glm::glm PRIVATE dermis::glad)
dermis_set_warnings(dermis_gl_host)
