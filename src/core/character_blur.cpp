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

}  // namespace

Result<BlurStep> BlurStep::create(rhi::Device& device, ShaderCache& shaders) {
  BlurStep step;
  DERMIS_ASSIGN_OR_RETURN(step.stretch_, StretchPass::create(device, shaders));
  return step;
}

Result<BlurFrame> planBlur(const Character& c, const RenderSettings& settings, uint32_t lightWidth,
                           bool resized) {
  DERMIS_TRY(checkBlurSettings(settings));
  BlurFrame frame;
  // finestMmPerTexelModel is at the largest light texture; a texel of a halved texture spans twice the skin.
  const double finest = c.finestMmPerTexelModel * smallestAxisScale(c.modelToWorld) *
                        (lightWidth ? double(c.maxLightWidth) / lightWidth : 1.0);
  // A mesh without uv area covers no texel, so any positive value does.
  frame.finestMmPerTexel = finest > 0.0 && std::isfinite(finest) ? finest : 1.0;
  DERMIS_ASSIGN_OR_RETURN(double reach, kernelReachMm(settings, frame.finestMmPerTexel));
  frame.bandTexels = blurBandTexels(reach, frame.finestMmPerTexel);
  if (settings.blurKernel != BlurKernel::PoissonDisc) {
    DERMIS_ASSIGN_OR_RETURN(frame.separable,
                            separableKernel(settings.profile, settings.blurKernel, frame.finestMmPerTexel));
  }
  const uint32_t band = settings.dilation ? frame.bandTexels : 0;
  frame.stretchNeeded = resized || !c.stretchRaw || c.stretchStale || c.stretchBand != band;
  return frame;
}

Status BlurStep::prepare(rhi::Device& device, ShaderCache& shaders, const RenderSettings& settings) {
  if (settings.blurKernel != BlurKernel::PoissonDisc && !gaussian_) {
    DERMIS_ASSIGN_OR_RETURN(gaussian_, GaussianBlurPass::create(device, shaders));
  }
  return okStatus();
}

void BlurStep::recordStretch(rhi::CommandList& list, const DilationPass& dilation, const Character& c,
                             const BlurFrame& frame, bool dilate) const {
  stretch_.record(list, {&c.geometry.mesh(), c.modelToWorld, c.millimetresPerUnit, c.stretchRaw.get(),
                         c.lightWidth, c.lightHeight});
  // The light's dilation this frame left each texel's nearest chart texel in the seed buffers, and the
  // stretch map covers the same texels: resolving with those seeds is the whole dilation.
  if (dilate)
    dilation.recordResolve(list, {c.stretchRaw.get(), c.stretch.get(), c.seeds.ping.get(), c.seeds.pong.get(),
                                  c.lightWidth, c.lightHeight, frame.bandTexels});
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
