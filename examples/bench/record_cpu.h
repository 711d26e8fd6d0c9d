// dermis-bench --record-cpu: the CPU time of Renderer::recordFrame alone (no submit, no GPU), per character,
// for 1 and 16 heads, static and animated, on the mock RHI and on each GL / Vulkan device this build opens.
#pragma once

#include <cstdint>

#include "dermis/result.h"

namespace dermis::bench {

// Prints one row per backend x character count x static/animated into stdout. `lightSize` is each head's
// light-texture side, `image` the square target's.
Status runRecordCpu(uint32_t frames, uint32_t lightSize, uint32_t image);

}  // namespace dermis::bench
