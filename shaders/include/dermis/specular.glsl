// Specular of the final pass: normalised Blinn-Phong per light, and the talk's shadow dimming of the key
// light. Host-includable.
//
// Units: the plugin's output is radiance times pi. Its diffuse term is albedo x irradiance (Lambert's
// albedo / pi, times pi), so the specular is the normalised Blinn-Phong BRDF (n + 8) / (8 pi) (N.H)^n times
// pi as well:
//   specular = intensity x (n + 8) / 8 x (N.H)^n x incident x max(N.L, 0).
// (n + 8) / (8 pi) keeps the lobe's reflected energy roughly constant as the exponent changes (Akenine-Moeller
// et al., Real-Time Rendering), so glossy lips are brighter where they are narrower rather than just smaller.
#ifndef DERMIS_SPECULAR_GLSL
#define DERMIS_SPECULAR_GLSL

#include "include/dermis/lights.glsl"
#include "include/dermis/math.glsl"

// One light's specular for unit `normal` and unit `toView`, before the intensity.
vec3 dermisBlinnPhong(DermisLight light, vec3 surfacePosition, vec3 normal, vec3 toView, float exponent) {
  vec3 toLight;
  vec3 incident;
  dermisLightIncidence(light, surfacePosition, toLight, incident);
  float nDotL = max(dot(normal, toLight), 0.0);
  vec3 halfway = dermisSafeNormalize(toLight + toView, normal);
  float nDotH = max(dot(normal, halfway), 0.0);
  return incident * (nDotL * (exponent + 8.0) * 0.125 * pow(nDotH, exponent));
}

// The shadow term of the key light's specular (ATI's Ruby demo, GDC 2004): the blurred light texture already
// holds the shadows, so its luminance, squared, dims the highlight where the diffuse light is dark. Clamped
// to [0, 1] so it only ever dims: lit skin (irradiance luminance 1 and above) keeps the full highlight.
float dermisSpecularShadow(vec3 blurredIrradiance) {
  float l = clamp(dermisLuminance(blurredIrradiance), 0.0, 1.0);
  return l * l;
}

#endif
