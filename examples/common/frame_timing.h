// Timing whole frames: the one loop dermis-bench's per-pass table, its --plan scenarios and the accuracy
// sweep (measureFrame) share. Each frame is recorded, submitted and waited for; GPU times come from the
// renderer's per-pass timestamps, wall time is submit-to-idle on the CPU clock and CPU time the process's
// (every thread), which on llvmpipe is the meaningful figure.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "dermis/renderer.h"

namespace dermis::timing {

struct FrameTimes {
  std::vector<PassTiming> passes;       // median per pass over the timed frames, in the order the passes ran
  double gpuMs = 0.0;                   // median over the timed frames of the sum of the passes
  double wallMs = 0.0;                  // median record + submit + wait
  double cpuMs = 0.0;                   // median process CPU time of the same span
  double pass(const char* name) const;  // the median of `name`, 0 when it did not run
};

struct TimingRun {
  uint32_t warmUpFrames = 3;  // untimed: pipelines, allocations, clocks, a static scene's first full frame
  uint32_t timedFrames = 20;
  // Called before each frame (warm-up ones too) with its index from 0, e.g. to pose the characters.
  std::function<Status(uint32_t frame)> beforeFrame;
};

// Records warmUpFrames + timedFrames frames with `settings` (timestamps are switched on) and returns the
// medians of the timed ones.
Result<FrameTimes> timeFrames(rhi::Device& device, Renderer& renderer, const Camera& camera,
                              std::span<const Light> lights, RenderSettings settings,
                              const FrameTarget& target, const TimingRun& run);

}  // namespace dermis::timing
