# dermis::reference: the CPU reference of light transport and the error metrics against it (src/,
# include/dermis/reference), and the per-pass oracles the tests compare each GPU pass with (oracles/). CPU only,
# double precision, std::thread. A tool outside the runtime: used by dermis-bench's sweep, dermis-render
# --compare-reference and the tests, and never installed. The oracles mirror the passes step by step, so they
# read the runtime's internal headers (src/).
add_library(dermis_reference STATIC
  src/error_metrics.cpp
  src/irradiance.cpp
  src/message_id.cpp
  src/reference_light.cpp
  src/surface_convolution.cpp
  src/surface_samples.cpp
  src/texel_surfaces.cpp
  src/triangle_bvh.cpp
  oracles/blur_reference.cpp
  oracles/final_reference.cpp
  oracles/gaussian_blur_reference.cpp
  oracles/texture_light_reference.cpp)
add_library(dermis::reference ALIAS dermis_reference)
target_include_directories(dermis_reference
  PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include" "${CMAKE_CURRENT_SOURCE_DIR}/oracles" "${PROJECT_SOURCE_DIR}/src"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
find_package(Threads REQUIRED)
target_link_libraries(dermis_reference PUBLIC dermis::dermis dermis::toolkit PRIVATE Threads::Threads)
dermis_set_warnings(dermis_reference)
