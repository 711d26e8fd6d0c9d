cmake_minimum_required(VERSION 3.25)
project(dermis VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Texture-space skin rendering plugin")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# As a subproject (add_subdirectory), only the libraries are built and nothing is installed by default.
option(DERMIS_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(DERMIS_BUILD_EXAMPLES "Build dermis-render, dermis-view and dermis-bench" ${PROJECT_IS_TOP_LEVEL})
option(DERMIS_INSTALL "Install headers, libraries, shaders and the CMake package" ${PROJECT_IS_TOP_LEVEL})
option(DERMIS_WITH_GLFW "Build the GLFW integration and dermis-view" ON)
option(DERMIS_WITH_VULKAN "Build the Vulkan backend (libvulkan, SPIR-V shaders through glslangValidator)" ON)
option(DERMIS_WITH_IMPORT "Build the glTF/texture import library (tinygltf, OpenImageIO)" ON)
option(DERMIS_WARNINGS_AS_ERRORS "Treat warnings in Dermis's own code as errors" ON)
option(DERMIS_BUILD_FUZZERS "Build the libFuzzer targets (clang; see scripts/fuzz.sh)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(DermisWarnings)
include(DermisDependencies)
include(DermisShaders)

add_subdirectory(foundation)
add_subdirectory(rhi)
add_subdirectory(shaders)
add_subdirectory(src)
add_subdirectory(toolkit)
add_subdirectory(integrations)

# The CPU reference and the per-pass oracles: tools for the examples and tests, never installed.
if(DERMIS_BUILD_EXAMPLES OR DERMIS_BUILD_TESTS)
  add_subdirectory(tools/reference)
endif()
if(DERMIS_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(DERMIS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(DERMIS_INSTALL)
  include(DermisInstall)
endif()
if(DERMIS_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
