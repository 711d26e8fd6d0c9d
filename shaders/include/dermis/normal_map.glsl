// Two-channel tangent-space normal maps (BC5 or RG8: x in red, y in green, both (n + 1) / 2) and the tangent
// frame they live in. Host-includable; image::reconstructNormal is the CPU twin of the decode.
#ifndef DERMIS_NORMAL_MAP_GLSL
#define DERMIS_NORMAL_MAP_GLSL

#include "include/dermis/math.glsl"

// x and y mapped to [-1, 1], z = sqrt(max(0, 1 - x^2 - y^2)), normalised: that only matters where block
// compression or filtering pushed (x, y) slightly outside the unit disc.
vec3 dermisReconstructNormal(vec2 encoded) {
  vec2 xy = encoded * 2.0 - 1.0;
  return dermisSafeNormalize(vec3(xy, sqrt(max(0.0, 1.0 - dot(xy, xy)))), vec3(0.0, 0.0, 1.0));
}

// The map's normal with its xy scaled (glTF normalTexture.scale) and its y turned onto the bitangent's axis:
// greenSign is +1 for maps whose green points along +v of the mesh UVs, -1 for maps whose green points along
// -v.
vec3 dermisTangentSpaceNormal(vec2 encoded, float scale, float greenSign) {
  vec3 n = dermisReconstructNormal(encoded);
  return dermisSafeNormalize(vec3(n.x * scale, n.y * scale * greenSign, n.z), vec3(0.0, 0.0, 1.0));
}

// Tangent space to world: the interpolated tangent is made orthogonal to the unit normal (Gram-Schmidt), the
// bitangent is sign * cross(normal, tangent) (tangent.w is the MikkTSpace bitangent sign). A degenerate
// tangent leaves the normal unperturbed.
vec3 dermisTangentToWorld(vec3 tangentSpace, vec3 normal, vec4 tangent) {
  vec3 t = tangent.xyz - normal * dot(normal, tangent.xyz);
  float lengthSquared = dot(t, t);
  if (!(lengthSquared > 1e-20)) return normal;
  t *= inversesqrt(lengthSquared);
  vec3 b = (tangent.w < 0.0 ? -1.0 : 1.0) * cross(normal, t);
  return dermisSafeNormalize(t * tangentSpace.x + b * tangentSpace.y + normal * tangentSpace.z, normal);
}

#endif
