# A foreign Vulkan host that owns its device and frame and composites Dermis's skin into its own scene.
add_executable(dermis-foreign-vulkan main.cpp)
target_link_libraries(dermis-foreign-vulkan PRIVATE dermis::vulkan_host dermis::toolkit dermis::image dermis_example_scene)
dermis_set_warnings(dermis-foreign-vulkan)
