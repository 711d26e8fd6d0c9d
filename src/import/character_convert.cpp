#include "dermis/import/character.h"

#include <limits>
#include <vector>

#include "dermis/skeleton.h"

namespace dermis::import {
namespace {

CharacterBounds boxOf(std::span<const glm::vec3> positions, const glm::mat4& toWorld) {
  if (positions.empty()) return {};
  CharacterBounds bounds{glm::vec3(std::numeric_limits<float>::max()),
                         glm::vec3(std::numeric_limits<float>::lowest())};
  for (const glm::vec3& p : positions) {
    const glm::vec3 world = glm::vec3(toWorld * glm::vec4(p, 1.0f));
    bounds.min = glm::min(bounds.min, world);
    bounds.max = glm::max(bounds.max, world);
  }
  return bounds;
}

}  // namespace

Result<CharacterDesc> toCharacterDesc(const ImportedCharacter& imported, std::string name,
                                      const ConvertOptions& options) {
  CharacterDesc character;
  DERMIS_ASSIGN_OR_RETURN(character.material, toCoreMaterial(imported.material, options));
  character.name = std::move(name);
  character.cage = imported.cage;
  character.modelToWorld = imported.meshToWorld;
  character.jointCount = uint32_t(imported.skeleton.skin.joints.size());
  return character;
}

Result<CharacterBounds> characterBounds(const CharacterDesc& character,
                                        std::span<const glm::mat4> jointMatrices) {
  const ControlMesh& cage = character.cage;
  if (!cage.isSkinned() || jointMatrices.empty()) return boxOf(cage.positions, character.modelToWorld);
  DERMIS_ASSIGN_OR_RETURN(SkinnedVertices posed,
                          skinVertices(cage.positions, {}, cage.joints, cage.weights, jointMatrices));
  return boxOf(posed.positions, character.modelToWorld);
}

}  // namespace dermis::import
