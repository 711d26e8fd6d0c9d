#version 450
// Dilation, step 1 of 3: jump-flooding seeds. Every chart texel (alpha > 0) is its own seed; the rest start with
// none (0xFFFFFFFF). A seed is its texel's coordinates packed as x | y << 16, not y * width + x: each round
// decodes nine seeds per texel, and shifts are much cheaper than integer division (1.5x faster rounds on
// llvmpipe). Textures stay below 65535 texels a side, so no seed equals the sentinel.
#include "include/dermis/shared/constants.h"
layout(local_size_x = DERMIS_TILE_SIZE, local_size_y = DERMIS_TILE_SIZE) in;

layout(std140, binding = 0) uniform DilationParams {
  uvec4 sizeAndStep;  // xy: texture size
} params;
layout(binding = 1) uniform sampler2D light;
layout(std430, binding = 2) writeonly buffer Seeds { uint seeds[]; };

void main() {
  uvec2 texel = gl_GlobalInvocationID.xy;
  if (any(greaterThanEqual(texel, params.sizeAndStep.xy))) return;
  bool covered = texelFetch(light, ivec2(texel), 0).a > 0.0;
  seeds[texel.y * params.sizeAndStep.x + texel.x] = covered ? texel.x | (texel.y << 16) : 0xFFFFFFFFu;
}
