// Face-varying UVs: the refined values of channel 0, over the cage's UV values. Each refined face corner
// names a refined value, so the values on the two sides of a UV seam stay separate at every level.
#include <opensubdiv/far/primvarRefiner.h>

#include "subdiv/subdiv_internal.h"

namespace dermis::subdiv {

StencilRows uvRows(const Far::TopologyRefiner& uniform, bool limit) {
  StencilRows points =
      levelPointRows(uniform, Far::StencilTableFactoryReal<double>::INTERPOLATE_FACE_VARYING);
  if (!limit) return points;
  // The texture was painted on the limit surface, so limit positions take limit UVs.
  StencilRows limitValues(points.size());
  Far::PrimvarRefinerReal<double>(uniform).LimitFaceVarying(points, limitValues, 0);
  return limitValues;
}

}  // namespace dermis::subdiv
