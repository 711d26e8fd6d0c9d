// Internal pieces of refine(), one file each. Only this directory includes OpenSubdiv.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyRefiner.h>
#include <glm/glm.hpp>

#include "dermis/subdiv.h"

namespace dermis::subdiv {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

// ---- stencils.cpp: sparse rows while building, CSR at the end ---------------------------------------------

// One refined value as a linear combination of control values. Weights are double while stencils are composed
// (level points, then limit masks or patch bases) so the float CSR is rounded once, at the end.
// Clear() and AddWithWeight() are the interface OpenSubdiv's PrimvarRefiner expects of a primvar, which lets
// it compose its limit masks with whole rows instead of values.
struct StencilRow {
  struct Entry {
    uint32_t index;
    double weight;
  };
  // Sorted by index, no index twice: adding merges, so a row never grows past its support (appending and
  // merging at the end costs ten times the memory on a limit-mask row).
  std::vector<Entry> entries;

  void Clear() { entries.clear(); }
  void AddWithWeight(const StencilRow& source, double weight);
  void add(uint32_t index, double weight);
};
using StencilRows = std::vector<StencilRow>;

// Stencils of the last level of a uniformly refined refiner (Far::StencilTableFactory), over control vertices
// (INTERPOLATE_VERTEX) or control face-varying values of channel 0 (INTERPOLATE_FACE_VARYING).
StencilRows levelPointRows(const Far::TopologyRefiner& refiner,
                           Far::StencilTableFactoryReal<double>::Mode mode);
// Rows of any Far stencil table, one per stencil.
StencilRows rowsOf(const Far::StencilTableReal<double>& table);
StencilRows identityRows(size_t count);
// Drops zero weights and rounds the weights to float; fails when 32-bit offsets cannot address the entries.
Result<StencilTable> toCsr(StencilRows rows);

// ---- topology_validation.cpp ----------------------------------------------------------------------------

SubdivScheme resolveScheme(const ControlMesh& cage, SubdivScheme requested);
// Everything OpenSubdiv would reject, warn about, or silently treat as non-manifold: see refine() in
// subdiv.h.
Status checkTopology(const ControlMesh& cage, SubdivScheme scheme);

// ---- topology_factory.cpp -------------------------------------------------------------------------------

using RefinerPtr = std::unique_ptr<Far::TopologyRefiner>;
// The unrefined Far::TopologyRefiner of a checked cage (checkTopology() first), with creases and, when the
// cage has UVs, face-varying channel 0.
Result<RefinerPtr> createRefiner(const ControlMesh& cage, SubdivScheme scheme,
                                 UvInterpolation uvInterpolation);

// ---- limit.cpp and patches.cpp: limit positions and derivatives of the level-L vertices
// ---------------------

struct LimitRows {
  StencilRows positions;
  StencilRows du;
  StencilRows dv;
};

// Limit masks applied to the level-L points (PrimvarRefiner::Limit) of a uniformly refined refiner.
LimitRows limitRows(const Far::TopologyRefiner& uniform, const StencilRows& levelPoints);

// crease_normals.cpp: replaces the derivative rows of level-L vertices where a sharp feature splits the
// tangent plane with the smooth masks' average of the sides. `semiSharpIsSmooth`: the derivatives came from
// patches, which resolve semi-sharp creases into a smooth (if tight) surface with a single tangent plane.
Status averageTwoSidedDerivatives(const ControlMesh& cage, SubdivScheme scheme,
                                  const Far::TopologyRefiner& uniform, const StencilRows& levelPoints,
                                  bool semiSharpIsSmooth, LimitRows& limit);

// Where a refined vertex lies on the limit surface: a ptex face and its (s, t) parameters.
struct SurfaceLocation {
  int ptexFace = -1;
  glm::dvec2 st{0.0};
};
// locations.cpp: the ptex location of every vertex of the last level of a uniformly refined refiner.
std::vector<SurfaceLocation> vertexLocations(const Far::TopologyRefiner& uniform);

// The patch table of an adaptively refined copy of the cage, evaluated at each level-L vertex of `uniform`
// (vertices no face uses keep their level point).
Result<LimitRows> patchLimitRows(const ControlMesh& cage, SubdivScheme scheme,
                                 const Far::TopologyRefiner& uniform, const StencilRows& levelPoints);

// ---- face_varying.cpp -----------------------------------------------------------------------------------

// Face-varying channel 0 at the last level of a uniformly refined refiner, pushed to the limit when `limit`.
StencilRows uvRows(const Far::TopologyRefiner& uniform, bool limit);

// ---- render_topology.cpp --------------------------------------------------------------------------------

// Polygons as corner lists: the cage at level 0, the last refined level otherwise.
struct Polygons {
  std::vector<uint32_t> counts;
  std::vector<uint32_t> vertices;
  std::vector<uint32_t> uvs;  // parallel to vertices, empty without UVs
};
Polygons lastLevelPolygons(const Far::TopologyRefiner& uniform);
// Fills the triangle and render-vertex fields of `topology` from `polygons`.
void buildRenderTopology(const Polygons& polygons, RefinedTopology& topology);

}  // namespace dermis::subdiv
