add_executable(dermis-bench main.cpp plan_scenarios.cpp)
target_link_libraries(dermis-bench PRIVATE dermis::dermis dermis::egl)
dermis_set_warnings(dermis-bench)
