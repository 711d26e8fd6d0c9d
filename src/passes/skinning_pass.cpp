#include "passes/skinning_pass.h"

#include <glm/glm.hpp>

#include "passes/compute_pass.h"

namespace dermis {
namespace {
enum Binding : uint32_t { kParams = 0, kRest = 1, kInfluences = 2, kJoints = 3, kOutput = 4 };
}

Result<SkinningPass> SkinningPass::create(rhi::Device& device, ShaderCache& shaders) {
  using rhi::BindingType;
  SkinningPass pass;
  DERMIS_ASSIGN_OR_RETURN(pass.pipeline_, createComputePipeline(device, shaders, "skinning.comp",
                                                                {{kParams, BindingType::UniformBuffer},
                                                                 {kRest, BindingType::StorageBuffer},
                                                                 {kInfluences, BindingType::StorageBuffer},
                                                                 {kJoints, BindingType::StorageBuffer},
                                                                 {kOutput, BindingType::StorageBuffer}}));
  return pass;
}

void SkinningPass::record(rhi::CommandList& list, const Inputs& inputs) const {
  rhi::ScopedDebugLabel label(list, "dermis.skinning");
  list.transition(inputs.restVertices, rhi::ResourceState::ShaderRead);
  list.transition(inputs.influences, rhi::ResourceState::ShaderRead);
  list.transition(inputs.jointMatrices, rhi::ResourceState::ShaderRead);
  list.transition(inputs.output, rhi::ResourceState::ShaderWrite);
  list.bindPipeline(pipeline_.get());
  list.pushUniforms(kParams, glm::uvec4(inputs.vertexCount, inputs.jointCount, 0, 0));
  list.bindStorageBuffer(kRest, inputs.restVertices);
  list.bindStorageBuffer(kInfluences, inputs.influences);
  list.bindStorageBuffer(kJoints, inputs.jointMatrices);
  list.bindStorageBuffer(kOutput, inputs.output);
  list.dispatch(groupsFor(inputs.vertexCount));
  list.transition(inputs.output, rhi::ResourceState::ShaderRead);
}

}  // namespace dermis
