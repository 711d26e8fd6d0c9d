#include "passes/dilation_pass.h"

#include <algorithm>
#include <bit>

#include "gpu/gpu_types.h"
#include "graph/frame_graph.h"
#include "passes/character.h"
#include "passes/compute_pass.h"
#include "passes/texture_light_pass.h"

namespace dermis {
namespace {

enum Binding : uint32_t { kParams = 0, kFirst = 1, kSecond = 2, kThird = 3 };
constexpr uint32_t kTile = gpu::kTileSize;
// Seeds are x | y << 16 with 0xFFFFFFFF for none (dilate_seed.comp), so a side must stay below 0xFFFF.
constexpr uint32_t kMaxSide = 0xFFFF;

void dispatchTexels(rhi::CommandList& list, uint32_t width, uint32_t height) {
  list.dispatch((width + kTile - 1) / kTile, (height + kTile - 1) / kTile);
}

}  // namespace

Result<DilationPass> DilationPass::create(rhi::Device& device, ShaderCache& shaders) {
  using rhi::BindingType;
  DilationPass pass;
  DERMIS_ASSIGN_OR_RETURN(pass.seed_, createComputePipeline(device, shaders, "dilate_seed.comp",
                                                            {{kParams, BindingType::UniformBuffer},
                                                             {kFirst, BindingType::SampledTexture},
                                                             {kSecond, BindingType::StorageBuffer}}));
  DERMIS_ASSIGN_OR_RETURN(pass.jump_, createComputePipeline(device, shaders, "dilate_jump.comp",
                                                            {{kParams, BindingType::UniformBuffer},
                                                             {kFirst, BindingType::StorageBuffer},
                                                             {kSecond, BindingType::StorageBuffer}}));
  DERMIS_ASSIGN_OR_RETURN(pass.resolve_, createComputePipeline(device, shaders, "dilate_resolve.comp",
                                                               {{kParams, BindingType::UniformBuffer},
                                                                {kFirst, BindingType::SampledTexture},
                                                                {kSecond, BindingType::StorageBuffer},
                                                                {kThird, BindingType::StorageTexture}}));
  rhi::SamplerDesc sampler;  // texelFetch only; filtering and addressing never apply
  sampler.minFilter = sampler.magFilter = sampler.mipFilter = rhi::Filter::Nearest;
  sampler.debugName = "dermis.dilation";
  DERMIS_ASSIGN_OR_RETURN(pass.sampler_, rhi::own(device, device.createSampler(sampler)));
  return pass;
}

Status DilationPass::checkSeedSize(uint32_t width, uint32_t height, const std::string& name) {
  if (width >= kMaxSide || height >= kMaxSide)
    return makeError(ErrorCode::InvalidArgument, MessageId::RendererSettings,
                     "dilation '" + name + "': " + std::to_string(width) + "x" + std::to_string(height) +
                         " texels; seeds address at most 65534 a side");
  return okStatus();
}

Result<DilationPass::SeedBuffers> DilationPass::createSeedBuffers(rhi::Device& device, uint32_t width,
                                                                  uint32_t height, const std::string& name) {
  DERMIS_TRY(checkSeedSize(width, height, name));
  const uint64_t bytes = seedBytes(width, height);
  SeedBuffers buffers;
  DERMIS_ASSIGN_OR_RETURN(
      buffers.ping,
      rhi::own(device, device.createBuffer({bytes, rhi::BufferUsage::Storage, name + ".seeds.ping"})));
  DERMIS_ASSIGN_OR_RETURN(
      buffers.pong,
      rhi::own(device, device.createBuffer({bytes, rhi::BufferUsage::Storage, name + ".seeds.pong"})));
  return buffers;
}

uint32_t DilationPass::firstStep(uint32_t bandTexels, uint32_t width, uint32_t height) {
  // A band wider than the texture reaches no farther than one as wide as the texture.
  const uint32_t band = std::min(bandTexels, std::max(width, height));
  return band == 0 ? 0 : std::bit_ceil(band);
}

uint32_t DilationPass::fillRadius(uint32_t bandTexels, uint32_t width, uint32_t height) {
  // No texel is farther than width + height from a chart texel.
  return bandTexels == 0 ? 0 : std::min(bandTexels, width + height) + 1;
}

void DilationPass::record(rhi::CommandList& list, const Inputs& inputs) const {
  rhi::ScopedDebugLabel label(list, "dermis.dilation");
  gpu::DilationUniforms uniforms{{inputs.width, inputs.height, 0, 0}};
  list.transition(inputs.source, rhi::ResourceState::ShaderRead);

  list.transition(inputs.seedsPing, rhi::ResourceState::ShaderWrite);
  list.bindPipeline(seed_.get());
  list.pushUniforms(kParams, uniforms);
  list.bindTexture(kFirst, inputs.source, sampler_.get());
  list.bindStorageBuffer(kSecond, inputs.seedsPing);
  dispatchTexels(list, inputs.width, inputs.height);
  list.transition(inputs.seedsPing, rhi::ResourceState::ShaderRead);

  rhi::BufferHandle current = inputs.seedsPing, next = inputs.seedsPong;
  list.transition(next, rhi::ResourceState::ShaderRead);  // so both buffers end in ShaderRead, rounds or none
  for (uint32_t step = firstStep(inputs.bandTexels, inputs.width, inputs.height); step > 0; step /= 2) {
    uniforms.sizeAndStep.z = step;
    list.transition(next, rhi::ResourceState::ShaderWrite);
    list.bindPipeline(jump_.get());
    list.pushUniforms(kParams, uniforms);
    list.bindStorageBuffer(kFirst, current);
    list.bindStorageBuffer(kSecond, next);
    dispatchTexels(list, inputs.width, inputs.height);
    list.transition(next, rhi::ResourceState::ShaderRead);
    std::swap(current, next);
  }

  recordResolveFrom(list, inputs, current);
}

void DilationPass::recordResolve(rhi::CommandList& list, const Inputs& inputs) const {
  rhi::ScopedDebugLabel label(list, "dermis.dilation.resolve");
  // record() ends its rounds in ping after an even number of rounds, in pong after an odd one.
  uint32_t rounds = 0;
  for (uint32_t step = firstStep(inputs.bandTexels, inputs.width, inputs.height); step > 0; step /= 2)
    ++rounds;
  list.transition(inputs.source, rhi::ResourceState::ShaderRead);
  recordResolveFrom(list, inputs, rounds % 2 == 0 ? inputs.seedsPing : inputs.seedsPong);
}

void DilationPass::recordResolveFrom(rhi::CommandList& list, const Inputs& inputs,
                                     rhi::BufferHandle seeds) const {
  gpu::DilationUniforms uniforms{
      {inputs.width, inputs.height, fillRadius(inputs.bandTexels, inputs.width, inputs.height), 0}};
  list.transition(seeds, rhi::ResourceState::ShaderRead);
  list.transition(inputs.target, rhi::ResourceState::ShaderWrite);
  list.bindPipeline(resolve_.get());
  list.pushUniforms(kParams, uniforms);
  list.bindTexture(kFirst, inputs.source, sampler_.get());
  list.bindStorageBuffer(kSecond, seeds);
  list.bindStorageTexture(kThird, inputs.target);
  dispatchTexels(list, inputs.width, inputs.height);
  list.transition(inputs.target, rhi::ResourceState::ShaderRead);
}

namespace {

// The frame's dilation of the raster light texture past its charts, by the band the blur needs (2 texels
// without blur); its seeds stay for the stretch map's resolve. The compute light needs none.
class DilationFramePass final : public TypedFramePass<std::monostate> {
 public:
  explicit DilationFramePass(const DilationPass& pass) : pass_(pass) {}
  PlannedPass slot() const override { return PlannedPass::Dilation; }

