#include "view_scene.h"

#include <cmath>

#include "scene_loader.h"

namespace dermis::view {
namespace {

// Light-texture texels per side: the resolution of 1K skin maps such as the Lee Perry-Smith head's (8 MiB of
// RGBA16F). It sets most of a frame's cost on llvmpipe, where the texture-space passes dominate.
constexpr uint32_t kLightTextureSize = 1024;

std::string describe(const examples::Scene& scene, const Options& options) {
  const CharacterDesc& c = scene.character;
  if (options.scene.empty()) return "default head, level " + std::to_string(options.level);
  std::string description = c.name + ": " + std::to_string(c.cage.positions.size()) + " vertices, level " +
                            std::to_string(options.level);
  if (c.cage.isSkinned()) description += ", " + std::to_string(c.jointCount) + " joints";
  if (scene.animation)
    description += ", playing " + (scene.animation->name.empty() ? std::string("animation 0")
                                                                 : "'" + scene.animation->name + "'");
  return description;
}

}  // namespace

Result<Scene> loadScene(const Options& options) {
  DERMIS_ASSIGN_OR_RETURN(examples::Scene loaded, examples::loadScene({options.scene, options.flipUv,
                                                                       options.material, options.level}));
  Scene scene;
  scene.description = describe(loaded, options);
  scene.bounds = {loaded.bounds.min, loaded.bounds.max};
  scene.character = std::move(loaded.character);
  scene.character.lightTextureWidth = kLightTextureSize;
  scene.character.lightTextureHeight = kLightTextureSize;
  scene.skeleton = std::move(loaded.skeleton);
  scene.animation = std::move(loaded.animation);
  return scene;
}

std::vector<glm::mat4> poseAt(const Scene& scene, double seconds) {
  if (!scene.character.cage.isSkinned()) return {};
  const Animation* animation = scene.animation ? &*scene.animation : nullptr;
  const double duration = animation ? animation->duration() : 0.0;
  const double time = duration > 0.0 ? std::fmod(seconds, duration) : 0.0;
  return jointMatrices(scene.skeleton, evaluatePose(scene.skeleton, animation, time));
}

}  // namespace dermis::view
