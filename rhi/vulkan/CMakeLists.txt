# The Vulkan 1.3 backend (dynamic rendering and synchronization2). Core entry points come from the Vulkan loader
# (libvulkan); VK_EXT_debug_utils ones are looked up through the instance when the extension is enabled.
add_library(dermis_rhi_vulkan STATIC
  src/barriers.cpp
  src/buffers.cpp
  src/debug_utils.cpp
  src/device.cpp
  src/execute.cpp
  src/formats.cpp
  src/memory.cpp
  src/pipelines.cpp
  src/queries.cpp
  src/samplers.cpp
  src/shaders.cpp
  src/submissions.cpp
  src/textures.cpp
  src/vk_util.cpp)
add_library(dermis::rhi_vulkan ALIAS dermis_rhi_vulkan)
target_include_directories(dermis_rhi_vulkan
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src" "${DERMIS_RHI_INTERNAL_INCLUDE_DIR}")
target_link_libraries(dermis_rhi_vulkan PUBLIC dermis::rhi Vulkan::Vulkan PRIVATE dermis::rhi_common)
dermis_set_warnings(dermis_rhi_vulkan)
