// From an imported glTF character (dermis/import/gltf.h) to the CharacterDesc the renderer takes, and the
// world-space bounds hosts frame a camera on. Part of dermis::import.
#pragma once

#include <span>
#include <string>

#include <glm/glm.hpp>

#include "dermis/import/gltf.h"
#include "dermis/import/material_convert.h"
#include "dermis/renderer.h"
#include "dermis/result.h"

namespace dermis::import {

// `imported`'s cage, mesh-to-world transform and joint count, its material through toCoreMaterial (its
// errors as that returns them), named `name`. The subdivision level, light-texture size and millimetres per
// unit keep CharacterDesc's defaults (glTF is metres) for the host to set.
Result<CharacterDesc> toCharacterDesc(const ImportedCharacter& imported, std::string name,
                                      const ConvertOptions& options = {});

struct CharacterBounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};

  glm::vec3 centre() const { return 0.5f * (min + max); }
  float radius() const { return 0.5f * glm::length(max - min); }
};

// The world-space box around `character`'s cage through its modelToWorld; for a skinned cage, posed by
// `jointMatrices` (jointMatrices() of its skeleton; empty: the rest positions). skinVertices' errors for
// matrices that do not fit the cage's joints. A cage without positions has the empty box at the origin.
Result<CharacterBounds> characterBounds(const CharacterDesc& character,
                                        std::span<const glm::mat4> jointMatrices = {});

}  // namespace dermis::import
