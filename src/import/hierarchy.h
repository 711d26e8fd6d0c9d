// The glTF node hierarchy as a Skeleton node list (parents first), after checking that it is a forest.
#pragma once

#include <cstdint>
#include <vector>

#include <tiny_gltf.h>

#include "dermis/result.h"
#include "dermis/skeleton.h"

namespace dermis::import::detail {

struct Hierarchy {
  std::vector<SkeletonNode> nodes;        // parents before children; glTF order wherever that already holds
  std::vector<uint32_t> skeletonIndexOf;  // glTF node index -> index into `nodes`
};

// GltfHierarchy errors: children out of range, a node listed twice or by two parents, cycles, malformed or
// non-finite transforms.
Result<Hierarchy> importHierarchy(const tinygltf::Model& model);

}  // namespace dermis::import::detail
