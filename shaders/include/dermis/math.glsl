// Small numerically careful helpers shared by every pass, includable by host shaders.
#ifndef DERMIS_MATH_GLSL
#define DERMIS_MATH_GLSL

// The normalised input, or `fallback` where the input is zero, tiny, infinite or NaN.
vec3 dermisSafeNormalize(vec3 v, vec3 fallback) {
  float lengthSquared = dot(v, v);
  return (lengthSquared > 1e-20 && !isinf(lengthSquared) && !isnan(lengthSquared)) ? v * inversesqrt(lengthSquared)
                                                                                   : fallback;
}

// Rec. 709 luminance of linear RGB.
float dermisLuminance(vec3 linearRgb) { return dot(linearRgb, vec3(0.2126, 0.7152, 0.0722)); }

#endif
