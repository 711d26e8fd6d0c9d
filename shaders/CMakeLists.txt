# The one GLSL 450 tree shared by the OpenGL and Vulkan backends. Entry shaders are listed here; files under
# include/ (*.glsl) are pulled in with #include "..." and are host-includable (see docs/shaders.md).
set(DERMIS_ENTRY_SHADERS
    texture_light.vert
    texture_light.frag
    texture_light.comp
    skinning.comp
    refine.comp
    final.vert
    final.frag
    dilate_seed.comp
    dilate_jump.comp
    dilate_resolve.comp
    fullscreen.vert
    blur.frag
    blur.comp
    shadow.vert
    stretch.vert
    stretch.frag
    stretch.comp
    gaussian_blur.comp)

add_library(dermis_shaders STATIC src/embedded.cpp)
add_library(dermis::shaders ALIAS dermis_shaders)
target_include_directories(dermis_shaders PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(dermis_shaders PUBLIC dermis::rhi)
dermis_set_warnings(dermis_shaders)
dermis_embed_shaders(dermis_shaders ROOT "${CMAKE_CURRENT_SOURCE_DIR}" SHADERS ${DERMIS_ENTRY_SHADERS})
