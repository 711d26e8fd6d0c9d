# dermis-view: the interactive viewer (GLFW window, GL backend, Dear ImGui from Debian's libimgui-dev).
if(NOT TARGET dermis::import)
  message(STATUS "dermis-view needs dermis::import (DERMIS_WITH_IMPORT=OFF): not built")
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(DERMIS_IMGUI REQUIRED IMPORTED_TARGET imgui)

add_executable(dermis-view
  frame_targets.cpp
  main.cpp
  options.cpp
  orbit_camera.cpp
  panel.cpp
  presenter.cpp
  scene_loader.cpp
  screenshot.cpp
  ui_context.cpp
  viewer.cpp)
# imgui.pc puts its include directory on the path (SYSTEM, as for every imported target); the backends' headers
# sit in its backends/ folder, added as SYSTEM too so -Werror stays on our code. libimgui.a holds the GLFW and
# OpenGL 3 backends; the latter brings its own loader, which dlopens libGL.so.1.
target_include_directories(dermis-view SYSTEM PRIVATE "${DERMIS_IMGUI_INCLUDEDIR}/backends")
target_link_libraries(dermis-view PRIVATE dermis_example_cli
  dermis::glfw dermis::import dermis::image dermis::glad PkgConfig::DERMIS_IMGUI ${CMAKE_DL_LIBS})
dermis_set_warnings(dermis-view)
