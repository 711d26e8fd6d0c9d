#version 450
// The Poisson-disc blur in compute: one invocation per texel, stored into an RGBA16F storage texture. Gives the
// values of blur.frag (the same kernel function).
#include "include/dermis/blur.glsl"

#include "include/dermis/shared/constants.h"
layout(local_size_x = DERMIS_TILE_SIZE, local_size_y = DERMIS_TILE_SIZE) in;

layout(std140, binding = 0) uniform BlurParams { DermisBlurParams blur; };
layout(binding = 1) uniform sampler2D dilatedLight;
layout(binding = 3) uniform sampler2D stretchMap;  // StretchPass: mm per texel along u, v
layout(rgba16f, binding = 2) writeonly uniform image2D blurredLight;

void main() {
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(texel, blur.size.xy))) return;
  imageStore(blurredLight, texel, dermisPoissonBlur(dilatedLight, stretchMap, texel, blur));
}
