#include "orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace dermis::view {
namespace {

constexpr float kFovY = glm::radians(30.0f);
constexpr float kRadiansPerPixel = 0.008f;
constexpr float kMaxPitch = 1.45f;  // about 83 degrees
constexpr float kZoomPerStep = 0.9f;
constexpr float kFrameMargin = 1.1f;

}  // namespace

OrbitAngles OrbitAngles::fromDirection(const glm::vec3& direction) {
  const glm::vec3 d = glm::normalize(direction);
  return {std::atan2(d.x, d.z), std::asin(std::clamp(d.y, -1.0f, 1.0f))};
}

glm::vec3 OrbitAngles::direction() const {
  return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
}

void OrbitAngles::drag(float dx, float dy) {
  yaw -= dx * kRadiansPerPixel;
  pitch = std::clamp(pitch + dy * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::frame(const Bounds& bounds, float aspect) {
  target_ = bounds.centre();
  radius_ = std::max(bounds.radius(), 1e-4f);
  angles_ = {0.0f, 0.1f};
  // The box's near face must fit the vertical and the horizontal field of view; the margin keeps the
  // silhouette off the window's edges. A bounding sphere would frame tall, thin characters far too small.
  const glm::vec3 half = 0.5f * (bounds.max - bounds.min);
  const float tanHalfFovY = std::tan(0.5f * kFovY);
  const float fit = std::max(half.y / tanHalfFovY, half.x / (tanHalfFovY * aspect));
  distance_ = std::clamp(kFrameMargin * fit + half.z, 0.3f * radius_, 20.0f * radius_);
}

void OrbitCamera::zoom(float steps) {
  distance_ = std::clamp(distance_ * std::pow(kZoomPerStep, steps), 0.3f * radius_, 20.0f * radius_);
}

Camera OrbitCamera::camera(float aspect) const {
  Camera camera;
  camera.position = target_ + distance_ * angles_.direction();
  camera.view = glm::lookAt(camera.position, target_, glm::vec3(0.0f, 1.0f, 0.0f));
  const float nearPlane = std::max(distance_ - 1.5f * radius_, 0.01f * radius_);
  const float farPlane = distance_ + 1.5f * radius_;
  camera.projection = glm::perspectiveRH_ZO(kFovY, aspect, nearPlane, farPlane);
  return camera;
}

}  // namespace dermis::view
