// The viewer's camera: orbits a target on a sphere, driven by mouse drags and the wheel.
#pragma once

#include <glm/glm.hpp>

#include "dermis/frame.h"

namespace dermis::view {

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};

  glm::vec3 centre() const { return 0.5f * (min + max); }
  float radius() const { return 0.5f * glm::length(max - min); }
};

// A direction as yaw about +Y and pitch above the horizon; (0, 0) is +Z, the way the heads face. Also steers
// the key light, so the camera and the light turn the same way under the same drag.
struct OrbitAngles {
  float yaw = 0.0f;    // radians, positive towards +X
  float pitch = 0.0f;  // radians, kept short of the poles so lookAt's up vector stays usable

  static OrbitAngles fromDirection(const glm::vec3& direction);
  glm::vec3 direction() const;
  // A drag of (dx, dy) window pixels: right turns the direction towards -X (the scene appears to turn right),
  // down raises it.
  void drag(float dx, float dy);
};

class OrbitCamera {
 public:
  // Looks at the bounds' centre from the front (+Z), slightly above, from just far enough for the box to fit
  // a view of width / height `aspect`.
  void frame(const Bounds& bounds, float aspect);
  void drag(float dx, float dy) { angles_.drag(dx, dy); }
  // Wheel steps: positive moves closer. Distance stays within 0.3 to 20 bounding radii.
  void zoom(float steps);

  // Depth in [0, 1] (perspectiveRH_ZO), as Camera requires; near and far hug the bounding sphere.
  Camera camera(float aspect) const;

 private:
  OrbitAngles angles_;
  glm::vec3 target_{0.0f};
  float radius_ = 1.0f;
  float distance_ = 3.0f;
};

}  // namespace dermis::view
