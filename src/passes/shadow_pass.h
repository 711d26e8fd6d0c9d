// The key light's shadow map: the mesh rendered depth-only from the light (model/shadow_fit.h gives the view
// and projection) into a square D32F texture, which TextureLightPass samples with a compare sampler.
//
// No face culling: the occluders of skin are often single-sided or open (a quad, an ear's rim, the neck's
// cut, eyelids), and front-face culling would drop such a surface from the map entirely, or let light through
// the open side; back-face culling would put the lit surfaces themselves in the map and invite acne. With
// both faces drawn the nearest surface wins, and acne is kept away by the slope-scaled rasteriser bias here
// plus the normal offset of the lookup (shaders/include/dermis/shadow.glsl). Drawing both faces also leaves
// the result independent of each backend's winding convention.
#pragma once

#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include "gpu/gpu_mesh.h"
#include "gpu/shader_cache.h"

namespace dermis {

class ShadowPass {
 public:
  static constexpr rhi::Format kDepthFormat = rhi::Format::D32F;
  // The renderer's map: one, shared by every character. CopySrc so tools and tests can read it back.
  static constexpr const char* kMapName = "dermis.shadow";
  static constexpr rhi::TextureUsage kMapUsage =
      rhi::TextureUsage::DepthTarget | rhi::TextureUsage::Sampled | rhi::TextureUsage::CopySrc;

  struct Options {
    // Rasteriser depth bias (RasterState): the slope factor scales the polygon's depth slope, so surfaces
    // steep to the light get more; the constant is in units of the depth format's resolution.
    float depthBiasSlope = 1.5f;
    float depthBiasConstant = 1.0f;
  };

  static Result<ShadowPass> create(rhi::Device& device, ShaderCache& shaders, const Options& options);
  // With the default Options (a default argument of a nested class with member initialisers does not
  // compile).
  static Result<ShadowPass> create(rhi::Device& device, ShaderCache& shaders) {
    return create(device, shaders, {});
  }

  // A size x size kDepthFormat texture with DepthTarget, Sampled and CopySrc usage. RendererShadow error for
  // a size of 0 or beyond the device's maxTextureSize.
  static Result<rhi::OwnedTexture> createShadowMap(rhi::Device& device, uint32_t size,
                                                   const std::string& name);
  // createShadowMap's check of the size, for a map allocated elsewhere (the frame's resource fitter).
  static Status checkMapSize(uint32_t size, uint32_t maxTextureSize, const std::string& name);

  struct Inputs {
    const GpuMesh* mesh = nullptr;
    glm::mat4 modelToWorld{1.0f};
    glm::mat4 lightViewProjection{
        1.0f};                  // world to the light's clip space: ShadowProjection::viewProjection()
    rhi::TextureHandle target;  // from createShadowMap(size)
    uint32_t size = 0;          // texels along each side of `target`, e.g. 1024
  };

  // Clears `target` to depth 1, draws the mesh with depth test and write (less), and leaves `target` in
  // ShaderRead for the lookup.
  void record(rhi::CommandList& list, const Inputs& inputs) const;

  const Options& options() const { return options_; }

 private:
  Options options_;
  rhi::OwnedPipeline pipeline_;
};

}  // namespace dermis
