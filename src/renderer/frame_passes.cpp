// The one list of the frame's passes, in recording order. A pass declares itself in its own file (a
// FramePass: setup and execute) and is added here by one entry; alternatives for one slot (the texture-space
// lighting in compute, then raster; the blur kernels) are listed together, and the plan takes the first that
// does not decline the frame.
#include "renderer/frame_passes.h"

namespace dermis {

// The list: one entry per implementation, in recording order. Entry X(Name) is makeNameFramePass, defined in
// the pass's own file.
#define DERMIS_FRAME_PASSES(X) \
  X(Skinning)                  \
  X(Refine)                    \
  X(Shadow)                    \
  X(TextureLightCompute)       \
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

}  // namespace dermis
