// Uniform refinement of catmark_cube against OpenSubdiv's Hbr baselines, which hold level-L points (not limit
// positions) and are numbered one lower than the steps they took: baseline/catmark_cube_levelK.obj is K+1
// steps.
#include <iostream>

#include "subdiv_test_util.h"

namespace dermis::test {
namespace {

TEST(SubdivBaseline, CatmarkCubeLevelPointsMatchHbr) {
  DERMIS_REQUIRE_ASSET("opensubdiv-shapes/catmark_cube.obj");
  const ControlMesh cage = loadShape("catmark_cube.obj");
  for (uint32_t steps = 1; steps <= 5; ++steps) {
    SCOPED_TRACE("steps " + std::to_string(steps));
    const std::string baselineFile = "baseline/catmark_cube_level" + std::to_string(steps - 1) + ".obj";
    DERMIS_REQUIRE_ASSET(kShapes + baselineFile);
    const ControlMesh baseline = loadShape(baselineFile);

    SubdivOptions options;
    options.level = steps;
    options.limitPositions = false;
    Result<RefinedTopology> topology = refine(cage, options);
    ASSERT_TRUE(topology.ok()) << topology.error().describe();
    EXPECT_EQ(topology->scheme, SubdivScheme::CatmullClark);
    EXPECT_EQ(topology->refinedVertexCount(), baseline.positions.size());
    EXPECT_EQ(topology->triangleCount(), 2 * baseline.faceCount());  // every refined quad is two triangles

    const std::vector<glm::vec3> points = refinedPositions(*topology, cage);
    EXPECT_LT(maxNearestDistance(points, baseline.positions), 1e-5);
    EXPECT_LT(maxNearestDistance(baseline.positions, points), 1e-5);
    std::cout << "catmark_cube, " << steps << " steps: " << topology->refinedVertexCount() << " vertices, "
              << topology->triangleCount() << " triangles, " << topology->renderVertexCount()
              << " render vertices; baseline " << baseline.positions.size() << " vertices, "
              << baseline.faceCount() << " quads\n";
  }
}

TEST(SubdivBaseline, LimitPositionsAreNotTheLevelPoints) {
  DERMIS_REQUIRE_ASSET("opensubdiv-shapes/catmark_cube.obj");
  const ControlMesh cage = loadShape("catmark_cube.obj");
  SubdivOptions options;
  options.level = 2;
  Result<RefinedTopology> limit = refine(cage, options);
  options.limitPositions = false;
  Result<RefinedTopology> points = refine(cage, options);
  ASSERT_TRUE(limit.ok() && points.ok());
  ASSERT_EQ(limit->refinedVertexCount(), points->refinedVertexCount());
  const std::vector<glm::vec3> a = refinedPositions(*limit, cage), b = refinedPositions(*points, cage);
  // The same vertices, pushed to the limit surface: a visible move at level 2.
  double largest = 0.0;
  for (size_t i = 0; i < a.size(); ++i) largest = std::max(largest, double(glm::length(a[i] - b[i])));
  EXPECT_GT(largest, 1e-2);
}

TEST(SubdivBaseline, CountsPerLevel) {
  DERMIS_REQUIRE_ASSET("opensubdiv-shapes/catmark_cube.obj");
  const ControlMesh cage = loadShape("catmark_cube.obj");
  for (uint32_t level = 0; level <= 4; ++level) {
    SubdivOptions options;
    options.level = level;
    Result<RefinedTopology> topology = refine(cage, options);
    ASSERT_TRUE(topology.ok()) << topology.error().describe();
    // Closed quad mesh of genus 0: F = 6 * 4^L, V = F + 2.
    const size_t faces = 6u << (2 * level);
    EXPECT_EQ(topology->triangleCount(), 2 * faces);
    EXPECT_EQ(topology->refinedVertexCount(), faces + 2);
    std::cout << "catmark_cube level " << level << ": " << topology->refinedVertexCount() << " vertices, "
              << topology->refinedUvCount() << " uvs, " << topology->triangleCount() << " triangles, "
              << topology->renderVertexCount() << " render vertices\n";
  }
}

}  // namespace
}  // namespace dermis::test
