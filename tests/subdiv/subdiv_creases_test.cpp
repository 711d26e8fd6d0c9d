// Creases, boundaries and the remaining regression shapes: refinement succeeds and sharp features stay sharp.
#include "subdiv_test_util.h"

namespace dermis::test {
namespace {

// Distance from p to the segment [a, b].
float segmentDistance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
  const float t = glm::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0f, 1.0f);
  return glm::length(p - (a + t * (b - a)));
}

// How far the refined surface stays from the midpoint of a control edge: the distance from the midpoint to
// the nearest refined vertex (0 when the edge is a straight sharp crease).
float midpointGap(const std::vector<glm::vec3>& refined, const ControlMesh& cage, const EdgeCrease& edge) {
  const glm::vec3 mid = 0.5f * (cage.positions[edge.v0] + cage.positions[edge.v1]);
  return glm::length(refined[nearestIndex(refined, mid)] - mid);
}

TEST(SubdivCreases, InfinitelySharpCubeEdgesStayOnTheEdgeLines) {
  DERMIS_REQUIRE_ASSET("opensubdiv-shapes/catmark_cube.obj");
  const ControlMesh smooth = loadShape("catmark_cube.obj");
  const ControlMesh sharp = withAllEdgesCreased(smooth, 10.0f);
  ASSERT_EQ(sharp.creases.size(), 12u);
  for (bool limit : {false, true}) {
    for (uint32_t level = 1; level <= 4; ++level) {
      SCOPED_TRACE(std::string(limit ? "limit" : "points") + " level " + std::to_string(level));
      SubdivOptions options;
      options.level = level;
      options.limitPositions = limit;
      Result<RefinedTopology> sharpTopology = refine(sharp, options);
      Result<RefinedTopology> smoothTopology = refine(smooth, options);
      ASSERT_TRUE(sharpTopology.ok()) << sharpTopology.error().describe();
      ASSERT_TRUE(smoothTopology.ok());
      const std::vector<glm::vec3> sharpPoints = refinedPositions(*sharpTopology, sharp);
      const std::vector<glm::vec3> smoothPoints = refinedPositions(*smoothTopology, smooth);

      // Points that depend on both ends of one crease edge and nothing else are the refined crease: on the
      // line.
      size_t onEdges = 0;
      for (const EdgeCrease& edge : sharp.creases) {
        EXPECT_LT(midpointGap(sharpPoints, sharp, edge), 1e-5f);
        EXPECT_GT(midpointGap(smoothPoints, smooth, edge), 0.1f);
        for (size_t i = 0; i < sharpPoints.size(); ++i) {
          const StencilTable& s = sharpTopology->vertexStencils;
          size_t ends = 0, others = 0;
          for (uint32_t k = s.offsets[i]; k < s.offsets[i + 1]; ++k)
            ++(s.indices[k] == edge.v0 || s.indices[k] == edge.v1 ? ends : others);
          if (ends != 2 || others != 0) continue;
          ++onEdges;
          EXPECT_LT(segmentDistance(sharpPoints[i], sharp.positions[edge.v0], sharp.positions[edge.v1]),
                    1e-5f);
        }
      }
      // Each edge holds 2^L - 1 refined points strictly inside it (the corners depend on one vertex only).
      EXPECT_EQ(onEdges, 12u * ((1u << level) - 1));
    }
  }
}

