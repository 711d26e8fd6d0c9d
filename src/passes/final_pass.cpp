#include "passes/final_pass.h"

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "gpu/gpu_types.h"
#include "graph/frame_graph.h"
#include "model/key_light.h"
#include "passes/character.h"

namespace dermis {

namespace {
constexpr uint32_t kParamsBinding = DERMIS_FINAL_BINDING_PARAMS;
constexpr uint32_t kLightBinding = DERMIS_FINAL_BINDING_LIGHT_TEXTURE;
constexpr uint32_t kBaseColorBinding = DERMIS_FINAL_BINDING_BASE_COLOR;
constexpr uint32_t kSpecularBinding = DERMIS_FINAL_BINDING_SPECULAR;
constexpr uint32_t kNormalBinding = DERMIS_FINAL_BINDING_NORMAL;
constexpr uint32_t kDirectParamsBinding = DERMIS_FINAL_BINDING_DIRECT_PARAMS;
constexpr uint32_t kShadowMapBinding = DERMIS_FINAL_BINDING_SHADOW_MAP;

// The texture-lighting features the direct variant compiles in: shadows and forward scatter only.
TextureLightPass::Features directFeatures(const FinalPass::Config& config) {
  TextureLightPass::Features features;
  if (!config.directLighting) return features;
  features.shadows = config.lighting.shadows;
  features.forwardScatter = config.lighting.forwardScatter;
  features.pcfTaps = features.shadows ? config.lighting.pcfTaps : 1;
  return features;
}

}  // namespace

rhi::Format FinalPass::colorFormat(Output output) {
  return output == Output::ToneMappedSrgb ? rhi::Format::RGBA8_SRGB : rhi::Format::RGBA16F;
}

FinalPass::Config FinalPass::configFor(const GpuMaterial& material, Output output) {
  Config config;
  config.output = output;
  config.specular = material.specularIntensity > 0.0f;
  config.normalMap = config.specular && material.hasNormalMap;
  config.cullBackFaces = !material.doubleSided;
  return config;
}

std::vector<std::string> FinalPass::defines(const Config& config) {
  std::vector<std::string> defines;
  if (config.specular) defines.push_back("DERMIS_SPECULAR 1");
  if (config.specular && config.normalMap) defines.push_back("DERMIS_NORMAL_MAP 1");
  if (config.output == Output::ToneMappedSrgb) defines.push_back("DERMIS_TONEMAP 1");
  if (config.directLighting) {
    defines.push_back("DERMIS_DIRECT_LIGHT 1");
    for (std::string& define : TextureLightPass::defines(directFeatures(config)))
      defines.push_back(std::move(define));
  }
  return defines;
}

uint32_t FinalPass::key(const Config& config) {
  const uint32_t lighting = config.directLighting ? 1 + directFeatures(config).index() : 0;
  return uint32_t(config.output) | uint32_t(config.specular) << 2 | uint32_t(config.normalMap) << 3 |
         uint32_t(config.cullBackFaces) << 4 | lighting << 5;
}

Result<FinalPass> FinalPass::create(rhi::Device& device, ShaderCache& shaders, const Config& config) {
  DERMIS_ASSIGN_OR_RETURN(rhi::ShaderHandle vertex, shaders.get("final.vert"));
  DERMIS_ASSIGN_OR_RETURN(rhi::ShaderHandle fragment, shaders.get("final.frag", defines(config)));

  rhi::GraphicsPipelineDesc desc;
  desc.vertexShader = vertex;
  desc.fragmentShader = fragment;
  describeVertexLayout(desc.vertexBuffers, desc.vertexAttributes);
  desc.raster.cull = config.cullBackFaces ? rhi::CullMode::Back : rhi::CullMode::None;
  desc.raster.frontFace = rhi::FrontFace::CounterClockwise;
  desc.depth = {true, true, rhi::CompareOp::Less};
  desc.colorFormats = {colorFormat(config.output)};
  desc.depthFormat = kDepthFormat;
  desc.bindings = {{kParamsBinding, rhi::BindingType::UniformBuffer, rhi::StageFlags::Graphics},
                   {kBaseColorBinding, rhi::BindingType::SampledTexture, rhi::StageFlags::Fragment}};
  if (config.directLighting) {
    desc.bindings.push_back(
        {kDirectParamsBinding, rhi::BindingType::UniformBuffer, rhi::StageFlags::Fragment});
    if (directFeatures(config).shadows)
      desc.bindings.push_back(
          {kShadowMapBinding, rhi::BindingType::SampledTexture, rhi::StageFlags::Fragment});
  } else {
    desc.bindings.push_back({kLightBinding, rhi::BindingType::SampledTexture, rhi::StageFlags::Fragment});
  }
  if (config.specular)
    desc.bindings.push_back({kSpecularBinding, rhi::BindingType::SampledTexture, rhi::StageFlags::Fragment});
  if (config.specular && config.normalMap)
    desc.bindings.push_back({kNormalBinding, rhi::BindingType::SampledTexture, rhi::StageFlags::Fragment});
  desc.debugName = config.directLighting ? "dermis.final+direct" : "dermis.final";

  FinalPass pass;
  pass.config_ = config;
  pass.clipYSign_ = device.info().originTopLeft ? -1.0f : 1.0f;
  DERMIS_ASSIGN_OR_RETURN(pass.pipeline_, rhi::own(device, device.createGraphicsPipeline(desc)));

  // The light texture has one level and is sampled at texel rate or below; clamping keeps chart texels at the
  // texture's border from blending with the opposite edge.
  if (!config.directLighting) {
    rhi::SamplerDesc light;
    light.mipFilter = rhi::Filter::Nearest;
    light.debugName = "dermis.final.light";
    DERMIS_ASSIGN_OR_RETURN(pass.lightSampler_, rhi::own(device, device.createSampler(light)));
  }
  rhi::SamplerDesc material;
  material.addressU = material.addressV = rhi::AddressMode::Repeat;
  material.maxAnisotropy = config.maxAnisotropy;
  material.debugName = "dermis.final.material";
  DERMIS_ASSIGN_OR_RETURN(pass.materialSampler_, rhi::own(device, device.createSampler(material)));
  if (directFeatures(config).shadows) {
    DERMIS_ASSIGN_OR_RETURN(pass.shadowSampler_,
                            rhi::own(device, device.createSampler(TextureLightPass::shadowSamplerDesc())));
  }
  return pass;
}

void FinalPass::record(rhi::CommandList& list, const Inputs& inputs) const {
  const GpuMaterial& material = *inputs.material;
  const size_t lightCount = std::min<size_t>(inputs.lights.size(), kMaxLights);
  gpu::FinalUniforms uniforms{};
  uniforms.model = inputs.modelToWorld;
  uniforms.normalMatrix = glm::mat4(glm::transpose(glm::inverse(glm::mat3(inputs.modelToWorld))));
  uniforms.viewProjection = inputs.viewProjection;
  uniforms.camera = glm::vec4(inputs.cameraPosition, inputs.exposure);
  uniforms.baseColorFactor = material.baseColorFactor;
  uniforms.specular = glm::vec4(material.specularIntensity, material.specularExponent, material.normalScale,
                                material.normalGreen == NormalGreen::PlusV ? 1.0f : -1.0f);
  uniforms.lightInfo =
      glm::ivec4(int(lightCount), keyLightIndex(inputs.lights.first(lightCount)), int(clipYSign_), 0);
  for (size_t i = 0; i < lightCount; ++i) uniforms.lights[i] = gpu::toGpu(inputs.lights[i]);

  rhi::ScopedDebugLabel label(list, "dermis.final");
  list.transition(inputs.mesh->vertices.get(), rhi::ResourceState::VertexBuffer);
  list.transition(inputs.mesh->indices.get(), rhi::ResourceState::IndexBuffer);
  const bool shadowed = directFeatures(config_).shadows;
  if (!config_.directLighting) list.transition(inputs.blurredLight, rhi::ResourceState::ShaderRead);
  if (shadowed) list.transition(inputs.shadow.map, rhi::ResourceState::ShaderRead);
  list.transition(material.baseColor.get(), rhi::ResourceState::ShaderRead);
  if (config_.specular) list.transition(material.specular.get(), rhi::ResourceState::ShaderRead);
  if (config_.specular && config_.normalMap)
    list.transition(material.normal.get(), rhi::ResourceState::ShaderRead);
  list.transition(inputs.colorTarget, rhi::ResourceState::RenderTarget);
  list.transition(inputs.depthTarget, rhi::ResourceState::DepthWrite);

  rhi::RenderPassDesc pass;
  rhi::ColorAttachment color{inputs.colorTarget,
                             0,
                             inputs.clearColor ? rhi::LoadOp::Clear : rhi::LoadOp::Load,
                             rhi::StoreOp::Store,
                             {}};
  for (int c = 0; c < 4; ++c) color.clearColor[c] = inputs.clearColorValue[c];
  pass.colors.push_back(color);
  pass.depth = {inputs.depthTarget, inputs.clearDepth ? rhi::LoadOp::Clear : rhi::LoadOp::Load,
                rhi::StoreOp::Store, 1.0f};
  pass.debugName = "dermis.final";
  list.beginRenderPass(pass);
  list.setViewport({0, 0, float(inputs.width), float(inputs.height), 0, 1});
  list.bindPipeline(pipeline_.get());
  list.bindVertexBuffer(0, inputs.mesh->vertices.get());
  list.bindIndexBuffer(inputs.mesh->indices.get(), rhi::IndexType::UInt32);
  list.pushUniforms(kParamsBinding, uniforms);
  if (config_.directLighting) {
    gpu::FinalDirectUniforms direct{};
    if (shadowed) {
      const TextureLightPass::ShadowUniforms shadow = TextureLightPass::shadowUniforms(inputs.shadow);
      direct.shadowViewProjection = shadow.viewProjection;
      direct.shadow = shadow.shadow;
      direct.shadowFilter = shadow.filter;
      list.bindTexture(kShadowMapBinding, inputs.shadow.map, shadowSampler_.get());
    }
    direct.scatter = glm::vec4(inputs.scatterStrength, inputs.scatterF0, 0.0f, 0.0f);
    list.pushUniforms(kDirectParamsBinding, direct);
  } else {
    list.bindTexture(kLightBinding, inputs.blurredLight, lightSampler_.get());
  }
  list.bindTexture(kBaseColorBinding, material.baseColor.get(), materialSampler_.get());
  if (config_.specular) list.bindTexture(kSpecularBinding, material.specular.get(), materialSampler_.get());
  if (config_.specular && config_.normalMap)
    list.bindTexture(kNormalBinding, material.normal.get(), materialSampler_.get());
  list.drawIndexed(inputs.mesh->indexCount);
  list.endRenderPass();
  list.transition(inputs.colorTarget, rhi::ResourceState::ShaderRead);
}

namespace {

// The optional features the character's final pass leaves out, each with why.
void listOmittedFeatures(const FrameFacts& frame, const GpuMaterial& material, bool specular,
                         std::vector<std::string>& omitted) {
  const RenderSettings& settings = frame.settings;
  if (material.specularIntensity <= 0.0f)
    omitted.push_back("specular: the material's specular intensity is 0");
  else if (!settings.specular)
    omitted.push_back("specular: off (RenderSettings::specular)");
  if (specular && !material.hasNormalMap)
    omitted.push_back("bump (normal map): the material has none");
  else if (specular && !settings.normalMap)
    omitted.push_back("bump (normal map): off (RenderSettings::normalMap)");
  else if (!specular && material.hasNormalMap)
    omitted.push_back("bump (normal map): it perturbs the specular only, which is off");
  if (!frame.keyLight) omitted.push_back("shadow test: " + frame.noShadowReason);
  if (!frame.scatter) omitted.push_back("forward scatter: RenderSettings::forwardScatter is 0");
  if (material.blurSizeIsOne) omitted.push_back("blur-size map: none (blur size 1)");
}

// "final+specular+normal_map+direct+shadows+pcf8+scatter+tonemap".
std::string finalVariantName(const FinalPass::Config& config) {
  std::string name = "final";
  if (config.specular) name += "+specular";
  if (config.specular && config.normalMap) name += "+normal_map";
  if (config.directLighting) name += "+direct";
  if (config.directLighting && config.lighting.shadows)
    name += "+shadows+pcf" + std::to_string(config.lighting.pcfTaps);
  if (config.directLighting && config.lighting.forwardScatter) name += "+scatter";
  if (config.output == FinalPass::Output::ToneMappedSrgb) name += "+tonemap";
  return name;
}

// The frame's final pass: the character drawn into the host's target, reading the last texture the
// texture-space chain wrote (this frame or a reused one), or lighting each pixel itself without blur.
class FinalFramePass final : public TypedFramePass<FinalPass::Config> {
 public:
  PlannedPass slot() const override { return PlannedPass::Final; }

