// What the final pass writes into the host's target. The frame facts decide it from the settings and check
// the target against it, below the pass that renders it.
#pragma once

#include <cstdint>

namespace dermis {

enum class FinalOutput : uint8_t {
  // RGBA16F: radiance x pi (see specular.glsl), alpha 1 where the mesh is drawn.
  LinearHdr,
  // RGBA8_SRGB: times the exposure, through Narkowicz's ACES filmic fit (tonemap.glsl), sRGB-encoded on
  // write.
  ToneMappedSrgb,
};

}  // namespace dermis
