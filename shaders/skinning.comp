#version 450
// Linear-blend skinning: rest vertices x blended joint matrices -> skinned vertices (both in the 12-float vertex
// layout). Positions and tangents go through the blended matrix, normals through its cofactor matrix.
#include "include/dermis/math.glsl"
#include "include/dermis/skinning.glsl"
#include "include/dermis/vertex_buffer.glsl"

#include "include/dermis/shared/constants.h"
layout(local_size_x = DERMIS_GROUP_SIZE_1D) in;

layout(std140, binding = 0) uniform SkinningParams {
  uvec4 counts;  // x: vertices, y: joints
} params;

layout(std430, binding = 1) readonly buffer RestVertices { float restVertices[]; };
struct Influence {
  uvec4 joints;
  vec4 weights;
};
layout(std430, binding = 2) readonly buffer Influences { Influence influences[]; };
layout(std430, binding = 3) readonly buffer JointMatrices { mat4 jointMatrices[]; };
layout(std430, binding = 4) writeonly buffer SkinnedVertices { float skinnedVertices[]; };

void main() {
  uint v = gl_GlobalInvocationID.x;
  if (v >= params.counts.x) return;
  Influence influence = influences[v];
  mat4 blended = mat4(0.0);
  for (int k = 0; k < 4; ++k) {
    // Joint indices were validated on import; clamping keeps a corrupt buffer from reading out of bounds.
    uint joint = min(influence.joints[k], params.counts.y - 1u);
    blended += influence.weights[k] * jointMatrices[joint];
  }
  vec3 position = DERMIS_READ_VEC3(restVertices, v, DERMIS_OFFSET_POSITION);
  vec3 normal = DERMIS_READ_VEC3(restVertices, v, DERMIS_OFFSET_NORMAL);
  vec3 tangent = DERMIS_READ_VEC3(restVertices, v, DERMIS_OFFSET_TANGENT);
  float tangentSign = restVertices[v * DERMIS_VERTEX_FLOATS + DERMIS_OFFSET_TANGENT + 3];

  vec3 skinnedPosition = (blended * vec4(position, 1.0)).xyz;
  vec3 skinnedNormal = dermisSafeNormalize(dermisNormalMatrix(mat3(blended)) * normal, vec3(0.0, 0.0, 1.0));
  vec3 skinnedTangent = mat3(blended) * tangent;
  // Re-orthogonalise against the skinned normal (Gram-Schmidt); fall back to any perpendicular direction.
  skinnedTangent -= skinnedNormal * dot(skinnedNormal, skinnedTangent);
  vec3 fallback = abs(skinnedNormal.x) < 0.9 ? cross(skinnedNormal, vec3(1, 0, 0)) : cross(skinnedNormal, vec3(0, 1, 0));
  skinnedTangent = dermisSafeNormalize(skinnedTangent, normalize(fallback));

  DERMIS_WRITE_VEC3(skinnedVertices, v, DERMIS_OFFSET_POSITION, skinnedPosition);
  DERMIS_WRITE_VEC3(skinnedVertices, v, DERMIS_OFFSET_NORMAL, skinnedNormal);
  skinnedVertices[v * DERMIS_VERTEX_FLOATS + DERMIS_OFFSET_UV] = restVertices[v * DERMIS_VERTEX_FLOATS + DERMIS_OFFSET_UV];
  skinnedVertices[v * DERMIS_VERTEX_FLOATS + DERMIS_OFFSET_UV + 1] = restVertices[v * DERMIS_VERTEX_FLOATS + DERMIS_OFFSET_UV + 1];
  DERMIS_WRITE_VEC3(skinnedVertices, v, DERMIS_OFFSET_TANGENT, skinnedTangent);
  skinnedVertices[v * DERMIS_VERTEX_FLOATS + DERMIS_OFFSET_TANGENT + 3] = tangentSign;
}
