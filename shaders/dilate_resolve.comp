#version 450
// Dilation, step 3 of 3: chart texels are copied as they are (bit for bit: half -> float -> half is exact), every
// other texel whose seed lies within the fill radius copies its seed's rgba, and the rest become (0, 0, 0, 0).
// The radius is band + 1 (DilationPass::fillRadius): the band, plus jump flooding's error within it.
#include "include/dermis/shared/constants.h"
layout(local_size_x = DERMIS_TILE_SIZE, local_size_y = DERMIS_TILE_SIZE) in;

layout(std140, binding = 0) uniform DilationParams {
  uvec4 sizeAndStep;  // xy: texture size; z: fill radius in texels
} params;
layout(binding = 1) uniform sampler2D light;
layout(std430, binding = 2) readonly buffer Seeds { uint seeds[]; };
layout(rgba16f, binding = 3) writeonly uniform image2D dilatedLight;

void main() {
  uvec2 texel = gl_GlobalInvocationID.xy;
  uint width = params.sizeAndStep.x;
  if (any(greaterThanEqual(texel, params.sizeAndStep.xy))) return;
  vec4 own = texelFetch(light, ivec2(texel), 0);
  uint seed = seeds[texel.y * width + texel.x];
  vec4 value = vec4(0.0);
  if (own.a > 0.0) {
    value = own;
  } else if (seed != 0xFFFFFFFFu) {
    ivec2 source = ivec2(int(seed & 0xFFFFu), int(seed >> 16));
    ivec2 d = source - ivec2(texel);
    int radius = int(params.sizeAndStep.z);
    if (d.x * d.x + d.y * d.y <= radius * radius) value = texelFetch(light, source, 0);
  }
  imageStore(dilatedLight, ivec2(texel), value);
}
