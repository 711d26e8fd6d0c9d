// What a host describes each frame: the camera, the settings, the target to draw into.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/diffusion_profile.h"
#include "dermis/rhi/format.h"
#include "dermis/rhi/handles.h"

namespace dermis {

struct Camera {
  glm::mat4 view{1.0f};
  // Clip depth in [0, 1] (glm::perspectiveRH_ZO); Dermis flips y itself where the backend needs it.
  glm::mat4 projection{1.0f};
  glm::vec3 position{0.0f};  // world space, for specular and forward scatter
};

// The blur kernels of the subsurface approximation. All share the texture-space lighting, dilation and final
// pass, and all take their per-channel size from RenderSettings::profile and the character's stretch map
// (millimetres per texel), times the blur-size map's artist scale (src/model/blur_kernel.h derives them).
enum class BlurKernel : uint8_t {
  // The talk's (Ruby demo) Poisson disc: blurTaps taps in one pass, disc radius per channel matched to the
  // profile's mean scattering radius, the disc stretched per texel into the ellipse that is round on the
  // skin.
  PoissonDisc,
  // d'Eon & Luebke (GPU Gems 3 ch. 14): the profile as a sum of Gaussians, each Gaussian reached from the
  // previous one by a separable (horizontal, vertical) blur of the difference variance, 1D taps scaled per
  // texel by the stretch map, the weighted sum accumulated per channel. Two compute passes per Gaussian.
  SeparableSumOfGaussians,
  // The cheap variant: one separable Gaussian per channel with the profile's mean scattering radius. Two
  // compute passes.
  SeparableGaussian,
};
inline constexpr uint32_t kBlurKernelCount = 3;
// "poisson-disc", "separable-sum-of-gaussians", "separable-gaussian"; "unknown" outside the enum.
const char* blurKernelName(BlurKernel kernel);

// Every switch a host may want to flip per frame. Features switched off are not recorded and their shader
// code is compiled out.
struct RenderSettings {
  // Shadows from the key light (the first light with castsShadows).
  bool shadows = true;
  uint32_t shadowMapSize = 1024;
  uint32_t shadowPcfTaps = 8;     // 1: one hardware-filtered lookup
  float faceShadowFactor = 1.0f;  // 0: no shadow on the skin, 1: full shadow
  // Subsurface approximation: dilation and the grow-able Poisson-disc blur of the light texture.
  bool dilation = true;
  bool blur = true;
  // The diffusion profile the blur follows (validated with validateProfile): its per-channel radii, in
  // millimetres on the skin, become texels through each character's stretch map (CharacterDesc::
  // millimetresPerUnit); the blur-size map scales them per texel on top.
  DiffusionProfile profile = DiffusionProfile::sixGaussianSkin();
  BlurKernel blurKernel = BlurKernel::PoissonDisc;
  uint32_t blurTaps = 16;     // PoissonDisc: 8, 16, 32 or 64
  uint32_t gaussianTaps = 7;  // separable kernels: taps per 1D pass, odd, 3..31 (d'Eon & Luebke use 7)
  // Compute is the default: on an NVIDIA H100 it ran the Poisson blur 17-31x faster than the fragment
  // version (docs/performance.md); both produce the same texels. The separable kernels are compute only.
  enum class BlurImplementation : uint8_t { Compute, Fragment };
  BlurImplementation blurImplementation = BlurImplementation::Compute;
  // The texture-space lighting. Compute (the default) lights one thread a texel from a static texel ->
  // surface map built once per light-texture size, only over the map's non-empty tiles, and extrapolates the
  // gutter itself, so no dilation pass runs. Raster draws the mesh in UV space and dilates its charts by jump
  // flooding; the plan also takes it where the device cannot run the compute form (FramePlan says why).
  enum class TextureLightImplementation : uint8_t { Compute, Raster };
  TextureLightImplementation textureLightImplementation = TextureLightImplementation::Compute;
  float forwardScatter = 0.0f;  // strength of the fresnel * V.L term; 0 switches it off
  // Without subsurface (blur off) the final pass lights each pixel itself and no light texture, dilation or
  // blur exists. false keeps the texture-space path (to compare the two, or to look at the light texture).
  bool directLightingWithoutBlur = true;
  // Reuse a character's light texture (blurred) from the last recorded frame when nothing it depends on
  // changed, recording only the final pass. Off: every frame re-renders it (benchmarks of the whole chain;
  // hosts that record frames they do not submit).
  bool reuseUnchangedLighting = true;
  // Final pass.
  bool specular = true;
  bool normalMap = true;
  bool toneMap = false;     // true: ACES-fitted tone map into an RGBA8_SRGB target; false: linear HDR
  bool timestamps = false;  // collect per-pass GPU times (Renderer::lastTimings)
};

// The host's colour and depth attachments for the final pass. Dermis transitions them to
// RenderTarget/DepthWrite and leaves colour in ShaderRead and depth in DepthWrite.
struct FrameTarget {
  rhi::TextureHandle color;  // RGBA16F (linear) or RGBA8_SRGB (toneMap)
  rhi::Format colorFormat = rhi::Format::RGBA16F;
  rhi::TextureHandle depth;  // D32F
  uint32_t width = 0;
  uint32_t height = 0;
  bool clear = true;
  glm::vec4 clearColor{0.0f, 0.0f, 0.0f, 1.0f};
};

struct PassTiming {
  std::string pass;  // e.g. "texture_light"
  double milliseconds = 0.0;
};

// Intermediate textures a viewer can show.
enum class DebugView : uint8_t { LightTexture, DilatedLight, BlurredLight, ShadowMap, BlurSizeMap };

}  // namespace dermis
