add_executable(dermis-bench main.cpp)
target_link_libraries(dermis-bench PRIVATE dermis::dermis dermis::egl)
dermis_set_warnings(dermis-bench)
# The sweep (error against the CPU reference vs GPU time) reads any glTF, so it needs dermis::import; it is
# compiled in only with the import build, and then dermis-bench links OpenImageIO's shared libraries too.
if(TARGET dermis::import)
  target_sources(dermis-bench PRIVATE sweep.cpp)
  target_compile_definitions(dermis-bench PRIVATE DERMIS_BENCH_SWEEP)
  target_link_libraries(dermis-bench PRIVATE dermis::import dermis_example_reference dermis_example_cli)
endif()
