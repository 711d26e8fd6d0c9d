#include "passes/gaussian_blur_pass.h"

#include "core/gpu_types.h"
#include "passes/blur_frame_pass.h"
#include "passes/compute_pass.h"

namespace dermis {
namespace {

enum Binding : uint32_t { kParams = 0, kSource = 1, kStretch = 2, kSum = 3, kOutput = 4 };
constexpr uint32_t kTile = gpu::kTileSize;
enum Mode : int { kNone = 0, kInit = 1, kAdd = 2 };

}  // namespace

Result<GaussianBlurPass> GaussianBlurPass::create(rhi::Device& device, ShaderCache& shaders) {
  using rhi::BindingType;
  const std::vector<rhi::BindingSlot> bindings = {{kParams, BindingType::UniformBuffer},
                                                  {kSource, BindingType::SampledTexture},
                                                  {kStretch, BindingType::SampledTexture},
                                                  {kSum, BindingType::StorageTexture},
                                                  {kOutput, BindingType::StorageTexture}};
  GaussianBlurPass pass;
  DERMIS_ASSIGN_OR_RETURN(pass.pass_, createComputePipeline(device, shaders, "gaussian_blur.comp", bindings));
  DERMIS_ASSIGN_OR_RETURN(pass.last_, createComputePipeline(device, shaders, "gaussian_blur.comp", bindings,
                                                            {"DERMIS_GAUSSIAN_LAST 1"}));
  // texelFetch only: the filter never applies.
  rhi::SamplerDesc sampler;
  sampler.minFilter = sampler.magFilter = sampler.mipFilter = rhi::Filter::Nearest;
  sampler.addressU = sampler.addressV = rhi::AddressMode::ClampToEdge;
  sampler.debugName = "dermis.gaussian_blur";
  DERMIS_ASSIGN_OR_RETURN(pass.sampler_, rhi::own(device, device.createSampler(sampler)));
  return pass;
}

Result<GaussianBlurPass::Scratch> GaussianBlurPass::createScratch(rhi::Device& device, uint32_t width,
                                                                  uint32_t height, const std::string& name) {
  auto make = [&](const char* suffix) {
    return rhi::own(device,
                    device.createTexture({width, height, 1, kScratchFormat, kScratchUsage, name + suffix}));
  };
  Scratch scratch;
  DERMIS_ASSIGN_OR_RETURN(scratch.horizontal, make(".gaussian_horizontal"));
  DERMIS_ASSIGN_OR_RETURN(scratch.step, make(".gaussian_step"));
  DERMIS_ASSIGN_OR_RETURN(scratch.sum, make(".gaussian_sum"));
  return scratch;
}

void GaussianBlurPass::record(rhi::CommandList& list, const Inputs& in) const {
  const ScratchTextures& s = in.scratch;
  const SeparableKernel& kernel = *in.kernel;
  rhi::ScopedDebugLabel label(list, "dermis.gaussian_blur");
  list.transition(in.source, rhi::ResourceState::ShaderRead);
  list.transition(in.stretch, rhi::ResourceState::ShaderRead);
  auto dispatch = [&](const rhi::OwnedPipeline& pipeline, rhi::TextureHandle source,
                      rhi::TextureHandle output, const gpu::GaussianBlurUniforms& uniforms) {
    list.transition(source, rhi::ResourceState::ShaderRead);
    list.transition(s.sum, rhi::ResourceState::ShaderWrite);
    list.transition(output, rhi::ResourceState::ShaderWrite);
    list.bindPipeline(pipeline.get());
    list.pushUniforms(kParams, uniforms);
    list.bindTexture(kSource, source, sampler_.get());
    list.bindTexture(kStretch, in.stretch, sampler_.get());
    list.bindStorageTexture(kSum, s.sum);
    list.bindStorageTexture(kOutput, output);
    list.dispatch((in.width + kTile - 1) / kTile, (in.height + kTile - 1) / kTile);
  };
  for (size_t k = 0; k < kernel.steps.size(); ++k) {
    const GaussianStep& step = kernel.steps[k];
    const bool last = k + 1 == kernel.steps.size();
    gpu::GaussianBlurUniforms uniforms{};
    uniforms.sigmaMm = glm::vec4(step.sigmaMm, 0.0f);
    uniforms.weight = glm::vec4(step.weight, 0.0f);
    uniforms.identity = glm::vec4(kernel.identityWeight, 0.0f);
    uniforms.size = glm::ivec4(int(in.width), int(in.height), int(in.taps), 0);
    uniforms.mode = glm::ivec4(k == 0 ? kInit : kNone, 0, 0, 0);
    dispatch(pass_, k == 0 ? in.source : s.step, s.horizontal, uniforms);
    uniforms.size.w = 1;
    uniforms.mode.x = kAdd;
    if (last)
      dispatch(last_, s.horizontal, in.target, uniforms);
    else
      dispatch(pass_, s.horizontal, s.step, uniforms);
  }
  list.transition(s.horizontal, rhi::ResourceState::ShaderRead);
  list.transition(s.step, rhi::ResourceState::ShaderRead);
  list.transition(s.sum, rhi::ResourceState::ShaderRead);
  list.transition(in.target, rhi::ResourceState::ShaderRead);
}

namespace {

// The frame's separable blur, one entry per separable kernel (BlurKernel::SeparableSumOfGaussians,
// SeparableGaussian): the kernel's steps come from the frame's facts, cached per profile.
class SeparableBlurFramePass final : public TypedFramePass<std::monostate> {
 public:
  explicit SeparableBlurFramePass(BlurKernel kernel) : kernel_(kernel) {}
  PlannedPass slot() const override { return PlannedPass::Blur; }
  std::optional<std::string> declines(const FrameFacts& frame) const override {
    return otherBlurKernel(frame, kernel_);
  }

