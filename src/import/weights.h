// Skin weight and joint checks for one primitive's JOINTS_0 / WEIGHTS_0.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/result.h"
#include "errors.h"

namespace dermis::import::detail {

// MeshBadWeights for a negative or non-finite weight or a vertex whose weights are all zero. Sums off 1 by
// more than 1e-3 are renormalised, with one MeshWeightsRenormalised warning for the primitive; smaller errors
// are left as stored (they are float rounding, and ControlMesh validation accepts them).
Status normaliseWeights(std::vector<glm::vec4>& weights, const std::string& where, Warnings& warnings);

// GltfSkin when a joint index with a non-zero weight is beyond the skin's `jointCount` joints. Out-of-range
// indices with zero weight (some exporters pad with garbage) are set to 0 so no consumer indexes past the
// skin.
Status checkJoints(std::vector<glm::uvec4>& joints, const std::vector<glm::vec4>& weights, size_t jointCount,
                   const std::string& where);

}  // namespace dermis::import::detail
