# The plugin. dermis::dermis is the runtime (meshes, subdivision, skinning, the passes); it takes geometry and
# pixels from the host through plain C++ descriptions. dermis::image (OpenImageIO) and dermis::import
# (tinygltf) are separate so an engine with its own asset pipeline can leave them out; demo content and
# readback are in dermis::toolkit (toolkit/), the CPU reference in dermis::reference (tools/reference/).
add_library(dermis STATIC
  core/character_geometry.cpp
  core/blur_kernel.cpp
  core/diffusion_profile.cpp
  core/frame.cpp
  core/frame_facts.cpp
  core/frame_passes.cpp
  core/frame_plan.cpp
  core/light_texture_inputs.cpp
  core/profile_cache.cpp
  core/resource_fitter.cpp
  core/frame_plan_format.cpp
  core/gpu_mesh.cpp
  core/gpu_types.cpp
  core/lights.cpp
  core/mesh.cpp
  core/renderer.cpp
  core/message_id.cpp
  core/shader_cache.cpp
  passes/compute_pass.cpp
  passes/refine_pass.cpp
  passes/skinning_pass.cpp
  passes/texture_light_pass.cpp
  passes/texel_surface_map.cpp
  passes/texture_light_compute_pass.cpp
  core/gpu_material.cpp
  passes/final_pass.cpp
  core/poisson_disc.cpp
  passes/dilation_pass.cpp
  passes/blur_pass.cpp
  passes/stretch_pass.cpp
  passes/gaussian_blur_pass.cpp
  core/shadow_fit.cpp
  passes/shadow_pass.cpp)
add_library(dermis::dermis ALIAS dermis)
target_include_directories(dermis
  PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(dermis PUBLIC dermis::foundation dermis::rhi dermis::shaders glm::glm)
dermis_set_warnings(dermis)

# The CPU skeleton, animation and skinning: core code whatever DERMIS_WITH_IMPORT says, since the frame uses
# skinVertices (before, with the import library off, dermis::dermis did not link).
target_sources(dermis PRIVATE core/skeleton/animation.cpp core/skeleton/pose.cpp core/skeleton/skinning.cpp)

add_subdirectory(subdiv)
if(DERMIS_WITH_IMPORT)
  add_subdirectory(image)
  add_subdirectory(import)
endif()
