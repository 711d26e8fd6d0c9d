# dermis-view's smoke tests (label view): five frames in a window under Xvfb (GLX on Mesa llvmpipe, or Vulkan
# on lavapipe through X11 WSI, since CI has no display), then the screenshot is checked. Skipped when xvfb-run
# is missing; absent when the viewer is not built (DERMIS_WITH_GLFW or DERMIS_BUILD_EXAMPLES off).
if(NOT TARGET dermis-view)
  return()
endif()

add_executable(dermis_view_check_screenshot check_screenshot.cpp)
target_link_libraries(dermis_view_check_screenshot PRIVATE dermis::image)
dermis_set_warnings(dermis_view_check_screenshot)

add_test(NAME view.smoke
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.sh" "$<TARGET_FILE:dermis-view>"
          "$<TARGET_FILE:dermis_view_check_screenshot>" "${CMAKE_CURRENT_BINARY_DIR}/dermis-view-smoke.png"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(view.smoke PROPERTIES LABELS view SKIP_RETURN_CODE 77 TIMEOUT 300
  FIXTURES_SETUP dermis_view_gl_screenshot)

# --backend vulkan with the validation layer: its screenshot is compared with view.smoke's (the fixture runs
# view.smoke first, also under ctest -R view.vulkan), plus a depth debug view and the no-driver error.
if(DERMIS_WITH_VULKAN)
  add_test(NAME view.vulkan
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/vulkan_smoke_test.sh" "$<TARGET_FILE:dermis-view>"
            "$<TARGET_FILE:dermis_view_check_screenshot>" "${CMAKE_CURRENT_BINARY_DIR}/dermis-view-vulkan.png"
            "${CMAKE_CURRENT_BINARY_DIR}/dermis-view-smoke.png"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(view.vulkan PROPERTIES LABELS "view;vulkan" SKIP_RETURN_CODE 77 TIMEOUT 300
    FIXTURES_REQUIRED dermis_view_gl_screenshot)
endif()

# The viewer's CPU pieces, compiled from its sources: command line and orbit camera.
dermis_add_test(dermis_view_unit_tests LABEL unit
  SOURCES view_options_test.cpp orbit_camera_test.cpp
          "${PROJECT_SOURCE_DIR}/examples/view/options.cpp" "${PROJECT_SOURCE_DIR}/examples/view/orbit_camera.cpp"
  LIBRARIES dermis::dermis dermis_example_cli)
target_include_directories(dermis_view_unit_tests PRIVATE "${PROJECT_SOURCE_DIR}/examples/view")

# rhi::gl::nativeTexture, the GL backend's hook the viewer presents through.
dermis_add_test(dermis_view_gl_tests LABEL gl
  SOURCES native_texture_test.cpp
  LIBRARIES dermis::egl dermis::rhi_gl dermis::rhi_mock dermis::glad)
