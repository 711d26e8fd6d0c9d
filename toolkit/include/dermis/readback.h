// Reading a texture back to the CPU: for tools, tests and hosts that want to inspect a pass. It submits and
// waits, so it is not for per-frame use.
#pragma once

#include <cstdint>
#include <vector>

#include "dermis/result.h"
#include "dermis/rhi/device.h"

namespace dermis {

struct TexturePixels {
  uint32_t width = 0;
  uint32_t height = 0;
  uint32_t channels = 0;      // as the format stores them (RGBA16F: 4, R32F: 1, D32F: 1, ...)
  std::vector<float> values;  // row 0 first (texel row 0 is v = 0 in texture space)
};

// Copies mip 0 of `texture` (width x height, `format`; uncompressed formats only) into a readback buffer,
// submits, waits and converts to floats (8-bit unorm to [0, 1], half to float). The texture must be in
// `state` beforehand; it is returned to `state` afterwards.
Result<TexturePixels> readTexture(rhi::Device& device, rhi::TextureHandle texture, uint32_t width,
                                  uint32_t height, rhi::Format format,
                                  rhi::ResourceState state = rhi::ResourceState::ShaderRead);

}  // namespace dermis
