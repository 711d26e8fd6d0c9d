// The MaterialDesc of the imported mesh: glTF material, Dermis extras or sidecar, and its textures.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "dermis/import/material.h"
#include "dermis/result.h"
#include "errors.h"
#include "gltf_document.h"

namespace dermis::import::detail {

struct MaterialSource {
  int materialIndex = -1;                        // glTF material of primitive 0; -1: glTF's default material
  std::optional<std::filesystem::path> sidecar;  // replaces the glTF material when set (see gltf.h)
  std::string assetName;                         // names embedded images: "<asset>#images[N]"
  bool loadTextures = true;
};

// MaterialDescription errors for bad texture/image references and descriptions; ImageRead / ImageFormat from
// the textures; each prefixed with the material and the map.
Result<MaterialDesc> importMaterial(const Document& document, const MaterialSource& source,
                                    Warnings& warnings);

}  // namespace dermis::import::detail
