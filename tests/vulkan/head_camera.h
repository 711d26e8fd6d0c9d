// A camera framing a cage from the front-right, as dermis-render frames its scenes.
#pragma once

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

#include "dermis/frame.h"
#include "dermis/mesh.h"

namespace dermis::vulkan_test {

inline Camera headCamera(const ControlMesh& cage) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& p : cage.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const glm::vec3 center = 0.5f * (lo + hi);
  const float radius = 0.5f * glm::length(hi - lo);
  const float fovY = glm::radians(30.0f);
  const float distance = radius / std::sin(0.5f * fovY) * 1.05f;
  Camera camera;
  camera.position = center + glm::normalize(glm::vec3(0.3f, 0.12f, 1.0f)) * distance;
  camera.view = glm::lookAt(camera.position, center, glm::vec3(0, 1, 0));
  camera.projection = glm::perspectiveRH_ZO(fovY, 1.0f, distance * 0.05f, distance * 3.0f);
  return camera;
}

}  // namespace dermis::vulkan_test
