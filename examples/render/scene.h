// The character dermis-render draws: the embedded default head, or one imported from glTF, with a camera that
// frames it.
#pragma once

#include <vector>

#include "dermis/frame.h"
#include "dermis/lights.h"
#include "dermis/renderer.h"
#include "options.h"

namespace dermis::render {

struct Scene {
  CharacterDesc character;
  std::vector<glm::mat4> jointMatrices;  // the pose at --time, for skinned scenes
  std::vector<Light> lights;
  glm::vec3 boundsCenter{0.0f};
  float boundsRadius = 1.0f;
};

Result<Scene> loadScene(const Options& options);

// A camera looking at the bounds from the front (+Z), slightly from the right and above.
Camera frameCamera(const Scene& scene, uint32_t width, uint32_t height);

}  // namespace dermis::render
