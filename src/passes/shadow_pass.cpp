#include "passes/shadow_pass.h"

#include "core/gpu_types.h"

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

Result<rhi::OwnedTexture> ShadowPass::createShadowMap(rhi::Device& device, uint32_t size,
                                                      const std::string& name) {
  const uint32_t maxSize = device.info().maxTextureSize;
  if (size == 0 || size > maxSize)
    return makeError(ErrorCode::InvalidArgument, MessageId::RendererShadow,
                     "shadow map '" + name + "': size " + std::to_string(size) + " is outside 1.." +
                         std::to_string(maxSize));
  // CopySrc so tools and tests can read the map back.
  rhi::TextureDesc desc{
      size,
      size,
      1,
      kDepthFormat,
      rhi::TextureUsage::DepthTarget | rhi::TextureUsage::Sampled | rhi::TextureUsage::CopySrc,
      name};
  return rhi::own(device, device.createTexture(desc));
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

}  // namespace dermis
