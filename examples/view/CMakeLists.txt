# dermis-view: the interactive viewer (GLFW window; GL backend, and Vulkan with DERMIS_WITH_VULKAN; Dear ImGui
# from Debian's libimgui-dev).
if(NOT TARGET dermis::import)
  message(STATUS "dermis-view needs dermis::import (DERMIS_WITH_IMPORT=OFF): not built")
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(DERMIS_IMGUI REQUIRED IMPORTED_TARGET imgui)

add_executable(dermis-view
  frame_targets.cpp
  gl_backend.cpp
  main.cpp
  options.cpp
  orbit_camera.cpp
  panel.cpp
  presenter.cpp
  view_scene.cpp
  screenshot.cpp
  ui_context.cpp
  viewer.cpp)
# The presenter's shaders, shared by both backends: GLSL text for GL, SPIR-V (built here) for Vulkan.
dermis_embed_shaders(dermis-view ROOT "${CMAKE_CURRENT_SOURCE_DIR}/shaders" NAMESPACE dermis::view::shaders
  SHADERS present.vert present.frag)
if(DERMIS_WITH_VULKAN)
  target_sources(dermis-view PRIVATE vulkan_backend.cpp vulkan_context.cpp vulkan_swapchain.cpp)
  target_link_libraries(dermis-view PRIVATE dermis::vulkan_host)
else()
  target_sources(dermis-view PRIVATE vulkan_unavailable.cpp)
endif()
# imgui.pc puts its include directory on the path (SYSTEM, as for every imported target); the backends' headers
# sit in its backends/ folder, added as SYSTEM too so -Werror stays on our code. libimgui.a holds the GLFW,
# OpenGL 3 and Vulkan backends; the OpenGL one brings its own loader, which dlopens libGL.so.1, and the Vulkan
# one calls the loader's exported functions (libvulkan, linked through dermis::vulkan_host).
target_include_directories(dermis-view SYSTEM PRIVATE "${DERMIS_IMGUI_INCLUDEDIR}/backends")
target_link_libraries(dermis-view PRIVATE dermis_example_cli dermis_example_scene
  dermis::glfw dermis::toolkit dermis::import dermis::image dermis::glad dermis::shaders PkgConfig::DERMIS_IMGUI ${CMAKE_DL_LIBS})
dermis_set_warnings(dermis-view)
