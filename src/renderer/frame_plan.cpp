// Building the frame plan: the frame's facts decided once (graph/frame_facts.h), then per character a loop
// over the one list of pass declarations (renderer/frame_passes.cpp) collecting which passes run, their
// variants, shader variants and resources. frame.cpp executes the plan; frame_plan_format.cpp prints it.
#include <set>

#include "renderer/renderer_impl.h"

namespace dermis {
namespace {

// The list entry that serves `slot` this frame: the first that does not decline it; `declined` gets why each
// before it did.
Result<FramePass*> implementationOf(const FramePassList& passes, PlannedPass slot, const FrameFacts& frame,
                                    const CharacterFacts& facts, std::vector<std::string>& declined) {
  for (const auto& pass : passes) {
    if (pass->slot() != slot) continue;
    std::optional<std::string> why = pass->declinesFor(frame, facts);
    if (!why) return pass.get();
    declined.push_back(std::move(*why));
  }
  std::string reasons;
  for (const std::string& why : declined) reasons += (reasons.empty() ? "" : "; ") + why;
  return makeError(ErrorCode::Unsupported, MessageId::RendererSettings,
                   std::string("no implementation of the ") + plannedPassName(slot) +
                       " pass serves this frame: " + reasons);
}

Status planCharacter(const FramePassList& passes, const FrameFacts& frame, PlannedCharacter& planned,
                     CharacterPlan& p, std::set<std::string>& variants) {
  const CharacterFacts& facts = planned.facts;
  p.character = facts.id;
  p.name = facts.character->name;
  p.lightWidth = facts.lightWidth;
  p.lightHeight = facts.lightHeight;
  p.screenDiameterPixels = facts.screenDiameterPixels;
  p.reusesLightTexture = facts.reusesLightTexture;
  p.keepsDilated = facts.keepsDilated;
  p.keepsBlurred = facts.keepsBlurred;
  p.dilationBandTexels = facts.dilationBandTexels;
  p.blurKernel = frame.kernel;
  if (frame.blurs) p.blurFinestMmPerTexel = facts.blur.finestMmPerTexel;
  for (int i = 0; i < kPlannedPassCount; ++i) {
    const PlannedPass slot = PlannedPass(i);
    std::vector<std::string> declined;
    DERMIS_ASSIGN_OR_RETURN(FramePass * pass, implementationOf(passes, slot, frame, facts, declined));
    DERMIS_ASSIGN_OR_RETURN(PassSetup setup, pass->setup(frame, facts, p));
    PassPlan& entry = p.passes[i];
    entry = {slot, setup.runs, setup.runs ? setup.variant : "", setup.runs ? "" : setup.omittedBecause,
             std::move(declined)};
    for (ResourceDecl& r : setup.resources) {
      p.resources.push_back(r.planned());
      planned.resources.push_back(std::move(r));
    }
    if (!setup.runs) continue;
    variants.insert(setup.shaderVariants.begin(), setup.shaderVariants.end());
    planned.steps.push_back({slot, pass, std::move(setup.config)});
  }
  return okStatus();
}

}  // namespace

const char* plannedPassName(PlannedPass pass) {
  switch (pass) {
    case PlannedPass::Skinning:
      return "skinning";
    case PlannedPass::Refine:
      return "refine";
    case PlannedPass::Shadow:
      return "shadow";
    case PlannedPass::TextureLight:
      return "texture_light";
    case PlannedPass::Dilation:
      return "dilation";
    case PlannedPass::Stretch:
      return "stretch";
    case PlannedPass::Blur:
      return "blur";
    case PlannedPass::Final:
      return "final";
  }
  return "unknown";
}

uint64_t FramePlan::resourceBytes() const {
  uint64_t bytes = 0;
  for (const PlannedResource& r : sharedResources) bytes += r.bytes;
  for (const CharacterPlan& c : characters)
    for (const PlannedResource& r : c.resources) bytes += r.bytes;
  return bytes;
}

Result<PlannedFrame> Renderer::Impl::planFrame(const Camera& camera, std::span<const Light> lights,
                                               const RenderSettings& settings,
                                               const FrameTarget& target) const {
  DERMIS_ASSIGN_OR_RETURN(FrameFacts facts,
                          frameFacts(camera, lights, settings, target, device->info(), profiles));
  PlannedFrame frame{{}, std::move(facts), {}, {}};
  for (const auto& pass : passes) DERMIS_TRY(pass->declareShared(frame.facts, frame.sharedResources));
  for (const ResourceDecl& r : frame.sharedResources) frame.plan.sharedResources.push_back(r.planned());
  if (frame.facts.keyLight) frame.plan.shadowMapSize = settings.shadowMapSize;
  std::set<std::string> variants;
  for (const auto& [id, c] : characters) {
    PlannedCharacter planned;
    DERMIS_ASSIGN_OR_RETURN(planned.facts, characterFacts(frame.facts, id, c, profiles));
    CharacterPlan p;
    DERMIS_TRY(planCharacter(passes, frame.facts, planned, p, variants));
    frame.plan.characters.push_back(std::move(p));
    frame.characters.push_back(std::move(planned));
  }
  frame.plan.shaderVariants.assign(variants.begin(), variants.end());
  return frame;
}

Result<FramePlan> Renderer::plan(const Camera& camera, std::span<const Light> lights,
                                 const RenderSettings& settings, const FrameTarget& target) const {
  DERMIS_ASSIGN_OR_RETURN(PlannedFrame frame, impl_->planFrame(camera, lights, settings, target));
  return std::move(frame.plan);
}

}  // namespace dermis
