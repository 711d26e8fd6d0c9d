#include "scene.h"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include "dermis/default_scene.h"
#include "scene_loader.h"

namespace dermis::render {

Result<Scene> loadScene(const Options& options) {
  DERMIS_ASSIGN_OR_RETURN(examples::Scene loaded, examples::loadScene({options.scene, options.flipUv,
                                                                       options.material, options.level}));
  Scene scene;
  scene.lights = makeDefaultLights();
  scene.jointMatrices = examples::poseAt(loaded, options.time);
  scene.character = std::move(loaded.character);
  scene.character.lightTextureWidth = scene.character.lightTextureHeight = options.lightTexture;
  DERMIS_ASSIGN_OR_RETURN(const import::CharacterBounds bounds,
                          import::characterBounds(scene.character, scene.jointMatrices));
  scene.boundsCenter = bounds.centre();
  scene.boundsRadius = std::max(bounds.radius(), 1e-6f);
  return scene;
}

Camera frameCamera(const Scene& scene, uint32_t width, uint32_t height) {
  const float fovY = glm::radians(30.0f);
  const float distance = scene.boundsRadius / std::sin(0.5f * fovY) * 1.05f;
  const glm::vec3 direction = glm::normalize(glm::vec3(0.3f, 0.12f, 1.0f));
  Camera camera;
  camera.position = scene.boundsCenter + direction * distance;
  camera.view = glm::lookAt(camera.position, scene.boundsCenter, glm::vec3(0, 1, 0));
  camera.projection =
      glm::perspectiveRH_ZO(fovY, float(width) / float(height), distance * 0.05f, distance * 3.0f);
  return camera;
}

}  // namespace dermis::render
