// What the window shows: the final image or one of the renderer's intermediate textures. The names serve both
// the --view option and the panel's list.
#pragma once

#include <cstdint>
#include <iterator>

namespace dermis::view {

enum class ViewMode : uint8_t { Final, LightTexture, DilatedLight, BlurredLight, ShadowMap, BlurSizeMap };

inline constexpr const char* kViewModeNames[] = {"final",         "light",      "dilated-light",
                                                 "blurred-light", "shadow-map", "blur-size"};
static_assert(std::size(kViewModeNames) == size_t(ViewMode::BlurSizeMap) + 1);

// What a view's values are multiplied by before display, until the user changes it. Irradiance reaches about
// 2 under the default lights and blur sizes run from 1 to about 2.5, so both are scaled down to show their
// detail rather than clip to white; depth and the final image are in [0, 1] already.
inline float defaultViewScale(ViewMode mode) {
  switch (mode) {
    case ViewMode::LightTexture:
    case ViewMode::DilatedLight:
    case ViewMode::BlurredLight:
      return 0.5f;
    case ViewMode::BlurSizeMap:
      return 0.4f;
    case ViewMode::ShadowMap:
    case ViewMode::Final:
      break;
  }
  return 1.0f;
}

}  // namespace dermis::view