TEST(SubdivCreases, SemiSharpCreasesAreSharperThanSmooth) {
  DERMIS_REQUIRE_ASSET("opensubdiv-shapes/catmark_cube_creases1.obj");
  const ControlMesh creased = loadShape("catmark_cube_creases1.obj");
  ASSERT_EQ(creased.creases.size(), 12u);
  ControlMesh smooth = creased;
  smooth.creases.clear();
  for (bool adaptive : {false, true}) {
    for (uint32_t level = 1; level <= 3; ++level) {
      SCOPED_TRACE(std::string(adaptive ? "adaptive" : "uniform") + " level " + std::to_string(level));
      SubdivOptions options;
      options.level = level;
      options.adaptive = adaptive;
      Result<RefinedTopology> creasedTopology = refine(creased, options);
      Result<RefinedTopology> smoothTopology = refine(smooth, options);
      ASSERT_TRUE(creasedTopology.ok()) << creasedTopology.error().describe();
      ASSERT_TRUE(smoothTopology.ok());
      const std::vector<glm::vec3> a = refinedPositions(*creasedTopology, creased);
      const std::vector<glm::vec3> b = refinedPositions(*smoothTopology, smooth);
      for (const EdgeCrease& edge : creased.creases) {
        if (edge.sharpness < 1.0f) continue;  // the file's one 0.1 crease is barely different from smooth
        EXPECT_LT(midpointGap(a, creased, edge), 0.5f * midpointGap(b, smooth, edge))
            << "crease " << edge.v0 << "-" << edge.v1;
      }
      ASSERT_TRUE(evaluate(*creasedTopology, creased.positions, creased.uvs).ok());
    }
  }
}

// Per refined vertex: its limit position and normal.
struct VertexFrames {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
};

VertexFrames framesOf(const ControlMesh& cage, const SubdivOptions& options) {
  Result<RefinedTopology> topology = refine(cage, options);
  EXPECT_TRUE(topology.ok()) << topology.error().describe();
  if (!topology.ok()) return {};
  Result<RenderMesh> mesh = evaluate(*topology, cage.positions, cage.uvs);
  EXPECT_TRUE(mesh.ok());
  VertexFrames frames{refinedPositions(*topology, cage),
                      std::vector<glm::vec3>(topology->refinedVertexCount())};
  for (size_t r = 0; r < mesh->vertexCount(); ++r)
    frames.normals[topology->renderVertexToVertex[r]] = mesh->normals[r];
  return frames;
}

TEST(SubdivCreases, AdaptiveIsExactOnSemiSharpCreases) {
  DERMIS_REQUIRE_ASSET("opensubdiv-shapes/catmark_cube_creases1.obj");
  const ControlMesh creased = loadShape("catmark_cube_creases1.obj");
  // Sharpness 5 has decayed to 0 after 5 levels, so limit masks at level 5 give the exact limit surface. The
  // level-2 vertices are among the level-5 ones (as vertex children), so their exact limits are in that set.
  SubdivOptions options;
  options.level = 5;
  const VertexFrames exact = framesOf(creased, options);
  options.level = 2;
  const VertexFrames uniform = framesOf(creased, options);
  options.adaptive = true;
  const VertexFrames adaptive = framesOf(creased, options);
  ASSERT_FALSE(exact.positions.empty() || uniform.positions.empty() || adaptive.positions.empty());

  EXPECT_LT(maxNearestDistance(adaptive.positions, exact.positions), 1e-5);
  float leastDot = 1.0f;
  for (size_t i = 0; i < adaptive.positions.size(); ++i)
    leastDot = std::min(
        leastDot,
        glm::dot(adaptive.normals[i], exact.normals[nearestIndex(exact.positions, adaptive.positions[i])]));
  EXPECT_GT(leastDot, 1.0f - 1e-4f);
  // At level 2 the limit masks still see sharpness 3 and treat the creases as infinitely sharp.
  EXPECT_GT(maxNearestDistance(uniform.positions, exact.positions), 1e-2);
}

