add_executable(dermis-render main.cpp options.cpp scene.cpp stats.cpp compare_reference.cpp)
target_link_libraries(dermis-render PRIVATE dermis::toolkit dermis::import dermis::image dermis_example_cli
  dermis_example_device dermis_example_reference)
dermis_set_warnings(dermis-render)
# --stats times the GPU skinning and stencil passes directly, through the core's internal headers.
target_include_directories(dermis-render PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(dermis-render PRIVATE dermis::shaders)
# --out checks: names refused before rendering, write failures as errors, case-insensitive extensions.
if(DERMIS_BUILD_TESTS)
  enable_testing()  # examples are added before the top level enables it
  add_test(NAME render.out_path COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/out_path_test.sh" $<TARGET_FILE:dermis-render>)
  set_tests_properties(render.out_path PROPERTIES LABELS gl TIMEOUT 300)
endif()
