// The one list of the frame's passes (frame_passes.cpp), made once by the renderer.
#pragma once

#include "graph/frame_graph.h"

namespace dermis {

// Every entry of the list, in recording order, each made from `deps`.
Result<FramePassList> makeFramePasses(const FramePassDeps& deps);

}  // namespace dermis
