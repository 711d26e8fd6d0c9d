# The render-hardware interface: the abstract API (dermis::rhi) and its backends.
add_library(dermis_rhi STATIC
  src/format.cpp
  src/log.cpp
  src/names.cpp
  src/result.cpp)
add_library(dermis::rhi ALIAS dermis_rhi)
target_include_directories(dermis_rhi PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_compile_features(dermis_rhi PUBLIC cxx_std_20)
dermis_set_warnings(dermis_rhi)
# Headers the backends share that hosts never see (never installed): the handle pools behind typed handles.
set(DERMIS_RHI_INTERNAL_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/internal" CACHE INTERNAL
    "The RHI backends' private headers")

add_subdirectory(validation)
add_subdirectory(common)
add_subdirectory(mock)
add_subdirectory(gl)
if(DERMIS_WITH_VULKAN)
  add_subdirectory(vulkan)
endif()
