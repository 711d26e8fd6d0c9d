# GoogleTest under CTest. Labels: unit (mock RHI or CPU only, no GPU), gl (OpenGL through EGL on Mesa llvmpipe).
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

# dermis_add_test(<name> LABEL <unit|gl|...> SOURCES <files...> LIBRARIES <targets...> [ONE_PROCESS])
# Each GoogleTest case becomes its own CTest test, except with ONE_PROCESS: binaries linking OpenImageIO pay
# about 1.4 s of shared-library loading per process, so they run as a single CTest test.
function(dermis_add_test name)
  cmake_parse_arguments(ARG "ONE_PROCESS" "" "LABEL;SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE dermis_test_support ${ARG_LIBRARIES})
  dermis_set_warnings(${name})
  if(ARG_ONE_PROCESS)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABEL}")
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABEL}" DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

add_subdirectory(mock)
add_subdirectory(gl)
add_subdirectory(import)
add_subdirectory(image)
add_subdirectory(subdiv)
add_subdirectory(plugin)
add_subdirectory(reference)
add_subdirectory(view)
