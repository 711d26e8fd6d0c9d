// The facts of a frame, decided once in the plan and read by every pass's setup and execute: the key light,
// the blur kernel and what the profile gives it, the output, the reasons passes share; per character its
// light-texture size, whether it reuses last frame's lighting, its bounds, the blur's band and kernel.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include <glm/glm.hpp>

#include "dermis/frame.h"
#include "dermis/lights.h"
#include "gpu/final_output.h"
#include "gpu/texture_light_features.h"
#include "model/blur_kernel.h"
#include "model/light_texture_inputs.h"
#include "model/shadow_fit.h"

namespace dermis {

struct Character;  // passes/character.h

struct FrameFacts {
  const Camera& camera;
  std::span<const Light> lights;
  const RenderSettings& settings;
  const FrameTarget& target;
  uint32_t maxTextureSize = 0;  // the device's
  // The texture-space lighting's implementation: TextureLightComputePass unless the settings ask for raster
  // or the device cannot run it, which computeLightDeclines says.
  bool computeLight = false;
  std::string computeLightDeclines;
  const Light* keyLight = nullptr;  // shadows on and a light casts shadows: the first such (key_light.h)
  FinalOutput output = FinalOutput::LinearHdr;
  bool blurs = false;    // subsurface on: a valid profile scatters in every channel
  bool direct = false;   // subsurface off and the final pass lights each pixel itself
  bool scatter = false;  // forward scatter on
  // The blur kernel: which one, and for the Poisson disc its radii from the profile.
  BlurKernel kernel = BlurKernel::PoissonDisc;
  bool poissonFragment = false;
  glm::vec3 poissonRadiiMm{0.0f};
  // Why passes are left out, shared by several of them.
  std::string noShadowReason, noBlurReason, reuseReason, directReason;
};

// The blur of one character at this frame's light-texture size.
struct BlurFacts {
  double finestMmPerTexel = 1.0;             // the character's finest texel in its current transform and size
  uint32_t bandTexels = 2;                   // dilation band the kernel needs
  std::optional<SeparableKernel> separable;  // the separable kernels' steps
};

struct CharacterFacts {
  uint32_t id = 0;
  const Character* character = nullptr;
  uint32_t lightWidth = 0, lightHeight = 0;  // 0 x 0 with direct lighting
  float screenDiameterPixels = 0.0f;         // 0 when sizing is fixed
  std::optional<BoundingSphere> bounds;      // world space, current pose: for coverage or a shadow that runs
  bool reusesLightTexture = false;  // nothing the light texture depends on changed since the last frame
  bool relights = false;            // the texture-space chain runs this frame
  // keepsDilated: a dilated copy of the light texture (the raster chain's); with the compute light the light
  // texture itself is dilated (its gutter extrapolated over the band), which dilatesInPlace says.
  bool keepsDilated = false, keepsBlurred = false, dilatesInPlace = false;
  // The frame's computeLight, unless this character's map is too large for a storage buffer (which says).
  bool computeLight = false;
  std::string computeLightDeclines;
  uint32_t dilationBandTexels = 0;  // 0 without dilation
  BlurFacts blur;                   // when it blurs
  TextureLightFeatures lighting;
  LightTextureInputs inputs;  // what the light texture holds once this frame is recorded
};

// What a character's passes hand each other within one frame.
struct CharacterProducts {
  ShadowLookup shadow;  // set by the shadow pass when it runs
};

}  // namespace dermis
