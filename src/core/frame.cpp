// Executing the frame plan (frame_plan.cpp): per character its posing, shadow map, texture-space lighting,
// dilation and blur, then the final pass into the host's target, each only where the plan runs it. Resources
// follow the plan: created when it first needs them, reallocated when their size changes, freed when it no
// longer uses them.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/renderer_impl.h"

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

Result<rhi::OwnedTexture> lightLikeTexture(rhi::Device& device, const Character& c, rhi::TextureUsage usage,
                                           const char* suffix) {
  return rhi::own(device,
                  device.createTexture({c.lightWidth, c.lightHeight, 1, TextureLightPass::kLightFormat,
                                        usage | rhi::TextureUsage::Sampled | rhi::TextureUsage::CopySrc,
                                        c.name + suffix}));
}

Result<rhi::OwnedTexture> stretchTexture(rhi::Device& device, const Character& c, rhi::TextureUsage usage,
                                         const char* suffix) {
  return rhi::own(device, device.createTexture({c.lightWidth, c.lightHeight, 1, StretchPass::kFormat,
                                                usage | rhi::TextureUsage::Sampled, c.name + suffix}));
}

// Makes the character's textures those `plan` uses: the light texture at the planned size (none with direct
// lighting), the dilation target and seeds only while it dilates, the blur target and stretch maps only while
// it blurs (and the Gaussian scratch while a separable kernel does). A size
// change reallocates all of them; textures the plan stops using are freed. Whatever changes, the cached
// lighting is forgotten.
Status fitTextures(rhi::Device& device, Character& c, const CharacterPlan& plan) {
  const bool dilates = plan.keepsDilated;
  const bool blurs = plan.keepsBlurred;
  const bool resized = plan.lightWidth != c.lightWidth || plan.lightHeight != c.lightHeight;
  if (resized || !plan.lightWidth) {
    c.light.reset();
    c.dilated.reset();
    c.blurred.reset();
    c.seeds = {};
    c.stretchRaw.reset();
    c.stretch.reset();
    c.stretchStale = true;
    c.gaussianScratch = {};
    c.lit.reset();
    c.lightWidth = plan.lightWidth;
    c.lightHeight = plan.lightHeight;
  }
  if (!plan.lightWidth) return okStatus();
  if (!c.light) {
    DERMIS_ASSIGN_OR_RETURN(c.light, lightLikeTexture(device, c, rhi::TextureUsage::RenderTarget, ".light"));
  }
  if (!dilates && c.dilated) {
    c.dilated.reset();
    c.seeds = {};
    c.lit.reset();
  } else if (dilates && (!c.dilated || !c.seeds.ping)) {
    // Both, or again: a failed seed allocation must not leave a dilated texture without seeds.
    DERMIS_ASSIGN_OR_RETURN(c.dilated, lightLikeTexture(device, c, rhi::TextureUsage::Storage, ".dilated"));
    DERMIS_ASSIGN_OR_RETURN(c.seeds,
                            DilationPass::createSeedBuffers(device, c.lightWidth, c.lightHeight, c.name));
  }
  if (!blurs && c.blurred) {
    c.blurred.reset();
    c.stretchRaw.reset();
    c.stretch.reset();
    c.stretchStale = true;
    c.lit.reset();
  } else if (blurs && !c.blurred) {
    // Both usages, so switching the implementation between frames needs no reallocation.
    DERMIS_ASSIGN_OR_RETURN(
        c.blurred, lightLikeTexture(device, c, rhi::TextureUsage::Storage | rhi::TextureUsage::RenderTarget,
                                    ".blurred"));
    DERMIS_ASSIGN_OR_RETURN(c.stretchRaw,
                            stretchTexture(device, c, rhi::TextureUsage::RenderTarget, ".stretch_raw"));
    DERMIS_ASSIGN_OR_RETURN(c.stretch, stretchTexture(device, c, rhi::TextureUsage::Storage, ".stretch"));
    c.stretchStale = true;
  }
  // The separable kernels' scratch, only while one of them blurs.
  const bool separable = blurs && plan.blurKernel != BlurKernel::PoissonDisc;
  if (!separable) {
    c.gaussianScratch = {};
  } else if (!c.gaussianScratch.sum) {
    DERMIS_ASSIGN_OR_RETURN(c.gaussianScratch,
                            GaussianBlurPass::createScratch(device, c.lightWidth, c.lightHeight, c.name));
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
          MessageId::RendererSettings,
          "character '" + character->name + "' is skinned but has no pose: call setJointMatrices");
    DERMIS_TRY(character->geometry.record(list, impl_->skinning, impl_->refine, character->jointMatrices));
    character->skinnedPoseVersion = character->poseVersion;
  }
  // This overwrites the light texture a frame may have cached; a plan that left it out brings it back at
  // the size the character was last lit at (its largest before any frame).
  character->lit.reset();
  if (!character->light) {
    if (!character->lightWidth) {
      character->lightWidth = character->maxLightWidth;
      character->lightHeight = character->maxLightHeight;
    }
    DERMIS_ASSIGN_OR_RETURN(character->light, lightLikeTexture(*impl_->device, *character,
                                                               rhi::TextureUsage::RenderTarget, ".light"));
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
  DERMIS_ASSIGN_OR_RETURN(PlannedFrame frame, r.planFrame(camera, lights, settings, target));
  const FramePlan& plan = frame.plan;

  // The shared shadow map follows the plan: (re)allocated at its size, freed when no light casts shadows.
  if (plan.shadowMapSize != r.shadowMapSize) {
    r.shadowMap.reset();
    r.shadowMapSize = 0;
    if (plan.shadowMapSize) {
      DERMIS_ASSIGN_OR_RETURN(r.shadowMap,
                              ShadowPass::createShadowMap(device, plan.shadowMapSize, "dermis.shadow"));
      r.shadowMapSize = plan.shadowMapSize;
    }
  }

  TimingFrame* timing = nullptr;
  if (settings.timestamps) {
    timing = &r.timing[r.timingSlot];
    r.timingSlot = (r.timingSlot + 1) % uint32_t(r.timing.size());
    timing->passes.clear();
    timing->recorded = true;
  }
  PassTimer timer(list, timing);
  const Light* key = nullptr;
  for (const Light& light : lights)
    if (!key && light.castsShadows && plan.shadowMapSize) key = &light;

  // What this frame's textures and vertex buffers will hold once the list runs. Committed only after the
  // whole frame recorded without error: a host drops a failed list, and nothing may then claim its results.
  std::vector<std::pair<Character*, const LightTextureInputs*>> lit;
  std::vector<Character*> skinned;
  std::vector<std::pair<Character*, uint32_t>> stretched;  // and the band each stretch map was dilated by
  bool firstCharacter = true;
  for (size_t index = 0; index < plan.characters.size(); ++index) {
    const CharacterPlan& p = plan.characters[index];
    const PlannedCharacter& planned = frame.characters[index];
    Character& c = r.characters.at(planned.id);
    rhi::ScopedDebugLabel label(list, "dermis.character." + c.name);
    if (!p.reusesLightTexture) c.lit.reset();  // about to be overwritten
    DERMIS_TRY(fitTextures(device, c, p));

    if (p.runs(PlannedPass::Skinning)) {
      Status posed = okStatus();
      timer.run("skinning", [&] { posed = c.geometry.record(list, r.skinning, r.refine, c.jointMatrices); });
      c.skinnedPoseVersion = 0;  // the vertex buffer holds no known pose until the list runs
      DERMIS_TRY(posed);
      skinned.push_back(&c);
    }

    TextureLightPass::Shadow shadow;
    if (p.runs(PlannedPass::Shadow)) {
      DERMIS_ASSIGN_OR_RETURN(ShadowProjection projection,
                              fitShadowProjection(*key, planned.bounds->center, planned.bounds->radius));
      timer.run("shadow", [&] {
        r.shadow.record(list, {&c.geometry.mesh(), c.modelToWorld, projection.viewProjection(),
                               r.shadowMap.get(), r.shadowMapSize});
      });
      shadow.map = r.shadowMap.get();
      shadow.projection = projection;
      shadow.size = r.shadowMapSize;
      shadow.pcfTaps = settings.shadowPcfTaps;
      if (settings.shadowPcfTaps > 1) shadow.normalOffsetTexels = shadow.pcfRadiusTexels + 1.5f;
      shadow.faceShadowFactor = settings.faceShadowFactor;
    }

    if (p.runs(PlannedPass::TextureLight)) {
      TextureLightPass::Inputs light;
      light.mesh = &c.geometry.mesh();
      light.modelToWorld = c.modelToWorld;
      light.lights = lights;
      light.target = c.light.get();
      light.width = c.lightWidth;
      light.height = c.lightHeight;
      light.cameraPosition = camera.position;
      light.scatterStrength = settings.forwardScatter;
      light.shadow = shadow;
      // A constant blur size of 1 needs no map lookup: the variant without it is compiled.
      if (p.textureLight.blurSizeMap) light.blurSizeMap = c.material.blurSize.get();
      DERMIS_TRY(r.textureLight.prepare(device, r.shaders, TextureLightPass::featuresOf(light)));
      timer.run("texture_light", [&] { r.textureLight.record(list, light); });
    }
    if (p.runs(PlannedPass::Dilation)) {
      DilationPass::Inputs dilate{c.light.get(), c.dilated.get(), c.seeds.ping.get(),  c.seeds.pong.get(),
                                  c.lightWidth,  c.lightHeight,   p.dilationBandTexels};
      timer.run("dilation", [&] { r.dilation.record(list, dilate); });
    }
    // The stretch map reuses the seeds the light's dilation just left, so it follows the dilation.
    if (p.runs(PlannedPass::Stretch)) {
      timer.run("stretch", [&] { r.blur.recordStretch(list, r.dilation, c, planned.blur, p.keepsDilated); });
      stretched.emplace_back(&c, p.keepsDilated ? planned.blur.bandTexels : 0);
    }
    // The one place the blur is invoked; the plan's blur entry names its kernel.
    if (p.runs(PlannedPass::Blur)) {
      DERMIS_TRY(r.blur.prepare(device, r.shaders, settings));
      Status blurred = okStatus();
      timer.run("blur", [&] {
        blurred = r.blur.record(list, device, r.shaders, c, settings, planned.blur,
                                c.dilated ? c.dilated.get() : c.light.get(), p.keepsDilated);
      });
      DERMIS_TRY(blurred);
    }
    // The texture the final pass reads: the last the texture-space chain writes, this frame or a reused one.
    rhi::TextureHandle diffuse = c.blurred ? c.blurred.get() : c.dilated ? c.dilated.get() : c.light.get();

    FinalPass::Config config;
    config.output = p.final.toneMap ? FinalPass::Output::ToneMappedSrgb : FinalPass::Output::LinearHdr;
    config.specular = p.final.specular;
    config.normalMap = p.final.normalMap;
    config.directLighting = p.final.directLighting;
    config.lighting.shadows = p.final.shadows;
    config.lighting.forwardScatter = p.final.forwardScatter;
    config.lighting.pcfTaps = p.final.pcfTaps;
    DERMIS_ASSIGN_OR_RETURN(const FinalPass* final, r.finalPass(config));
    FinalPass::Inputs inputs;
    inputs.mesh = &c.geometry.mesh();
    inputs.material = &c.material;
    inputs.modelToWorld = c.modelToWorld;
    inputs.viewProjection = camera.projection * camera.view;
    inputs.cameraPosition = camera.position;
    inputs.lights = lights;
    if (!config.directLighting) inputs.blurredLight = diffuse;
    inputs.shadow = shadow;
    inputs.scatterStrength = settings.forwardScatter;
    inputs.colorTarget = target.color;
    inputs.depthTarget = target.depth;
    inputs.width = target.width;
    inputs.height = target.height;
    inputs.clearColor = inputs.clearDepth = target.clear && firstCharacter;
    inputs.clearColorValue = target.clearColor;
    timer.run("final", [&] { final->record(list, inputs); });
    firstCharacter = false;

    if (!p.reusesLightTexture) {
      c.frameHadShadow = p.runs(PlannedPass::Shadow);
      c.frameHadDilation = p.runs(PlannedPass::Dilation);
      c.frameHadBlur = p.runs(PlannedPass::Blur);
      if (!p.final.directLighting) lit.emplace_back(&c, &planned.inputs);
    }
  }
  DERMIS_TRY(list.status());
  for (auto& [character, inputs] : lit) character->lit = *inputs;
  for (Character* character : skinned) character->skinnedPoseVersion = character->poseVersion;
  for (auto& [character, band] : stretched) {
    character->stretchStale = false;
    character->stretchBand = band;
  }
  return okStatus();
}

}  // namespace dermis
