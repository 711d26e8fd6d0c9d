// The last pass of the technique: the mesh rasterised in the camera's view, its blurred texture-space light
// sampled at each fragment's uv and multiplied by the base colour (diffuse), plus normal-mapped Blinn-Phong
// specular from every light, the key light's dimmed by luminance(blurred light)^2 (shaders/final.frag).
//
// Orientation: Inputs::viewProjection follows the GL convention (clip y up the screen, e.g.
// glm::perspectiveRH_ZO) with clip depth in [0, 1] on every backend. The vertex stage negates clip y when
// DeviceInfo::originTopLeft is set, so the image is upright as each backend presents it: on GL (bottom-left
// origin, no flip) the top of the picture is the colour target's last row, on top-left-origin backends its
// row 0. A host writing an image file from a GL readback (row 0 first) flips rows. Winding is unchanged by
// the flip (front faces are counter-clockwise on screen either way); a model matrix that mirrors (negative
// determinant) turns them clockwise, so such a mesh shows its back faces: give it a mesh mirrored in its
// positions instead.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/lights.h"
#include "gpu/final_output.h"
#include "gpu/gpu_material.h"
#include "gpu/gpu_mesh.h"
#include "gpu/shader_cache.h"
#include "passes/texture_light_pass.h"

namespace dermis {

class FinalPass {
 public:
  using Output = FinalOutput;
  static constexpr rhi::Format kDepthFormat = rhi::Format::D32F;
  static constexpr rhi::Format kLightFormat = rhi::Format::RGBA16F;
  static rhi::Format colorFormat(Output output);

  // What the pipeline compiles in (ShaderCache defines): a feature left out runs no code and binds no map.
  struct Config {
    Output output = Output::LinearHdr;
    bool specular = true;
    // The normal map perturbs the specular's normal only (diffuse light comes from the light texture), so it
    // is compiled out along with the specular.
    bool normalMap = true;
    bool cullBackFaces = true;   // closed skin meshes; off for Material::doubleSided (see configFor)
    float maxAnisotropy = 4.0f;  // of the material maps' trilinear sampler
    // No light texture: the irradiance is computed per pixel as texture-space lighting computes it per texel
    // (skin_irradiance.glsl), for frames without subsurface blur. `lighting` says which of its features are
    // compiled in (blurSizeMap is ignored: nothing blurs).
    bool directLighting = false;
    TextureLightPass::Features lighting;
  };
  // The fragment shader's defines for `config`.
  static std::vector<std::string> defines(const Config& config);
  // A key unique per distinct pipeline, for caching passes by config.
  static uint32_t key(const Config& config);
  // The cheapest config that renders `material` fully: no normal mapping without a normal map, no specular
  // when its intensity is 0, no culling for a double-sided material.
  static Config configFor(const GpuMaterial& material, Output output);

  static Result<FinalPass> create(rhi::Device& device, ShaderCache& shaders, const Config& config);

  struct Inputs {
    const GpuMesh* mesh = nullptr;  // gpu::Vertex with tangents (tangent.w = bitangent sign)
    const GpuMaterial* material = nullptr;
    glm::mat4 modelToWorld{1.0f};
    glm::mat4 viewProjection{1.0f};  // world to clip, see the orientation note above
    glm::vec3 cameraPosition{0.0f};  // world space, for the view vector
    // At most kMaxLights (checked by the caller), those texture lighting used; the first that casts shadows
    // is the key light.
    std::span<const Light> lights;
    rhi::TextureHandle blurredLight;  // kLightFormat, irradiance in rgb; any state, left in ShaderRead; null
                                      // with Config::directLighting
    // Config::directLighting only: the key light's shadow (map in any state, left in ShaderRead) and forward
    // scatter, as TextureLightPass::Inputs takes them.
    TextureLightPass::Shadow shadow;
    float scatterStrength = 0.0f;
    float scatterF0 = 0.028f;
    rhi::TextureHandle colorTarget;   // colorFormat(config.output), RenderTarget usage; left in ShaderRead
    rhi::TextureHandle depthTarget;   // kDepthFormat, DepthTarget usage; left in DepthWrite
    uint32_t width = 0, height = 0;   // of both targets
    bool clearColor = true;           // false: load, drawing over what the target holds
    glm::vec4 clearColorValue{0.0f};  // linear
    bool clearDepth = true;           // to 1; false: load, depth-testing against the host's depth
    float exposure = 1.0f;            // multiplies the colour before tone mapping (ToneMappedSrgb only)
  };

  // Draws the mesh with depth test and write (less), and leaves the colour target in ShaderRead.
  void record(rhi::CommandList& list, const Inputs& inputs) const;

  const Config& config() const { return config_; }

 private:
  Config config_;
  float clipYSign_ = 1.0f;
  rhi::OwnedPipeline pipeline_;
  rhi::OwnedSampler lightSampler_;  // the light texture's; none with directLighting
  rhi::OwnedSampler materialSampler_;
  rhi::OwnedSampler shadowSampler_;  // directLighting with shadows
};

}  // namespace dermis
