# The render-hardware interface: the abstract API (dermis::rhi) and its backends.
add_library(dermis_rhi STATIC
  src/format.cpp
  src/message_id.cpp
  src/names.cpp)
add_library(dermis::rhi ALIAS dermis_rhi)
target_include_directories(dermis_rhi PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(dermis_rhi PUBLIC dermis::foundation)
dermis_set_warnings(dermis_rhi)

# What the backends share but hosts never see (the generation-checked handle pool): not installed.
add_library(dermis_rhi_internal INTERFACE)
target_include_directories(dermis_rhi_internal INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/internal/include")
target_link_libraries(dermis_rhi_internal INTERFACE dermis::rhi)

add_subdirectory(validation)
add_subdirectory(common)
add_subdirectory(mock)
add_subdirectory(gl)
if(DERMIS_WITH_VULKAN)
  add_subdirectory(vulkan)
endif()
