#include "passes/refine_pass.h"

#include <glm/glm.hpp>

#include "passes/compute_pass.h"

namespace dermis {
namespace {
enum Binding : uint32_t { kParams = 0, kControl, kOffsets, kIndices, kWeights, kRenderVertices, kOutput };

struct RefineUniforms {
  glm::uvec4 counts;
  glm::uvec4 tableOffset;
};
}  // namespace

Result<RefinePass> RefinePass::create(rhi::Device& device, ShaderCache& shaders) {
  using rhi::BindingType;
  RefinePass pass;
  DERMIS_ASSIGN_OR_RETURN(pass.pipeline_,
                          createComputePipeline(device, shaders, "refine.comp",
                                                {{kParams, BindingType::UniformBuffer},
                                                 {kControl, BindingType::StorageBuffer},
                                                 {kOffsets, BindingType::StorageBuffer},
                                                 {kIndices, BindingType::StorageBuffer},
                                                 {kWeights, BindingType::StorageBuffer},
                                                 {kRenderVertices, BindingType::StorageBuffer},
                                                 {kOutput, BindingType::StorageBuffer}}));
  return pass;
}

void RefinePass::record(rhi::CommandList& list, const Inputs& inputs) const {
  rhi::ScopedDebugLabel label(list, "dermis.refine");
  for (rhi::BufferHandle b : {inputs.controlVertices, inputs.rowOffsets, inputs.stencilIndices,
                              inputs.stencilWeights, inputs.renderVertices})
    list.transition(b, rhi::ResourceState::ShaderRead);
  // Read-write: the shader keeps the UVs already in the buffer.
  list.transition(inputs.output, rhi::ResourceState::ShaderWrite);
  list.bindPipeline(pipeline_.get());
  const RefineUniforms uniforms{{inputs.renderVertexCount, 0, 0, 0},
                                {inputs.positionTableRow, inputs.duTableRow, inputs.dvTableRow, 0}};
  list.pushUniforms(kParams, uniforms);
  list.bindStorageBuffer(kControl, inputs.controlVertices);
  list.bindStorageBuffer(kOffsets, inputs.rowOffsets);
  list.bindStorageBuffer(kIndices, inputs.stencilIndices);
  list.bindStorageBuffer(kWeights, inputs.stencilWeights);
  list.bindStorageBuffer(kRenderVertices, inputs.renderVertices);
  list.bindStorageBuffer(kOutput, inputs.output);
  list.dispatch(groupsFor(inputs.renderVertexCount));
  list.transition(inputs.output, rhi::ResourceState::ShaderRead);
}

}  // namespace dermis
