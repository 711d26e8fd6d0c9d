# Glue for hosts: headless EGL contexts, GLFW windows, adopting a host's GL context or Vulkan device.
add_subdirectory(egl)
add_subdirectory(gl)
if(DERMIS_WITH_GLFW)
  add_subdirectory(glfw)
endif()
if(DERMIS_WITH_VULKAN)
  add_subdirectory(vulkan)
endif()
