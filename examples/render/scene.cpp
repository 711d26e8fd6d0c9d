#include "scene.h"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include "dermis/animation.h"
#include "dermis/default_scene.h"
#include "dermis/import/gltf.h"
#include "dermis/import/material_convert.h"
#include "dermis/skeleton.h"

namespace dermis::render {
namespace {

void setBounds(Scene& scene, const std::vector<glm::vec3>& points, const glm::mat4& transform) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& p : points) {
    const glm::vec3 w = glm::vec3(transform * glm::vec4(p, 1.0f));
    lo = glm::min(lo, w);
    hi = glm::max(hi, w);
  }
  scene.boundsCenter = 0.5f * (lo + hi);
  scene.boundsRadius = std::max(0.5f * glm::length(hi - lo), 1e-6f);
}

}  // namespace

Result<Scene> loadScene(const Options& options) {
  Scene scene;
  scene.lights = makeDefaultLights();
  CharacterDesc& c = scene.character;
  c.subdivision.level = options.level;
  c.lightTextureWidth = c.lightTextureHeight = options.lightTexture;
  if (options.scene.empty()) {
    c.name = "default-head";
    c.cage = makeDefaultHeadCage();
    c.material = makeDefaultHeadMaterial();
    setBounds(scene, c.cage.positions, c.modelToWorld);
    return scene;
  }

  import::ImportOptions importOptions;
  importOptions.flipUvOrigin = options.flipUv;
  importOptions.materialSidecar = options.material;
  DERMIS_ASSIGN_OR_RETURN(import::ImportedCharacter imported,
                          import::importGltf(options.scene, importOptions));
  c.name = std::filesystem::path(options.scene).stem().string();
  c.cage = std::move(imported.cage);
  c.modelToWorld = imported.meshToWorld;
  c.jointCount = uint32_t(imported.skeleton.skin.joints.size());
  DERMIS_ASSIGN_OR_RETURN(c.material, import::toCoreMaterial(imported.material));
  if (c.jointCount > 0) {
    const Animation* animation = imported.animations.empty() ? nullptr : &imported.animations[0];
    scene.jointMatrices =
        jointMatrices(imported.skeleton, evaluatePose(imported.skeleton, animation, options.time));
    DERMIS_ASSIGN_OR_RETURN(SkinnedVertices posed, skinVertices(c.cage.positions, {}, c.cage.joints,
                                                                c.cage.weights, scene.jointMatrices));
    setBounds(scene, posed.positions, c.modelToWorld);
  } else {
    setBounds(scene, c.cage.positions, c.modelToWorld);
  }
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
