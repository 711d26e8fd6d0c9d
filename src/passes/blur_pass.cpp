#include "passes/blur_pass.h"

#include <map>

#include <algorithm>
#include <string>

#include "model/poisson_disc.h"
#include "passes/blur_frame_pass.h"
#include "passes/compute_pass.h"

namespace dermis {
namespace {

enum Binding : uint32_t { kParams = 0, kSource = 1, kTarget = 2, kStretch = 3 };
constexpr uint32_t kTile = gpu::kTileSize;
static_assert(sizeof(gpu::BlurUniforms::taps) / sizeof(glm::vec4) == kMaxPoissonTaps);

Result<rhi::OwnedPipeline> createFragmentPipeline(rhi::Device& device, ShaderCache& shaders) {
  DERMIS_ASSIGN_OR_RETURN(rhi::ShaderHandle vertex, shaders.get("fullscreen.vert"));
  DERMIS_ASSIGN_OR_RETURN(rhi::ShaderHandle fragment, shaders.get("blur.frag"));
  rhi::GraphicsPipelineDesc desc;
  desc.vertexShader = vertex;
  desc.fragmentShader = fragment;
  desc.colorFormats = {rhi::Format::RGBA16F};
  desc.bindings = {{kParams, rhi::BindingType::UniformBuffer, rhi::StageFlags::Fragment},
                   {kSource, rhi::BindingType::SampledTexture, rhi::StageFlags::Fragment},
                   {kStretch, rhi::BindingType::SampledTexture, rhi::StageFlags::Fragment}};
  desc.debugName = "dermis.blur.frag";
  return rhi::own(device, device.createGraphicsPipeline(desc));
}

}  // namespace

Result<BlurPass> BlurPass::create(rhi::Device& device, ShaderCache& shaders, const Options& options) {
  if (!isPoissonTapCount(options.taps))
    return makeError(
        ErrorCode::InvalidArgument, MessageId::RendererSettings,
        "blur: " + std::to_string(options.taps) + " taps; the Poisson-disc tables have 8, 16, 32 or 64");
  BlurPass pass;
  pass.options_ = options;
  const std::span<const PoissonTap> taps = poissonDisc(options.taps);
  for (size_t i = 0; i < taps.size(); ++i)
    pass.table_.taps[i] = glm::vec4(taps[i].offset, taps[i].weight, 0.0f);
  pass.table_.options = glm::ivec4(0, 0, int(taps.size()), options.rotate ? 1 : 0);

  if (options.variant == Variant::Compute) {
    using rhi::BindingType;
    DERMIS_ASSIGN_OR_RETURN(pass.pipeline_, createComputePipeline(device, shaders, "blur.comp",
                                                                  {{kParams, BindingType::UniformBuffer},
                                                                   {kSource, BindingType::SampledTexture},
                                                                   {kTarget, BindingType::StorageTexture},
                                                                   {kStretch, BindingType::SampledTexture}}));
  } else {
    DERMIS_ASSIGN_OR_RETURN(pass.pipeline_, createFragmentPipeline(device, shaders));
  }
  // The kernel reads with textureGather and texelFetch only, so the filter never applies; clamp-to-edge does.
  rhi::SamplerDesc sampler;
  sampler.minFilter = sampler.magFilter = sampler.mipFilter = rhi::Filter::Nearest;
  sampler.addressU = sampler.addressV = rhi::AddressMode::ClampToEdge;
  sampler.debugName = "dermis.blur";
  DERMIS_ASSIGN_OR_RETURN(pass.sampler_, rhi::own(device, device.createSampler(sampler)));
  return pass;
}

void BlurPass::record(rhi::CommandList& list, const Inputs& inputs) const {
  gpu::BlurUniforms uniforms = table_;
  glm::vec3 radius;
  for (int c = 0; c < 3; ++c) radius[c] = std::max(inputs.radiusMm[c], 0.0f);  // NaN included
  uniforms.radius = glm::vec4(radius, std::max({radius.x, radius.y, radius.z}));
  uniforms.options.x = int(inputs.width);
  uniforms.options.y = int(inputs.height);

  rhi::ScopedDebugLabel label(list, "dermis.blur");
  list.transition(inputs.source, rhi::ResourceState::ShaderRead);
  list.transition(inputs.stretch, rhi::ResourceState::ShaderRead);
  if (options_.variant == Variant::Compute)
    recordCompute(list, inputs, uniforms);
  else
    recordFragment(list, inputs, uniforms);
  list.transition(inputs.target, rhi::ResourceState::ShaderRead);
}

void BlurPass::recordCompute(rhi::CommandList& list, const Inputs& inputs,
                             const gpu::BlurUniforms& uniforms) const {
  list.transition(inputs.target, rhi::ResourceState::ShaderWrite);
  list.bindPipeline(pipeline_.get());
  list.pushUniforms(kParams, uniforms);
  list.bindTexture(kSource, inputs.source, sampler_.get());
  list.bindTexture(kStretch, inputs.stretch, sampler_.get());
  list.bindStorageTexture(kTarget, inputs.target);
  list.dispatch((inputs.width + kTile - 1) / kTile, (inputs.height + kTile - 1) / kTile);
}

void BlurPass::recordFragment(rhi::CommandList& list, const Inputs& inputs,
                              const gpu::BlurUniforms& uniforms) const {
  list.transition(inputs.target, rhi::ResourceState::RenderTarget);
  rhi::RenderPassDesc pass;
  // Every texel is written, so the old contents need not be loaded.
  pass.colors.push_back({inputs.target, 0, rhi::LoadOp::DontCare, rhi::StoreOp::Store, {0, 0, 0, 0}});
  pass.debugName = "dermis.blur";
  list.beginRenderPass(pass);
  list.setViewport({0, 0, float(inputs.width), float(inputs.height), 0, 1});
  list.bindPipeline(pipeline_.get());
  list.pushUniforms(kParams, uniforms);
  list.bindTexture(kSource, inputs.source, sampler_.get());
  list.bindTexture(kStretch, inputs.stretch, sampler_.get());
  list.draw(3);
  list.endRenderPass();
}

namespace {

// The frame's Poisson-disc blur (BlurKernel::PoissonDisc), compute or fragment as
// RenderSettings::blurImplementation says.
class PoissonDiscFramePass final : public TypedFramePass<BlurPass::Options> {
 public:
  PlannedPass slot() const override { return PlannedPass::Blur; }
  std::optional<std::string> declines(const FrameFacts& frame) const override {
    return otherBlurKernel(frame, BlurKernel::PoissonDisc);
  }

