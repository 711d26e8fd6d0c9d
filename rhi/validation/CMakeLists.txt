# The RHI's validation layer (ValidatingDevice, a Device wrapping any backend's) and the rules every validator
# shares: the one table that gives each message id its error code, so a fault is refused with the same code
# whichever backend (GL, Vulkan, mock) finds it.
add_library(dermis_rhi_validation STATIC
  src/command_rules.cpp
  src/description_rules.cpp
  src/device_facts.cpp
  src/error_codes.cpp
  src/validating_command_list.cpp
  src/validating_device.cpp)
add_library(dermis::rhi_validation ALIAS dermis_rhi_validation)
target_include_directories(dermis_rhi_validation PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(dermis_rhi_validation PUBLIC dermis::rhi)
dermis_set_warnings(dermis_rhi_validation)
