// Triangles and render vertices of the refined mesh, numbered exactly as triangulate() numbers the cage's so
// that level 0 reproduces it.
#include <unordered_map>

#include "subdiv/subdiv_internal.h"

namespace dermis::subdiv {

Polygons lastLevelPolygons(const Far::TopologyRefiner& uniform) {
  const Far::TopologyLevel& last = uniform.GetLevel(uniform.GetMaxLevel());
  const bool hasUvs = uniform.GetNumFVarChannels() > 0;
  Polygons polygons;
  polygons.counts.reserve(size_t(last.GetNumFaces()));
  polygons.vertices.reserve(size_t(last.GetNumFaceVertices()));
  if (hasUvs) polygons.uvs.reserve(size_t(last.GetNumFaceVertices()));
  for (Far::Index f = 0; f < last.GetNumFaces(); ++f) {
    const Far::ConstIndexArray vertices = last.GetFaceVertices(f);
    polygons.counts.push_back(uint32_t(vertices.size()));
    for (const Far::Index v : vertices) polygons.vertices.push_back(uint32_t(v));
    if (hasUvs)
      for (const Far::Index uv : last.GetFaceFVarValues(f, 0)) polygons.uvs.push_back(uint32_t(uv));
  }
  return polygons;
}

void buildRenderTopology(const Polygons& polygons, RefinedTopology& topology) {
  const bool hasUvs = !polygons.uvs.empty();
  std::unordered_map<uint64_t, uint32_t> renderVertexOf;
  renderVertexOf.reserve(polygons.vertices.size());
  auto addCorner = [&](size_t corner) {
    const uint32_t v = polygons.vertices[corner];
    const uint32_t uv = hasUvs ? polygons.uvs[corner] : 0;
    topology.triangleVertices.push_back(v);
    if (hasUvs) topology.triangleUvs.push_back(uv);
    const auto [it, inserted] =
        renderVertexOf.try_emplace((uint64_t(v) << 32) | uv, uint32_t(topology.renderVertexToVertex.size()));
    if (inserted) {
      topology.renderVertexToVertex.push_back(v);
      if (hasUvs) topology.renderVertexToUv.push_back(uv);
    }
    topology.renderIndices.push_back(it->second);
  };
  size_t first = 0;
  for (const uint32_t count : polygons.counts) {
    // Fan from the first corner: a refined quad splits along its (0, 2) diagonal. The split is fixed per
    // topology (not the shorter diagonal of the current pose) so the index buffer never changes while
    // animating.
    for (uint32_t i = 1; i + 1 < count; ++i) {
      addCorner(first);
      addCorner(first + i);
      addCorner(first + i + 1);
    }
    first += count;
  }
}

}  // namespace dermis::subdiv
