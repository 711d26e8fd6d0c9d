#version 450
// Subdivision stencil evaluation: each render vertex gathers its refined vertex's limit position and limit
// tangents (du, dv) from the (skinned) control cage through CSR stencil tables, and writes position, limit normal
// and a tangent rebuilt from its rest-pose coefficients. UVs in the output buffer are static and left untouched.
#include "include/dermis/math.glsl"
#include "include/dermis/vertex_buffer.glsl"

#include "include/dermis/shared/constants.h"
layout(local_size_x = DERMIS_GROUP_SIZE_1D) in;

layout(std140, binding = 0) uniform RefineParams {
  uvec4 counts;       // x: render vertices
  uvec4 tableOffset;  // x, y, z: first row of the position, du and dv tables in `rowOffsets`
} params;

layout(std430, binding = 1) readonly buffer ControlVertices { float control[]; };
layout(std430, binding = 2) readonly buffer RowOffsets { uint rowOffsets[]; };
layout(std430, binding = 3) readonly buffer StencilIndices { uint stencilIndices[]; };
layout(std430, binding = 4) readonly buffer StencilWeights { float stencilWeights[]; };
// Per render vertex: xyz/w = tangent coefficients (a, b, c, bitangent sign) so that at rest
// tangent = a du + b dv + c n; refinedVertex = the stencil row this render vertex evaluates.
struct RenderVertexInfo {
  vec4 tangentCoefficients;
  uvec4 refinedVertex;
};
layout(std430, binding = 5) readonly buffer RenderVertices { RenderVertexInfo renderVertices[]; };
layout(std430, binding = 6) buffer OutputVertices { float outputVertices[]; };

vec3 applyStencil(uint row) {
  vec3 sum = vec3(0.0);
  for (uint k = rowOffsets[row]; k < rowOffsets[row + 1u]; ++k)
    sum += stencilWeights[k] * DERMIS_READ_VEC3(control, stencilIndices[k], DERMIS_OFFSET_POSITION);
  return sum;
}

void main() {
  uint v = gl_GlobalInvocationID.x;
  if (v >= params.counts.x) return;
  RenderVertexInfo info = renderVertices[v];
  uint row = info.refinedVertex.x;
  vec3 position = applyStencil(params.tableOffset.x + row);
  vec3 du = applyStencil(params.tableOffset.y + row);
  vec3 dv = applyStencil(params.tableOffset.z + row);
  vec3 normal = dermisSafeNormalize(cross(du, dv), vec3(0.0, 0.0, 1.0));
  vec4 c = info.tangentCoefficients;
  vec3 tangent = c.x * du + c.y * dv + c.z * normal;
  tangent -= normal * dot(normal, tangent);
  vec3 fallback = abs(normal.x) < 0.9 ? cross(normal, vec3(1, 0, 0)) : cross(normal, vec3(0, 1, 0));
  tangent = dermisSafeNormalize(tangent, normalize(fallback));

  DERMIS_WRITE_VEC3(outputVertices, v, DERMIS_OFFSET_POSITION, position);
  DERMIS_WRITE_VEC3(outputVertices, v, DERMIS_OFFSET_NORMAL, normal);
  DERMIS_WRITE_VEC3(outputVertices, v, DERMIS_OFFSET_TANGENT, tangent);
  outputVertices[v * DERMIS_VERTEX_FLOATS + DERMIS_OFFSET_TANGENT + 3] = c.w;
}
