#include "core/character_blur.h"

#include <algorithm>
#include <cmath>

namespace dermis {
namespace {

// The smallest scale modelToWorld applies along a model axis (column lengths of its linear part): what the
// finest texel shrinks to at most, for an unsheared transform.
double smallestAxisScale(const glm::mat4& m) {
  return std::min(
      {glm::length(glm::dvec3(m[0])), glm::length(glm::dvec3(m[1])), glm::length(glm::dvec3(m[2]))});
}

Result<rhi::OwnedTexture> stretchTexture(rhi::Device& device, const Character& c, rhi::TextureUsage usage,
                                         const char* suffix) {
  return rhi::own(device, device.createTexture({c.lightWidth, c.lightHeight, 1, StretchPass::kFormat,
                                                usage | rhi::TextureUsage::Sampled, c.name + suffix}));
}

}  // namespace

Result<BlurStep> BlurStep::create(rhi::Device& device, ShaderCache& shaders) {
  BlurStep step;
  DERMIS_ASSIGN_OR_RETURN(step.stretch_, StretchPass::create(device, shaders));
  return step;
}

Result<BlurFrame> BlurStep::prepare(rhi::Device& device, ShaderCache& shaders, Character& c,
                                    const RenderSettings& settings) {
  DERMIS_TRY(checkBlurSettings(settings));
  BlurFrame frame;
  const double finest = c.finestMmPerTexelModel * smallestAxisScale(c.modelToWorld);
  // A mesh without uv area covers no texel, so any positive value does.
  frame.finestMmPerTexel = finest > 0.0 && std::isfinite(finest) ? finest : 1.0;
  DERMIS_ASSIGN_OR_RETURN(double reach, kernelReachMm(settings, frame.finestMmPerTexel));
  frame.bandTexels = blurBandTexels(reach, frame.finestMmPerTexel);
  if (settings.blurKernel != BlurKernel::PoissonDisc) {
    DERMIS_ASSIGN_OR_RETURN(frame.separable,
                            separableKernel(settings.profile, settings.blurKernel, frame.finestMmPerTexel));
    if (!gaussian_) {
      DERMIS_ASSIGN_OR_RETURN(gaussian_, GaussianBlurPass::create(device, shaders));
    }
    if (!c.gaussianScratch.sum) {
      DERMIS_ASSIGN_OR_RETURN(c.gaussianScratch,
                              GaussianBlurPass::createScratch(device, c.lightWidth, c.lightHeight, c.name));
    }
  }
  if (!c.stretchRaw) {
    DERMIS_ASSIGN_OR_RETURN(c.stretchRaw,
                            stretchTexture(device, c, rhi::TextureUsage::RenderTarget, ".stretch_raw"));
    DERMIS_ASSIGN_OR_RETURN(c.stretch, stretchTexture(device, c, rhi::TextureUsage::Storage, ".stretch"));
  }
  const uint32_t band = settings.dilation ? frame.bandTexels : 0;
  frame.stretchNeeded = c.stretchStale || c.stretchBand != band;
  return frame;
}

void BlurStep::recordStretch(rhi::CommandList& list, const DilationPass& dilation, Character& c,
                             const BlurFrame& frame, bool dilate) const {
  stretch_.record(list, {&c.geometry.mesh(), c.modelToWorld, c.millimetresPerUnit, c.stretchRaw.get(),
                         c.lightWidth, c.lightHeight});
  // The light's dilation this frame left each texel's nearest chart texel in the seed buffers, and the
  // stretch map covers the same texels: resolving with those seeds is the whole dilation.
  if (dilate)
    dilation.recordResolve(list, {c.stretchRaw.get(), c.stretch.get(), c.seeds.ping.get(), c.seeds.pong.get(),
                                  c.lightWidth, c.lightHeight, frame.bandTexels});
  c.stretchStale = false;
  c.stretchBand = dilate ? frame.bandTexels : 0;
}

Status BlurStep::record(rhi::CommandList& list, rhi::Device& device, ShaderCache& shaders, Character& c,
                        const RenderSettings& settings, const BlurFrame& frame, rhi::TextureHandle source,
                        bool dilate) {
  const rhi::TextureHandle stretchMap = dilate ? c.stretch.get() : c.stretchRaw.get();
  if (settings.blurKernel == BlurKernel::PoissonDisc) {
    const bool fragment = settings.blurImplementation == RenderSettings::BlurImplementation::Fragment;
    BlurPass::Options options;
    options.variant = fragment ? BlurPass::Variant::Fragment : BlurPass::Variant::Compute;
    options.taps = settings.blurTaps;
    const uint32_t key = uint32_t(options.variant) << 16 | options.taps;
    auto it = poisson_.find(key);
    if (it == poisson_.end()) {
      DERMIS_ASSIGN_OR_RETURN(BlurPass pass, BlurPass::create(device, shaders, options));
      it = poisson_.emplace(key, std::move(pass)).first;
    }
    const BlurPass* blur = &it->second;
    BlurPass::Inputs inputs;
    inputs.source = source;
    inputs.target = c.blurred.get();
    inputs.width = c.lightWidth;
    inputs.height = c.lightHeight;
    inputs.stretch = stretchMap;
    inputs.radiusMm = poissonDiscRadiiMm(settings.profile, settings.blurTaps);
    blur->record(list, inputs);
    return okStatus();
  }
  GaussianBlurPass::Inputs inputs;
  inputs.source = source;
  inputs.stretch = stretchMap;
  inputs.target = c.blurred.get();
  inputs.scratch = &c.gaussianScratch;
  inputs.width = c.lightWidth;
  inputs.height = c.lightHeight;
  inputs.taps = settings.gaussianTaps;
  inputs.kernel = &*frame.separable;
  gaussian_->record(list, inputs);
  return okStatus();
}

}  // namespace dermis
