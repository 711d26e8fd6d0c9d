add_executable(dermis-render main.cpp options.cpp scene.cpp)
target_link_libraries(dermis-render PRIVATE dermis::dermis dermis::egl dermis::import dermis::image)
dermis_set_warnings(dermis-render)
