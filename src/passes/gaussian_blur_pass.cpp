#include "passes/gaussian_blur_pass.h"

#include "core/gpu_types.h"
#include "passes/compute_pass.h"

namespace dermis {
namespace {

enum Binding : uint32_t { kParams = 0, kSource = 1, kStretch = 2, kSum = 3, kOutput = 4 };
constexpr uint32_t kTile = 8;  // local_size_x and _y of gaussian_blur.comp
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
    return rhi::own(device, device.createTexture({width, height, 1, kScratchFormat,
                                                  rhi::TextureUsage::Storage | rhi::TextureUsage::Sampled,
                                                  name + suffix}));
  };
  Scratch scratch;
  DERMIS_ASSIGN_OR_RETURN(scratch.horizontal, make(".gaussian_horizontal"));
  DERMIS_ASSIGN_OR_RETURN(scratch.step, make(".gaussian_step"));
  DERMIS_ASSIGN_OR_RETURN(scratch.sum, make(".gaussian_sum"));
  return scratch;
}

void GaussianBlurPass::record(rhi::CommandList& list, const Inputs& in) const {
  const Scratch& s = *in.scratch;
  const SeparableKernel& kernel = *in.kernel;
  rhi::ScopedDebugLabel label(list, "dermis.gaussian_blur");
  list.transition(in.source, rhi::ResourceState::ShaderRead);
  list.transition(in.stretch, rhi::ResourceState::ShaderRead);
  auto dispatch = [&](const rhi::OwnedPipeline& pipeline, rhi::TextureHandle source,
                      rhi::TextureHandle output, const gpu::GaussianBlurUniforms& uniforms) {
    list.transition(source, rhi::ResourceState::ShaderRead);
    list.transition(s.sum.get(), rhi::ResourceState::ShaderWrite);
    list.transition(output, rhi::ResourceState::ShaderWrite);
    list.bindPipeline(pipeline.get());
    list.pushUniforms(kParams, uniforms);
    list.bindTexture(kSource, source, sampler_.get());
    list.bindTexture(kStretch, in.stretch, sampler_.get());
    list.bindStorageTexture(kSum, s.sum.get());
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
    dispatch(pass_, k == 0 ? in.source : s.step.get(), s.horizontal.get(), uniforms);
    uniforms.size.w = 1;
    uniforms.mode.x = kAdd;
    if (last)
      dispatch(last_, s.horizontal.get(), in.target, uniforms);
    else
      dispatch(pass_, s.horizontal.get(), s.step.get(), uniforms);
  }
  list.transition(s.horizontal.get(), rhi::ResourceState::ShaderRead);
  list.transition(s.step.get(), rhi::ResourceState::ShaderRead);
  list.transition(s.sum.get(), rhi::ResourceState::ShaderRead);
  list.transition(in.target, rhi::ResourceState::ShaderRead);
}

}  // namespace dermis
