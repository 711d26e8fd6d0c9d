// Executing the frame plan (frame_plan.cpp): the shared resources and each character's fitted to what the
// plan's passes declare, then per character each planned pass handed its config and resources, in the list's
// order. What the frame produced is committed only after the whole list recorded without error.
#include <functional>
#include <map>
#include <utility>
#include <vector>

#include "passes/texture_light_pass.h"
#include "renderer/renderer_impl.h"

namespace dermis {
namespace {

// Brackets each pass with timestamps when the frame is timed.
class PassTimer {
 public:
  PassTimer(rhi::CommandList& list, TimingFrame* frame) : list_(list), frame_(frame) {}
  template <class F>
  void run(const char* pass, F&& record) {
    const bool timed = frame_ && frame_->passes.size() < kMaxTimedPasses;
    const uint32_t index = timed ? uint32_t(frame_->passes.size()) : 0;
    if (timed) {
      frame_->passes.push_back(pass);
      list_.writeTimestamp(frame_->pool.get(), 2 * index);
    }
    record();
    if (timed) list_.writeTimestamp(frame_->pool.get(), 2 * index + 1);
  }

 private:
  rhi::CommandList& list_;
  TimingFrame* frame_;
};

// What recording one frame needs besides the plan.
struct FrameRecording {
  rhi::CommandList& list;
  rhi::Device& device;
  ShaderCache& shaders;
  std::map<uint32_t, Character>& characters;
  const ResourceSet& shared;
  const PlannedFrame& frame;
  PassTimer timer;
  std::vector<std::function<void()>> onCommit;
};

// Fits the character's resources to the plan (whatever it loses, the lighting cached in them goes too), then
// runs its planned passes.
Status recordCharacter(FrameRecording& r, const PlannedCharacter& planned, const CharacterPlan& p,
                       bool first) {
  Character& c = r.characters.at(planned.facts.id);
  rhi::ScopedDebugLabel label(r.list, "dermis.character." + c.name);
  if (!p.reusesLightTexture) c.lit.reset();  // about to be overwritten
  c.lightWidth = planned.facts.lightWidth;
  c.lightHeight = planned.facts.lightHeight;
  DERMIS_ASSIGN_OR_RETURN(bool lost, c.resources.fit(r.device, planned.resources));
  if (lost) c.lit.reset();
  CharacterProducts products;
  PassContext context{r.list, r.device, r.shaders, r.frame.facts, planned.facts,
                      c,      r.shared, first,     products,      r.onCommit};
  for (const PlannedStep& step : planned.steps) {
    Status recorded = okStatus();
    r.timer.run(plannedPassName(step.slot), [&] { recorded = step.pass->execute(context, step.config); });
    DERMIS_TRY(recorded);
  }
  if (!p.reusesLightTexture) {
    c.frameHadShadow = p.runs(PlannedPass::Shadow);
    // The compute light dilates in place: its light texture is the dilated one.
    c.frameHadDilation =
        p.runs(PlannedPass::Dilation) || (planned.facts.dilatesInPlace && p.runs(PlannedPass::TextureLight));
    c.frameHadBlur = p.runs(PlannedPass::Blur);
    if (!p.final.directLighting) r.onCommit.push_back([&c, &planned] { c.lit = planned.facts.inputs; });
  }
  return okStatus();
}

}  // namespace

Status Renderer::recordTextureLighting(rhi::CommandList& list, CharacterId id,
                                       std::span<const Light> lights) {
  DERMIS_ASSIGN_OR_RETURN(Character * character, impl_->find(id));
  DERMIS_TRY(validateLights(lights));
  if (character->geometry.isSkinned()) {
    if (character->jointMatrices.empty())
      return rendererError(
          MessageId::RendererNoPose,
          "character '" + character->name + "' is skinned but has no pose: call setJointMatrices");
    DERMIS_TRY(character->geometry.record(list, impl_->skinning, impl_->refine, character->jointMatrices));
    character->skinnedPoseVersion = character->poseVersion;
  }
  // This overwrites the light texture a frame may have cached; a plan that left it out brings it back at
  // the size the character was last lit at (its largest before any frame).
  character->lit.reset();
  if (!character->lightWidth) {
    character->lightWidth = character->maxLightWidth;
    character->lightHeight = character->maxLightHeight;
  }
  const ResourceDecl light = lightTextureResource(*character, character->lightWidth, character->lightHeight);
  DERMIS_TRY(character->resources.ensure(*impl_->device, light));
  TextureLightPass::Inputs inputs;
  inputs.mesh = &character->geometry.mesh();
  inputs.modelToWorld = character->modelToWorld;
  inputs.lights = lights;
  inputs.target = character->resources.texture(light.name);
  inputs.width = character->lightWidth;
  inputs.height = character->lightHeight;
  DERMIS_TRY(
      impl_->textureLight.prepare(*impl_->device, impl_->shaders, TextureLightPass::featuresOf(inputs)));
  impl_->textureLight.record(list, inputs);
  return list.status();
}

Status Renderer::recordFrame(rhi::CommandList& list, const Camera& camera, std::span<const Light> lights,
                             const RenderSettings& settings, const FrameTarget& target) {
  Impl& r = *impl_;
  DERMIS_ASSIGN_OR_RETURN(PlannedFrame frame, r.planFrame(camera, lights, settings, target));
  DERMIS_TRY(r.shared.fit(*r.device, frame.sharedResources));
  TimingFrame* timing = nullptr;
  if (settings.timestamps) {
    timing = &r.timing[r.timingSlot];
    r.timingSlot = (r.timingSlot + 1) % uint32_t(r.timing.size());
    timing->passes.clear();
    timing->recorded = true;
  }
  FrameRecording recording{list, *r.device, r.shaders, r.characters, r.shared, frame, PassTimer(list, timing),
                           {}};
  for (size_t index = 0; index < frame.characters.size(); ++index)
    DERMIS_TRY(recordCharacter(recording, frame.characters[index], frame.plan.characters[index], index == 0));
  DERMIS_TRY(list.status());
  for (const auto& commit : recording.onCommit) commit();
  return okStatus();
}

}  // namespace dermis
