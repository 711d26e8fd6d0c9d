#include "passes/texture_light_pass.h"

#include <algorithm>
#include <string>
#include <vector>

#include "gpu/gpu_types.h"
#include "graph/frame_graph.h"
#include "model/key_light.h"
#include "passes/character.h"

namespace dermis {

namespace {
constexpr uint32_t kParamsBinding = DERMIS_TEXTURE_LIGHT_BINDING_PARAMS;
constexpr uint32_t kShadowMapBinding = DERMIS_TEXTURE_LIGHT_BINDING_SHADOW_MAP;
constexpr uint32_t kBlurSizeMapBinding = DERMIS_TEXTURE_LIGHT_BINDING_BLUR_SIZE_MAP;

// x in [lo, hi]; NaN gives lo.
float clampOrLow(float x, float lo, float hi) {
  return x >= lo ? std::min(x, hi) : lo;
}

}  // namespace

std::string TextureLightPass::variantName(Features features) {
  std::string name = "dermis.texture_light";
  if (features.shadows) name += "+shadows";
  if (features.forwardScatter) name += "+scatter";
  if (features.blurSizeMap) name += "+blur_size_map";
  if (features.shadows && supportedShadowPcfTaps(features.pcfTaps) > 1)
    name += "+pcf" + std::to_string(supportedShadowPcfTaps(features.pcfTaps));
  return name;
}

uint32_t TextureLightPass::supportedPcfTaps(uint32_t taps) {
  return supportedShadowPcfTaps(taps);
}

Result<TextureLightPass> TextureLightPass::create(rhi::Device& device, ShaderCache& shaders) {
  TextureLightPass pass;
  DERMIS_TRY(pass.prepare(device, shaders, Features{}));
  // Outside the map (which the fit makes hold the whole character) reads as depth 1, lit.
  DERMIS_ASSIGN_OR_RETURN(pass.shadowSampler_, rhi::own(device, device.createSampler(shadowSamplerDesc())));
  DERMIS_ASSIGN_OR_RETURN(pass.blurSizeLinear_,
                          rhi::own(device, device.createSampler(blurSizeSamplerDesc(rhi::Filter::Linear))));
  DERMIS_ASSIGN_OR_RETURN(pass.blurSizeNearest_,
                          rhi::own(device, device.createSampler(blurSizeSamplerDesc(rhi::Filter::Nearest))));
  return pass;
}

TextureLightPass::Features TextureLightPass::featuresOf(const Inputs& inputs) {
  const size_t lightCount = std::min<size_t>(inputs.lights.size(), kMaxLights);
  Features features;
  features.shadows = !inputs.shadow.map.isNull() && keyLightIndex(inputs.lights.first(lightCount)) >= 0;
  features.forwardScatter = inputs.scatterStrength > 0.0f;
  features.blurSizeMap = !inputs.blurSizeMap.isNull();
  features.pcfTaps = features.shadows ? supportedShadowPcfTaps(inputs.shadow.pcfTaps) : 1;
  return features;
}

std::vector<std::string> TextureLightPass::defines(Features features) {
  std::vector<std::string> defines;
  if (features.shadows) {
    defines.push_back("DERMIS_SHADOWS 1");
    defines.push_back("DERMIS_PCF_TAPS " + std::to_string(supportedShadowPcfTaps(features.pcfTaps)));
  }
  if (features.forwardScatter) defines.push_back("DERMIS_FORWARD_SCATTER 1");
  if (features.blurSizeMap) defines.push_back("DERMIS_BLUR_SIZE_MAP 1");
  return defines;
}

TextureLightPass::ShadowUniforms TextureLightPass::shadowUniforms(const Shadow& shadow) {
  const float size = float(std::max(shadow.size, 1u));
  ShadowUniforms out;
  out.viewProjection = shadow.projection.viewProjection();
  // One texel spans 2 / size in NDC x; NDC x = P[0][0] x_view / w for both the orthographic (w = 1) and the
  // perspective fit, so its world size at a point is 2 w / (size P[0][0]).
  const float texelPerW = 2.0f / (size * shadow.projection.projection[0][0]);
  out.shadow =
      glm::vec4(texelPerW, clampOrLow(shadow.normalOffsetTexels, 0.0f, 1e6f),
                clampOrLow(shadow.depthBias, 0.0f, 1.0f), clampOrLow(shadow.faceShadowFactor, 0.0f, 1.0f));
  out.filter = glm::vec4(clampOrLow(shadow.pcfRadiusTexels, 0.0f, 1e6f) / size, 0.0f, 0.0f, 0.0f);
  return out;
}

rhi::SamplerDesc TextureLightPass::shadowSamplerDesc() {
  rhi::SamplerDesc shadow;
  shadow.mipFilter = rhi::Filter::Nearest;
  shadow.addressU = shadow.addressV = rhi::AddressMode::ClampToBorder;
  shadow.border = rhi::BorderColor::OpaqueWhite;
  shadow.compareEnable = true;
  shadow.compare = rhi::CompareOp::LessEqual;  // 1 where the reference is not beyond the stored depth
  shadow.debugName = "dermis.shadow_compare";
  return shadow;
}

rhi::SamplerDesc TextureLightPass::blurSizeSamplerDesc(rhi::Filter filter) {
  rhi::SamplerDesc blurSize;
  blurSize.minFilter = blurSize.magFilter = blurSize.mipFilter = filter;
  blurSize.debugName = filter == rhi::Filter::Nearest ? "dermis.texture_light.blur_size_nearest"
                                                      : "dermis.texture_light.blur_size_linear";
  return blurSize;
}

gpu::TextureLightUniforms TextureLightPass::uniformsOf(const Inputs& inputs) {
  const size_t lightCount = std::min<size_t>(inputs.lights.size(), kMaxLights);
  gpu::TextureLightUniforms uniforms{};
  uniforms.model = inputs.modelToWorld;
  uniforms.normalMatrix = glm::mat4(glm::transpose(glm::inverse(glm::mat3(inputs.modelToWorld))));
  for (size_t i = 0; i < lightCount; ++i) uniforms.lights[i] = gpu::toGpu(inputs.lights[i]);
  uniforms.lightCount = glm::ivec4(int(lightCount), 0, 0, 0);
  uniforms.cameraPosition = glm::vec4(inputs.cameraPosition, 1.0f);
  uniforms.scatter = glm::vec4(inputs.scatterStrength, inputs.scatterF0, 0.0f, 0.0f);
  uniforms.blurSize = glm::vec4(inputs.blurSizeScale, 0.0f, 0.0f, 0.0f);
  uniforms.options = glm::ivec4(keyLightIndex(inputs.lights.first(lightCount)), 0, 0, 0);
  if (featuresOf(inputs).shadows) {
    const ShadowUniforms shadow = shadowUniforms(inputs.shadow);
    uniforms.shadowViewProjection = shadow.viewProjection;
    uniforms.shadow = shadow.shadow;
    uniforms.shadowFilter = shadow.filter;
  }
  return uniforms;
}

Status TextureLightPass::prepare(rhi::Device& device, ShaderCache& shaders, Features features) {
  rhi::OwnedPipeline& slot = pipelines_[features.index()];
  if (slot) return okStatus();
  DERMIS_ASSIGN_OR_RETURN(rhi::ShaderHandle vertex, shaders.get("texture_light.vert"));
  DERMIS_ASSIGN_OR_RETURN(rhi::ShaderHandle fragment, shaders.get("texture_light.frag", defines(features)));
  rhi::GraphicsPipelineDesc desc;
  desc.vertexShader = vertex;
  desc.fragmentShader = fragment;
  describeVertexLayout(desc.vertexBuffers, desc.vertexAttributes);
  // UV charts may be mirrored, so both windings in UV space must rasterise.
  desc.raster.cull = rhi::CullMode::None;
  desc.colorFormats = {kLightFormat};
  desc.bindings = {{kParamsBinding, rhi::BindingType::UniformBuffer, rhi::StageFlags::Graphics}};
  if (features.shadows)
    desc.bindings.push_back({kShadowMapBinding, rhi::BindingType::SampledTexture, rhi::StageFlags::Fragment});
  if (features.blurSizeMap)
    desc.bindings.push_back(
        {kBlurSizeMapBinding, rhi::BindingType::SampledTexture, rhi::StageFlags::Fragment});
  desc.debugName = variantName(features);
  DERMIS_ASSIGN_OR_RETURN(slot, rhi::own(device, device.createGraphicsPipeline(desc)));
  return okStatus();
}

void TextureLightPass::record(rhi::CommandList& list, const Inputs& inputs) const {
  const Features features = featuresOf(inputs);
  const gpu::TextureLightUniforms uniforms = uniformsOf(inputs);

  rhi::ScopedDebugLabel label(list, variantName(features));
  list.transition(inputs.mesh->vertices.get(), rhi::ResourceState::VertexBuffer);
  list.transition(inputs.mesh->indices.get(), rhi::ResourceState::IndexBuffer);
  if (features.shadows) list.transition(inputs.shadow.map, rhi::ResourceState::ShaderRead);
  if (features.blurSizeMap) list.transition(inputs.blurSizeMap, rhi::ResourceState::ShaderRead);
  list.transition(inputs.target, rhi::ResourceState::RenderTarget);
  rhi::RenderPassDesc pass;
  pass.colors.push_back({inputs.target, 0, rhi::LoadOp::Clear, rhi::StoreOp::Store, {0, 0, 0, 0}});
  pass.debugName = "dermis.texture_light";
  list.beginRenderPass(pass);
  list.setViewport({0, 0, float(inputs.width), float(inputs.height), 0, 1});
  list.bindPipeline(pipelines_[features.index()].get());  // null when not prepared: the list reports it
  list.bindVertexBuffer(0, inputs.mesh->vertices.get());
  list.bindIndexBuffer(inputs.mesh->indices.get(), rhi::IndexType::UInt32);
  list.pushUniforms(kParamsBinding, uniforms);
  if (features.shadows) list.bindTexture(kShadowMapBinding, inputs.shadow.map, shadowSampler_.get());
  if (features.blurSizeMap)
    list.bindTexture(
        kBlurSizeMapBinding, inputs.blurSizeMap,
        inputs.blurSizeFilter == rhi::Filter::Nearest ? blurSizeNearest_.get() : blurSizeLinear_.get());
  list.drawIndexed(inputs.mesh->indexCount);
  list.endRenderPass();
  list.transition(inputs.target, rhi::ResourceState::ShaderRead);
}

ResourceDecl lightTextureResource(const Character& c, uint32_t width, uint32_t height) {
  // Storage for the compute implementation, RenderTarget for the raster one (and the compute one's clear):
  // one declaration for both, so switching them reallocates nothing.
  return textureResource(c.name + ".light", TextureLightPass::kLightFormat,
                         rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Storage |
                             rhi::TextureUsage::Sampled | rhi::TextureUsage::CopySrc,
                         width, height);
}

namespace {

// The frame's texture-space lighting into the character's light texture, with the features the frame's
// facts give (the key light's shadow, forward scatter, the blur-size map).
class TextureLightFramePass final : public TypedFramePass<std::monostate> {
 public:
  explicit TextureLightFramePass(TextureLightPass& pass) : pass_(pass) {}
  PlannedPass slot() const override { return PlannedPass::TextureLight; }

