// Pass 1 of the technique: diffuse light rendered into texture space. The mesh is rasterised with its UVs as
// position; each fragment computes, at its interpolated world position and normal N:
//   - N.L irradiance of up to three lights (lights.glsl);
//   - the key light's (the first with castsShadows) diffuse times mix(1, visibility, faceShadowFactor), where
//     visibility is its shadow-map test (shadow.glsl: normal-offset bias, constant depth bias, PCF); other
//     lights are unshadowed;
//   - forward scatter from every light (lights.glsl, dermisForwardScatter):
//       strength * fresnelSchlick(N.V, f0) * max(0, dot(-V, L)) * incident radiance,
//     V the unit vector from the surface to the camera and L to the light, unshadowed (it models light that
//     came through the skin). It makes the light texture depend on the camera position.
// Alpha is the texel's blur size, which the blur pass reads: the blur-size map's red at the texel's uv times
// blurSizeScale, clamped to [kMinBlurSize, kMaxValue] (NaN to kMinBlurSize), or 1 with no map. Covered
// texels therefore always have alpha >= kMinBlurSize > 0, and texels no triangle covers keep the clear's
// alpha 0. Irradiance is clamped to kMaxValue too, so every texel is finite: zero or non-finite normals fall
// back to +Z, and a point light or the camera on the surface is handled by clamped distances.
//
// Each feature is compiled in only when a frame uses it (ShaderCache defines DERMIS_SHADOWS with
// DERMIS_PCF_TAPS, DERMIS_FORWARD_SCATTER, DERMIS_BLUR_SIZE_MAP), so a scene without shadows runs no shadow
// code and binds no shadow map. The pass keeps one pipeline per feature combination (Features), created by
// prepare() on first request.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/lights.h"
#include "gpu/gpu_mesh.h"
#include "gpu/gpu_types.h"
#include "gpu/shader_cache.h"
#include "gpu/texture_light_features.h"
#include "graph/resource_fitter.h"
#include "model/shadow_fit.h"

namespace dermis {

struct Character;

class TextureLightPass {
 public:
  static constexpr rhi::Format kLightFormat = rhi::Format::RGBA16F;
  static constexpr float kMinBlurSize = 1.0f / 256.0f;  // DERMIS_MIN_BLUR_SIZE
  // DERMIS_LIGHT_TEXTURE_MAX, the largest finite half: irradiance and blur size are clamped to it, so a point
  // light on the surface (its distance clamped to 1e-4) still gives finite texels.
  static constexpr float kMaxValue = 65504.0f;
  static constexpr std::array<uint32_t, 5> kPcfTapCounts = kShadowPcfTapCounts;
  static constexpr uint32_t kMaxPcfTaps = kPcfTapCounts.back();

  using Features = TextureLightFeatures;
  static constexpr uint32_t kVariantCount = 8 * kPcfTapCounts.size();

  // Creates the featureless variant (plain N.L, alpha 1) and the samplers.
  static Result<TextureLightPass> create(rhi::Device& device, ShaderCache& shaders);

  using Shadow = ShadowLookup;

  struct Inputs {
    const GpuMesh* mesh = nullptr;
    glm::mat4 modelToWorld{1.0f};
    std::span<const Light> lights;  // at most kMaxLights (checked by the caller)
    rhi::TextureHandle target;      // kLightFormat, RenderTarget usage
    uint32_t width = 0, height = 0;
    glm::vec3 cameraPosition{0.0f};  // world space; read by forward scatter only
    float scatterStrength = 0.0f;    // forward scatter off unless > 0
    float scatterF0 = 0.028f;  // Fresnel reflectance at normal incidence (skin, index of refraction ~1.4)
    Shadow shadow;             // applies when shadow.map is set and a light casts shadows
    rhi::TextureHandle blurSizeMap;  // single-channel (red read), Sampled usage; null: blur size 1
    float blurSizeScale = 1.0f;
    rhi::Filter blurSizeFilter = rhi::Filter::Linear;  // min and mag filter of the map's lookup
  };

  // The features `inputs` ask for.
  static Features featuresOf(const Inputs& inputs);
  // "dermis.texture_light+shadows+pcf8": the variant's pipeline and debug-label name.
  static std::string variantName(Features features);
  // The PCF tap count a variant compiles in for `taps`: the smallest of kPcfTapCounts >= taps.
  static uint32_t supportedPcfTaps(uint32_t taps);
  // The fragment shader's defines for `features` (also those of the final pass's direct-lighting variant).
  static std::vector<std::string> defines(Features features);
  // Uniform values of a shadow test: world to the light's clip space, the packed `shadow` vector (texel size
  // per clip w, normal offset, depth bias, face shadow factor) and the PCF radius in uv (x of `filter`).
  struct ShadowUniforms {
    glm::mat4 viewProjection{1.0f};
    glm::vec4 shadow{0.0f};
    glm::vec4 filter{0.0f};
  };
  static ShadowUniforms shadowUniforms(const Shadow& shadow);
  // The compare sampler every shadow lookup uses: border depth 1 (lit) outside the map.
  static rhi::SamplerDesc shadowSamplerDesc();
  // The blur-size map's sampler for Inputs::blurSizeFilter.
  static rhi::SamplerDesc blurSizeSamplerDesc(rhi::Filter filter);
  // The uniform block of `inputs` (texture_light_params.glsl), shared with TextureLightComputePass.
  static gpu::TextureLightUniforms uniformsOf(const Inputs& inputs);

  // Compiles and keeps the variant for `features` (a no-op once it exists); a pcfTaps not in kPcfTapCounts is
  // rounded up as featuresOf does. `shaders` must be a cache on the pass's device.
  Status prepare(rhi::Device& device, ShaderCache& shaders, Features features);
  bool isPrepared(Features features) const { return bool(pipelines_[features.index()]); }

  // Clears `target` to transparent black, lights every covered texel, and leaves the target in ShaderRead
  // (the shadow map and blur-size map too, which it samples). The variant for featuresOf(inputs) must be
  // prepared; if it is not, the list records a null pipeline bind, so its status() and submit() fail and
  // nothing is drawn.
  void record(rhi::CommandList& list, const Inputs& inputs) const;

 private:
  std::array<rhi::OwnedPipeline, kVariantCount> pipelines_;
  rhi::OwnedSampler shadowSampler_;
  rhi::OwnedSampler blurSizeLinear_;
  rhi::OwnedSampler blurSizeNearest_;
};

// The character's light texture as the texture-light pass declares it (also what recordTextureLighting and
// addCharacter allocate).
ResourceDecl lightTextureResource(const Character& c, uint32_t width, uint32_t height);

}  // namespace dermis