 protected:
  Status declare(const FrameFacts& frame, const CharacterFacts& facts, CharacterPlan& plan, PassSetup& setup,
                 FinalPass::Config& config) const override {
    const GpuMaterial& material = facts.character->material;
    config = FinalPass::configFor(material, frame.output);
    config.specular = config.specular && frame.settings.specular;
    listOmittedFeatures(frame, material, config.specular, plan.omittedFeatures);
    config.normalMap = config.normalMap && frame.settings.normalMap;
    config.directLighting = frame.direct;
    if (frame.direct) {
      config.lighting = facts.lighting;
      config.lighting.blurSizeMap = false;
    }
    const bool shadowed = frame.direct && frame.keyLight;
    plan.final = {config.output == FinalPass::Output::ToneMappedSrgb,
                  config.specular,
                  config.specular && config.normalMap,
                  frame.direct,
                  shadowed,
                  frame.direct && frame.scatter,
                  shadowed ? facts.lighting.pcfTaps : 1};
    setup.run(finalVariantName(config),
              {"final.vert", shaderVariant("final.frag", FinalPass::defines(config))});
    return okStatus();
  }
  Status run(PassContext& context, const FinalPass::Config& config) override {
    DERMIS_ASSIGN_OR_RETURN(const FinalPass* pass, passFor(context, config));
    const Character& c = context.character;
    const FrameFacts& frame = context.frame;
    FinalPass::Inputs inputs;
    inputs.mesh = &c.geometry.mesh();
    inputs.material = &c.material;
    inputs.modelToWorld = c.modelToWorld;
    inputs.viewProjection = frame.camera.projection * frame.camera.view;
    inputs.cameraPosition = frame.camera.position;
    inputs.lights = frame.lights;
    if (!config.directLighting) inputs.blurredLight = diffuse(context);
    inputs.shadow = context.products.shadow;
    inputs.scatterStrength = frame.settings.forwardScatter;
    inputs.colorTarget = frame.target.color;
    inputs.depthTarget = frame.target.depth;
    inputs.width = frame.target.width;
    inputs.height = frame.target.height;
    inputs.clearColor = inputs.clearDepth = frame.target.clear && context.firstCharacter;
    inputs.clearColorValue = frame.target.clearColor;
    pass->record(context.list, inputs);
    return okStatus();
  }

 private:
  // The last texture the texture-space chain writes: blurred, else dilated, else the light.
  static rhi::TextureHandle diffuse(const PassContext& context) {
    if (context.facts.keepsBlurred) return context.character.texture(".blurred");
    if (context.facts.keepsDilated) return context.character.texture(".dilated");
    return context.character.texture(".light");
  }
  Result<const FinalPass*> passFor(PassContext& context, const FinalPass::Config& config) {
    const uint32_t key = FinalPass::key(config);
    if (auto it = passes_.find(key); it != passes_.end()) return &it->second;
    DERMIS_ASSIGN_OR_RETURN(FinalPass pass, FinalPass::create(context.device, context.shaders, config));
    return &passes_.emplace(key, std::move(pass)).first->second;
  }

  std::map<uint32_t, FinalPass> passes_;  // per pipeline key, created the first time a frame asks for it
};

}  // namespace

Result<std::unique_ptr<FramePass>> makeFinalFramePass(const FramePassDeps&) {
  return std::unique_ptr<FramePass>(new FinalFramePass);
}

}  // namespace dermis
