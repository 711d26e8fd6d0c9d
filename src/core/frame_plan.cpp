// Building the frame plan: from the characters, lights, camera, settings and what changed since the last
// recorded frame, which passes, resources and shader variants each character's frame needs. frame.cpp
// executes the plan; frame_plan_format.cpp prints it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "core/renderer_impl.h"
#include "dermis/skeleton.h"

namespace dermis {
namespace {

// Shrinking the light texture waits until the wanted extent is this far below the smaller size, so a
// character hovering around a size boundary keeps one size.
constexpr float kShrinkHysteresis = 0.8f;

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
// rather than the refined mesh is enough (the surface lies in the cage's convex hull) and far cheaper per
// frame.
Result<BoundingSphere> characterBounds(const Character& c) {
  if (!c.geometry.isSkinned()) return boundingSphere(c.cagePositions, c.modelToWorld);
  DERMIS_ASSIGN_OR_RETURN(SkinnedVertices skinned,
                          skinVertices(c.cagePositions, {}, c.cageJoints, c.cageWeights, c.jointMatrices));
  return boundingSphere(skinned.positions, c.modelToWorld);
}

// The sphere's projected diameter in target pixels; infinite when the camera is inside or next to it, 0 when
// it lies wholly behind the camera.
float screenDiameter(const BoundingSphere& sphere, const Camera& camera, const FrameTarget& target) {
  const glm::vec4 clip = camera.projection * camera.view * glm::vec4(sphere.center, 1.0f);
  const float scale = std::max(std::abs(camera.projection[0][0]) * float(target.width),
                               std::abs(camera.projection[1][1]) * float(target.height));
  const bool orthographic = camera.projection[2][3] == 0.0f;
  if (orthographic) return sphere.radius * scale;
  if (clip.w < -sphere.radius) return 0.0f;
  if (clip.w <= sphere.radius) return std::numeric_limits<float>::infinity();
  return sphere.radius * scale / clip.w;
}

// How many halvings of the largest light-texture size the character gets for `diameter` pixels on screen.
uint32_t lightTextureShift(const Character& c, float diameter) {
  const uint32_t largest = std::max(c.maxLightWidth, c.maxLightHeight);
  const float wanted = diameter * c.lightTexelsPerPixel;
  const uint32_t floorExtent = std::max(c.minLightExtent, 1u);
  uint32_t shift = 0;
  while ((largest >> (shift + 1)) >= floorExtent && float(largest >> (shift + 1)) >= wanted) ++shift;
  const uint32_t current =
      c.lightWidth == 0
          ? 0
          : uint32_t(std::round(std::log2(double(largest) / std::max(c.lightWidth, c.lightHeight))));
  if (shift > current && wanted > kShrinkHysteresis * float(largest >> shift)) --shift;
  return shift;
}

// "blur.poisson-disc.compute.16taps", "blur.separable-sum-of-gaussians.7taps".
std::string blurVariant(const RenderSettings& s) {
  const std::string kernel = std::string("blur.") + blurKernelName(s.blurKernel) + ".";
  if (s.blurKernel != BlurKernel::PoissonDisc) return kernel + std::to_string(s.gaussianTaps) + "taps";
  const bool fragment = s.blurImplementation == RenderSettings::BlurImplementation::Fragment;
  return kernel + (fragment ? "fragment." : "compute.") + std::to_string(s.blurTaps) + "taps";
}

bool sameProfile(const DiffusionProfile& a, const DiffusionProfile& b) {
  if (a.kind != b.kind || a.shapeDistanceMm != b.shapeDistanceMm || a.gaussians.size() != b.gaussians.size())
    return false;
  for (size_t i = 0; i < a.gaussians.size(); ++i)
    if (a.gaussians[i].varianceMm2 != b.gaussians[i].varianceMm2 ||
        a.gaussians[i].weight != b.gaussians[i].weight)
      return false;
  return true;
}

std::string shaderVariant(const char* shader, const std::vector<std::string>& defines) {
  std::string name = shader;
  if (defines.empty()) return name;
  name += "[";
  for (size_t i = 0; i < defines.size(); ++i) name += (i ? "," : "") + defines[i];
  return name + "]";
}

PlannedResource texture(std::string name, rhi::Format format, uint32_t width, uint32_t height) {
  return {std::move(name), format, width, height, rhi::textureLevelBytes(format, width, height), false};
}

}  // namespace

bool operator==(const LightTextureInputs& a, const LightTextureInputs& b) {
  if (a.lights.size() != b.lights.size()) return false;
  for (size_t i = 0; i < a.lights.size(); ++i) {
    const Light& x = a.lights[i];
    const Light& y = b.lights[i];
    if (x.type != y.type || x.position != y.position || x.direction != y.direction || x.color != y.color ||
        x.intensity != y.intensity || x.castsShadows != y.castsShadows)
      return false;
  }
  return a.poseVersion == b.poseVersion && a.transformVersion == b.transformVersion &&
         a.shadows == b.shadows && a.shadowMapSize == b.shadowMapSize && a.shadowPcfTaps == b.shadowPcfTaps &&
         a.faceShadowFactor == b.faceShadowFactor && a.dilation == b.dilation && a.blur == b.blur &&
         a.blurFragment == b.blurFragment && a.blurKernel == b.blurKernel && a.blurTaps == b.blurTaps &&
         a.gaussianTaps == b.gaussianTaps && sameProfile(a.profile, b.profile) &&
         a.forwardScatter == b.forwardScatter && a.cameraPosition == b.cameraPosition && a.width == b.width &&
         a.height == b.height;
}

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
  DERMIS_TRY(validateLights(lights));
  DERMIS_TRY(checkSettings(settings));
  const FinalPass::Output output =
      settings.toneMap ? FinalPass::Output::ToneMappedSrgb : FinalPass::Output::LinearHdr;
  if (target.color.isNull() || target.depth.isNull() || target.width == 0 || target.height == 0 ||
      target.colorFormat != FinalPass::colorFormat(output))
    return rendererError(MessageId::RendererTarget,
                         std::string("the frame target needs a colour texture of format ") +
                             rhi::formatName(FinalPass::colorFormat(output)) + " (toneMap " +
                             (settings.toneMap ? "on" : "off") + "), a D32F depth texture and a size > 0");

