# The OpenGL 4.5 core backend. Every GL call goes through the device's own glad function table (no GL symbol is
# linked), so a host can hand over whatever context it has current, and several devices can coexist.
add_library(dermis_rhi_gl STATIC
  src/barriers.cpp
  src/buffers.cpp
  src/debug_output.cpp
  src/device.cpp
  src/execute.cpp
  src/formats.cpp
  src/framebuffers.cpp
  src/gl_util.cpp
  src/host_state.cpp
  src/loader.cpp
  src/pipelines.cpp
  src/queries.cpp
  src/samplers.cpp
  src/shader_log.cpp
  src/shaders.cpp
  src/textures.cpp
  src/uniform_ring.cpp)
add_library(dermis::rhi_gl ALIAS dermis_rhi_gl)
target_include_directories(dermis_rhi_gl
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src" "${DERMIS_RHI_INTERNAL_INCLUDE_DIR}")
target_link_libraries(dermis_rhi_gl PUBLIC dermis::rhi PRIVATE dermis::rhi_common dermis::glad)
dermis_set_warnings(dermis_rhi_gl)
