// What dermis-bench's sweep and dermis-render --compare-reference share: the character's refined, posed mesh
// on the CPU (what the GPU draws), the kernel table and the blur settings for a diffusion profile, and
// one timed frame read back and measured against the CPU reference (dermis::reference).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "dermis/diffusion_profile.h"
#include "dermis/reference/error_metrics.h"
#include "dermis/reference/reference_light.h"
#include "dermis/renderer.h"

namespace dermis::compare {

// The refined mesh in model space, posed by `jointMatrices` (empty for a static character) exactly as the GPU
// skins the cage and applies the stencils.
Result<RenderMesh> posedRenderMesh(const CharacterDesc& character, std::span<const glm::mat4> jointMatrices);

// Millimetres per light-texture texel: the square root of the median covered texel's surface area.
double millimetresPerTexel(const reference::ReferenceLight& reference);

// A GPU kernel the sweep measures, with the tap counts it measures it at. kernels() lists every
// BlurKernel.
struct Kernel {
  BlurKernel kernel;
  std::vector<uint32_t> taps;
  const char* name() const { return blurKernelName(kernel); }
};
std::span<const Kernel> kernels();

// Sets the blur of `settings` to `kernel` with `taps` taps (blurTaps or gaussianTaps) following `profile`,
// the profile the reference convolves with; the radii in texels come from the profile and each character's
// stretch map (CharacterDesc::millimetresPerUnit).
void applyKernel(RenderSettings& settings, const DiffusionProfile& profile, BlurKernel kernel, uint32_t taps);

struct FrameMeasurement {
  reference::LightTextureError error;
  std::vector<PassTiming> timings;  // median per pass over the timed frames
  double totalMs = 0.0;             // median over the timed frames of the sum of the passes
};

// Records `frames` timed frames (after 2 warm-up frames) with `settings` (timestamps on, every frame renders
// the light texture: no reuse of an unchanged one, no direct lighting without blur), reads back
// the character's unblurred and blurred light textures of the last one and compares them with `reference`.
Result<FrameMeasurement> measureFrame(rhi::Device& device, Renderer& renderer, CharacterId id,
                                      const Camera& camera, std::span<const Light> lights,
                                      RenderSettings settings, const FrameTarget& target,
                                      const reference::ReferenceLight& reference, uint32_t frames);

}  // namespace dermis::compare
