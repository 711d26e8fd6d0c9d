#include "passes/refine_pass.h"

#include <glm/glm.hpp>

#include "graph/frame_graph.h"
#include "passes/character.h"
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

namespace {

// The frame's refinement: the skinned cage refined into the render vertices by the stencil tables, whenever
// the skinning runs on a character refined per frame.
class RefineFramePass final : public TypedFramePass<std::monostate> {
 public:
  explicit RefineFramePass(const RefinePass& pass) : pass_(pass) {}
  PlannedPass slot() const override { return PlannedPass::Refine; }

 protected:
  Status declare(const FrameFacts&, const CharacterFacts& facts, CharacterPlan&, PassSetup& setup,
                 std::monostate&) const override {
    const Character& c = *facts.character;
    if (!c.geometry.isSkinned())
      setup.omit("static mesh (refined once when added)");
    else if (c.skinnedPoseVersion == c.poseVersion)
      setup.omit("pose unchanged since it was last skinned");
    else if (!c.geometry.isRefinedPerFrame())
      setup.omit("refinement level 0: no stencil tables");
    else
      setup.run("refine.comp", {"refine.comp"});
    return okStatus();
  }
  Status run(PassContext& context, const std::monostate&) override {
    context.character.geometry.recordRefinement(context.list, pass_);
    return okStatus();
  }

 private:
  const RefinePass& pass_;
};

}  // namespace

Result<std::unique_ptr<FramePass>> makeRefineFramePass(const FramePassDeps& deps) {
  return std::unique_ptr<FramePass>(new RefineFramePass(deps.refine));
}

}  // namespace dermis
