// A glTF skin as a dermis::Skin: joints mapped to skeleton nodes, inverse bind matrices read and counted.
#pragma once

#include <cstdint>
#include <vector>

#include <tiny_gltf.h>

#include "dermis/result.h"
#include "dermis/skeleton.h"

namespace dermis::import::detail {

// GltfSkin errors: skin index out of range, no joints, a joint node out of range or repeated, an inverse bind
// matrix count that differs from the joint count, non-finite matrices. Accessor problems are GltfAccessor.
Result<Skin> importSkin(const tinygltf::Model& model, int skinIndex,
                        const std::vector<uint32_t>& skeletonIndexOf);

}  // namespace dermis::import::detail
