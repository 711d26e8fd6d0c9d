// The grow-able Poisson-disc blur of texture-space lighting (ATI's Ruby demo, GDC 2004), shared by blur.comp and
// blur.frag and includable by hosts. DermisBlurParams must match dermis::gpu::BlurUniforms (src/gpu/gpu_types.h)
// under std140; the CPU reference in tests/plugin/blur_reference.cpp mirrors every step here.
#ifndef DERMIS_BLUR_GLSL
#define DERMIS_BLUR_GLSL
// DERMIS_BLUR_MAX_TAPS comes from the constants C++ shares.

#include "include/dermis/shared/constants.h"

struct DermisBlurParams {
  vec4 radius;  // xyz: disc radius per channel in mm on the skin at alpha 1; w: the largest of them
  ivec4 size;   // xy: texture size in texels; z: taps in use; w: 1 rotates the disc per texel
  vec4 taps[DERMIS_BLUR_MAX_TAPS];  // xy: offset in the unit disc (tap 0 is the centre); z: weight
};

// PCG hash (Jarzynski and Olano, "Hash Functions for GPU Rendering", JCGT 2020).
uint dermisPcgHash(uint v) {
  uint state = v * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

// The disc's rotation at a texel as (cos, sin). A hash rather than a smooth function: neighbouring texels sample
// unrelated directions, so the few taps' pattern averages into fine noise instead of repeating as bands.
vec2 dermisBlurRotation(ivec2 texel) {
  uint h = dermisPcgHash(uint(texel.x) + dermisPcgHash(uint(texel.y)));
  float angle = float(h >> 8u) * (6.283185307179586 / 16777216.0);  // 24 bits: exact in a float
  return vec2(cos(angle), sin(angle));
}

// textureGather needs a constant component.
vec4 dermisGatherChannel(sampler2D light, vec2 uv, int channel) {
  if (channel == 0) return textureGather(light, uv, 0);
  if (channel == 1) return textureGather(light, uv, 1);
  return textureGather(light, uv, 2);
}

// One channel of `light` at `position` (texel units, texel centres at +0.5), bilinear under clamp-to-edge. False
// when a texel of the bilinear footprint with a non-zero weight is uncovered (alpha not > 0): such a tap would pull
// in light from outside the charts, so the caller drops it. Both gathers sample the corner the four texels share,
// so the hardware picks exactly the footprint weighted here even where `position` sits on a texel centre.
bool dermisCoveredBilinear(sampler2D light, vec2 position, vec2 size, int channel, out float value) {
  vec2 f = position - 0.5;
  vec2 base = floor(f);
  vec2 t = f - base;
  vec2 corner = (base + 1.0) / size;
  vec4 alphas = textureGather(light, corner, 3);
  vec4 values = dermisGatherChannel(light, corner, channel);
  // Gather order: (x0, y1), (x1, y1), (x1, y0), (x0, y0). Lerps of the form a + t (b - a) give back a constant
  // exactly, as a weighted sum of the four need not.
  float bottom = values.w + t.x * (values.z - values.w);
  float top = values.x + t.x * (values.y - values.x);
  value = bottom + t.y * (top - bottom);
  vec4 weights = vec4((1.0 - t.x) * t.y, t.x * t.y, t.x * (1.0 - t.y), (1.0 - t.x) * (1.0 - t.y));
  return dot(vec4(not(greaterThan(alphas, vec4(0.0)))), weights) == 0.0;
}

// The blurred light at `texel`. Channel c gathers its taps over a disc of radius alpha x params.radius[c] mm
// (alpha: the per-texel blur size, so red, the widest, spreads farthest), which the stretch map (mm per texel
// along u and v) turns into an ellipse in texels that is round on the skin; rotated per texel when
// params.size.w is 1. Weights are the taps' Gaussian falloff, renormalised per channel over the taps not
// dropped. A texel whose alpha x max radius is below 1e-6 (uncovered texels included), or that has no stretch
// (alpha 0: outside the dilation band), is returned exactly; alpha is always kept. Stretch is clamped to at
// least DERMIS_BLUR_MIN_MM_PER_TEXEL, so a degenerate triangle gives a wide but finite disc.
#define DERMIS_BLUR_MIN_MM_PER_TEXEL 1e-3
vec4 dermisPoissonBlur(sampler2D light, sampler2D stretch, ivec2 texel, DermisBlurParams params) {
  vec4 centre = texelFetch(light, texel, 0);
  vec4 mmPerTexel = texelFetch(stretch, texel, 0);
  if (!(centre.a * params.radius.w >= 1e-6) || !(mmPerTexel.a > 0.0)) return centre;
  vec2 texelsPerMm = 1.0 / max(mmPerTexel.xy, vec2(DERMIS_BLUR_MIN_MM_PER_TEXEL));
  vec2 rotation = params.size.w != 0 ? dermisBlurRotation(texel) : vec2(1.0, 0.0);
  vec2 centrePosition = vec2(texel) + 0.5;
  vec3 radius = centre.a * params.radius.xyz;
  vec2 size = vec2(params.size.xy);
  vec3 sum = vec3(0.0);
  vec3 weightSum = vec3(0.0);
  for (int i = 0; i < params.size.z; ++i) {
    vec4 tap = params.taps[i];
    vec2 offset = vec2(rotation.x * tap.x - rotation.y * tap.y, rotation.y * tap.x + rotation.x * tap.y);
    offset *= texelsPerMm;
    for (int c = 0; c < 3; ++c) {
      float value;
      if (dermisCoveredBilinear(light, centrePosition + radius[c] * offset, size, c, value)) {
        sum[c] += tap.z * value;
        weightSum[c] += tap.z;
      }
    }
  }
  // The centre tap lands on this covered texel alone, so no weight sum is zero.
  return vec4(sum / weightSum, centre.a);
}

#endif
