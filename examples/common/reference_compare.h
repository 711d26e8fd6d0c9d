// What dermis-bench's sweep and dermis-render --compare-reference share: the character's refined, posed mesh
// on the CPU (what the GPU draws), the blur settings derived from a diffusion profile, the kernel table, and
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

// A GPU kernel the sweep measures. The list is one table (kernels()); every entry shares the rest of the
// frame.
struct Kernel {
  const char* name;
  // Sets the blur of `settings` for `profile` at `mmPerTexel`, with `taps` taps.
  void (*apply)(RenderSettings& settings, const DiffusionProfile& profile, double mmPerTexel, uint32_t taps);
  std::vector<uint32_t> taps;  // tap counts it accepts
};
std::span<const Kernel> kernels();

// Red's disc radius in texels and the green and blue scales of the talk's Poisson disc, matched to the
// profile's second moment ∫ r^2 R dA per channel (the disc's Gaussian tap weights, sigma = 0.5 of the radius,
// give E[r^2] = 0.3435 radius^2).
void applyPoissonDiscForProfile(RenderSettings& settings, const DiffusionProfile& profile, double mmPerTexel,
                                uint32_t taps);

struct FrameMeasurement {
  reference::LightTextureError error;
  std::vector<PassTiming> timings;  // median per pass over the timed frames
  double totalMs = 0.0;
};

// Records `frames` timed frames (after 2 warm-up frames) with `settings` (timestamps on, every frame renders
// the light texture: no reuse of an unchanged one, no direct lighting without blur), reads back
// the character's unblurred and blurred light textures of the last one and compares them with `reference`.
Result<FrameMeasurement> measureFrame(rhi::Device& device, Renderer& renderer, CharacterId id,
                                      const Camera& camera, std::span<const Light> lights,
                                      RenderSettings settings, const FrameTarget& target,
                                      const reference::ReferenceLight& reference, uint32_t frames);

}  // namespace dermis::compare
