// Recording a frame: per character its posing, shadow map, texture-space lighting, dilation and blur, then
// the final pass into the host's target. Only what the settings and the scene need is recorded.
#include <algorithm>
#include <cmath>

#include "core/renderer_impl.h"
#include "core/shadow_fit.h"
#include "dermis/skeleton.h"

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

const Light* keyLight(std::span<const Light> lights) {
  for (const Light& light : lights)
    if (light.castsShadows) return &light;
  return nullptr;
}

Status checkSettings(const RenderSettings& s) {
  auto bad = [](std::string what) { return rendererError(MessageId::RendererSettings, std::move(what)); };
  if (s.shadows &&
      (s.shadowMapSize == 0 || s.shadowPcfTaps == 0 || s.shadowPcfTaps > TextureLightPass::kMaxPcfTaps))
    return bad("shadowMapSize must be > 0 and shadowPcfTaps in 1.." +
               std::to_string(TextureLightPass::kMaxPcfTaps));
  if (!(s.faceShadowFactor >= 0.0f && s.faceShadowFactor <= 1.0f))
    return bad("faceShadowFactor must be in [0, 1]");
  if (s.blur) {
    DERMIS_TRY(checkBlurSettings(s));
  }
  if (!(s.forwardScatter >= 0.0f && std::isfinite(s.forwardScatter)))
    return bad("forwardScatter must be >= 0");
  return okStatus();
}

// The key light's view of a character: its world-space bounding sphere in the current pose. Bounding the cage
// rather than the refined mesh is enough (the surface lies in the cage's convex hull) and far cheaper per frame.
Result<BoundingSphere> characterBounds(const Character& c) {
  if (!c.geometry.isSkinned()) return boundingSphere(c.cagePositions, c.modelToWorld);
  DERMIS_ASSIGN_OR_RETURN(SkinnedVertices skinned,
                          skinVertices(c.cagePositions, {}, c.cageJoints, c.cageWeights, c.jointMatrices));
  return boundingSphere(skinned.positions, c.modelToWorld);
}

Result<rhi::OwnedTexture> lightLikeTexture(rhi::Device& device, const Character& c, rhi::TextureUsage usage,
                                           const char* suffix) {
  return rhi::own(device,
                  device.createTexture({c.lightWidth, c.lightHeight, 1, TextureLightPass::kLightFormat,
                                        usage | rhi::TextureUsage::Sampled | rhi::TextureUsage::CopySrc,
                                        c.name + suffix}));
}

}  // namespace

