# GLFW windows for interactive hosts such as dermis-view: OpenGL 4.5 core windows with a GL device on the
# window's context, and (with the Vulkan backend) Vulkan surfaces on windows without a context.
add_library(dermis_glfw STATIC src/glfw_window.cpp src/message_id.cpp)
add_library(dermis::glfw ALIAS dermis_glfw)
target_include_directories(dermis_glfw PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
# glfw is public: hosts drive the window (events, buffer swaps) through Window::handle().
target_link_libraries(dermis_glfw PUBLIC dermis::foundation dermis::rhi_gl glfw)
if(DERMIS_WITH_VULKAN)
  # Vulkan's headers only: GLFW loads the Vulkan loader itself, so nothing here links libvulkan, and the
  # installed package (which has no Vulkan targets) needs no Vulkan dependency. Hosts including glfw_vulkan.h
  # bring their own Vulkan headers, as they do for their own Vulkan code.
  target_sources(dermis_glfw PRIVATE src/glfw_vulkan.cpp)
  target_link_libraries(dermis_glfw PRIVATE $<BUILD_INTERFACE:Vulkan::Vulkan>)
endif()
dermis_set_warnings(dermis_glfw)
