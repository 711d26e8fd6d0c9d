#include "passes/stretch_compute_pass.h"

#include "passes/compute_pass.h"

namespace dermis {
namespace {

// The bindings of stretch.comp.
enum Binding : uint32_t {
  kParams = 0,
  kVertices = 1,
  kTriangles = 2,
  kTexelSurfaces = 3,
  kTarget = 4,
  kTiles = 5
};

// StretchParams in shaders/stretch.comp.
struct StretchComputeUniforms {
  glm::mat4 model;
  glm::vec4 scale;  // millimetres per unit, width, height
};
static_assert(sizeof(StretchComputeUniforms) == 80);

}  // namespace

Result<StretchComputePass> StretchComputePass::create(rhi::Device& device, ShaderCache& shaders) {
  using rhi::BindingType;
  StretchComputePass pass;
  DERMIS_ASSIGN_OR_RETURN(pass.pipeline_, createComputePipeline(device, shaders, "stretch.comp",
                                                                {{kParams, BindingType::UniformBuffer},
                                                                 {kVertices, BindingType::StorageBuffer},
                                                                 {kTriangles, BindingType::StorageBuffer},
                                                                 {kTexelSurfaces, BindingType::StorageBuffer},
                                                                 {kTarget, BindingType::StorageTexture},
                                                                 {kTiles, BindingType::StorageBuffer}}));
  return pass;
}

void StretchComputePass::record(rhi::CommandList& list, const Inputs& inputs) const {
  const StretchComputeUniforms uniforms{
      inputs.modelToWorld,
      glm::vec4(inputs.millimetresPerUnit, float(inputs.width), float(inputs.height), 0.0f)};
  rhi::ScopedDebugLabel label(list, "dermis.stretch.compute");
  list.transition(inputs.mesh->vertices.get(), rhi::ResourceState::ShaderRead);
  list.transition(inputs.map.triangles, rhi::ResourceState::ShaderRead);
  list.transition(inputs.map.texels, rhi::ResourceState::ShaderRead);
  list.transition(inputs.map.tiles, rhi::ResourceState::ShaderRead);
  list.transition(inputs.target, rhi::ResourceState::ShaderWrite);
  list.bindPipeline(pipeline_.get());
  list.pushUniforms(kParams, uniforms);
  list.bindStorageBuffer(kVertices, inputs.mesh->vertices.get());
  list.bindStorageBuffer(kTriangles, inputs.map.triangles);
  list.bindStorageBuffer(kTexelSurfaces, inputs.map.texels);
  list.bindStorageTexture(kTarget, inputs.target);
  list.bindStorageBuffer(kTiles, inputs.map.tiles);
  dispatchTiles(list, inputs.map.tileCount);
  list.transition(inputs.target, rhi::ResourceState::ShaderRead);
}

}  // namespace dermis
