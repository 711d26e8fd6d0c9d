#include "passes/shadow_pass.h"

#include "gpu/gpu_types.h"
#include "graph/frame_graph.h"
#include "passes/character.h"
#include "passes/texture_light_pass.h"

namespace dermis {

namespace {
constexpr uint32_t kParamsBinding = 0;  // ShadowParams in shadow.vert
}

Result<ShadowPass> ShadowPass::create(rhi::Device& device, ShaderCache& shaders, const Options& options) {
  DERMIS_ASSIGN_OR_RETURN(rhi::ShaderHandle vertex, shaders.get("shadow.vert"));
  rhi::GraphicsPipelineDesc desc;
  desc.vertexShader = vertex;  // no fragment shader: depth only
  describeVertexLayout(desc.vertexBuffers, desc.vertexAttributes);
  desc.raster.cull = rhi::CullMode::None;  // see the header
  desc.raster.depthBiasSlope = options.depthBiasSlope;
  desc.raster.depthBiasConstant = options.depthBiasConstant;
  desc.depth = {true, true, rhi::CompareOp::Less};
  desc.depthFormat = kDepthFormat;
  desc.bindings = {{kParamsBinding, rhi::BindingType::UniformBuffer, rhi::StageFlags::Vertex}};
  desc.debugName = "dermis.shadow";
  ShadowPass pass;
  pass.options_ = options;
  DERMIS_ASSIGN_OR_RETURN(pass.pipeline_, rhi::own(device, device.createGraphicsPipeline(desc)));
  return pass;
}

Status ShadowPass::checkMapSize(uint32_t size, uint32_t maxTextureSize, const std::string& name) {
  if (size == 0 || size > maxTextureSize)
    return makeError(ErrorCode::InvalidArgument, MessageId::RendererShadow,
                     "shadow map '" + name + "': size " + std::to_string(size) + " is outside 1.." +
                         std::to_string(maxTextureSize));
  return okStatus();
}

Result<rhi::OwnedTexture> ShadowPass::createShadowMap(rhi::Device& device, uint32_t size,
                                                      const std::string& name) {
  DERMIS_TRY(checkMapSize(size, device.info().maxTextureSize, name));
  return rhi::own(device, device.createTexture({size, size, 1, kDepthFormat, kMapUsage, name}));
}

void ShadowPass::record(rhi::CommandList& list, const Inputs& inputs) const {
  gpu::ShadowUniforms uniforms{};
  uniforms.modelViewProjection = inputs.lightViewProjection * inputs.modelToWorld;

  rhi::ScopedDebugLabel label(list, "dermis.shadow");
  list.transition(inputs.mesh->vertices.get(), rhi::ResourceState::VertexBuffer);
  list.transition(inputs.mesh->indices.get(), rhi::ResourceState::IndexBuffer);
  list.transition(inputs.target, rhi::ResourceState::DepthWrite);
  rhi::RenderPassDesc pass;
  pass.depth = {inputs.target, rhi::LoadOp::Clear, rhi::StoreOp::Store, 1.0f};
  pass.debugName = "dermis.shadow";
  list.beginRenderPass(pass);
  list.setViewport({0, 0, float(inputs.size), float(inputs.size), 0, 1});
  list.bindPipeline(pipeline_.get());
  list.bindVertexBuffer(0, inputs.mesh->vertices.get());
  list.bindIndexBuffer(inputs.mesh->indices.get(), rhi::IndexType::UInt32);
  list.pushUniforms(kParamsBinding, uniforms);
  list.drawIndexed(inputs.mesh->indexCount);
  list.endRenderPass();
  list.transition(inputs.target, rhi::ResourceState::ShaderRead);
}

namespace {

// The key light's shadow map, shared by every character: each renders its shadow into it (fitted to its
// bounds) and its texture-space lighting reads it before the next character's shadow overwrites it.
class ShadowFramePass final : public TypedFramePass<std::monostate> {
 public:
  explicit ShadowFramePass(ShadowPass pass) : pass_(std::move(pass)) {}
  PlannedPass slot() const override { return PlannedPass::Shadow; }

  Status declareShared(const FrameFacts& frame, std::vector<ResourceDecl>& shared) const override {
    if (!frame.keyLight) return okStatus();
    const uint32_t size = frame.settings.shadowMapSize;
    DERMIS_TRY(ShadowPass::checkMapSize(size, frame.maxTextureSize, ShadowPass::kMapName));
    shared.push_back(
        textureResource(ShadowPass::kMapName, ShadowPass::kDepthFormat, ShadowPass::kMapUsage, size, size));
    return okStatus();
  }

 protected:
  Status declare(const FrameFacts& frame, const CharacterFacts& facts, CharacterPlan&, PassSetup& setup,
                 std::monostate&) const override {
    if (!frame.keyLight)
      setup.omit(frame.noShadowReason);
    else if (facts.reusesLightTexture)
      setup.omit(frame.reuseReason);
    else
      setup.run("shadow.vert", {"shadow.vert"});
    return okStatus();
  }
  Status run(PassContext& context, const std::monostate&) override {
    const RenderSettings& settings = context.frame.settings;
    const BoundingSphere& bounds = *context.facts.bounds;
    DERMIS_ASSIGN_OR_RETURN(ShadowProjection projection,
                            fitShadowProjection(*context.frame.keyLight, bounds.center, bounds.radius));
    TextureLightPass::Shadow& shadow = context.products.shadow;
    shadow.map = context.shared.texture(ShadowPass::kMapName);
    shadow.projection = projection;
    shadow.size = settings.shadowMapSize;
    shadow.pcfTaps = settings.shadowPcfTaps;
    if (settings.shadowPcfTaps > 1) shadow.normalOffsetTexels = shadow.pcfRadiusTexels + 1.5f;
    shadow.faceShadowFactor = settings.faceShadowFactor;
    const Character& c = context.character;
    pass_.record(context.list,
                 {&c.geometry.mesh(), c.modelToWorld, projection.viewProjection(), shadow.map, shadow.size});
    return okStatus();
  }

 private:
  ShadowPass pass_;
};

}  // namespace

Result<std::unique_ptr<FramePass>> makeShadowFramePass(const FramePassDeps& deps) {
  DERMIS_ASSIGN_OR_RETURN(ShadowPass pass, ShadowPass::create(deps.device, deps.shaders));
  return std::unique_ptr<FramePass>(new ShadowFramePass(std::move(pass)));
}

}  // namespace dermis
