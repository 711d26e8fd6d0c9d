// Derivatives where the surface has two tangent planes: vertices on an interior sharp crease and sharp
// corners.
//
// There every limit normal is one side's (limit masks take the crease's first sector, a patch is on one
// side), which shades the other side of each crease with a normal perpendicular to it. What a single vertex
// normal should be is the average of the sides. OpenSubdiv's smooth tangent masks applied to the same level-L
// points give just that: the tangent plane of a smooth surface through the vertex's (creased) ring of
// neighbours. They come from a crease-free copy of the refiner, which has the same topology and so the same
// vertex numbering at every level. The result is still a pair of linear stencils, so the GPU needs no special
// case.
#include <opensubdiv/far/primvarRefiner.h>

#include "subdiv/subdiv_internal.h"

namespace dermis::subdiv {
namespace {

// Level-L vertices whose tangent plane a sharp feature splits. A boundary edge has one side, and a single
// sharp edge ending in a smooth surface (a dart) leaves the plane whole; two or more sharp interior edges, or
// a sharp interior vertex, split it.
std::vector<Far::Index> twoSidedVertices(const Far::TopologyLevel& last, bool semiSharpIsSmooth) {
  auto sharp = [&](Far::Index edge) {
    return last.IsEdgeInfSharp(edge) || (!semiSharpIsSmooth && last.IsEdgeSemiSharp(edge));
  };
  std::vector<Far::Index> vertices;
  for (Far::Index v = 0; v < last.GetNumVertices(); ++v) {
    int sharpInteriorEdges = 0;
    for (const Far::Index e : last.GetVertexEdges(v))
      sharpInteriorEdges += !last.IsEdgeBoundary(e) && sharp(e);
    const bool sharpVertex = !last.IsVertexBoundary(v) &&
                             (last.IsVertexInfSharp(v) || (!semiSharpIsSmooth && last.IsVertexSemiSharp(v)));
    if (sharpInteriorEdges >= 2 || sharpVertex) vertices.push_back(v);
  }
  return vertices;
}

}  // namespace

Status averageTwoSidedDerivatives(const ControlMesh& cage, SubdivScheme scheme,
                                  const Far::TopologyRefiner& uniform, const StencilRows& levelPoints,
                                  bool semiSharpIsSmooth, LimitRows& limit) {
  const std::vector<Far::Index> split =
      twoSidedVertices(uniform.GetLevel(uniform.GetMaxLevel()), semiSharpIsSmooth);
  if (split.empty()) return okStatus();

  ControlMesh smoothCage;
  smoothCage.positions = cage.positions;
  smoothCage.faceVertexCounts = cage.faceVertexCounts;
  smoothCage.faceVertexIndices = cage.faceVertexIndices;
  DERMIS_ASSIGN_OR_RETURN(RefinerPtr smooth, createRefiner(smoothCage, scheme, UvInterpolation::Linear));
  Far::TopologyRefiner::UniformOptions options(uniform.GetMaxLevel());
  options.fullTopologyInLastLevel = true;
  smooth->RefineUniform(options);
  const LimitRows smoothLimit = limitRows(*smooth, levelPoints);
  for (const Far::Index v : split) {
    limit.du[size_t(v)] = smoothLimit.du[size_t(v)];
    limit.dv[size_t(v)] = smoothLimit.dv[size_t(v)];
  }
  return okStatus();
}

}  // namespace dermis::subdiv
