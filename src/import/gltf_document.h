// Loading a .gltf or .glb into tinygltf's model, after the container and JSON checks that must precede it.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include <tiny_gltf.h>

#include "dermis/result.h"
#include "errors.h"

namespace dermis::import::detail {

struct Document {
  tinygltf::Model model;                         // images hold their encoded bytes (as_is), or none
  std::optional<std::filesystem::path> baseDir;  // where relative URIs resolve; none: read no files
};

struct DocumentSource {
  std::span<const std::byte> data;               // GLB (by magic) or glTF JSON text
  std::optional<std::filesystem::path> baseDir;  // none: in-memory import, external files are refused
  bool keepImageBytes = true;                    // keep encoded image bytes for the material step
};

// tinygltf's own messages become GltfParse errors (prefixed "tinygltf: ") and warnings; exceptions from it
// are caught here so none crosses the API.
Result<Document> loadDocument(const DocumentSource& source, Warnings& warnings);

}  // namespace dermis::import::detail
