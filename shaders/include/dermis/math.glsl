// Small numerically careful helpers shared by every pass, includable by host shaders.
#ifndef DERMIS_MATH_GLSL
#define DERMIS_MATH_GLSL

// The normalised input, or `fallback` where it has no direction: zero (denormals flushed included), infinite or
// NaN. Divided by its largest component first, so its magnitude does not matter: the cofactors of a skinning
// matrix scaled by 1e-6 are 1e-12 long (squared length 1e-24) and a refined surface's cross(du, dv) at that scale
// 1e-15, while 1e20-long vectors would overflow dot(v, v); both still normalise exactly as a unit vector would.
vec3 dermisSafeNormalize(vec3 v, vec3 fallback) {
  vec3 magnitude = abs(v);
  float largest = max(max(magnitude.x, magnitude.y), magnitude.z);
  if (any(isnan(v)) || any(isinf(v)) || !(largest > 0.0)) return fallback;
  vec3 scaled = v / largest;
  return scaled * inversesqrt(dot(scaled, scaled));
}

// Rec. 709 luminance of linear RGB.
float dermisLuminance(vec3 linearRgb) { return dot(linearRgb, vec3(0.2126, 0.7152, 0.0722)); }

#endif