 protected:
  Status declare(const FrameFacts& frame, const CharacterFacts& facts, CharacterPlan& plan, PassSetup& setup,
                 std::monostate&) const override {
    plan.blurTaps = frame.blurs ? frame.settings.gaussianTaps : 0;
    if (frame.blurs) {
      for (const char* suffix : {".gaussian_horizontal", ".gaussian_step", ".gaussian_sum"})
        setup.resources.push_back(
            textureResource(facts.character->name + suffix, GaussianBlurPass::kScratchFormat,
                            GaussianBlurPass::kScratchUsage, facts.lightWidth, facts.lightHeight));
    }
    if (blurLeftOut(frame, facts, setup)) return okStatus();
    setup.run(std::string("blur.") + blurKernelName(kernel_) + "." +
                  std::to_string(frame.settings.gaussianTaps) + "taps",
              {"gaussian_blur.comp", shaderVariant("gaussian_blur.comp", {"DERMIS_GAUSSIAN_LAST 1"})});
    return okStatus();
  }
  Status run(PassContext& context, const std::monostate&) override {
    if (!pass_) {
      DERMIS_ASSIGN_OR_RETURN(pass_, GaussianBlurPass::create(context.device, context.shaders));
    }
    const BlurTextures textures = blurTextures(context);
    GaussianBlurPass::Inputs inputs;
    inputs.source = textures.source;
    inputs.stretch = textures.stretch;
    inputs.target = textures.target;
    inputs.scratch = {context.texture(".gaussian_horizontal"), context.texture(".gaussian_step"),
                      context.texture(".gaussian_sum")};
    inputs.width = context.facts.lightWidth;
    inputs.height = context.facts.lightHeight;
    inputs.taps = context.frame.settings.gaussianTaps;
    inputs.kernel = &*context.facts.blur.separable;
    pass_->record(context.list, inputs);
    return okStatus();
  }

 private:
  BlurKernel kernel_;
  std::optional<GaussianBlurPass> pass_;  // created by the first frame that blurs with this kernel
};

}  // namespace

Result<std::unique_ptr<FramePass>> makeSeparableSumOfGaussiansFramePass(const FramePassDeps&) {
  return std::unique_ptr<FramePass>(new SeparableBlurFramePass(BlurKernel::SeparableSumOfGaussians));
}

Result<std::unique_ptr<FramePass>> makeSeparableGaussianFramePass(const FramePassDeps&) {
  return std::unique_ptr<FramePass>(new SeparableBlurFramePass(BlurKernel::SeparableGaussian));
}

}  // namespace dermis