Status Renderer::recordTextureLighting(rhi::CommandList& list, CharacterId id,
                                       std::span<const Light> lights) {
  DERMIS_ASSIGN_OR_RETURN(Character * character, impl_->find(id));
  if (lights.size() > size_t(kMaxLights))
    return makeError(ErrorCode::InvalidArgument, MessageId::RendererLights,
                     std::to_string(lights.size()) + " lights given; at most " + std::to_string(kMaxLights) +
                         " are supported");
  if (character->geometry.isSkinned()) {
    if (character->jointMatrices.empty())
      return rendererError(
          MessageId::RendererSettings,
          "character '" + character->name + "' is skinned but has no pose: call setJointMatrices");
    DERMIS_TRY(character->geometry.record(list, impl_->skinning, impl_->refine, character->jointMatrices));
  }
  TextureLightPass::Inputs inputs;
  inputs.mesh = &character->geometry.mesh();
  inputs.modelToWorld = character->modelToWorld;
  inputs.lights = lights;
  inputs.target = character->light.get();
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
  rhi::Device& device = *r.device;
  if (lights.size() > size_t(kMaxLights))
    return makeError(ErrorCode::InvalidArgument, MessageId::RendererLights,
                     std::to_string(lights.size()) + " lights given; at most " + std::to_string(kMaxLights) +
                         " are supported");
  DERMIS_TRY(checkSettings(settings));
  const FinalPass::Output output =
      settings.toneMap ? FinalPass::Output::ToneMappedSrgb : FinalPass::Output::LinearHdr;
  if (target.color.isNull() || target.depth.isNull() || target.width == 0 || target.height == 0 ||
      target.colorFormat != FinalPass::colorFormat(output))
    return rendererError(MessageId::RendererTarget,
                         std::string("the frame target needs a colour texture of format ") +
                             rhi::formatName(FinalPass::colorFormat(output)) + " (toneMap " +
                             (settings.toneMap ? "on" : "off") + "), a D32F depth texture and a size > 0");

  TimingFrame* timing = nullptr;
  if (settings.timestamps) {
    timing = &r.timing[r.timingSlot];
    r.timingSlot = (r.timingSlot + 1) % uint32_t(r.timing.size());
    timing->passes.clear();
    timing->recorded = true;
  }
  PassTimer timer(list, timing);
  const Light* key = settings.shadows ? keyLight(lights) : nullptr;

  bool firstCharacter = true;
  for (auto& [id, c] : r.characters) {
    rhi::ScopedDebugLabel label(list, "dermis.character." + c.name);
    if (c.geometry.isSkinned()) {
      if (c.jointMatrices.empty())
        return rendererError(MessageId::RendererSettings,
                             "character '" + c.name + "' is skinned but has no pose: call setJointMatrices");
      Status posed = okStatus();
      timer.run("skinning", [&] { posed = c.geometry.record(list, r.skinning, r.refine, c.jointMatrices); });
      DERMIS_TRY(posed);
    }

    TextureLightPass::Inputs light;
    light.mesh = &c.geometry.mesh();
    light.modelToWorld = c.modelToWorld;
    light.lights = lights;
    light.target = c.light.get();
    light.width = c.lightWidth;
    light.height = c.lightHeight;
    light.cameraPosition = camera.position;
    light.scatterStrength = settings.forwardScatter;
    // A constant blur size of 1 needs no map lookup: the variant without it is compiled.
    if (!c.material.blurSizeIsOne) light.blurSizeMap = c.material.blurSize.get();

    c.frameHadShadow = false;
    if (key) {
      if (c.shadowMapSize != settings.shadowMapSize) {
        DERMIS_ASSIGN_OR_RETURN(
            c.shadowMap, ShadowPass::createShadowMap(device, settings.shadowMapSize, c.name + ".shadow"));
        c.shadowMapSize = settings.shadowMapSize;
      }
      DERMIS_ASSIGN_OR_RETURN(BoundingSphere bounds, characterBounds(c));
      DERMIS_ASSIGN_OR_RETURN(ShadowProjection projection,
                              fitShadowProjection(*key, bounds.center, bounds.radius));
      timer.run("shadow", [&] {
        r.shadow.record(list, {&c.geometry.mesh(), c.modelToWorld, projection.viewProjection(),
                               c.shadowMap.get(), c.shadowMapSize});
      });
      light.shadow.map = c.shadowMap.get();
      light.shadow.projection = projection;
      light.shadow.size = c.shadowMapSize;
      light.shadow.pcfTaps = settings.shadowPcfTaps;
      if (settings.shadowPcfTaps > 1) light.shadow.normalOffsetTexels = light.shadow.pcfRadiusTexels + 1.5f;
      light.shadow.faceShadowFactor = settings.faceShadowFactor;
      c.frameHadShadow = true;
    } else if (c.shadowMap) {
      // Shadows went away: give the map back rather than keep it for a frame that may never come.
      c.shadowMap.reset();
      c.shadowMapSize = 0;
    }
    DERMIS_TRY(r.textureLight.prepare(device, r.shaders, TextureLightPass::featuresOf(light)));
    timer.run("texture_light", [&] { r.textureLight.record(list, light); });

    BlurFrame blurFrame;  // the blur's kernel and the dilation band it needs (core/character_blur.h)
    if (settings.blur) {
      DERMIS_ASSIGN_OR_RETURN(blurFrame, r.blur.prepare(device, r.shaders, c, settings));
    }
    rhi::TextureHandle diffuse = c.light.get();
    c.frameHadDilation = settings.dilation;
    if (settings.dilation) {
      if (!c.dilated) {
        DERMIS_ASSIGN_OR_RETURN(c.dilated,
                                lightLikeTexture(device, c, rhi::TextureUsage::Storage, ".dilated"));
        DERMIS_ASSIGN_OR_RETURN(c.seeds,
                                DilationPass::createSeedBuffers(device, c.lightWidth, c.lightHeight, c.name));
      }
      DilationPass::Inputs dilate{diffuse,      c.dilated.get(), c.seeds.ping.get(),  c.seeds.pong.get(),
                                  c.lightWidth, c.lightHeight,   blurFrame.bandTexels};
      timer.run("dilation", [&] { r.dilation.record(list, dilate); });
      diffuse = c.dilated.get();
    }
    c.frameHadBlur = settings.blur;
    if (settings.blur) {
      if (!c.blurred) {
        // Both usages, so switching the implementation between frames needs no reallocation.
        DERMIS_ASSIGN_OR_RETURN(
            c.blurred,
            lightLikeTexture(device, c, rhi::TextureUsage::Storage | rhi::TextureUsage::RenderTarget,
                             ".blurred"));
      }
      if (blurFrame.stretchNeeded)
        timer.run("stretch",
                  [&] { r.blur.recordStretch(list, r.dilation, c, blurFrame, settings.dilation); });
      Status blurred = okStatus();
      timer.run("blur", [&] {
        blurred = r.blur.record(list, device, r.shaders, c, settings, blurFrame, diffuse, settings.dilation);
      });
      DERMIS_TRY(blurred);
      diffuse = c.blurred.get();
    }

    FinalPass::Config config = FinalPass::configFor(c.material, output);
    config.specular = config.specular && settings.specular;
    config.normalMap = config.normalMap && settings.normalMap;
    DERMIS_ASSIGN_OR_RETURN(const FinalPass* final, r.finalPass(config));
    FinalPass::Inputs inputs;
    inputs.mesh = &c.geometry.mesh();
    inputs.material = &c.material;
    inputs.modelToWorld = c.modelToWorld;
    inputs.viewProjection = camera.projection * camera.view;
    inputs.cameraPosition = camera.position;
    inputs.lights = lights;
    inputs.blurredLight = diffuse;
    inputs.colorTarget = target.color;
    inputs.depthTarget = target.depth;
    inputs.width = target.width;
    inputs.height = target.height;
    inputs.clearColor = inputs.clearDepth = target.clear && firstCharacter;
    inputs.clearColorValue = target.clearColor;
    timer.run("final", [&] { final->record(list, inputs); });
    firstCharacter = false;
  }
  return list.status();
}

}  // namespace dermis
