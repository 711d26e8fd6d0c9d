// Per-vertex tangent frames in the MikkTSpace convention that baked tangent-space normal maps expect.
#pragma once

#include "dermis/mesh.h"

namespace dermis {

// Fills mesh.tangents (xyz unit tangent along +u, orthogonal to the normal; w = +1 or -1, the sign of the
// bitangent along +v, with bitangent = w * cross(normal, tangent)). Triangles with zero UV area contribute
// nothing; vertices left without a tangent get an arbitrary one orthogonal to their normal.
Status computeTangents(RenderMesh& mesh);

}  // namespace dermis
