# GoogleTest under CTest. Labels: unit (mock RHI or CPU only, no GPU), gl (OpenGL through EGL on Mesa llvmpipe),
# stability (extreme inputs, CPU and device; tests/stability).
include(GoogleTest)

# Test data from ../shared/assets; DERMIS_ASSETS_DIR in the environment overrides the configured default.
set(DERMIS_TEST_ASSETS_DIR "${PROJECT_SOURCE_DIR}/../shared/assets" CACHE PATH "Third-party test assets")

add_library(dermis_test_support INTERFACE)
target_include_directories(dermis_test_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/support")
target_compile_definitions(dermis_test_support INTERFACE
  DERMIS_TEST_ASSETS_DIR="${DERMIS_TEST_ASSETS_DIR}"
  DERMIS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
target_link_libraries(dermis_test_support INTERFACE GTest::gtest GTest::gtest_main)
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/output")

# Every GL device a test renders on comes from test::createCheckedGlDevice: a KHR_debug error-type message fails
# the test whose GL call caused it. Linked into every test labelled gl.
add_library(dermis_checked_gl_device STATIC support/checked_gl_device.cpp)
target_link_libraries(dermis_checked_gl_device PUBLIC dermis_test_support dermis::egl)
dermis_set_warnings(dermis_checked_gl_device)
add_test(NAME tests.gl_devices_are_checked
  COMMAND ${CMAKE_COMMAND} -DTESTS_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -P "${CMAKE_CURRENT_SOURCE_DIR}/support/check_gl_devices_are_checked.cmake")
set_tests_properties(tests.gl_devices_are_checked PROPERTIES LABELS unit)

# The runtime's sources include only down their layers (model < gpu < graph < passes < renderer).
add_test(NAME tests.src_includes_run_down_the_layers
  COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/scripts/check-layers.py" "${PROJECT_SOURCE_DIR}/src")
set_tests_properties(tests.src_includes_run_down_the_layers PROPERTIES LABELS unit)

# dermis_add_test(<name> LABEL <unit|gl|...> SOURCES <files...> LIBRARIES <targets...> [ONE_PROCESS])
# Each GoogleTest case becomes its own CTest test, except with ONE_PROCESS: binaries linking OpenImageIO pay
# about 1.4 s of shared-library loading per process, so they run as a single CTest test.
function(dermis_add_test name)
  cmake_parse_arguments(ARG "ONE_PROCESS" "" "LABEL;SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE dermis_test_support ${ARG_LIBRARIES})
  # Every test may make GL devices (gl, stability, vulkan parity); they all come from createCheckedGlDevice.
  target_link_libraries(${name} PRIVATE dermis_checked_gl_device)
  dermis_set_warnings(${name})
  if(ARG_ONE_PROCESS)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABEL}")
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABEL}" DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

add_subdirectory(foundation)
add_subdirectory(mock)
add_subdirectory(gl)
add_subdirectory(import)
add_subdirectory(image)
add_subdirectory(subdiv)
add_subdirectory(plugin)
add_subdirectory(reference)
add_subdirectory(view)
add_subdirectory(stability)
if(DERMIS_WITH_VULKAN)
  add_subdirectory(vulkan)
endif()

# dermis-foreign-gl's smoke test: a host with its own GL context composites the skin into its scene; the
# program checks both are in the image (examples/foreign-gl/main.cpp).
if(TARGET dermis-foreign-gl)
  add_test(NAME foreign_gl.smoke
    COMMAND dermis-foreign-gl --size 256 --out "${CMAKE_CURRENT_BINARY_DIR}/output/dermis-foreign-gl.png")
  set_tests_properties(foreign_gl.smoke PROPERTIES LABELS gl TIMEOUT 300)
  # The same on a compatibility-profile context whose host leaves alpha test, polygon stipple and colour
  # clamping set.
  add_test(NAME foreign_gl.smoke_compatibility
    COMMAND dermis-foreign-gl --size 256 --compatibility
            --out "${CMAKE_CURRENT_BINARY_DIR}/output/dermis-foreign-gl-compatibility.png")
  set_tests_properties(foreign_gl.smoke_compatibility PROPERTIES LABELS gl TIMEOUT 300)
endif()
