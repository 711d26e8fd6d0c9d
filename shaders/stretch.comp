#version 450
// The stretch map from the texel -> surface map (StretchComputePass): per texel the millimetres of skin per
// texel along u (x) and v (y) of its triangle in the posed mesh. World position is affine in uv within a
// triangle, so the stretch is the triangle's constant, as the raster stretch.frag's derivatives give it.
// Gutter texels take their nearest chart texel's triangle (the map's choice), as a dilation copying that
// texel would; alpha 1 marks covered and gutter texels, 0 empty ones. One group per listed tile.
#include "include/dermis/texel_tiles.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

#define DERMIS_TEXEL_EMPTY 0xFFFFFFFFu
#define DERMIS_TEXEL_GUTTER 0x80000000u

layout(std140, binding = 0) uniform StretchParams {
  mat4 model;
  vec4 scale;  // x: millimetres per world unit; y, z: the map's width and height in texels
}
params;
layout(std430, binding = 1) readonly buffer Vertices { vec4 vertices[]; };  // three vec4s a vertex
layout(std430, binding = 2) readonly buffer Triangles { uint triangleVertices[]; };
layout(std430, binding = 3) readonly buffer TexelSurfaces { uvec2 texelSurfaces[]; };
layout(rgba16f, binding = 4) writeonly uniform image2D stretchMap;
layout(std430, binding = 5) readonly buffer Tiles {
  uint tileCount;
  uint tiles[];
};

void main() {
  uint index = dermisTileIndex();
  ivec2 texel = dermisTileTexel(index, tileCount, index < tileCount ? tiles[index] : 0u);
  ivec2 size = imageSize(stretchMap);
  if (texel.x < 0 || any(greaterThanEqual(texel, size))) return;
  uint surface = texelSurfaces[texel.y * size.x + texel.x].x;
  if (surface == DERMIS_TEXEL_EMPTY) {
    imageStore(stretchMap, texel, vec4(0.0));
    return;
  }
  uint triangle = surface & ~DERMIS_TEXEL_GUTTER;
  uint i0 = triangleVertices[3u * triangle], i1 = triangleVertices[3u * triangle + 1u],
       i2 = triangleVertices[3u * triangle + 2u];
  vec3 p0 = vertices[3u * i0].xyz, p1 = vertices[3u * i1].xyz, p2 = vertices[3u * i2].xyz;
  vec2 t0 = vertices[3u * i0 + 1u].zw, t1 = vertices[3u * i1 + 1u].zw, t2 = vertices[3u * i2 + 1u].zw;
  // [e1 e2] = [dP/du dP/dv] [d1 d2]: invert the 2x2 uv edge matrix (StretchPass::triangleStretch).
  vec3 e1 = mat3(params.model) * (p1 - p0), e2 = mat3(params.model) * (p2 - p0);
  vec2 d1 = t1 - t0, d2 = t2 - t0;
  float det = d1.x * d2.y - d2.x * d1.y;
  vec3 dPdu = (e1 * d2.y - e2 * d1.y) / det, dPdv = (e2 * d1.x - e1 * d2.x) / det;
  vec2 stretch = vec2(length(dPdu) / params.scale.y, length(dPdv) / params.scale.z) * params.scale.x;
  // Clamped to the largest finite half (NaN from a degenerate uv span to 0), as stretch.frag does.
  stretch = vec2(isnan(stretch.x) ? 0.0 : min(stretch.x, 65504.0), isnan(stretch.y) ? 0.0 : min(stretch.y, 65504.0));
  imageStore(stretchMap, texel, vec4(stretch, 0.0, 1.0));
}
