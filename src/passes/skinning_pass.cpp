#include "passes/skinning_pass.h"

#include <glm/glm.hpp>

#include "graph/frame_graph.h"
#include "passes/character.h"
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

namespace {

// The frame's skinning: the pose uploaded and the vertices (or the cage, when refined per frame) skinned,
// only when the pose changed since the vertex buffer was last skinned.
class SkinningFramePass final : public TypedFramePass<std::monostate> {
 public:
  explicit SkinningFramePass(const SkinningPass& pass) : pass_(pass) {}
  PlannedPass slot() const override { return PlannedPass::Skinning; }

 protected:
  Status declare(const FrameFacts&, const CharacterFacts& facts, CharacterPlan&, PassSetup& setup,
                 std::monostate&) const override {
    const Character& c = *facts.character;
    if (!c.geometry.isSkinned())
      setup.omit("static mesh");
    else if (c.skinnedPoseVersion == c.poseVersion)
      setup.omit("pose unchanged since it was last skinned");
    else
      setup.run("skinning.comp", {"skinning.comp"});
    return okStatus();
  }
  Status run(PassContext& context, const std::monostate&) override {
    Character& c = context.character;
    c.skinnedPoseVersion = 0;  // the vertex buffer holds no known pose until the list runs
    DERMIS_TRY(c.geometry.recordSkinning(context.list, pass_, c.jointMatrices));
    context.onCommit.push_back([&c, pose = c.poseVersion] { c.skinnedPoseVersion = pose; });
    return okStatus();
  }

 private:
  const SkinningPass& pass_;
};

}  // namespace

Result<std::unique_ptr<FramePass>> makeSkinningFramePass(const FramePassDeps& deps) {
  return std::unique_ptr<FramePass>(new SkinningFramePass(deps.skinning));
}

}  // namespace dermis
