// Plain C++ descriptions of the geometry the plugin renders. Hosts with their own asset pipeline fill these
// directly; dermis::import fills them from glTF. No GPU types appear here.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/result.h"

namespace dermis {

// A semi-sharp crease on the edge between two control vertices (OpenSubdiv sharpness; >= 10 is infinitely
// sharp).
struct EdgeCrease {
  uint32_t v0 = 0;
  uint32_t v1 = 0;
  float sharpness = 0.0f;
};

// The control cage: welded vertices with polygon faces, plus face-varying UVs so UV seams stay seams through
// refinement. Joints and weights are per control vertex and optional (empty for static meshes).
struct ControlMesh {
  std::vector<glm::vec3> positions;
  std::vector<uint32_t> faceVertexCounts;   // 3 or more per face
  std::vector<uint32_t> faceVertexIndices;  // into positions, sum(faceVertexCounts) entries
  std::vector<glm::vec2> uvs;               // face-varying values
  std::vector<uint32_t> faceUvIndices;      // into uvs, parallel to faceVertexIndices (empty: no UVs)
  std::vector<glm::vec3> normals;           // per control vertex, optional (computed when empty or zero)
  std::vector<glm::uvec4> joints;           // per control vertex, indices into the skin's joints
  std::vector<glm::vec4> weights;           // per control vertex, summing to 1
  std::vector<EdgeCrease> creases;

  size_t faceCount() const { return faceVertexCounts.size(); }
  bool isSkinned() const { return !joints.empty(); }
};

// A triangle mesh ready for the passes: one vertex per distinct (position, UV) pair.
struct RenderMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec4> tangents;  // xyz tangent, w = bitangent sign (MikkTSpace convention)
  std::vector<glm::vec2> uvs;
  std::vector<uint32_t> indices;  // triangles, counter-clockwise seen from outside

  size_t vertexCount() const { return positions.size(); }
  size_t triangleCount() const { return indices.size() / 3; }
};

// Checks sizes, index ranges and finiteness; the error names the first problem found.
Status validate(const ControlMesh& mesh);
Status validate(const RenderMesh& mesh);

// Splits vertices where UVs differ, fan-triangulates polygons and computes area-weighted normals where the
// cage has none. Tangents are left empty (see tangents.h).
Result<RenderMesh> triangulate(const ControlMesh& mesh);

// Area-weighted vertex normals of a triangle mesh; zero-area neighbourhoods fall back to +Z.
std::vector<glm::vec3> computeVertexNormals(const std::vector<glm::vec3>& positions,
                                            const std::vector<uint32_t>& indices);

}  // namespace dermis
