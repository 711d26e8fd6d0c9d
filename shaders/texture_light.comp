#version 450
// Texture-space lighting in compute (TextureLightComputePass): one invocation a texel reads the static texel ->
// surface map (passes/texel_surface_map.h), interpolates the posed vertices of its triangle at the stored
// barycentrics and lights that point with the raster pass's own code (include/dermis/texture_light.glsl).
// Gutter texels light the surface extrapolated past their chart, their blur size read at the nearest point of
// the triangle; empty texels get (0, 0, 0, 0), as the raster pass's clear leaves them. One group per listed
// tile (texel_tiles.glsl): tiles the map lists as empty are not touched.
#include "include/dermis/texel_tiles.glsl"
#include "include/dermis/texture_light.glsl"

#include "include/dermis/shared/constants.h"
layout(local_size_x = DERMIS_TILE_SIZE, local_size_y = DERMIS_TILE_SIZE) in;

// TexelSurfaceMap::kEmpty and kGutterBit.
#define DERMIS_TEXEL_EMPTY 0xFFFFFFFFu
#define DERMIS_TEXEL_GUTTER 0x80000000u

// The posed vertices (vertex_buffer.glsl's 12 floats) as three vec4s each: position.xyz normal.x | normal.yz uv |
// tangent, so a vertex is two 16-byte loads rather than eight scalar ones.
layout(std430, binding = 3) readonly buffer Vertices { vec4 vertices[]; };
layout(std430, binding = 4) readonly buffer Triangles { uint triangleVertices[]; };
// Per texel, row 0 first: x triangle (| DERMIS_TEXEL_GUTTER) or DERMIS_TEXEL_EMPTY, y packHalf2x16(b1, b2).
layout(std430, binding = 5) readonly buffer TexelSurfaces { uvec2 texelSurfaces[]; };
layout(rgba16f, binding = 6) writeonly uniform image2D lightTexture;
layout(std430, binding = 7) readonly buffer Tiles {
  uint tileCount;
  uint tiles[];
};

void main() {
  uint index = dermisTileIndex();
  ivec2 texel = dermisTileTexel(index, tileCount, index < tileCount ? tiles[index] : 0u);
  ivec2 size = imageSize(lightTexture);
  if (texel.x < 0 || any(greaterThanEqual(texel, size))) return;
  uvec2 surface = texelSurfaces[texel.y * size.x + texel.x];
  if (surface.x == DERMIS_TEXEL_EMPTY) {
    imageStore(lightTexture, texel, vec4(0.0));
    return;
  }
  uint triangle = surface.x & ~DERMIS_TEXEL_GUTTER;
  vec2 b12 = unpackHalf2x16(surface.y);
  vec3 b = vec3(1.0 - b12.x - b12.y, b12);
  uint i0 = triangleVertices[3u * triangle], i1 = triangleVertices[3u * triangle + 1u],
       i2 = triangleVertices[3u * triangle + 2u];
  vec4 p0 = vertices[3u * i0], p1 = vertices[3u * i1], p2 = vertices[3u * i2];
  vec4 q0 = vertices[3u * i0 + 1u], q1 = vertices[3u * i1 + 1u], q2 = vertices[3u * i2 + 1u];
  vec3 position = b.x * p0.xyz + b.y * p1.xyz + b.z * p2.xyz;
  vec3 normal = b.x * vec3(p0.w, q0.xy) + b.y * vec3(p1.w, q1.xy) + b.z * vec3(p2.w, q2.xy);
  // The blur-size map is authored on the charts only: gutter texels read it inside their triangle (their
  // barycentrics clamped to it and renormalised), covered ones where they are.
  vec3 inside = max(b, vec3(0.0));
  inside /= max(inside.x + inside.y + inside.z, 1e-20);
  vec2 blurSizeUv = inside.x * q0.zw + inside.y * q1.zw + inside.z * q2.zw;
  vec3 worldPosition = (params.model * vec4(position, 1.0)).xyz;
  vec3 worldNormal = mat3(params.normalMatrix) * normal;
  imageStore(lightTexture, texel, dermisLightTexel(worldPosition, worldNormal, blurSizeUv));
}
