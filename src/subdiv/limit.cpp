// Limit positions and tangents of the level-L vertices from OpenSubdiv's limit masks.
//
// PrimvarRefiner::Limit is applied to the level-L point stencils themselves (StencilRow is a valid primvar),
// so the resulting rows are exactly what Limit would compute for any control positions: composing linear maps
// is exact, whereas sampling Far::LimitStencilTableFactory at the same points would go through patch end
// caps.
//
// One caveat of limit masks: a crease whose sharpness outlasts the refinement (sharpness > level) is pushed
// to the limit as if it were infinitely sharp. The adaptive path (patches.cpp) is exact there.
#include <opensubdiv/far/primvarRefiner.h>

#include "subdiv/subdiv_internal.h"

namespace dermis::subdiv {

LimitRows limitRows(const Far::TopologyRefiner& uniform, const StencilRows& levelPoints) {
  const size_t count = size_t(uniform.GetLevel(uniform.GetMaxLevel()).GetNumVertices());
  LimitRows limit{StencilRows(count), StencilRows(count), StencilRows(count)};
  Far::PrimvarRefinerReal<double>(uniform).Limit(levelPoints, limit.positions, limit.du, limit.dv);
  return limit;
}

}  // namespace dermis::subdiv