  const Light* key = settings.shadows ? keyLight(lights) : nullptr;
  // A valid profile scatters in every channel: blur on is subsurface on.
  const bool blurs = settings.blur;
  const bool direct = !blurs && settings.directLightingWithoutBlur;
  const bool scatter = settings.forwardScatter > 0.0f;
  const std::string noShadowReason =
      !settings.shadows ? "shadows off (RenderSettings::shadows)" : "no light casts shadows";
  const std::string noBlurReason = "blur off (RenderSettings::blur)";
  const std::string reuseReason = "light texture reused: pose, transform, lights and settings unchanged" +
                                  std::string(scatter ? ", camera too (forward scatter is on)" : "");

  PlannedFrame frame;
  std::set<std::string> variants;
  if (key) {
    frame.plan.shadowMapSize = settings.shadowMapSize;
    frame.plan.sharedResources.push_back(
        texture("dermis.shadow", ShadowPass::kDepthFormat, settings.shadowMapSize, settings.shadowMapSize));
  }
  for (const auto& [id, c] : characters) {
    if (c.geometry.isSkinned() && c.jointMatrices.empty())
      return rendererError(MessageId::RendererSettings,
                           "character '" + c.name + "' is skinned but has no pose: call setJointMatrices");
    CharacterPlan p;
    p.character = id;
    p.name = c.name;
    for (int i = 0; i < kPlannedPassCount; ++i) p.passes[i].pass = PlannedPass(i);
    auto run = [&](PlannedPass pass, std::string variant) {
      p.passes[int(pass)].runs = true;
      p.passes[int(pass)].variant = std::move(variant);
    };
    auto omit = [&](PlannedPass pass, std::string why) {
      p.passes[int(pass)].omittedBecause = std::move(why);
    };
    PlannedCharacter planned;
    planned.id = id;

    // Light-texture size, from coverage when the host set a minimum.
    // Bounds cost a CPU skinning of the cage: only for coverage sizing or a shadow pass that runs.
    std::optional<BoundingSphere> bounds;
    if (!direct && c.minLightExtent > 0) {
      DERMIS_ASSIGN_OR_RETURN(bounds, characterBounds(c));
    }
    if (!direct) {
      uint32_t shift = 0;
      if (c.minLightExtent > 0) {
        p.screenDiameterPixels = screenDiameter(*bounds, camera, target);
        shift = lightTextureShift(c, p.screenDiameterPixels);
      }
      p.lightWidth = std::max(c.maxLightWidth >> shift, 1u);
      p.lightHeight = std::max(c.maxLightHeight >> shift, 1u);
    }
    // The blur is sized in mm: a smaller texture has larger texels, which the kernel and band follow.
    if (blurs) {
      const bool resized = p.lightWidth != c.lightWidth || p.lightHeight != c.lightHeight;
      DERMIS_ASSIGN_OR_RETURN(planned.blur, planBlur(c, settings, p.lightWidth, resized));
      p.blurFinestMmPerTexel = planned.blur.finestMmPerTexel;
    }

    LightTextureInputs& inputs = planned.inputs;
    inputs.poseVersion = c.poseVersion;
    inputs.transformVersion = c.transformVersion;
    inputs.lights.assign(lights.begin(), lights.end());
    inputs.shadows = key != nullptr;
    if (key) {
      inputs.shadowMapSize = settings.shadowMapSize;
      inputs.shadowPcfTaps = settings.shadowPcfTaps;
      inputs.faceShadowFactor = settings.faceShadowFactor;
    }
    inputs.dilation = settings.dilation;
    inputs.blur = blurs;
    if (blurs) {
      inputs.blurFragment = settings.blurImplementation == RenderSettings::BlurImplementation::Fragment;
      inputs.blurKernel = settings.blurKernel;
      inputs.blurTaps = settings.blurTaps;
      inputs.gaussianTaps = settings.gaussianTaps;
      inputs.profile = settings.profile;
    }
    inputs.forwardScatter = settings.forwardScatter;
    if (scatter) inputs.cameraPosition = camera.position;
    inputs.width = p.lightWidth;
    inputs.height = p.lightHeight;
    p.reusesLightTexture = settings.reuseUnchangedLighting && !direct && c.lit && *c.lit == inputs;

    // Posing.
    const bool posed = c.geometry.isSkinned() && c.skinnedPoseVersion != c.poseVersion;
    if (!c.geometry.isSkinned()) {
      omit(PlannedPass::Skinning, "static mesh");
      omit(PlannedPass::Refine, "static mesh (refined once when added)");
    } else if (!posed) {
      omit(PlannedPass::Skinning, "pose unchanged since it was last skinned");
      omit(PlannedPass::Refine, "pose unchanged since it was last skinned");
    } else {
      run(PlannedPass::Skinning, "skinning.comp");
      variants.insert("skinning.comp");
      if (c.geometry.isRefinedPerFrame()) {
        run(PlannedPass::Refine, "refine.comp");
        variants.insert("refine.comp");
      } else {
        omit(PlannedPass::Refine, "refinement level 0: no stencil tables");
      }
    }

    // Shadow map and texture-space lighting.
    const bool lightsTexture = !direct && !p.reusesLightTexture;
    const std::string directReason = "subsurface off (" + noBlurReason + "): the final pass lights directly";
    if (!key)
      omit(PlannedPass::Shadow, noShadowReason);
    else if (p.reusesLightTexture)
      omit(PlannedPass::Shadow, reuseReason);
    else {
      run(PlannedPass::Shadow, "shadow.vert");
      variants.insert("shadow.vert");
      if (!bounds) {
        DERMIS_ASSIGN_OR_RETURN(bounds, characterBounds(c));
      }
      planned.bounds = bounds;
    }
    TextureLightPass::Features lighting;
    lighting.shadows = key != nullptr;
    lighting.forwardScatter = scatter;
    lighting.blurSizeMap = !c.material.blurSizeIsOne && !direct;
    lighting.pcfTaps = key ? TextureLightPass::supportedPcfTaps(settings.shadowPcfTaps) : 1;
    p.textureLight = {lighting.shadows, lighting.forwardScatter, lighting.blurSizeMap, lighting.pcfTaps};
    if (direct)
      omit(PlannedPass::TextureLight, directReason);
    else if (p.reusesLightTexture)
      omit(PlannedPass::TextureLight, reuseReason);
    else {
      run(PlannedPass::TextureLight, TextureLightPass::variantName(lighting).substr(7));  // without "dermis."
      variants.insert("texture_light.vert");
      variants.insert(shaderVariant("texture_light.frag", TextureLightPass::defines(lighting)));
    }
    if (direct)
      omit(PlannedPass::Dilation, directReason);
    else if (!settings.dilation)
      omit(PlannedPass::Dilation, "dilation off (RenderSettings::dilation)");
    else if (!lightsTexture)
      omit(PlannedPass::Dilation, reuseReason);
    else {
      run(PlannedPass::Dilation, "dilate_seed/jump/resolve.comp");
      for (const char* shader : {"dilate_seed.comp", "dilate_jump.comp", "dilate_resolve.comp"})
        variants.insert(shader);
    }
    p.keepsDilated = !direct && settings.dilation;
    p.keepsBlurred = blurs;
    // Without blur the band is the dilation's 2 texels (filtering and mip margin).
    if (p.keepsDilated) p.dilationBandTexels = blurs ? planned.blur.bandTexels : 2;
    const bool separable = settings.blurKernel != BlurKernel::PoissonDisc;
    p.blurKernel = settings.blurKernel;
    p.blurFragment =
        blurs && !separable && settings.blurImplementation == RenderSettings::BlurImplementation::Fragment;
    p.blurTaps = !blurs ? 0 : separable ? settings.gaussianTaps : settings.blurTaps;
    if (!blurs)
      omit(PlannedPass::Stretch, noBlurReason);
    else if (!lightsTexture)
      omit(PlannedPass::Stretch, reuseReason);
    else if (!planned.blur.stretchNeeded)
      omit(PlannedPass::Stretch, "stretch map unchanged: pose, transform, size and band as when it was made");
    else {
      run(PlannedPass::Stretch, settings.dilation ? "stretch+dilate_resolve" : "stretch");
      variants.insert("stretch.vert");
      variants.insert("stretch.frag");
      if (settings.dilation) variants.insert("dilate_resolve.comp");
    }
    if (!blurs)
      omit(PlannedPass::Blur, noBlurReason);
    else if (!lightsTexture)
      omit(PlannedPass::Blur, reuseReason);
    else {
      run(PlannedPass::Blur, blurVariant(settings));
      if (separable) {
        variants.insert("gaussian_blur.comp");
        variants.insert(shaderVariant("gaussian_blur.comp", {"DERMIS_GAUSSIAN_LAST 1"}));
      } else {
        variants.insert(p.blurFragment ? "blur.frag" : "blur.comp");
        if (p.blurFragment) variants.insert("fullscreen.vert");
      }
    }

    // The final pass.
    FinalPass::Config config = FinalPass::configFor(c.material, output);
    if (c.material.specularIntensity <= 0.0f)
      p.omittedFeatures.push_back("specular: the material's specular intensity is 0");
    else if (!settings.specular)
      p.omittedFeatures.push_back("specular: off (RenderSettings::specular)");
    config.specular = config.specular && settings.specular;
    if (config.specular && !c.material.hasNormalMap)
      p.omittedFeatures.push_back("bump (normal map): the material has none");
    else if (config.specular && !settings.normalMap)
      p.omittedFeatures.push_back("bump (normal map): off (RenderSettings::normalMap)");
    else if (!config.specular && c.material.hasNormalMap)
      p.omittedFeatures.push_back("bump (normal map): it perturbs the specular only, which is off");
    config.normalMap = config.normalMap && settings.normalMap;
    config.directLighting = direct;
    if (direct) {
      config.lighting = lighting;
      config.lighting.blurSizeMap = false;
    }
    if (!key) p.omittedFeatures.push_back("shadow test: " + noShadowReason);
    if (!scatter) p.omittedFeatures.push_back("forward scatter: RenderSettings::forwardScatter is 0");
    if (c.material.blurSizeIsOne) p.omittedFeatures.push_back("blur-size map: none (blur size 1)");
    p.final = {config.output == FinalPass::Output::ToneMappedSrgb,
               config.specular,
               config.specular && config.normalMap,
               direct,
               direct && key != nullptr,
               direct && scatter,
               direct && key ? lighting.pcfTaps : 1};
    std::string finalName = "final";
    if (config.specular) finalName += "+specular";
    if (config.specular && config.normalMap) finalName += "+normal_map";
    if (direct) finalName += "+direct";
    if (direct && key) finalName += "+shadows+pcf" + std::to_string(lighting.pcfTaps);
    if (direct && scatter) finalName += "+scatter";
    if (config.output == FinalPass::Output::ToneMappedSrgb) finalName += "+tonemap";
    run(PlannedPass::Final, finalName);
    variants.insert("final.vert");
    variants.insert(shaderVariant("final.frag", FinalPass::defines(config)));

    // What the character keeps allocated for this plan.
    if (!direct) {
      p.resources.push_back(
          texture(c.name + ".light", TextureLightPass::kLightFormat, p.lightWidth, p.lightHeight));
      if (p.keepsDilated) {
        p.resources.push_back(
            texture(c.name + ".dilated", TextureLightPass::kLightFormat, p.lightWidth, p.lightHeight));
        const uint64_t seedBytes = uint64_t(p.lightWidth) * p.lightHeight * sizeof(uint32_t);
        for (const char* suffix : {".seeds.ping", ".seeds.pong"})
          p.resources.push_back(
              {c.name + suffix, rhi::Format::Undefined, uint32_t(seedBytes), 1, seedBytes, true});
      }
      if (p.keepsBlurred) {
        p.resources.push_back(
            texture(c.name + ".blurred", TextureLightPass::kLightFormat, p.lightWidth, p.lightHeight));
        for (const char* suffix : {".stretch_raw", ".stretch"})
          p.resources.push_back(texture(c.name + suffix, StretchPass::kFormat, p.lightWidth, p.lightHeight));
        if (separable)
          for (const char* suffix : {".gaussian_horizontal", ".gaussian_step", ".gaussian_sum"})
            p.resources.push_back(
                texture(c.name + suffix, GaussianBlurPass::kScratchFormat, p.lightWidth, p.lightHeight));
      }
    }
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
