#version 450
// Texture-space lighting in compute (TextureLightComputePass): one invocation a texel reads the static texel ->
// surface map (passes/texel_surface_map.h), interpolates the posed vertices of its triangle at the stored
// barycentrics and lights that point with the raster pass's own code (include/dermis/texture_light.glsl).
// Gutter texels light the surface extrapolated past their chart, their blur size read at the nearest point of
// the triangle; empty texels get (0, 0, 0, 0), as the raster pass's clear leaves them.
#include "include/dermis/texture_light.glsl"
#include "include/dermis/vertex_buffer.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

// TexelSurfaceMap::kEmpty and kGutterBit.
#define DERMIS_TEXEL_EMPTY 0xFFFFFFFFu
#define DERMIS_TEXEL_GUTTER 0x80000000u

layout(std430, binding = 3) readonly buffer Vertices { float vertices[]; };
layout(std430, binding = 4) readonly buffer Triangles { uint triangleVertices[]; };
// Per texel, row 0 first: x triangle (| DERMIS_TEXEL_GUTTER) or DERMIS_TEXEL_EMPTY, y packHalf2x16(b1, b2).
layout(std430, binding = 5) readonly buffer TexelSurfaces { uvec2 texelSurfaces[]; };
layout(rgba16f, binding = 6) writeonly uniform image2D lightTexture;

void main() {
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(lightTexture);
  if (any(greaterThanEqual(texel, size))) return;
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
  vec3 position = b.x * DERMIS_READ_VEC3(vertices, i0, DERMIS_OFFSET_POSITION) +
                  b.y * DERMIS_READ_VEC3(vertices, i1, DERMIS_OFFSET_POSITION) +
                  b.z * DERMIS_READ_VEC3(vertices, i2, DERMIS_OFFSET_POSITION);
  vec3 normal = b.x * DERMIS_READ_VEC3(vertices, i0, DERMIS_OFFSET_NORMAL) +
                b.y * DERMIS_READ_VEC3(vertices, i1, DERMIS_OFFSET_NORMAL) +
                b.z * DERMIS_READ_VEC3(vertices, i2, DERMIS_OFFSET_NORMAL);
  // The blur-size map is authored on the charts only: gutter texels read it inside their triangle (their
  // barycentrics clamped to it and renormalised), covered ones where they are.
  vec3 inside = max(b, vec3(0.0));
  inside /= max(inside.x + inside.y + inside.z, 1e-20);
  vec2 blurSizeUv = inside.x * vec2(vertices[i0 * DERMIS_VERTEX_FLOATS + DERMIS_OFFSET_UV],
                                    vertices[i0 * DERMIS_VERTEX_FLOATS + DERMIS_OFFSET_UV + 1]) +
                    inside.y * vec2(vertices[i1 * DERMIS_VERTEX_FLOATS + DERMIS_OFFSET_UV],
                                    vertices[i1 * DERMIS_VERTEX_FLOATS + DERMIS_OFFSET_UV + 1]) +
                    inside.z * vec2(vertices[i2 * DERMIS_VERTEX_FLOATS + DERMIS_OFFSET_UV],
                                    vertices[i2 * DERMIS_VERTEX_FLOATS + DERMIS_OFFSET_UV + 1]);
  vec3 worldPosition = (params.model * vec4(position, 1.0)).xyz;
  vec3 worldNormal = mat3(params.normalMatrix) * normal;
  imageStore(lightTexture, texel, dermisLightTexel(worldPosition, worldNormal, blurSizeUv));
}
