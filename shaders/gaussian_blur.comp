#version 450
// One 1D pass of the separable Gaussian kernels (BlurKernel::SeparableSumOfGaussians, SeparableGaussian): a work
// group is a tile of DERMIS_GAUSSIAN_ROWS rows (columns along v) of DERMIS_GAUSSIAN_ROW texels, one invocation
// per texel (gaussian_blur.glsl). Intermediate results and the weighted sum are RGBA32F, so a chain of up to a
// dozen passes rounds to half float once, at the end.
//   default:             result = blur(source); along v also sum = base + weight x result, where base is the
//                        identity weight x the unblurred light in the first step (mode 1), the sum after
//                        (mode 2)
//   DERMIS_GAUSSIAN_LAST: output (RGBA16F) = base + weight x blur(source), nothing else written
#include "include/dermis/gaussian_blur.glsl"

#include "include/dermis/shared/constants.h"
layout(local_size_x = DERMIS_GAUSSIAN_ROW, local_size_y = DERMIS_GAUSSIAN_ROWS) in;

layout(std140, binding = 0) uniform GaussianParams { DermisGaussianParams params; };
layout(binding = 1) uniform sampler2D source;
layout(binding = 2) uniform sampler2D stretch;
layout(rgba32f, binding = 3) uniform image2D weightedSum;
layout(binding = 5) uniform sampler2D light;  // the unblurred light, for the identity weight
#ifdef DERMIS_GAUSSIAN_LAST
layout(rgba16f, binding = 4) writeonly uniform image2D blurredLight;
#else
layout(rgba32f, binding = 4) writeonly uniform image2D result;
#endif

// What the step's weighted result adds to: the first step starts the sum from the unblurred light, so no
// pass writes the identity term alone.
vec3 dermisGaussianBase(ivec2 texel) {
  if (params.mode.x == 1) return params.identity.xyz * texelFetch(light, texel, 0).rgb;
  return imageLoad(weightedSum, texel).rgb;
}

void main() {
  DermisGaussianPlace place = dermisGaussianPlace(params);
  dermisGaussianLoadTile(source, params, place);
  ivec2 texel = place.texel;
  if (any(greaterThanEqual(texel, params.size.xy))) return;
  vec4 blurred = dermisGaussianBlur(source, stretch, place, params);
#ifdef DERMIS_GAUSSIAN_LAST
  imageStore(blurredLight, texel, vec4(dermisGaussianBase(texel) + params.weight.xyz * blurred.rgb, blurred.a));
#else
  imageStore(result, texel, blurred);
  if (params.mode.x != 0)
    imageStore(weightedSum, texel, vec4(dermisGaussianBase(texel) + params.weight.xyz * blurred.rgb, 0.0));
#endif
}
