// dermis-view's orbit camera: framing keeps the whole character in view at any aspect, and drags turn the way
// the viewer's help says.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/glm.hpp>

#include "orbit_camera.h"

namespace dermis::view {
namespace {

// Every corner of `bounds` lands inside the clip volume (x, y in [-1, 1], depth in [0, 1]).
::testing::AssertionResult inView(const Camera& camera, const Bounds& bounds) {
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? bounds.max.x : bounds.min.x, (corner & 2) ? bounds.max.y : bounds.min.y,
                      (corner & 4) ? bounds.max.z : bounds.min.z);
    const glm::vec4 clip = camera.projection * camera.view * glm::vec4(p, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    if (clip.w <= 0.0f || std::abs(ndc.x) > 1.0f || std::abs(ndc.y) > 1.0f || ndc.z < 0.0f || ndc.z > 1.0f)
      return ::testing::AssertionFailure()
             << "corner " << corner << " at ndc (" << ndc.x << ", " << ndc.y << ", " << ndc.z << ")";
  }
  return ::testing::AssertionSuccess();
}

// The framed box fills a fair part of the view along its tighter axis, rather than sitting small in the
// middle.
float largestExtentInNdc(const Camera& camera, const Bounds& bounds) {
  glm::vec2 lo(1e9f), hi(-1e9f);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? bounds.max.x : bounds.min.x, (corner & 2) ? bounds.max.y : bounds.min.y,
                      (corner & 4) ? bounds.max.z : bounds.min.z);
    const glm::vec4 clip = camera.projection * camera.view * glm::vec4(p, 1.0f);
    lo = glm::min(lo, glm::vec2(clip) / clip.w);
    hi = glm::max(hi, glm::vec2(clip) / clip.w);
  }
  return std::max(hi.x - lo.x, hi.y - lo.y);
}

TEST(OrbitCamera, FramesHeadsTallFiguresAndWideBustsAtAnyAspect) {
  const Bounds shapes[] = {
      {{-0.09f, -0.13f, -0.11f}, {0.09f, 0.13f, 0.11f}},  // the default head
      {{-0.4f, 0.0f, -0.2f}, {0.4f, 1.5f, 0.2f}},         // a standing figure
      {{-4.3f, -4.0f, -2.6f}, {4.3f, 4.0f, 2.6f}},        // the Lee Perry-Smith bust
  };
  for (const Bounds& bounds : shapes)
    for (float aspect : {16.0f / 9.0f, 1.0f, 9.0f / 16.0f}) {
      OrbitCamera camera;
      camera.frame(bounds, aspect);
      EXPECT_TRUE(inView(camera.camera(aspect), bounds)) << "aspect " << aspect;
      EXPECT_GT(largestExtentInNdc(camera.camera(aspect), bounds), 1.4f) << "aspect " << aspect;
    }
}

TEST(OrbitCamera, StartsInFrontAndDragsTurnTheScene) {
  const Bounds bounds{{-1.0f, -1.0f, -1.0f}, {1.0f, 1.0f, 1.0f}};
  OrbitCamera camera;
  camera.frame(bounds, 1.0f);
  const glm::vec3 front = camera.camera(1.0f).position;
  EXPECT_GT(front.z, 0.0f);
  EXPECT_NEAR(front.x, 0.0f, 1e-5f);

  camera.drag(50.0f, 0.0f);  // right: the camera swings to -X, so the scene turns right
  EXPECT_LT(camera.camera(1.0f).position.x, -0.1f);
  const float heightBefore = camera.camera(1.0f).position.y;
  camera.drag(0.0f, 50.0f);  // down: the camera rises
  EXPECT_GT(camera.camera(1.0f).position.y, heightBefore + 0.1f);
}

TEST(OrbitCamera, ZoomStaysBetweenLimits) {
  const Bounds bounds{{-1.0f, -1.0f, -1.0f}, {1.0f, 1.0f, 1.0f}};
  const float radius = bounds.radius();
  OrbitCamera camera;
  camera.frame(bounds, 1.0f);
  const float start = glm::length(camera.camera(1.0f).position);
  camera.zoom(1.0f);
  EXPECT_LT(glm::length(camera.camera(1.0f).position), start);
  camera.zoom(1000.0f);
  EXPECT_NEAR(glm::length(camera.camera(1.0f).position), 0.3f * radius, 1e-4f);
  camera.zoom(-1000.0f);
  EXPECT_NEAR(glm::length(camera.camera(1.0f).position), 20.0f * radius, 1e-3f);
}

TEST(OrbitAngles, RoundTripsDirectionsAndKeepsOffThePoles) {
  const glm::vec3 key = glm::normalize(glm::vec3(0.55f, 0.55f, 0.75f));
  const glm::vec3 back = OrbitAngles::fromDirection(key).direction();
  EXPECT_NEAR(glm::distance(key, back), 0.0f, 1e-5f);
  OrbitAngles angles;
  angles.drag(0.0f, 1e6f);
  EXPECT_LT(angles.direction().y, 0.999f);
  EXPECT_GT(angles.direction().y, 0.98f);
}

}  // namespace
}  // namespace dermis::view