 protected:
  Status declare(const FrameFacts& frame, const CharacterFacts& facts, CharacterPlan& plan, PassSetup& setup,
                 std::monostate&) const override {
    const TextureLightPass::Features& lighting = facts.lighting;
    plan.textureLight = {lighting.shadows, lighting.forwardScatter, lighting.blurSizeMap, lighting.pcfTaps};
    if (frame.direct) {
      setup.omit(frame.directReason);
      return okStatus();
    }
    setup.resources.push_back(lightTextureResource(*facts.character, facts.lightWidth, facts.lightHeight));
    if (facts.reusesLightTexture)
      setup.omit(frame.reuseReason);
    else
      setup.run(
          TextureLightPass::variantName(lighting).substr(7),  // without "dermis."
          {"texture_light.vert", shaderVariant("texture_light.frag", TextureLightPass::defines(lighting))});
    return okStatus();
  }
  Status run(PassContext& context, const std::monostate&) override {
    const Character& c = context.character;
    TextureLightPass::Inputs light;
    light.mesh = &c.geometry.mesh();
    light.modelToWorld = c.modelToWorld;
    light.lights = context.frame.lights;
    light.target = context.character.texture(".light");
    light.width = context.facts.lightWidth;
    light.height = context.facts.lightHeight;
    light.cameraPosition = context.frame.camera.position;
    light.scatterStrength = context.frame.settings.forwardScatter;
    light.shadow = context.products.shadow;
    // A constant blur size of 1 needs no map lookup: the variant without it is compiled.
    if (context.facts.lighting.blurSizeMap) light.blurSizeMap = c.material.blurSize.get();
    DERMIS_TRY(pass_.prepare(context.device, context.shaders, TextureLightPass::featuresOf(light)));
    pass_.record(context.list, light);
    return okStatus();
  }

 private:
  TextureLightPass& pass_;
};

}  // namespace

Result<std::unique_ptr<FramePass>> makeTextureLightFramePass(const FramePassDeps& deps) {
  return std::unique_ptr<FramePass>(new TextureLightFramePass(deps.textureLight));
}

}  // namespace dermis
