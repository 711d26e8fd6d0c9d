# Helpers the example hosts share (command-line parsing).
add_library(dermis_example_cli STATIC cli.cpp)
target_include_directories(dermis_example_cli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(dermis_example_cli PUBLIC dermis::dermis)
dermis_set_warnings(dermis_example_cli)

# Timing whole frames (dermis-bench's tables, the sweep's measureFrame).
add_library(dermis_example_timing STATIC frame_timing.cpp)
target_include_directories(dermis_example_timing PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(dermis_example_timing PUBLIC dermis::dermis)
dermis_set_warnings(dermis_example_timing)

# Measuring a frame against the CPU reference (dermis-bench's sweep, dermis-render --compare-reference).
# The final-image comparison runs the core's internal FinalPass, hence the src/ include and dermis::shaders.
add_library(dermis_example_reference STATIC reference_compare.cpp final_image_compare.cpp)
target_include_directories(dermis_example_reference PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
  PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(dermis_example_reference PUBLIC dermis::dermis dermis::reference
  PRIVATE dermis::shaders dermis_example_timing)
dermis_set_warnings(dermis_example_reference)

# The device of a headless host's --backend (dermis-render, dermis-bench): EGL + GL, or Vulkan.
add_library(dermis_example_device STATIC headless_device.cpp)
target_include_directories(dermis_example_device PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(dermis_example_device PUBLIC dermis::dermis dermis::egl PRIVATE dermis_example_cli)
if(DERMIS_WITH_VULKAN)
  target_link_libraries(dermis_example_device PRIVATE dermis::rhi_vulkan)
  target_compile_definitions(dermis_example_device PRIVATE DERMIS_HAS_VULKAN)
endif()
dermis_set_warnings(dermis_example_device)

# The scene every example host shows (--scene, --flip-uv, --material, --level): the default head or a glTF
# character through dermis::import.
if(DERMIS_WITH_IMPORT)
  add_library(dermis_example_scene STATIC scene_loader.cpp)
  target_include_directories(dermis_example_scene PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(dermis_example_scene PUBLIC dermis::dermis dermis::import PRIVATE dermis::toolkit)
  dermis_set_warnings(dermis_example_scene)
endif()
