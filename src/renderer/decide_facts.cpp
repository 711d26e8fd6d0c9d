// Deciding the frame's facts once: the arguments checked, the key light, the kernel and what the profile
// gives it; per character the light-texture size (from screen coverage, with hysteresis), the bounds, the
// blur's band and kernel, and whether last frame's lighting can be reused.
#include "renderer/decide_facts.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dermis/skeleton.h"
#include "model/key_light.h"
#include "passes/final_pass.h"
#include "passes/texel_surface_map.h"
#include "passes/texture_light_pass.h"

namespace dermis {
namespace {

constexpr uint64_t kMaxStorageBufferBytes = uint64_t(1) << 27;

// Shrinking the light texture waits until the wanted extent is this far below the smaller size, so a
// character hovering around a size boundary keeps one size.
constexpr float kShrinkHysteresis = 0.8f;

Error settingsError(std::string what) {
  return makeError(ErrorCode::InvalidArgument, MessageId::RendererSettings, std::move(what));
}

Status checkSettings(const RenderSettings& s, ProfileCache& profiles) {
  if (s.shadows &&
      (s.shadowMapSize == 0 || s.shadowPcfTaps == 0 || s.shadowPcfTaps > TextureLightPass::kMaxPcfTaps))
    return settingsError("shadowMapSize must be > 0 and shadowPcfTaps in 1.." +
                         std::to_string(TextureLightPass::kMaxPcfTaps));
  if (!(s.faceShadowFactor >= 0.0f && s.faceShadowFactor <= 1.0f))
    return settingsError("faceShadowFactor must be in [0, 1]");
  if (s.blur) {
    DERMIS_TRY(checkBlurKernelSettings(s));
    DERMIS_TRY(profiles.validate(s.profile));
  }
  if (!(s.forwardScatter >= 0.0f && std::isfinite(s.forwardScatter)))
    return settingsError("forwardScatter must be >= 0");
  return okStatus();
}

Status checkTarget(const FrameTarget& target, const RenderSettings& settings, FinalPass::Output output) {
  if (target.color.isNull() || target.depth.isNull() || target.width == 0 || target.height == 0 ||
      target.colorFormat != FinalPass::colorFormat(output))
    return makeError(ErrorCode::InvalidArgument, MessageId::RendererTarget,
                     std::string("the frame target needs a colour texture of format ") +
                         rhi::formatName(FinalPass::colorFormat(output)) + " (toneMap " +
                         (settings.toneMap ? "on" : "off") + "), a D32F depth texture and a size > 0");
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

// The smallest scale modelToWorld applies along a model axis (column lengths of its linear part): what the
// finest texel shrinks to at most, for an unsheared transform.
double smallestAxisScale(const glm::mat4& m) {
  return std::min(
      {glm::length(glm::dvec3(m[0])), glm::length(glm::dvec3(m[1])), glm::length(glm::dvec3(m[2]))});
}

// The blur at a light texture of lightWidth texels across (the finest texel grows as the coverage-sized
// texture shrinks): the kernel and the band its reach needs.
Result<BlurFacts> blurFacts(const FrameFacts& frame, const Character& c, uint32_t lightWidth,
                            ProfileCache& profiles) {
  BlurFacts blur;
  // finestMmPerTexelModel is at the largest light texture; a texel of a halved texture spans twice the skin.
  const double finest = c.finestMmPerTexelModel * smallestAxisScale(c.modelToWorld) *
                        (lightWidth ? double(c.maxLightWidth) / lightWidth : 1.0);
  // A mesh without uv area covers no texel, so any positive value does.
  blur.finestMmPerTexel = finest > 0.0 && std::isfinite(finest) ? finest : 1.0;
  glm::vec3 reach = frame.poissonRadiiMm;
  if (frame.kernel != BlurKernel::PoissonDisc) {
    DERMIS_ASSIGN_OR_RETURN(blur.separable,
                            profiles.separable(frame.settings.profile, frame.kernel, blur.finestMmPerTexel));
    reach = blur.separable->supportMm;
  }
  blur.bandTexels = blurBandTexels(double(std::max({reach.x, reach.y, reach.z})), blur.finestMmPerTexel);
  return blur;
}

LightTextureInputs lightTextureInputs(const FrameFacts& frame, const Character& c, uint32_t width,
                                      uint32_t height) {
  const RenderSettings& settings = frame.settings;
  LightTextureInputs inputs;
  inputs.poseVersion = c.poseVersion;
  inputs.transformVersion = c.transformVersion;
  inputs.lights.assign(frame.lights.begin(), frame.lights.end());
  inputs.shadows = frame.keyLight != nullptr;
  if (frame.keyLight) {
    inputs.shadowMapSize = settings.shadowMapSize;
    inputs.shadowPcfTaps = settings.shadowPcfTaps;
    inputs.faceShadowFactor = settings.faceShadowFactor;
  }
  inputs.dilation = settings.dilation;
  inputs.blur = frame.blurs;
  if (frame.blurs) {
    inputs.blurFragment = frame.poissonFragment;
    inputs.blurKernel = settings.blurKernel;
    inputs.blurTaps = settings.blurTaps;
    inputs.gaussianTaps = settings.gaussianTaps;
    inputs.profile = settings.profile;
  }
  inputs.forwardScatter = settings.forwardScatter;
  if (frame.scatter) inputs.cameraPosition = frame.camera.position;
  inputs.width = width;
  inputs.height = height;
  return inputs;
}

// Compute unless the settings ask for raster or the device's groups cannot hold a tile (the texture-light
// formats' storage writes are core in GL 4.5 and Vulkan, which the dilation and blur rely on already).
void decideTextureLight(FrameFacts& f, const rhi::DeviceInfo& device) {
  const uint32_t tileThreads = TexelSurfaceMap::kTile * TexelSurfaceMap::kTile;
  if (f.settings.textureLightImplementation == RenderSettings::TextureLightImplementation::Raster)
    f.computeLightDeclines = "texture_light.compute: RenderSettings::textureLightImplementation is Raster";
  else if (device.maxComputeGroupSize < tileThreads)
    f.computeLightDeclines = "texture_light.compute: the device's compute groups hold " +
                             std::to_string(device.maxComputeGroupSize) + " threads, a tile needs " +
                             std::to_string(tileThreads);
  f.computeLight = f.computeLightDeclines.empty();
}

// The character keeps the frame's choice unless its texel map would pass the storage-buffer range every
// device addresses (GL's GL_MAX_SHADER_STORAGE_BLOCK_SIZE and Vulkan's maxStorageBufferRange are at least
// 2^27 bytes): an 8192² map takes 512 MiB.
void decideTextureLight(CharacterFacts& f, const FrameFacts& frame) {
  f.computeLight = f.inputs.computeLight;
  if (f.computeLight || !frame.computeLight) {
    f.computeLightDeclines = frame.computeLightDeclines;
    return;
  }
  f.computeLightDeclines = "texture_light.compute: the " + std::to_string(f.lightWidth) + "x" +
                           std::to_string(f.lightHeight) + " texel map takes " +
                           std::to_string(TexelSurfaceMap::texelBytes(f.lightWidth, f.lightHeight) >> 20) +
                           " MiB, past the 128 MiB a storage buffer is sure to address";
}

void decideReasons(FrameFacts& f) {
  f.noShadowReason = !f.settings.shadows ? "shadows off (RenderSettings::shadows)" : "no light casts shadows";
  f.noBlurReason = "blur off (RenderSettings::blur)";
  f.reuseReason = "light texture reused: pose, transform, lights and settings unchanged" +
                  std::string(f.scatter ? ", camera too (forward scatter is on)" : "");
  f.directReason = "subsurface off (" + f.noBlurReason + "): the final pass lights directly";
}

}  // namespace

Result<FrameFacts> frameFacts(const Camera& camera, std::span<const Light> lights,
                              const RenderSettings& settings, const FrameTarget& target,
                              const rhi::DeviceInfo& device, ProfileCache& profiles) {
  DERMIS_TRY(validateLights(lights));
  DERMIS_TRY(checkSettings(settings, profiles));
  FrameFacts f{camera, lights, settings, target, device.maxTextureSize};
  f.output = settings.toneMap ? FinalPass::Output::ToneMappedSrgb : FinalPass::Output::LinearHdr;
  DERMIS_TRY(checkTarget(target, settings, f.output));
  const int key = settings.shadows ? keyLightIndex(lights) : -1;
  f.keyLight = key >= 0 ? &lights[size_t(key)] : nullptr;
  f.blurs = settings.blur;
  f.direct = !f.blurs && settings.directLightingWithoutBlur;
  f.scatter = settings.forwardScatter > 0.0f;
  f.kernel = settings.blurKernel;
  f.poissonFragment = f.blurs && f.kernel == BlurKernel::PoissonDisc &&
                      settings.blurImplementation == RenderSettings::BlurImplementation::Fragment;
  if (f.blurs && f.kernel == BlurKernel::PoissonDisc)
    f.poissonRadiiMm = poissonDiscRadiiMm(settings.profile, settings.blurTaps);
  decideTextureLight(f, device);
  decideReasons(f);
  return f;
}

Result<CharacterFacts> characterFacts(const FrameFacts& frame, uint32_t id, const Character& c,
                                      ProfileCache& profiles) {
  if (c.geometry.isSkinned() && c.jointMatrices.empty())
    return makeError(ErrorCode::InvalidArgument, MessageId::RendererNoPose,
                     "character '" + c.name + "' is skinned but has no pose: call setJointMatrices");
  CharacterFacts f;
  f.id = id;
  f.character = &c;
  // Light-texture size, from coverage when the host set a minimum. Bounds cost a CPU skinning of the cage:
  // only for coverage sizing or a shadow pass that runs.
  if (!frame.direct) {
    uint32_t shift = 0;
    if (c.minLightExtent > 0) {
      DERMIS_ASSIGN_OR_RETURN(f.bounds, characterBounds(c));
      f.screenDiameterPixels = screenDiameter(*f.bounds, frame.camera, frame.target);
      shift = lightTextureShift(c, f.screenDiameterPixels);
    }
    f.lightWidth = std::max(c.maxLightWidth >> shift, 1u);
    f.lightHeight = std::max(c.maxLightHeight >> shift, 1u);
  }
  // The blur is sized in mm: a smaller texture has larger texels, which the kernel and band follow.
  if (frame.blurs) {
    DERMIS_ASSIGN_OR_RETURN(f.blur, blurFacts(frame, c, f.lightWidth, profiles));
  }
  f.inputs = lightTextureInputs(frame, c, f.lightWidth, f.lightHeight);
  f.inputs.computeLight = frame.computeLight &&
                          TexelSurfaceMap::texelBytes(f.lightWidth, f.lightHeight) <= kMaxStorageBufferBytes;
  f.reusesLightTexture =
      frame.settings.reuseUnchangedLighting && !frame.direct && c.lit && *c.lit == f.inputs;
  f.relights = !frame.direct && !f.reusesLightTexture;
  if (frame.keyLight && !f.reusesLightTexture && !f.bounds) {
    DERMIS_ASSIGN_OR_RETURN(f.bounds, characterBounds(c));
  }
  decideTextureLight(f, frame);
  const bool dilates = !frame.direct && frame.settings.dilation;
  f.keepsDilated = dilates && !f.computeLight;
  f.dilatesInPlace = dilates && f.computeLight;
  f.keepsBlurred = frame.blurs;
  // Without blur the band is the dilation's 2 texels (filtering and mip margin).
  if (dilates) f.dilationBandTexels = frame.blurs ? f.blur.bandTexels : 2;
  f.lighting.shadows = frame.keyLight != nullptr;
  f.lighting.forwardScatter = frame.scatter;
  f.lighting.blurSizeMap = !c.material.blurSizeIsOne && !frame.direct;
  f.lighting.pcfTaps = frame.keyLight ? TextureLightPass::supportedPcfTaps(frame.settings.shadowPcfTaps) : 1;
  return f;
}

}  // namespace dermis
