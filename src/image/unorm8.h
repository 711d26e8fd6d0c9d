// Float to 8-bit unsigned-normalised conversion, shared by the 8-bit writers, toRGBA8 and the BC5 encoder so
// that every 8-bit path rounds the same way.
#pragma once

#include <cmath>
#include <cstdint>

namespace dermis::image {

// Clamps to [0, 1] and rounds to nearest, so k/255 maps back to k exactly; NaN becomes 0.
inline uint8_t toUnorm8(float value) {
  if (!(value > 0.f)) return 0;  // also catches NaN
  if (value >= 1.f) return 255;
  return uint8_t(std::lround(value * 255.f));
}

}  // namespace dermis::image
