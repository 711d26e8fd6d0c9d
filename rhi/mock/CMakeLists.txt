# The mock backend: records every call as data and validates usage like a debug layer, for unit tests of the
# plugin without a GPU.
add_library(dermis_rhi_mock STATIC
  src/copies.cpp
  src/create_validation.cpp
  src/device_execution.cpp
  src/device_inspection.cpp
  src/draw_validation.cpp
  src/list_submit.cpp
  src/mock_command_list.cpp
  src/mock_device.cpp
  src/mock_state.cpp
  src/recorded_calls.cpp
  src/render_pass.cpp
  src/state_tracking.cpp)
add_library(dermis::rhi_mock ALIAS dermis_rhi_mock)
target_include_directories(dermis_rhi_mock
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(dermis_rhi_mock PUBLIC dermis::rhi PRIVATE dermis::rhi_validation $<BUILD_INTERFACE:dermis_rhi_internal>)
dermis_set_warnings(dermis_rhi_mock)
