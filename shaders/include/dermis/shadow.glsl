// Shadow-map lookup of the key light, host-includable: normal-offset bias, a constant depth bias and
// percentage-closer filtering through a compare sampler (sampler2DShadow, LessEqual: 1 = lit).
//
// Bias, in world space: the lookup point moves along the surface normal by k shadow-map texels (their world size
// at the point) times sin(angle between normal and light). A surface at angle theta to the light changes depth by
// texel * tan(theta) per texel across the map; the offset puts the point k * texel * tan(theta) in front of its own
// surface along the light, so a filter reading texels less than k texels away never sees the surface itself (no
// acne), at any angle, while surfaces facing the light (sin = 0) get no offset and contact shadows stay put. The
// constant depth bias covers depth rounding alone.
#ifndef DERMIS_SHADOW_GLSL
#define DERMIS_SHADOW_GLSL

// Taps per lookup, a compile-time constant so the loop unrolls: llvmpipe ran one lookup inside a loop of run-time
// length about 4x slower than a plain lookup, and 16 unrolled taps faster than that one.
#ifndef DERMIS_PCF_TAPS
#define DERMIS_PCF_TAPS 1
#endif

// World position moved off the surface for the shadow lookup. `normal` is unit, `nDotL` its cosine to the light,
// `texelWorld` the shadow map's texel size in world units at the point, `offsetTexels` k.
vec3 dermisShadowLookupPosition(vec3 position, vec3 normal, float nDotL, float texelWorld, float offsetTexels) {
  float c = clamp(nDotL, -1.0, 1.0);
  float sinTheta = sqrt(max(1.0 - c * c, 0.0));
  return position + normal * (offsetTexels * texelWorld * sinTheta);
}

// Tap i of n of a Vogel (golden-angle) disc of unit radius: evenly spread for every n, so any tap count is a good
// pattern; n = 1 is the centre.
vec2 dermisVogelTap(int i, int n) {
  if (n <= 1) return vec2(0.0);
  float r = sqrt((float(i) + 0.5) / float(n));
  float a = float(i) * 2.39996323;  // pi (3 - sqrt 5)
  return r * vec2(cos(a), sin(a));
}

// Fraction of DERMIS_PCF_TAPS taps that see the light at `coord` (xy shadow-map uv, z reference depth). Each tap
// is one hardware-filtered comparison (bilinear PCF of the 2x2 texels around it); more than one spread over a disc
// of `radiusUv`. Explicit LOD, so callers may sample in non-uniform control flow; the map has one level.
float dermisShadowVisibility(sampler2DShadow map, vec3 coord, float radiusUv) {
#if DERMIS_PCF_TAPS <= 1
  return textureLod(map, coord, 0.0);
#else
  float lit = 0.0;
  for (int i = 0; i < DERMIS_PCF_TAPS; ++i)
    lit += textureLod(map, vec3(coord.xy + dermisVogelTap(i, DERMIS_PCF_TAPS) * radiusUv, coord.z), 0.0);
  return lit / float(DERMIS_PCF_TAPS);
#endif
}

#endif
