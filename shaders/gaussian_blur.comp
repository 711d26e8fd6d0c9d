#version 450
// One 1D pass of the separable Gaussian kernels (BlurKernel::SeparableSumOfGaussians, SeparableGaussian): one
// invocation per texel. Intermediate results and the weighted sum are RGBA32F, so a chain of up to a dozen
// passes rounds to half float once, at the end.
//   default:             result = blur(source); the sum initialised (mode 1) or added to (mode 2)
//   DERMIS_GAUSSIAN_LAST: output (RGBA16F) = sum + weight x blur(source), nothing else written
#include "include/dermis/gaussian_blur.glsl"

#include "include/dermis/shared/constants.h"
layout(local_size_x = DERMIS_TILE_SIZE, local_size_y = DERMIS_TILE_SIZE) in;

layout(std140, binding = 0) uniform GaussianParams { DermisGaussianParams params; };
layout(binding = 1) uniform sampler2D source;
layout(binding = 2) uniform sampler2D stretch;
layout(rgba32f, binding = 3) uniform image2D weightedSum;
#ifdef DERMIS_GAUSSIAN_LAST
layout(rgba16f, binding = 4) writeonly uniform image2D blurredLight;
#else
layout(rgba32f, binding = 4) writeonly uniform image2D result;
#endif

void main() {
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(texel, params.size.xy))) return;
  vec4 blurred = dermisGaussianBlur(source, stretch, texel, params);
#ifdef DERMIS_GAUSSIAN_LAST
  vec4 sum = imageLoad(weightedSum, texel);
  imageStore(blurredLight, texel, vec4(sum.rgb + params.weight.xyz * blurred.rgb, blurred.a));
#else
  imageStore(result, texel, blurred);
  if (params.mode.x == 1) {
    imageStore(weightedSum, texel, vec4(params.identity.xyz * texelFetch(source, texel, 0).rgb, 0.0));
  } else if (params.mode.x == 2) {
    vec4 sum = imageLoad(weightedSum, texel);
    imageStore(weightedSum, texel, vec4(sum.rgb + params.weight.xyz * blurred.rgb, 0.0));
  }
#endif
}
