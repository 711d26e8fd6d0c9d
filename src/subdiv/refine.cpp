// refine(): checks, then either the level-0 identity or uniform refinement through OpenSubdiv.
#include <new>
#include <string>

#include "subdiv/subdiv_internal.h"

namespace dermis {
namespace {

using namespace subdiv;

// Level 0 is the cage itself; nothing of OpenSubdiv is built.
Status fillCage(const ControlMesh& cage, RefinedTopology& out) {
  DERMIS_ASSIGN_OR_RETURN(out.vertexStencils, toCsr(identityRows(cage.positions.size())));
  DERMIS_ASSIGN_OR_RETURN(out.uvStencils, toCsr(identityRows(out.controlUvCount)));
  Polygons polygons{cage.faceVertexCounts, cage.faceVertexIndices, cage.faceUvIndices};
  buildRenderTopology(polygons, out);
  return okStatus();
}

Status fillRefined(const ControlMesh& cage, const SubdivOptions& options, RefinedTopology& out) {
  DERMIS_ASSIGN_OR_RETURN(RefinerPtr refiner, createRefiner(cage, out.scheme, options.uvInterpolation));
  Far::TopologyRefiner::UniformOptions uniform(int(options.level));
  uniform.fullTopologyInLastLevel = true;  // PrimvarRefiner::Limit needs the last level's edges
  refiner->RefineUniform(uniform);

  StencilRows points = levelPointRows(*refiner, Far::StencilTableFactoryReal<double>::INTERPOLATE_VERTEX);
  LimitRows limit;
  if (options.adaptive) {
    DERMIS_ASSIGN_OR_RETURN(limit, patchLimitRows(cage, out.scheme, *refiner, points));
  } else {
    limit = limitRows(*refiner, points);
  }
  DERMIS_TRY(averageTwoSidedDerivatives(cage, out.scheme, *refiner, points, options.adaptive, limit));
  DERMIS_ASSIGN_OR_RETURN(out.vertexStencils,
                          toCsr(options.limitPositions ? std::move(limit.positions) : std::move(points)));
  DERMIS_ASSIGN_OR_RETURN(out.duStencils, toCsr(std::move(limit.du)));
  DERMIS_ASSIGN_OR_RETURN(out.dvStencils, toCsr(std::move(limit.dv)));
  if (out.controlUvCount > 0) {
    DERMIS_ASSIGN_OR_RETURN(out.uvStencils, toCsr(uvRows(*refiner, options.limitPositions)));
  }
  buildRenderTopology(lastLevelPolygons(*refiner), out);
  return okStatus();
}

}  // namespace

Result<RefinedTopology> refine(const ControlMesh& cage, const SubdivOptions& options) {
  DERMIS_TRY(validate(cage));
  if (options.level > kMaxSubdivLevel)
    return makeError(
        ErrorCode::InvalidArgument, MessageId::SubdivLevel,
        "subdivision level " + std::to_string(options.level) + " is above the maximum of " +
            std::to_string(kMaxSubdivLevel) +
            ": each level multiplies vertices and faces by about 4 (level 7 is 16384 times the cage), "
            "too much memory for the stencils of any real cage");
  RefinedTopology out;
  out.level = options.level;
  out.scheme = resolveScheme(cage, options.scheme);
  out.limitPositions = options.limitPositions;
  out.adaptive = options.adaptive;
  out.controlVertexCount = cage.positions.size();
  out.controlUvCount = cage.faceUvIndices.empty() ? 0 : cage.uvs.size();
  DERMIS_TRY(checkTopology(cage, out.scheme));
  // OpenSubdiv and the stencil tables allocate with new; running out of memory at a high level is the one
  // failure that arrives as an exception, and it must not escape the plugin.
  try {
    DERMIS_TRY(options.level == 0 ? fillCage(cage, out) : fillRefined(cage, options, out));
  } catch (const std::bad_alloc&) {
    return makeError(ErrorCode::OutOfMemory, MessageId::SubdivLevel,
                     "out of memory refining to level " + std::to_string(options.level));
  }
  return out;
}

}  // namespace dermis
