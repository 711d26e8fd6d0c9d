// The triangle primitives of one glTF mesh, validated and merged into one vertex/index soup (not yet welded).
#pragma once

#include <cstdint>
#include <vector>

#include <tiny_gltf.h>
#include <glm/glm.hpp>

#include "dermis/result.h"
#include "errors.h"

namespace dermis::import::detail {

struct MeshSoup {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // empty unless every primitive has NORMAL
  std::vector<glm::vec2> uvs;      // empty unless some primitive has TEXCOORD_0 (the others get (0, 0))
  std::vector<glm::uvec4> joints;  // empty for a static mesh
  std::vector<glm::vec4> weights;  // normalised
  std::vector<uint32_t> indices;   // triangles
  int material = -1;               // the first primitive's glTF material
};

struct MeshImportOptions {
  bool skinned = false;   // read JOINTS_0/WEIGHTS_0 (required then)
  size_t jointCount = 0;  // joints in the skin, for the index check
  bool flipUvOrigin = false;
};

// Errors: GltfNoMesh (index), GltfUnsupported (non-triangle modes, more than 4 influences), GltfAccessor
// (types, counts, ranges, index values), MeshNonFinite (positions, normals, UVs, tangents), MeshBadWeights,
// GltfSkin.
Result<MeshSoup> importMesh(const tinygltf::Model& model, int meshIndex, const MeshImportOptions& options,
                            Warnings& warnings);

}  // namespace dermis::import::detail
