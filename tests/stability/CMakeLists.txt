# The stability suite (label stability): the whole pipeline and each pass on extreme inputs (docs/stability.md).
# Device-backed cases are parameterised by backend through stability_device.h: "gl" and "vulkan".
add_library(dermis_stability_support STATIC stability_checks.cpp stability_device.cpp stability_frame.cpp)
target_link_libraries(dermis_stability_support
  PUBLIC dermis::toolkit dermis::shaders dermis::egl dermis::rhi_gl dermis_test_support dermis_checked_gl_device)
if(DERMIS_WITH_VULKAN)
  target_link_libraries(dermis_stability_support PUBLIC dermis::rhi_vulkan)
endif()
# Without the Vulkan backend the vulkan instances still exist and skip, saying why.
target_compile_definitions(dermis_stability_support PRIVATE DERMIS_STABILITY_WITH_VULKAN=$<BOOL:${DERMIS_WITH_VULKAN}>)
# The suite's own shaders (the device-side scan of the 8192^2 light texture), with SPIR-V for Vulkan.
dermis_embed_shaders(dermis_stability_support ROOT "${CMAKE_CURRENT_SOURCE_DIR}/shaders"
  NAMESPACE dermis::stability::embedded SHADERS scan_light.comp)
dermis_set_warnings(dermis_stability_support)

# dermis_add_stability_gpu_test(<name> SOURCES <files...>): a device-backed stability test, built like
# dermis_add_test's, whose instances are discovered per backend: Backends/<Suite>.<Case>/gl are labelled
# stability, Backends/<Suite>.<Case>/vulkan stability and vulkan (they need lavapipe and the validation layer,
# like every vulkan test).
function(dermis_add_stability_gpu_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE dermis_stability_support)
  dermis_set_warnings(${name})
  gtest_discover_tests(${name} TEST_FILTER "*/gl" PROPERTIES LABELS stability DISCOVERY_TIMEOUT 60)
  # A machine without lavapipe or the validation layer skips them (GTEST_SKIP, reported as skipped by CTest).
  gtest_discover_tests(${name} TEST_FILTER "*/vulkan" TEST_LIST ${name}_vulkan DISCOVERY_TIMEOUT 60
    PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
  # Two labels cannot pass through gtest_discover_tests's PROPERTIES (the list is split on the way), so they
  # are set by a CTest include file that runs after the discovered tests were added.
  set(labels "${CMAKE_CURRENT_BINARY_DIR}/${name}_vulkan_labels.cmake")
  file(WRITE "${labels}"
    "if(${name}_vulkan)\n  set_tests_properties(\${${name}_vulkan} PROPERTIES LABELS \"stability;vulkan\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels}")
endfunction()

dermis_add_stability_gpu_test(dermis_stability_lighting_tests SOURCES lighting_stability_test.cpp)

# CPU only: the diffusion profiles' math at the extremes (profile_cases.h is the GPU kernels' hook).
dermis_add_test(dermis_stability_profile_tests LABEL stability
  SOURCES profile_stability_test.cpp
  LIBRARIES dermis::dermis)

# CPU only: subdivision, triangulation, tangents and the skinning reference at the extremes.
dermis_add_test(dermis_stability_geometry_tests LABEL stability
  SOURCES geometry_stability_test.cpp
  LIBRARIES dermis::dermis)

# GPU skinning and refinement under extreme joint matrices (internal headers).
dermis_add_stability_gpu_test(dermis_stability_skinning_tests SOURCES skinning_stability_test.cpp)
target_include_directories(dermis_stability_skinning_tests PRIVATE "${PROJECT_SOURCE_DIR}/src")

# Dilation and blur through whole frames at blur radius 0, sub-texel and wider than the character; UV seams.
dermis_add_stability_gpu_test(dermis_stability_blur_tests SOURCES blur_stability_test.cpp)

# Whole frames and the texture-space lighting pass on extreme inputs (internal headers for the pass).
dermis_add_stability_gpu_test(dermis_stability_frame_tests SOURCES frame_stability_test.cpp)
target_include_directories(dermis_stability_frame_tests PRIVATE "${PROJECT_SOURCE_DIR}/src")

# An 8192^2 light texture (texture lighting and final pass), scanned on the device.
dermis_add_stability_gpu_test(dermis_stability_large_tests SOURCES large_light_texture_test.cpp)
