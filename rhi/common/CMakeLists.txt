# What the GL and Vulkan backends share: the recorded command data each backend's executor translates, the
# answers their object tables give the validation layer, and the create-time checks of buffer, texture and
# pipeline descriptions. Its headers
# are the backends' internals (never installed); the library is installed only because the static backend
# libraries link it.
add_library(dermis_rhi_common STATIC
  src/command_recorder.cpp
  src/description_checks.cpp)
add_library(dermis::rhi_common ALIAS dermis_rhi_common)
target_include_directories(dermis_rhi_common PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(dermis_rhi_common PUBLIC dermis::rhi dermis::rhi_validation)
dermis_set_warnings(dermis_rhi_common)
