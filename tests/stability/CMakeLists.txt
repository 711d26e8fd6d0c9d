# The stability suite (label stability): the whole pipeline and each pass on extreme inputs (docs/stability.md).
# Device-backed cases are parameterised by backend through stability_device.h; only "gl" exists so far.
add_library(dermis_stability_support STATIC stability_checks.cpp stability_device.cpp stability_frame.cpp)
target_link_libraries(dermis_stability_support PUBLIC dermis::dermis dermis::egl dermis::rhi_gl dermis_test_support)
dermis_set_warnings(dermis_stability_support)

dermis_add_test(dermis_stability_lighting_gl_tests LABEL stability
  SOURCES lighting_stability_gl_test.cpp
  LIBRARIES dermis_stability_support)

# CPU only: the diffusion profiles' math at the extremes (profile_cases.h is the GPU kernels' hook).
dermis_add_test(dermis_stability_profile_tests LABEL stability
  SOURCES profile_stability_test.cpp
  LIBRARIES dermis::dermis)

# CPU only: subdivision, triangulation, tangents and the skinning reference at the extremes.
dermis_add_test(dermis_stability_geometry_tests LABEL stability
  SOURCES geometry_stability_test.cpp
  LIBRARIES dermis::dermis)

# GPU skinning and refinement under extreme joint matrices (internal headers).
dermis_add_test(dermis_stability_skinning_gl_tests LABEL stability
  SOURCES skinning_stability_gl_test.cpp
  LIBRARIES dermis_stability_support)
target_include_directories(dermis_stability_skinning_gl_tests PRIVATE "${PROJECT_SOURCE_DIR}/src")

# Dilation and blur through whole frames at blur radius 0, sub-texel and wider than the character; UV seams.
dermis_add_test(dermis_stability_blur_gl_tests LABEL stability
  SOURCES blur_stability_gl_test.cpp
  LIBRARIES dermis_stability_support)

# Whole frames and the texture-space lighting pass on extreme inputs (internal headers for the pass).
dermis_add_test(dermis_stability_frame_gl_tests LABEL stability
  SOURCES frame_stability_gl_test.cpp
  LIBRARIES dermis_stability_support)
target_include_directories(dermis_stability_frame_gl_tests PRIVATE "${PROJECT_SOURCE_DIR}/src")

# An 8192^2 light texture (texture lighting and final pass), scanned on the device.
dermis_add_test(dermis_stability_large_gl_tests LABEL stability
  SOURCES large_light_texture_gl_test.cpp
  LIBRARIES dermis_stability_support)
