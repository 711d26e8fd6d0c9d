// Topology checks done before OpenSubdiv sees a cage. OpenSubdiv accepts most broken topology by tagging it
// non-manifold and making it sharp, and reports the rest as printed warnings; for a skin asset either means a
// modelling error that should be fixed at the source, so it is reported here as a value instead.
#include <algorithm>
#include <string>
#include <unordered_map>
#include <vector>

#include "subdiv/subdiv_internal.h"

namespace dermis::subdiv {
namespace {

// OpenSubdiv's Vtr::VALENCE_LIMIT (vtr/types.h, an internal header): the largest face size and vertex valence
// its 16-bit local indices can hold.
constexpr uint32_t kValenceLimit = (1u << 16) - 1;

Error topologyError(std::string message) {
  return makeError(ErrorCode::InvalidData, MessageId::SubdivTopology, std::move(message));
}

std::string edgeName(uint32_t a, uint32_t b) {
  // Appending, rather than "(" + std::to_string(a), sidesteps GCC 12's false -Wrestrict (GCC bug 105329).
  std::string name = "(";
  name += std::to_string(a);
  name += ", ";
  name += std::to_string(b);
  name += ")";
  return name;
}

uint64_t edgeKey(uint32_t a, uint32_t b) {
  return a < b ? (uint64_t(a) << 32) | b : (uint64_t(b) << 32) | a;
}

// How the faces seen so far use one undirected edge.
struct EdgeUse {
  uint32_t faceCount = 0;
  uint32_t firstFace = 0;
  uint32_t secondFace = 0;
  bool firstRunsLowToHigh = false;
};

Status checkFaceVertices(std::span<const uint32_t> face, size_t f) {
  // Sorting a copy finds repeats in O(n log n), which matters for the rare huge polygon.
  std::vector<uint32_t> sorted(face.begin(), face.end());
  std::sort(sorted.begin(), sorted.end());
  if (auto repeat = std::adjacent_find(sorted.begin(), sorted.end()); repeat != sorted.end())
    return topologyError("face " + std::to_string(f) + " uses vertex " + std::to_string(*repeat) +
                         " more than once (degenerate face)");
  return okStatus();
}

}  // namespace

SubdivScheme resolveScheme(const ControlMesh& cage, SubdivScheme requested) {
  if (requested != SubdivScheme::Auto) return requested;
  const bool allTriangles = std::all_of(cage.faceVertexCounts.begin(), cage.faceVertexCounts.end(),
                                        [](uint32_t n) { return n == 3; });
  return allTriangles ? SubdivScheme::Loop : SubdivScheme::CatmullClark;
}

Status checkTopology(const ControlMesh& cage, SubdivScheme scheme) {
  std::unordered_map<uint64_t, EdgeUse> edges;
  edges.reserve(cage.faceVertexIndices.size());
  std::vector<uint32_t> valence(cage.positions.size(), 0);
  size_t first = 0;
  for (size_t f = 0; f < cage.faceVertexCounts.size(); ++f) {
    const uint32_t n = cage.faceVertexCounts[f];
    if (scheme == SubdivScheme::Loop && n != 3)
      return topologyError("Loop subdivision needs triangles, but face " + std::to_string(f) + " has " +
                           std::to_string(n) + " vertices (use SubdivScheme::CatmullClark or Auto)");
    if (n > kValenceLimit)
      return topologyError("face " + std::to_string(f) + " has " + std::to_string(n) +
                           " vertices, more than OpenSubdiv's limit of " + std::to_string(kValenceLimit));
    const std::span<const uint32_t> face(cage.faceVertexIndices.data() + first, n);
    DERMIS_TRY(checkFaceVertices(face, f));
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t a = face[i], b = face[(i + 1) % n];
      EdgeUse& use = edges[edgeKey(a, b)];
      if (use.faceCount == 0) {
        use.firstFace = uint32_t(f);
        use.firstRunsLowToHigh = a < b;
        if (++valence[a] > kValenceLimit || ++valence[b] > kValenceLimit)
          return topologyError("a vertex of edge " + edgeName(a, b) + " has more than " +
                               std::to_string(kValenceLimit) + " edges");
      } else if (use.faceCount == 1) {
        // Two faces wound the same way traverse their shared edge in opposite directions.
        if (use.firstRunsLowToHigh == (a < b))
          return topologyError("faces " + std::to_string(use.firstFace) + " and " + std::to_string(f) +
                               " are wound in opposite directions across edge " + edgeName(a, b) +
                               " (inconsistent orientation)");
        use.secondFace = uint32_t(f);
      } else {
        return topologyError("non-manifold edge " + edgeName(a, b) + " is shared by more than two faces (" +
                             std::to_string(use.firstFace) + ", " + std::to_string(use.secondFace) + ", " +
                             std::to_string(f) + ")");
      }
      ++use.faceCount;
    }
    first += n;
  }
  for (size_t i = 0; i < cage.creases.size(); ++i) {
    const EdgeCrease& crease = cage.creases[i];
    if (crease.v0 == crease.v1 || !edges.contains(edgeKey(crease.v0, crease.v1)))
      return topologyError("crease " + std::to_string(i) + " names " + edgeName(crease.v0, crease.v1) +
                           ", which is not an edge of the cage");
  }
  return okStatus();
}

}  // namespace dermis::subdiv
