// The Dermis material description (keys in gltf.h), from a glTF material's extras or a sidecar file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "dermis/result.h"

namespace dermis::import::detail {

struct MaterialDescription {
  std::optional<std::filesystem::path> baseColorMap, specularMap, normalMap, blurSizeMap;  // resolved
  std::optional<glm::vec4> baseColorFactor;
  std::optional<float> specularIntensity, specularExponent, normalScale, blurSizeScale;
  std::optional<bool> doubleSided;
};

// The description object in `json`. Relative paths resolve against `baseDir`; without one (in-memory imports)
// a path is an error. `where` prefixes messages. MaterialDescription errors.
Result<MaterialDescription> parseMaterialDescription(std::string_view json,
                                                     const std::optional<std::filesystem::path>& baseDir,
                                                     const std::string& where);

// The "dermis" member of a material's extras JSON, when it has one.
Result<std::optional<MaterialDescription>> parseMaterialExtras(
    std::string_view extrasJson, const std::optional<std::filesystem::path>& baseDir,
    const std::string& where);

// Reads and parses a sidecar file; its paths resolve against its directory.
Result<MaterialDescription> readMaterialSidecar(const std::filesystem::path& path);

}  // namespace dermis::import::detail
