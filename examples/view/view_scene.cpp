#include "scene_loader.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include "dermis/default_scene.h"
#include "dermis/import/gltf.h"
#include "dermis/import/material_convert.h"

namespace dermis::view {
namespace {

// Light-texture texels per side: the resolution of 1K skin maps such as the Lee Perry-Smith head's (8 MiB of
// RGBA16F). It sets most of a frame's cost on llvmpipe, where the texture-space passes dominate.
constexpr uint32_t kLightTextureSize = 1024;

Bounds boundsOf(const std::vector<glm::vec3>& positions, const glm::mat4& toWorld) {
  Bounds bounds{glm::vec3(std::numeric_limits<float>::max()),
                glm::vec3(std::numeric_limits<float>::lowest())};
  for (const glm::vec3& p : positions) {
    const glm::vec3 world = glm::vec3(toWorld * glm::vec4(p, 1.0f));
    bounds.min = glm::min(bounds.min, world);
    bounds.max = glm::max(bounds.max, world);
  }
  return bounds;
}

Scene defaultScene(const Options& options) {
  Scene scene;
  scene.character.name = "default-head";
  scene.character.cage = makeDefaultHeadCage();
  scene.character.material = makeDefaultHeadMaterial();
  scene.character.subdivision.level = options.level;
  scene.bounds = boundsOf(scene.character.cage.positions, scene.character.modelToWorld);
  scene.description = "default head, level " + std::to_string(options.level);
  return scene;
}

Result<Scene> importedScene(const Options& options) {
  import::ImportOptions importOptions;
  importOptions.flipUvOrigin = options.flipUv;
  importOptions.materialSidecar = options.material;
  DERMIS_ASSIGN_OR_RETURN(import::ImportedCharacter imported,
                          import::importGltf(options.scene, importOptions));

  Scene scene;
  scene.character.name = std::filesystem::path(options.scene).stem().string();
  DERMIS_ASSIGN_OR_RETURN(scene.character.material, import::toCoreMaterial(imported.material));
  scene.character.cage = std::move(imported.cage);
  scene.character.subdivision.level = options.level;
  scene.character.modelToWorld = imported.meshToWorld;
  scene.character.jointCount = uint32_t(imported.skeleton.skin.joints.size());
  scene.skeleton = std::move(imported.skeleton);
  if (!imported.animations.empty()) scene.animation = std::move(imported.animations.front());

  scene.description = scene.character.name + ": " + std::to_string(scene.character.cage.positions.size()) +
                      " vertices, level " + std::to_string(options.level);
  if (scene.character.cage.isSkinned()) {
    scene.description += ", " + std::to_string(scene.character.jointCount) + " joints";
    DERMIS_ASSIGN_OR_RETURN(SkinnedVertices skinned,
                            skinVertices(scene.character.cage.positions, {}, scene.character.cage.joints,
                                         scene.character.cage.weights, poseAt(scene, 0.0)));
    scene.bounds = boundsOf(skinned.positions, scene.character.modelToWorld);
  } else {
    scene.bounds = boundsOf(scene.character.cage.positions, scene.character.modelToWorld);
  }
  if (scene.animation)
    scene.description += ", playing " + (scene.animation->name.empty() ? std::string("animation 0")
                                                                       : "'" + scene.animation->name + "'");
  return scene;
}

}  // namespace

Result<Scene> loadScene(const Options& options) {
  Result<Scene> scene = options.scene.empty() ? Result<Scene>(defaultScene(options)) : importedScene(options);
  if (scene.ok()) {
    scene->character.lightTextureWidth = kLightTextureSize;
    scene->character.lightTextureHeight = kLightTextureSize;
  }
  return scene;
}

std::vector<glm::mat4> poseAt(const Scene& scene, double seconds) {
  const Animation* animation = scene.animation ? &*scene.animation : nullptr;
  const double duration = animation ? animation->duration() : 0.0;
  const double time = duration > 0.0 ? std::fmod(seconds, duration) : 0.0;
  return jointMatrices(scene.skeleton, evaluatePose(scene.skeleton, animation, time));
}

}  // namespace dermis::view
