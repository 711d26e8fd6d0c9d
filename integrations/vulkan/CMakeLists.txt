# A host's own Vulkan device: Dermis adopts it, records into the host's command buffers and leaves the host's
# images in the layouts the host asks for.
add_library(dermis_vulkan_host STATIC src/vulkan_host.cpp)
add_library(dermis::vulkan_host ALIAS dermis_vulkan_host)
target_include_directories(dermis_vulkan_host PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(dermis_vulkan_host PUBLIC dermis::foundation dermis::rhi_vulkan)
dermis_set_warnings(dermis_vulkan_host)
