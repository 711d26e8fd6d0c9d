// The reference's irradiance: the GPU pass's light model with exact ray-cast shadows of the key light.
#include <gtest/gtest.h>

#include "dermis/reference/irradiance.h"
#include "dermis/reference/triangle_bvh.h"

namespace dermis::reference {
namespace {

// A 2 x 2 mm occluder square at z = 1, over the origin.
TriangleBvh occluder() {
  const std::vector<glm::dvec3> positions{{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};
  const std::vector<uint32_t> indices{0, 1, 2, 0, 2, 3};
  return TriangleBvh::build(positions, indices);
}

TEST(TriangleBvh, SegmentsHitOnlyWithinTheirRange) {
  const TriangleBvh bvh = occluder();
  EXPECT_TRUE(bvh.occluded({0.3, 0.2, 0}, {0, 0, 1}, 0.0, 10.0));
  EXPECT_FALSE(bvh.occluded({0.3, 0.2, 0}, {0, 0, 1}, 0.0, 0.5));  // stops short
  EXPECT_FALSE(bvh.occluded({0.3, 0.2, 0}, {0, 0, -1}, 0.0, 10.0));
  EXPECT_FALSE(bvh.occluded({1.5, 0.0, 0}, {0, 0, 1}, 0.0, 10.0));
  EXPECT_TRUE(bvh.occluded({0.3, 0.2, 2}, {0, 0, -1}, 0.0, 10.0));  // back face too
}

TEST(TriangleBvh, ManyTrianglesAgreeWithBruteForce) {
  // A strip of 1000 small triangles along x at z = 1: a ray hits exactly when it passes under one.
  std::vector<glm::dvec3> positions;
  std::vector<uint32_t> indices;
  for (int i = 0; i < 1000; ++i) {
    const double x = i * 0.01;
    const uint32_t base = uint32_t(positions.size());
    positions.insert(positions.end(), {{x, 0, 1}, {x + 0.005, 0, 1}, {x, 0.005, 1}});
    indices.insert(indices.end(), {base, base + 1, base + 2});
  }
  const TriangleBvh bvh = TriangleBvh::build(positions, indices);
  for (int i = 0; i < 1000; ++i) {
    const double x = i * 0.01;
    EXPECT_TRUE(bvh.occluded({x + 0.001, 0.001, 0}, {0, 0, 1}, 0.0, 5.0)) << i;
    EXPECT_FALSE(bvh.occluded({x + 0.004, 0.004, 0}, {0, 0, 1}, 0.0, 5.0)) << i;  // outside the hypotenuse
  }
}

TEST(Irradiance, MatchesTheGpuLightModel) {
  Light key;
  key.type = LightType::Directional;
  key.direction = {0, 0, 2};  // not unit: normalised as the shader does
  key.color = {1.0f, 0.5f, 0.25f};
  key.intensity = 2.0f;
  key.castsShadows = true;
  Light point;
  point.type = LightType::Point;
  point.position = {0.0f, 0.0f, 0.002f};  // world units: 2 mm at 1000 mm per unit
  point.intensity = 1e-6f;
  const std::vector<Light> lights{key, point};
  const TriangleBvh bvh = occluder();
  IrradianceOptions options;
  options.faceShadowFactor = 0.75;
  const IrradianceModel model(lights, 1000.0, &bvh, options);
  // Under the occluder: the key is 75 % shadowed; the point light at 2 mm (0.002 units) is below the occluder
  // and adds intensity / distance^2 in world units.
  const glm::dvec3 under = model.at({0.5, 0, 0}, {0, 0, 1}, 1e-6);
  const glm::dvec3 toPoint = glm::dvec3(point.position) - glm::dvec3(0.0005, 0.0, 0.0);
  const double pointE = double(1e-6f) / glm::dot(toPoint, toPoint) * (toPoint.z / glm::length(toPoint));
  EXPECT_NEAR(under.x, 2.0 * 0.25 + pointE, 1e-9);
  EXPECT_NEAR(under.y, 1.0 * 0.25 + pointE, 1e-9);
  // Beyond it: fully lit.
  const glm::dvec3 lit = model.at({3.0, 0, 0}, {0, 0, 1}, 1e-6);
  const glm::dvec3 toPointLit = glm::dvec3(point.position) - glm::dvec3(0.003, 0.0, 0.0);
  EXPECT_NEAR(
      lit.z,
      0.5 + double(1e-6f) / glm::dot(toPointLit, toPointLit) * (toPointLit.z / glm::length(toPointLit)),
      1e-9);
  // Shadows off: the key is unshadowed everywhere.
  options.shadows = false;
  const IrradianceModel unshadowed(lights, 1000.0, &bvh, options);
  EXPECT_NEAR(unshadowed.at({0.5, 0, 0}, {0, 0, 1}, 1e-6).x, 2.0 + pointE, 1e-9);
}

}  // namespace
}  // namespace dermis::reference
