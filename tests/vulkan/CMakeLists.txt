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

# The same frames through GL (llvmpipe) and Vulkan (lavapipe): Renderer::recordFrame of the default head.
dermis_add_test(dermis_vulkan_parity_tests LABEL vulkan
  SOURCES vulkan_test_support.cpp parity_test.cpp
  LIBRARIES dermis::toolkit dermis::rhi_vulkan dermis::egl dermis_vulkan_test_shaders)

# The compute texture-space lighting pass against the raster pass on lavapipe (tests/plugin's support, shared
# with the GL tests).
dermis_add_test(dermis_vulkan_texture_light_compute_tests LABEL vulkan
  SOURCES vulkan_test_support.cpp texture_light_compute_test.cpp
  LIBRARIES dermis_texture_light_compute_support dermis::rhi_vulkan dermis_vulkan_test_shaders)

# A host owning its device: Dermis records a frame into the host's command buffer (integrations/vulkan).
dermis_add_test(dermis_vulkan_host_tests LABEL vulkan
  SOURCES vulkan_test_support.cpp host_test.cpp
  LIBRARIES dermis::vulkan_host dermis::toolkit dermis_vulkan_test_shaders)

# The foreign Vulkan host example runs with validation (any message fails it) and writes its PNG.
if(TARGET dermis-foreign-vulkan)
  add_test(NAME dermis_foreign_vulkan_example
           COMMAND dermis-foreign-vulkan --validate --size 128 --out "${CMAKE_CURRENT_BINARY_DIR}/../output/foreign-vulkan.png")
  set_tests_properties(dermis_foreign_vulkan_example PROPERTIES LABELS vulkan)
endif()
