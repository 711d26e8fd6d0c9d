#include "passes/texture_light_compute_pass.h"

#include <vector>

#include "passes/compute_pass.h"

namespace dermis {
namespace {

// The bindings of texture_light.comp (0-2 those of texture_light.glsl, as in the raster pass).
enum Binding : uint32_t {
  kParams = DERMIS_TEXTURE_LIGHT_BINDING_PARAMS,
  kShadowMap = DERMIS_TEXTURE_LIGHT_BINDING_SHADOW_MAP,
  kBlurSizeMap = DERMIS_TEXTURE_LIGHT_BINDING_BLUR_SIZE_MAP,
  kVertices = 3,
  kTriangles = 4,
  kTexelSurfaces = 5,
  kLightTexture = 6,
  kTiles = 7
};

}  // namespace

Result<TextureLightComputePass> TextureLightComputePass::create(rhi::Device& device, ShaderCache& shaders) {
  TextureLightComputePass pass;
  DERMIS_TRY(pass.prepare(device, shaders, Features{}));
  DERMIS_ASSIGN_OR_RETURN(pass.shadowSampler_,
                          rhi::own(device, device.createSampler(TextureLightPass::shadowSamplerDesc())));
  DERMIS_ASSIGN_OR_RETURN(
      pass.blurSizeLinear_,
      rhi::own(device, device.createSampler(TextureLightPass::blurSizeSamplerDesc(rhi::Filter::Linear))));
  DERMIS_ASSIGN_OR_RETURN(
      pass.blurSizeNearest_,
      rhi::own(device, device.createSampler(TextureLightPass::blurSizeSamplerDesc(rhi::Filter::Nearest))));
  return pass;
}

std::string TextureLightComputePass::variantName(Features features) {
  const std::string raster = TextureLightPass::variantName(features);  // "dermis.texture_light+..."
  return "dermis.texture_light_compute" + raster.substr(std::string("dermis.texture_light").size());
}

Status TextureLightComputePass::prepare(rhi::Device& device, ShaderCache& shaders, Features features) {
  rhi::OwnedPipeline& slot = pipelines_[features.index()];
  if (slot) return okStatus();
  using rhi::BindingType;
  std::vector<rhi::BindingSlot> bindings = {
      {kParams, BindingType::UniformBuffer},        {kVertices, BindingType::StorageBuffer},
      {kTriangles, BindingType::StorageBuffer},     {kTexelSurfaces, BindingType::StorageBuffer},
      {kLightTexture, BindingType::StorageTexture}, {kTiles, BindingType::StorageBuffer}};
  if (features.shadows) bindings.push_back({kShadowMap, BindingType::SampledTexture});
  if (features.blurSizeMap) bindings.push_back({kBlurSizeMap, BindingType::SampledTexture});
  DERMIS_ASSIGN_OR_RETURN(slot,
                          createComputePipeline(device, shaders, "texture_light.comp", std::move(bindings),
                                                TextureLightPass::defines(features)));
  return okStatus();
}

void TextureLightComputePass::record(rhi::CommandList& list, const Inputs& inputs) const {
  const TextureLightPass::Inputs& light = inputs.light;
  const Features features = TextureLightPass::featuresOf(light);
  rhi::ScopedDebugLabel label(list, variantName(features));
  list.transition(light.mesh->vertices.get(), rhi::ResourceState::ShaderRead);
  list.transition(inputs.map.triangles, rhi::ResourceState::ShaderRead);
  list.transition(inputs.map.texels, rhi::ResourceState::ShaderRead);
  list.transition(inputs.map.tiles, rhi::ResourceState::ShaderRead);
  if (features.shadows) list.transition(light.shadow.map, rhi::ResourceState::ShaderRead);
  if (features.blurSizeMap) list.transition(light.blurSizeMap, rhi::ResourceState::ShaderRead);
  list.transition(light.target, rhi::ResourceState::ShaderWrite);
  list.bindPipeline(pipelines_[features.index()].get());  // null when not prepared: the list reports it
  list.pushUniforms(kParams, TextureLightPass::uniformsOf(light));
  list.bindStorageBuffer(kVertices, light.mesh->vertices.get());
  list.bindStorageBuffer(kTriangles, inputs.map.triangles);
  list.bindStorageBuffer(kTexelSurfaces, inputs.map.texels);
  list.bindStorageBuffer(kTiles, inputs.map.tiles);
  list.bindStorageTexture(kLightTexture, light.target);
  if (features.shadows) list.bindTexture(kShadowMap, light.shadow.map, shadowSampler_.get());
  if (features.blurSizeMap)
    list.bindTexture(
        kBlurSizeMap, light.blurSizeMap,
        light.blurSizeFilter == rhi::Filter::Nearest ? blurSizeNearest_.get() : blurSizeLinear_.get());
  dispatchTiles(list, inputs.map.tileCount);
  list.transition(light.target, rhi::ResourceState::ShaderRead);
}

}  // namespace dermis
