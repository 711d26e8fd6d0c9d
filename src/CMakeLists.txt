# The plugin. dermis::dermis is the runtime (meshes, subdivision, skinning, the passes); it takes geometry and
# pixels from the host through plain C++ descriptions. dermis::image (OpenImageIO) and dermis::import
# (tinygltf) are separate so an engine with its own asset pipeline can leave them out; demo content and
# readback are in dermis::toolkit (toolkit/), the CPU reference in dermis::reference (tools/reference/).
# The runtime's layers, each including only its own or lower ones (scripts/check-layers.py): model (CPU data
# and maths), gpu (GPU-side data), graph (the frame-graph interface), passes, renderer.
add_library(dermis STATIC
  model/blur_kernel.cpp
  model/diffusion_profile.cpp
  model/light_texture_inputs.cpp
  model/lights.cpp
  model/mesh.cpp
  model/message_id.cpp
  model/poisson_disc.cpp
  model/profile_cache.cpp
  model/shadow_fit.cpp
  model/skeleton/animation.cpp
  model/skeleton/pose.cpp
  model/skeleton/skinning.cpp
  gpu/gpu_material.cpp
  gpu/gpu_mesh.cpp
  gpu/gpu_types.cpp
  gpu/shader_cache.cpp
  gpu/texture_light_features.cpp
  graph/frame_graph.cpp
  graph/resource_fitter.cpp
  passes/blur_pass.cpp
  passes/character_geometry.cpp
  passes/compute_pass.cpp
  passes/dilation_pass.cpp
  passes/final_pass.cpp
  passes/gaussian_blur_pass.cpp
  passes/refine_pass.cpp
  passes/shadow_pass.cpp
  passes/skinning_pass.cpp
  passes/stretch_pass.cpp
  passes/texel_surface_map.cpp
  passes/texture_light_compute_pass.cpp
  passes/texture_light_pass.cpp
  passes/texture_light_compute_frame_pass.cpp
  passes/stretch_compute_pass.cpp
  renderer/decide_facts.cpp
  renderer/frame.cpp
  renderer/frame_passes.cpp
  renderer/frame_plan.cpp
  renderer/frame_plan_format.cpp
  renderer/renderer.cpp)
add_library(dermis::dermis ALIAS dermis)
target_include_directories(dermis
  PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(dermis PUBLIC dermis::foundation dermis::rhi dermis::shaders glm::glm)
dermis_set_warnings(dermis)

add_subdirectory(subdiv)
if(DERMIS_WITH_IMPORT)
  add_subdirectory(image)
  add_subdirectory(import)
endif()