 protected:
  Status declare(const FrameFacts& frame, const CharacterFacts& facts, CharacterPlan& plan, PassSetup& setup,
                 BlurPass::Options& options) const override {
    plan.blurFragment = frame.poissonFragment;
    plan.blurTaps = frame.blurs ? frame.settings.blurTaps : 0;
    if (blurLeftOut(frame, facts, setup)) return okStatus();
    options.variant = frame.poissonFragment ? BlurPass::Variant::Fragment : BlurPass::Variant::Compute;
    options.taps = frame.settings.blurTaps;
    const std::string taps = std::to_string(options.taps) + "taps";
    if (frame.poissonFragment)
      setup.run("blur.poisson-disc.fragment." + taps, {"blur.frag", "fullscreen.vert"});
    else
      setup.run("blur.poisson-disc.compute." + taps, {"blur.comp"});
    return okStatus();
  }
  Status run(PassContext& context, const BlurPass::Options& options) override {
    const uint32_t key = uint32_t(options.variant) << 16 | options.taps;
    auto it = passes_.find(key);
    if (it == passes_.end()) {
      DERMIS_ASSIGN_OR_RETURN(BlurPass pass, BlurPass::create(context.device, context.shaders, options));
      it = passes_.emplace(key, std::move(pass)).first;
    }
    const BlurTextures textures = blurTextures(context);
    BlurPass::Inputs inputs;
    inputs.source = textures.source;
    inputs.target = textures.target;
    inputs.stretch = textures.stretch;
    inputs.width = context.facts.lightWidth;
    inputs.height = context.facts.lightHeight;
    inputs.radiusMm = context.frame.poissonRadiiMm;
    it->second.record(context.list, inputs);
    return okStatus();
  }

 private:
  std::map<uint32_t, BlurPass> passes_;  // per variant and tap count, created on first use
};

}  // namespace

Result<std::unique_ptr<FramePass>> makePoissonDiscFramePass(const FramePassDeps&) {
  return std::unique_ptr<FramePass>(new PoissonDiscFramePass);
}

}  // namespace dermis
