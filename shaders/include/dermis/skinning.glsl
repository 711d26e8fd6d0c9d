// Linear-blend skinning helpers, includable by host shaders.
#ifndef DERMIS_SKINNING_GLSL
#define DERMIS_SKINNING_GLSL

// Transpose of the inverse of m, up to the positive factor 1/|det m|: the cofactor matrix times sign(det). It
// carries normals correctly through non-uniform scale and mirroring, and stays finite for near-singular m where
// inverse() would blow up (the caller normalises the result).
mat3 dermisNormalMatrix(mat3 m) {
  mat3 cofactor = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
  return determinant(m) < 0.0 ? -cofactor : cofactor;
}

#endif
