#include "scene_loader.h"

#include <filesystem>

#include "dermis/default_scene.h"
#include "dermis/import/gltf.h"

namespace dermis::examples {
namespace {

Scene defaultHead() {
  Scene scene;
  scene.character.name = "default-head";
  scene.character.cage = makeDefaultHeadCage();
  scene.character.material = makeDefaultHeadMaterial();
  return scene;
}

Result<Scene> importedScene(const SceneOptions& options) {
  import::ImportOptions importOptions;
  importOptions.flipUvOrigin = options.flipUv;
  importOptions.materialSidecar = options.material;
  DERMIS_ASSIGN_OR_RETURN(import::ImportedCharacter imported,
                          import::importGltf(options.scene, importOptions));
  Scene scene;
  DERMIS_ASSIGN_OR_RETURN(
      scene.character,
      import::toCharacterDesc(imported, std::filesystem::path(options.scene).stem().string()));
  scene.skeleton = std::move(imported.skeleton);
  if (!imported.animations.empty()) scene.animation = std::move(imported.animations.front());
  return scene;
}

}  // namespace

Result<Scene> loadScene(const SceneOptions& options) {
  Scene scene;
  if (options.scene.empty()) {
    scene = defaultHead();
  } else {
    DERMIS_ASSIGN_OR_RETURN(scene, importedScene(options));
  }
  scene.character.subdivision.level = options.level;
  DERMIS_ASSIGN_OR_RETURN(scene.bounds, import::characterBounds(scene.character, poseAt(scene, 0.0)));
  return scene;
}

std::vector<glm::mat4> poseAt(const Scene& scene, double seconds) {
  if (!scene.character.cage.isSkinned()) return {};
  const Animation* animation = scene.animation ? &*scene.animation : nullptr;
  return jointMatrices(scene.skeleton, evaluatePose(scene.skeleton, animation, seconds));
}

}  // namespace dermis::examples
