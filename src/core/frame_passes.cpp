// The one list of the frame's passes, in recording order. A pass declares itself in its own file (a
// FramePass: setup and execute) and is added here by one entry; alternatives for one slot (the blur kernels)
// are listed together, and the plan takes the first that does not decline the frame.
#include "core/frame_graph.h"
#include "passes/dilation_pass.h"
#include "passes/stretch_pass.h"

namespace dermis {

// The list: one entry per implementation, in recording order. Entry X(Name) is makeNameFramePass, defined in
// the pass's own file.
#define DERMIS_FRAME_PASSES(X) \
  X(Skinning)                  \
  X(Refine)                    \
  X(Shadow)                    \
  X(TextureLight)              \
  X(Dilation)                  \
  X(Stretch)                   \
  X(PoissonDisc)               \
  X(SeparableSumOfGaussians)   \
  X(SeparableGaussian)         \
  X(Final)

#define DERMIS_DECLARE_FRAME_PASS(name) \
  Result<std::unique_ptr<FramePass>> make##name##FramePass(const FramePassDeps&);
DERMIS_FRAME_PASSES(DERMIS_DECLARE_FRAME_PASS)
#undef DERMIS_DECLARE_FRAME_PASS

namespace {

// The blur's stretch map, rasterised and dilated with the light's seeds; only when the pose, transform,
// light-texture size or dilation band changed since it was last made.
class StretchFramePass final : public TypedFramePass<uint32_t> {  // config: the band it is dilated by
 public:
  StretchFramePass(StretchPass pass, const DilationPass& dilation)
      : pass_(std::move(pass)), dilation_(dilation) {}
  PlannedPass slot() const override { return PlannedPass::Stretch; }

 protected:
  Status declare(const FrameFacts& frame, const CharacterFacts& facts, CharacterPlan&, PassSetup& setup,
                 uint32_t& band) const override {
    if (!frame.blurs) {
      setup.omit(frame.noBlurReason);
      return okStatus();
    }
    const Character& c = *facts.character;
    const uint32_t w = facts.lightWidth, h = facts.lightHeight;
    setup.resources = {textureResource(c.name + ".stretch_raw", StretchPass::kFormat,
                                       rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Sampled, w, h),
                       textureResource(c.name + ".stretch", StretchPass::kFormat,
                                       rhi::TextureUsage::Storage | rhi::TextureUsage::Sampled, w, h)};
    band = frame.settings.dilation ? facts.blur.bandTexels : 0;
    const bool held = c.resources.holds(setup.resources[0]) && c.resources.holds(setup.resources[1]);
    if (!facts.relights)
      setup.omit(frame.reuseReason);
    else if (held && !c.stretchStale && c.stretchBand == band)
      setup.omit("stretch map unchanged: pose, transform, size and band as when it was made");
    else if (frame.settings.dilation)
      setup.run("stretch+dilate_resolve", {"stretch.vert", "stretch.frag", "dilate_resolve.comp"});
    else
      setup.run("stretch", {"stretch.vert", "stretch.frag"});
    return okStatus();
  }
  Status run(PassContext& context, const uint32_t& band) override {
    Character& c = context.character;
    const uint32_t w = context.facts.lightWidth, h = context.facts.lightHeight;
    pass_.record(context.list, {&c.geometry.mesh(), c.modelToWorld, c.millimetresPerUnit,
                                context.texture(".stretch_raw"), w, h});
    // The light's dilation this frame left each texel's nearest chart texel in the seed buffers, and the
    // stretch map covers the same texels: resolving with those seeds is the whole dilation.
    if (context.facts.keepsDilated)
      dilation_.recordResolve(context.list,
                              {context.texture(".stretch_raw"), context.texture(".stretch"),
                               context.buffer(".seeds.ping"), context.buffer(".seeds.pong"), w, h, band});
    context.onCommit.push_back([&c, band] {
      c.stretchStale = false;
      c.stretchBand = band;
    });
    return okStatus();
  }

 private:
  StretchPass pass_;
  const DilationPass& dilation_;
};

}  // namespace

Result<std::unique_ptr<FramePass>> makeStretchFramePass(const FramePassDeps& deps) {
  DERMIS_ASSIGN_OR_RETURN(StretchPass pass, StretchPass::create(deps.device, deps.shaders));
  return std::unique_ptr<FramePass>(new StretchFramePass(std::move(pass), deps.dilation));
}

namespace {

using MakeFramePass = Result<std::unique_ptr<FramePass>> (*)(const FramePassDeps&);
#define DERMIS_FRAME_PASS_FACTORY(name) make##name##FramePass,
constexpr MakeFramePass kFramePasses[] = {DERMIS_FRAME_PASSES(DERMIS_FRAME_PASS_FACTORY)};
#undef DERMIS_FRAME_PASS_FACTORY

}  // namespace

Result<FramePassList> makeFramePasses(const FramePassDeps& deps) {
  FramePassList passes;
  for (MakeFramePass make : kFramePasses) {
    DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<FramePass> pass, make(deps));
    passes.push_back(std::move(pass));
  }
  return passes;
}

rhi::TextureHandle PassContext::texture(std::string_view suffix) const {
  return character.resources.texture(character.name + std::string(suffix));
}

rhi::BufferHandle PassContext::buffer(std::string_view suffix) const {
  return character.resources.buffer(character.name + std::string(suffix));
}

}  // namespace dermis
