# dermis::reference: the CPU reference of light transport (issue 6) and the error metrics against it. CPU only,
# double precision, std::thread; used by dermis-bench's sweep, dermis-render --compare-reference and the tests.
add_library(dermis_reference STATIC
  error_metrics.cpp
  irradiance.cpp
  reference_light.cpp
  surface_convolution.cpp
  surface_samples.cpp
  texel_surfaces.cpp
  triangle_bvh.cpp)
add_library(dermis::reference ALIAS dermis_reference)
target_include_directories(dermis_reference PRIVATE "${PROJECT_SOURCE_DIR}/src")
find_package(Threads REQUIRED)
target_link_libraries(dermis_reference PUBLIC dermis::dermis PRIVATE Threads::Threads)
dermis_set_warnings(dermis_reference)
