# A tiny integrator's project: builds against an installed Dermis (find_package(dermis CONFIG), the default)
# or a Dermis source tree (-DDERMIS_CONSUMER_SOURCE_TREE=<dir>: add_subdirectory). scripts/test-consumer.sh
# builds and runs it both ways, and as a GL-only host (DERMIS_CONSUMER_COMPONENTS "gl;toolkit" with Vulkan's
# and GLFW's packages hidden from find_package).
cmake_minimum_required(VERSION 3.25)
project(dermis_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

set(DERMIS_CONSUMER_SOURCE_TREE "" CACHE PATH "Dermis source tree to add_subdirectory (empty: find_package)")
set(DERMIS_CONSUMER_COMPONENTS "" CACHE STRING "Components for find_package(dermis) (empty: all the package has)")
if(DERMIS_CONSUMER_SOURCE_TREE)
  # Only what this host needs; the subproject builds no tests or examples by default.
  set(DERMIS_WITH_IMPORT OFF)
  set(DERMIS_WITH_GLFW OFF)
  add_subdirectory("${DERMIS_CONSUMER_SOURCE_TREE}" dermis EXCLUDE_FROM_ALL)
  set(shader_dir "${DERMIS_CONSUMER_SOURCE_TREE}/shaders")
else()
  if(DERMIS_CONSUMER_COMPONENTS)
    find_package(dermis 0.1 CONFIG REQUIRED COMPONENTS ${DERMIS_CONSUMER_COMPONENTS})
  else()
    find_package(dermis 0.1 CONFIG REQUIRED)
  endif()
  set(shader_dir "${dermis_SHADER_DIR}")
endif()

add_executable(dermis_consumer main.cpp host_swizzles.cpp)
target_link_libraries(dermis_consumer PRIVATE dermis::dermis dermis::toolkit dermis::egl dermis::gl_host)
target_compile_definitions(dermis_consumer PRIVATE DERMIS_CONSUMER_SHADER_DIR="${shader_dir}")
# A package built with the Vulkan backend: render through it too.
if(TARGET dermis::rhi_vulkan)
  target_link_libraries(dermis_consumer PRIVATE dermis::rhi_vulkan)
  target_compile_definitions(dermis_consumer PRIVATE DERMIS_CONSUMER_VULKAN)
endif()