TEST(SubdivCreases, NormalsOnSharpCreasesAverageBothSides) {
  DERMIS_REQUIRE_ASSET("opensubdiv-shapes/catmark_cube.obj");
  const ControlMesh sharp = withAllEdgesCreased(loadShape("catmark_cube.obj"), 10.0f);
  // Each cube face's outward normal, from its corners (faces are planar: the creases keep them flat).
  auto faceNormal = [&](size_t f) {
    const uint32_t* v = sharp.faceVertexIndices.data() + 4 * f;
    return glm::normalize(glm::cross(sharp.positions[v[1]] - sharp.positions[v[0]],
                                     sharp.positions[v[2]] - sharp.positions[v[0]]));
  };
  for (bool adaptive : {false, true}) {
    SCOPED_TRACE(adaptive ? "adaptive" : "uniform");
    SubdivOptions options;
    options.level = 2;
    options.adaptive = adaptive;
    const VertexFrames frames = framesOf(sharp, options);
    ASSERT_FALSE(frames.positions.empty());
    // The refined vertex at each edge's midpoint takes the bisector of the two faces' normals, not one
    // side's.
    size_t edges = 0;
    for (size_t f = 0; f < sharp.faceCount(); ++f)
      for (size_t g = f + 1; g < sharp.faceCount(); ++g) {
        const uint32_t *a = sharp.faceVertexIndices.data() + 4 * f,
                       *b = sharp.faceVertexIndices.data() + 4 * g;
        std::vector<uint32_t> shared;
        for (int i = 0; i < 4; ++i)
          for (int j = 0; j < 4; ++j)
            if (a[i] == b[j]) shared.push_back(a[i]);
        if (shared.size() != 2) continue;
        ++edges;
        const glm::vec3 mid = 0.5f * (sharp.positions[shared[0]] + sharp.positions[shared[1]]);
        const size_t v = nearestIndex(frames.positions, mid);
        ASSERT_LT(glm::length(frames.positions[v] - mid), 1e-5f);
        EXPECT_GT(glm::dot(frames.normals[v], glm::normalize(faceNormal(f) + faceNormal(g))), 1.0f - 1e-4f);
      }
    EXPECT_EQ(edges, 12u);
  }
}

TEST(SubdivCreases, PawnWithBoundaryAndCreases) {
  DERMIS_REQUIRE_ASSET("opensubdiv-shapes/catmark_pawn.obj");
  const ControlMesh pawn = loadShape("catmark_pawn.obj");
  ASSERT_EQ(pawn.creases.size(), 120u);
  for (bool adaptive : {false, true}) {
    SCOPED_TRACE(adaptive ? "adaptive" : "uniform");
    SubdivOptions options;
    options.level = 2;
    options.adaptive = adaptive;
    Result<RefinedTopology> topology = refine(pawn, options);
    ASSERT_TRUE(topology.ok()) << topology.error().describe();
    EXPECT_EQ(topology->triangleCount(), 2 * 16 * pawn.faceCount());
    Result<RenderMesh> mesh = evaluate(*topology, pawn.positions, pawn.uvs);
    ASSERT_TRUE(mesh.ok()) << mesh.error().describe();
    ASSERT_TRUE(validate(*mesh).ok());
  }
}

TEST(SubdivCreases, ToroidalTetAndRightHandedPanel) {
  for (const char* shape : {"catmark_toroidal_tet.obj", "catmark_righthanded.obj"}) {
    SCOPED_TRACE(shape);
    DERMIS_REQUIRE_ASSET(kShapes + std::string(shape));
    const ControlMesh cage = loadShape(shape);
    // Closed quad meshes: E = 2F, so V - F is the Euler characteristic at every level (tet: genus 3).
    const long euler = long(cage.positions.size()) - long(cage.faceCount());
    for (uint32_t level = 1; level <= 3; ++level) {
      SubdivOptions options;
      options.level = level;
      Result<RefinedTopology> topology = refine(cage, options);
      ASSERT_TRUE(topology.ok()) << topology.error().describe();
      EXPECT_EQ(long(topology->refinedVertexCount()) - long(topology->triangleCount() / 2), euler);
      Result<RenderMesh> mesh = evaluate(*topology, cage.positions, cage.uvs);
      ASSERT_TRUE(mesh.ok()) << mesh.error().describe();
      // Refinement stays inside the cage's bounding box (Catmull-Clark points are convex combinations).
      glm::vec3 lo(1e30f), hi(-1e30f);
      for (const glm::vec3& p : cage.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
      for (const glm::vec3& p : mesh->positions) {
        ASSERT_TRUE(glm::all(glm::greaterThanEqual(p, lo - 1e-5f)) &&
                    glm::all(glm::lessThanEqual(p, hi + 1e-5f)));
      }
    }
  }
}

}  // namespace
}  // namespace dermis::test
