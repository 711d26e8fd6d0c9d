// glTF animations as dermis::Animation, with channels retargeted to skeleton node indices.
#pragma once

#include <vector>

#include <tiny_gltf.h>

#include "dermis/animation.h"
#include "dermis/result.h"
#include "errors.h"
#include "hierarchy.h"

namespace dermis::import::detail {

// GltfAnimation errors: bad sampler or node indices, unknown paths or interpolations, a matrix node targeted,
// a target animated twice, and everything validate(AnimationSampler) rejects (times not strictly increasing,
// output count mismatch, non-finite values). Accessor problems are GltfAccessor. Morph-target ("weights")
// channels are skipped with a warning.
Result<std::vector<Animation>> importAnimations(const tinygltf::Model& model, const Hierarchy& hierarchy,
                                                Warnings& warnings);

}  // namespace dermis::import::detail
