# Example hosts: dermis-render (headless CLI), dermis-view (GLFW window) and dermis-bench (GPU time per pass).
add_subdirectory(render)
add_subdirectory(bench)
if(DERMIS_WITH_GLFW)
  add_subdirectory(view)
endif()
