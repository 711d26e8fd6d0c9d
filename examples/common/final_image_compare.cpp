#include "final_image_compare.h"

#include <deque>

#include <glm/gtc/packing.hpp>

#include "dermis/readback.h"
#include "dermis/reference/error_metrics.h"
#include "dermis/rhi/owned.h"
#include "gpu/gpu_material.h"
#include "gpu/gpu_mesh.h"
#include "gpu/shader_cache.h"
#include "passes/final_pass.h"

namespace dermis::compare {
namespace {

// RGBA16F texels of the reference exitance, alpha 1 on covered texels; uncovered ones take the nearest
// covered texel's value (breadth-first, 4-connected), alpha 1 too, as the GPU's dilated texture has.
std::vector<uint16_t> referenceTexels(const reference::ReferenceLight& r) {
  const size_t count = r.texelCount();
  std::vector<glm::vec3> value(count, glm::vec3(0.0f));
  std::vector<bool> filled(count, false);
  std::deque<size_t> queue;
  for (size_t i = 0; i < count; ++i)
    if (r.coverage[i] == reference::TexelCoverage::Covered) {
      value[i] = r.exitance[i];
      filled[i] = true;
      queue.push_back(i);
    }
  while (!queue.empty()) {
    const size_t i = queue.front();
    queue.pop_front();
    const size_t x = i % r.width, y = i / r.width;
    const size_t neighbours[4] = {x > 0 ? i - 1 : i, x + 1 < r.width ? i + 1 : i, y > 0 ? i - r.width : i,
                                  y + 1 < r.height ? i + r.width : i};
    for (size_t n : neighbours)
      if (!filled[n]) {
        filled[n] = true;
        value[n] = value[i];
        queue.push_back(n);
      }
  }
  std::vector<uint16_t> halves(4 * count);
  for (size_t i = 0; i < count; ++i) {
    for (int c = 0; c < 3; ++c) halves[4 * i + c] = glm::packHalf1x16(value[i][c]);
    halves[4 * i + 3] = glm::packHalf1x16(1.0f);
  }
  return halves;
}

}  // namespace

Result<glm::dvec3> finalImageError(rhi::Device& device, const Renderer& renderer, CharacterId id,
                                   const CharacterDesc& character, const RenderMesh& posedMesh,
                                   const Camera& camera, std::span<const Light> lights,
                                   const reference::ReferenceLight& reference, uint32_t width,
                                   uint32_t height) {
  DERMIS_ASSIGN_OR_RETURN(Renderer::DebugTexture blurred, renderer.debugTexture(id, DebugView::BlurredLight));
  if (blurred.width != reference.width || blurred.height != reference.height)
    return makeError(ErrorCode::InvalidArgument, reference::MessageId::ReferenceMismatch,
                     "the light texture and the reference differ in size");
  ShaderCache shaders(device);
  FinalPass::Config config;
  config.specular = false;
  config.normalMap = false;
  DERMIS_ASSIGN_OR_RETURN(FinalPass pass, FinalPass::create(device, shaders, config));
  DERMIS_ASSIGN_OR_RETURN(GpuMesh mesh, GpuMesh::upload(device, posedMesh, "compare.mesh"));
  DERMIS_ASSIGN_OR_RETURN(GpuMaterial material, GpuMaterial::upload(device, character.material));
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedTexture referenceLight,
      rhi::own(device, device.createTexture({reference.width, reference.height, 1, FinalPass::kLightFormat,
                                             rhi::TextureUsage::Sampled, "compare.reference_light"})));
  const std::vector<uint16_t> texels = referenceTexels(reference);
  DERMIS_TRY(device.writeTexture(referenceLight.get(), 0, std::as_bytes(std::span(texels))));
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedTexture color,
      rhi::own(device, device.createTexture({width, height, 1, FinalPass::colorFormat(config.output),
                                             rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Sampled |
                                                 rhi::TextureUsage::CopySrc,
                                             "compare.color"})));
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedTexture depth,
      rhi::own(device, device.createTexture({width, height, 1, FinalPass::kDepthFormat,
                                             rhi::TextureUsage::DepthTarget, "compare.depth"})));
  auto render = [&](rhi::TextureHandle light) -> Result<TexturePixels> {
    FinalPass::Inputs inputs;
    inputs.mesh = &mesh;
    inputs.material = &material;
    inputs.modelToWorld = character.modelToWorld;
    inputs.viewProjection = camera.projection * camera.view;
    inputs.cameraPosition = camera.position;
    inputs.lights = lights;
    inputs.blurredLight = light;
    inputs.colorTarget = color.get();
    inputs.depthTarget = depth.get();
    inputs.width = width;
    inputs.height = height;
    inputs.clearColorValue = glm::vec4(0.0f);  // alpha 0 marks pixels the mesh does not cover
    DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::CommandList> list, device.createCommandList());
    pass.record(*list, inputs);
    DERMIS_TRY(device.submit(*list));
    return readTexture(device, color.get(), width, height, FinalPass::colorFormat(config.output));
  };
  DERMIS_ASSIGN_OR_RETURN(TexturePixels gpu, render(blurred.texture));
  DERMIS_ASSIGN_OR_RETURN(TexturePixels ref, render(referenceLight.get()));
  return reference::imageRelativeRmse(gpu.values, ref.values);
}

}  // namespace dermis::compare
