// A flat square of n x n cells in the z = 0 plane, centred at the origin, every cell split along the same
// diagonal (so the reference's samples form a regular lattice), normals +Z, UVs spanning [0, 1]^2.
#pragma once

#include <cstdint>

#include "dermis/mesh.h"

namespace dermis::test {

inline RenderMesh makePlane(float size, uint32_t cells) {
  RenderMesh mesh;
  for (uint32_t y = 0; y <= cells; ++y)
    for (uint32_t x = 0; x <= cells; ++x) {
      const glm::vec2 uv(float(x) / float(cells), float(y) / float(cells));
      mesh.positions.push_back(glm::vec3((uv - 0.5f) * size, 0.0f));
      mesh.normals.push_back(glm::vec3(0, 0, 1));
      mesh.tangents.push_back(glm::vec4(1, 0, 0, 1));
      mesh.uvs.push_back(uv);
    }
  for (uint32_t y = 0; y < cells; ++y)
    for (uint32_t x = 0; x < cells; ++x) {
      const uint32_t a = y * (cells + 1) + x, b = a + 1, c = a + cells + 2, d = a + cells + 1;
      for (uint32_t i : {a, b, c, a, c, d}) mesh.indices.push_back(i);
    }
  return mesh;
}

}  // namespace dermis::test
