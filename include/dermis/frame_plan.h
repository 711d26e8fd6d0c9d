// The frame plan: what Renderer::recordFrame will record for a camera, lights, settings and target, decided
// from the scene and from what changed since the last recorded frame. Plain data, so a host (or a test) can
// print it, diff two of them and assert on them; Renderer::plan returns it, recordFrame builds and executes
// the same plan.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dermis/frame.h"
#include "dermis/rhi/format.h"

namespace dermis {

// The passes of a character's frame, in recording order.
// Stretch: the blur's stretch map (millimetres per texel), rasterised and dilated with the light's seeds;
// only when the pose, transform, light-texture size or dilation band changed since it was last made.
enum class PlannedPass : uint8_t { Skinning, Refine, Shadow, TextureLight, Dilation, Stretch, Blur, Final };
inline constexpr int kPlannedPassCount = 8;
const char* plannedPassName(PlannedPass pass);  // "skinning", "refine", ..., "stretch", "blur", "final"

struct PassPlan {
  PlannedPass pass = PlannedPass::Final;
  bool runs = false;
  // The shader variant or kernel it runs, e.g. "texture_light+shadows+pcf8",
  // "blur.poisson-disc.compute.16taps", "blur.separable-sum-of-gaussians.7taps"; empty when it is left out.
  std::string variant;
  // Why it is left out, e.g. "no light casts shadows"; empty when it runs.
  std::string omittedBecause;
  // The slot's implementations listed before the one that serves and passed over, each with why, e.g.
  // "texture_light.compute: RenderSettings::textureLightImplementation is Raster".
  std::vector<std::string> declined;
};

// A GPU resource the plan keeps alive for this frame.
struct PlannedResource {
  std::string name;  // debug name, e.g. "head.light", "dermis.shadow"
  rhi::Format format = rhi::Format::Undefined;
  uint32_t width = 0, height = 0;  // texels; for buffers width = bytes, height = 1
  uint64_t bytes = 0;
  bool isBuffer = false;
};

struct CharacterPlan {
  uint32_t character = 0;  // CharacterId::value
  std::string name;
  PassPlan passes[kPlannedPassCount];  // indexed by PlannedPass
  const PassPlan& pass(PlannedPass p) const { return passes[int(p)]; }
  bool runs(PlannedPass p) const { return pass(p).runs; }

  // What the texture-space lighting and the final pass compile in.
  struct TextureLightVariant {
    bool shadows = false;
    bool forwardScatter = false;
    bool blurSizeMap = false;
    uint32_t pcfTaps = 1;
  } textureLight;
  struct FinalVariant {
    bool toneMap = false;
    bool specular = false;
    bool normalMap = false;
    // Subsurface off (no blur): the final pass lights each pixel itself, with the key light's shadow and
    // forward scatter, and no light texture exists.
    bool directLighting = false;
    bool shadows = false;         // directLighting only: shadow-test the key light
    bool forwardScatter = false;  // directLighting only
    uint32_t pcfTaps = 1;
  } final;
  // Optional shader features left out of this character's variants, each with why, e.g. "specular: the
  // material's specular intensity is 0".
  std::vector<std::string> omittedFeatures;
  // Which of the light texture's copies the character keeps (the final pass reads the last of light, dilated,
  // blurred): kept while the chain produces them, whether it runs this frame or its result is reused.
  bool keepsDilated = false;
  bool keepsBlurred = false;
  // The blur (its kernel, implementation and taps also in the Blur entry's variant): the Poisson disc's taps,
  // or the separable kernels' taps per 1D pass; 0 without blur. Its size in texels follows from the profile
  // (mm) and the stretch map; blurFinestMmPerTexel is the character's finest texel at the chosen
  // light-texture size, which sets the dilation band and which Gaussians are sub-texel.
  BlurKernel blurKernel = BlurKernel::PoissonDisc;
  bool blurFragment = false;
  uint32_t blurTaps = 0;
  double blurFinestMmPerTexel = 0.0;
  uint32_t dilationBandTexels = 0;  // texels past the charts the dilation fills (0 without dilation)

  // The light texture this frame: its size (0 x 0 with direct lighting) and why it has that size.
  uint32_t lightWidth = 0, lightHeight = 0;
  // The character's bounding sphere's projected diameter in target pixels (0 when sizing is fixed).
  float screenDiameterPixels = 0.0f;
  // Nothing the light texture depends on changed since the last recorded frame: the final pass reads what
  // that frame left, and none of the texture-space passes run.
  bool reusesLightTexture = false;
  std::vector<PlannedResource> resources;  // owned by this character
};

struct FramePlan {
  std::vector<CharacterPlan> characters;  // in the order they are recorded
  // Shared by every character: the key light's shadow map, rendered and consumed per character in turn.
  std::vector<PlannedResource> sharedResources;
  uint32_t shadowMapSize = 0;  // 0: no shadow map this frame
  // Shader variants the frame uses, e.g. "final.frag[DERMIS_SPECULAR]" (sorted, each once).
  std::vector<std::string> shaderVariants;

  uint64_t resourceBytes() const;  // every planned resource, shared ones once
};

// A human-readable listing: per character the passes (with variants, or why each omitted one is left out),
// its resources with sizes and memory; then the shared resources, the shader variants and the total.
std::string describe(const FramePlan& plan);

}  // namespace dermis
