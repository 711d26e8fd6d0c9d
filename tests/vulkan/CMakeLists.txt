# The Vulkan backend on Mesa lavapipe with VK_LAYER_KHRONOS_validation: any validation message fails a test.
# Test shaders (shaders/) are compiled to SPIR-V at build time like the plugin's.
add_library(dermis_vulkan_test_shaders STATIC)
target_link_libraries(dermis_vulkan_test_shaders PUBLIC dermis::shaders)
dermis_embed_shaders(dermis_vulkan_test_shaders ROOT "${CMAKE_CURRENT_SOURCE_DIR}/shaders" NAMESPACE dermis::vulkan_test
  SHADERS rect.vert rect.frag copy_texel.frag attributes.vert attributes.frag fill.comp gradient.comp)

dermis_add_test(dermis_vulkan_tests LABEL vulkan
  SOURCES
    vulkan_test_support.cpp
    compute_test.cpp
    device_test.cpp
    draw_test.cpp
    resources_test.cpp
  LIBRARIES dermis::rhi_vulkan dermis_vulkan_test_shaders)
