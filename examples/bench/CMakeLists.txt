# dermis-bench links no image library, so it runs where only the GL driver is present (the GPU machine). Its
# sweep reads the embedded head, or glTF characters from the scene cache that dermis-bench-import (the same
# program with dermis::import, for the build machine) writes next to the reference cache.
set(DERMIS_BENCH_SOURCES main.cpp plan_scenarios.cpp record_cpu.cpp sweep.cpp scene_cache.cpp)
add_executable(dermis-bench ${DERMIS_BENCH_SOURCES})
target_link_libraries(dermis-bench PRIVATE dermis::toolkit dermis_example_device dermis_example_timing dermis_example_reference dermis_example_cli dermis::rhi_mock)
dermis_set_warnings(dermis-bench)
if(TARGET dermis::import)
  add_executable(dermis-bench-import ${DERMIS_BENCH_SOURCES})
  target_link_libraries(dermis-bench-import PRIVATE dermis::toolkit dermis_example_device dermis::import
    dermis_example_timing dermis_example_reference dermis_example_cli dermis::rhi_mock)
  target_compile_definitions(dermis-bench-import PRIVATE DERMIS_BENCH_IMPORT)
  dermis_set_warnings(dermis-bench-import)
endif()
