// Stable message ids of the glTF import library (who owns which numbers: dermis/foundation/message_id.h).
// Skeleton and animation faults the core finds in imported data keep the core's ids
// (dermis::MessageId::GltfSkin, GltfHierarchy, GltfAnimation); unreadable textures are the image library's
// (dermis::image::MessageId).
#pragma once

#include <cstdint>

#include "dermis/foundation/message_id.h"

namespace dermis::import {

// X(name, number, dotted.identifier)
#define DERMIS_IMPORT_MESSAGE_IDS(X)           \
  /* glTF: 3100-3102, 3106-3199 */             \
  X(GltfParse, 3100, "gltf.parse")             \
  X(GltfNoMesh, 3101, "gltf.no_mesh")          \
  X(GltfAccessor, 3102, "gltf.accessor")       \
  X(GltfUnsupported, 3106, "gltf.unsupported") \
  X(GltfWarning, 3107, "gltf.warning")         \
  X(GltfJsonDepth, 3108, "gltf.json_depth")    \
  X(GltfFile, 3109, "gltf.file")               \
  /* material sidecars and extras: 3204 */     \
  X(MaterialDescription, 3204, "material.description")

DERMIS_DECLARE_MESSAGE_IDS(DERMIS_IMPORT_MESSAGE_IDS);

}  // namespace dermis::import
