add_executable(dermis-render main.cpp options.cpp scene.cpp stats.cpp compare_reference.cpp)
target_link_libraries(dermis-render PRIVATE dermis::toolkit dermis::import dermis::image dermis_example_cli
  dermis_example_device dermis_example_reference dermis_example_scene)
dermis_set_warnings(dermis-render)
# --stats times the GPU skinning and stencil passes directly, through the core's internal headers.
target_include_directories(dermis-render PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(dermis-render PRIVATE dermis::shaders)
