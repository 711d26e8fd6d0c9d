#include "gpu/texture_light_features.h"

#include <algorithm>

namespace dermis {

uint32_t supportedShadowPcfTaps(uint32_t taps) {
  for (uint32_t count : kShadowPcfTapCounts)
    if (count >= taps) return count;
  return kShadowPcfTapCounts.back();
}

uint32_t TextureLightFeatures::index() const {
  const auto& counts = kShadowPcfTapCounts;
  const uint32_t tap =
      uint32_t(std::find(counts.begin(), counts.end(), supportedShadowPcfTaps(pcfTaps)) - counts.begin());
  const uint32_t bits = uint32_t(shadows) | uint32_t(forwardScatter) << 1 | uint32_t(blurSizeMap) << 2;
  return bits + 8 * (shadows ? tap : 0);
}

}  // namespace dermis
