# Example hosts: dermis-render (headless CLI), dermis-view (GLFW window) and dermis-bench (GPU time per pass).
add_subdirectory(common)
add_subdirectory(bench)
# dermis-render and dermis-view load glTF scenes and write images, so they need the import library.
if(DERMIS_WITH_IMPORT)
  add_subdirectory(render)
  if(DERMIS_WITH_VULKAN)
    add_subdirectory(foreign-vulkan)
  endif()
  add_subdirectory(foreign-gl)
  if(DERMIS_WITH_GLFW)
    add_subdirectory(view)
  endif()
endif()
