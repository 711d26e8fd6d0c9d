// Tone mapping of the final pass's optional display output. Host-includable.
#ifndef DERMIS_TONEMAP_GLSL
#define DERMIS_TONEMAP_GLSL

// Krzysztof Narkowicz's fit of the ACES filmic curve (2015), per channel, linear in and linear [0, 1] out
// (the sRGB encoding is left to an sRGB target): x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14).
vec3 dermisTonemapAcesFit(vec3 x) {
  x = max(x, vec3(0.0));
  return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

#endif