 protected:
  Status declare(const FrameFacts& frame, const CharacterFacts& facts, CharacterPlan&, PassSetup& setup,
                 std::monostate&) const override {
    if (frame.direct) {
      setup.omit(frame.directReason);
      return okStatus();
    }
    if (!frame.settings.dilation) {
      setup.omit("dilation off (RenderSettings::dilation)");
      return okStatus();
    }
    if (facts.dilatesInPlace) {
      setup.omit("the compute light texture is dilated already: its gutter is lit " +
                 std::to_string(facts.dilationBandTexels) + " texels past the charts");
      return okStatus();
    }
    const std::string& name = facts.character->name;
    const uint32_t w = facts.lightWidth, h = facts.lightHeight;
    DERMIS_TRY(DilationPass::checkSeedSize(w, h, name));
    setup.resources = {
        textureResource(name + ".dilated", TextureLightPass::kLightFormat,
                        rhi::TextureUsage::Storage | rhi::TextureUsage::Sampled | rhi::TextureUsage::CopySrc,
                        w, h),
        bufferResource(name + ".seeds.ping", rhi::BufferUsage::Storage, DilationPass::seedBytes(w, h)),
        bufferResource(name + ".seeds.pong", rhi::BufferUsage::Storage, DilationPass::seedBytes(w, h))};
    if (!facts.relights)
      setup.omit(frame.reuseReason);
    else
      setup.run("dilate_seed/jump/resolve.comp",
                {"dilate_seed.comp", "dilate_jump.comp", "dilate_resolve.comp"});
    return okStatus();
  }
  Status run(PassContext& context, const std::monostate&) override {
    const CharacterFacts& facts = context.facts;
    pass_.record(context.list,
                 {context.character.texture(".light"), context.character.texture(".dilated"),
                  context.character.buffer(".seeds.ping"), context.character.buffer(".seeds.pong"),
                  facts.lightWidth, facts.lightHeight, facts.dilationBandTexels});
    return okStatus();
  }

 private:
  const DilationPass& pass_;
};

}  // namespace

Result<std::unique_ptr<FramePass>> makeDilationFramePass(const FramePassDeps& deps) {
  return std::unique_ptr<FramePass>(new DilationFramePass(deps.dilation));
}

}  // namespace dermis
