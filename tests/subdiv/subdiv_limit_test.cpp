// Limit positions and normals against closed-form references: the bicubic B-spline of a regular mesh, the
// classic limit-point formulas at extraordinary vertices, and the adaptive (patch table) path against the
// uniform (limit mask) one.
#include <set>

#include "subdiv_test_util.h"

namespace dermis::test {
namespace {

// catmark_torus is an 8 x 4 periodic grid: vertex (r, j) is r * 4 + j (checked below).
constexpr int kRings = 8, kAround = 4;

glm::dvec3 torusVertex(const ControlMesh& cage, int r, int j) {
  return glm::dvec3(
      cage.positions[size_t(((r % kRings + kRings) % kRings) * kAround + (j % kAround + kAround) % kAround)]);
}

// Uniform cubic B-spline basis and its derivative at t in [0, 1).
void bspline(double t, double b[4], double d[4]) {
  const double s = 1.0 - t;
  b[0] = s * s * s / 6.0;
  b[1] = (3.0 * t * t * t - 6.0 * t * t + 4.0) / 6.0;
  b[2] = (-3.0 * t * t * t + 3.0 * t * t + 3.0 * t + 1.0) / 6.0;
  b[3] = t * t * t / 6.0;
  d[0] = -s * s / 2.0;
  d[1] = (3.0 * t * t - 4.0 * t) / 2.0;
  d[2] = (-3.0 * t * t + 2.0 * t + 1.0) / 2.0;
  d[3] = t * t / 2.0;
}

struct SurfacePoint {
  glm::vec3 position;
  glm::vec3 normal;  // unit, orientation not fixed
};

// The torus's limit surface evaluated directly as a bicubic B-spline over its control grid, at grid
// parameters (u, w) = (r + fu, j + fw).
SurfacePoint torusBspline(const ControlMesh& cage, int r, int j, double fu, double fw) {
  double bu[4], du[4], bw[4], dw[4];
  bspline(fu, bu, du);
  bspline(fw, bw, dw);
  glm::dvec3 p(0.0), pu(0.0), pw(0.0);
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      const glm::dvec3 c = torusVertex(cage, r - 1 + a, j - 1 + b);
      p += bu[a] * bw[b] * c;
      pu += du[a] * bw[b] * c;
      pw += bu[a] * dw[b] * c;
    }
  return {glm::vec3(p), glm::vec3(glm::normalize(glm::cross(pu, pw)))};
}

TEST(SubdivLimit, RegularTorusMatchesBicubicBspline) {
  DERMIS_REQUIRE_ASSET("opensubdiv-shapes/catmark_torus.obj");
  const ControlMesh cage = loadShape("catmark_torus.obj");
  ASSERT_EQ(cage.positions.size(), size_t(kRings * kAround));
  for (int r = 0; r < kRings; ++r)
    for (int j = 0; j < kAround; ++j) {
      const size_t f = size_t(r * kAround + j);
      const std::vector<uint32_t> face(cage.faceVertexIndices.begin() + 4 * f,
                                       cage.faceVertexIndices.begin() + 4 * f + 4);
      const auto at = [](int rr, int jj) { return uint32_t((rr % kRings) * kAround + jj % kAround); };
      ASSERT_EQ(face, (std::vector<uint32_t>{at(r + 1, j), at(r + 1, j + 1), at(r, j + 1), at(r, j)}));
    }

  for (bool adaptive : {false, true}) {
    SCOPED_TRACE(adaptive ? "adaptive" : "uniform");
    const uint32_t level = 2, steps = 1u << level;
    SubdivOptions options;
    options.level = level;
    options.adaptive = adaptive;
    Result<RefinedTopology> topology = refine(cage, options);
    ASSERT_TRUE(topology.ok()) << topology.error().describe();
    Result<RenderMesh> mesh = evaluate(*topology, cage.positions, cage.uvs);
    ASSERT_TRUE(mesh.ok()) << mesh.error().describe();

    // Every level-L vertex of a regular mesh is the B-spline at a dyadic grid parameter, and vice versa.
    std::vector<SurfacePoint> expected;
    for (int r = 0; r < kRings; ++r)
      for (int j = 0; j < kAround; ++j)
        for (uint32_t a = 0; a < steps; ++a)
          for (uint32_t b = 0; b < steps; ++b)
            expected.push_back(torusBspline(cage, r, j, double(a) / steps, double(b) / steps));
    std::vector<glm::vec3> expectedPositions;
    for (const SurfacePoint& p : expected) expectedPositions.push_back(p.position);
    const std::vector<glm::vec3> limit = refinedPositions(*topology, cage);
    ASSERT_EQ(limit.size(), expected.size());
    EXPECT_LT(maxNearestDistance(limit, expectedPositions), 1e-5);
    EXPECT_LT(maxNearestDistance(expectedPositions, limit), 1e-5);

    // Limit normals are the B-spline's normals (up to the grid's orientation, which is fixed by the winding).
    for (const SurfacePoint& p : expected) {
      const size_t r = nearestIndex(mesh->positions, p.position);
      EXPECT_GT(std::abs(glm::dot(mesh->normals[r], p.normal)), 1.0f - 1e-5f);
    }
    // Outward: the tube's centre line is the unit circle in the y = 0 plane (its control rings have radii
    // 0.646 and 1.354 and y = +-0.354), and its cross-section is convex around it.
    for (size_t i = 0; i < mesh->positions.size(); ++i) {
      const glm::vec3 p = mesh->positions[i];
      const glm::vec3 centre = glm::normalize(glm::vec3(p.x, 0.0f, p.z));
      EXPECT_GT(glm::dot(mesh->normals[i], p - centre), 0.0f) << "normal " << i << " points inward";
    }
  }
}

// The limit of a control vertex of valence n in an all-quad Catmull-Clark mesh: (n^2 v + 4 sum(edge
// neighbours)
// + sum(face-opposite vertices)) / (n (n + 5)).
std::vector<glm::vec3> catmarkVertexLimits(const ControlMesh& cage) {
  std::vector<std::set<uint32_t>> edgeNeighbours(cage.positions.size());
  std::vector<glm::dvec3> faceSum(cage.positions.size(), glm::dvec3(0.0));
  for (size_t f = 0; f < cage.faceCount(); ++f) {
    const uint32_t* face = cage.faceVertexIndices.data() + 4 * f;
    for (int i = 0; i < 4; ++i) {
      edgeNeighbours[face[i]].insert({face[(i + 1) % 4], face[(i + 3) % 4]});
      faceSum[face[i]] += glm::dvec3(cage.positions[face[(i + 2) % 4]]);
    }
  }
  std::vector<glm::vec3> limits;
  for (size_t v = 0; v < cage.positions.size(); ++v) {
    const double n = double(edgeNeighbours[v].size());
    glm::dvec3 edgeSum(0.0);
    for (uint32_t e : edgeNeighbours[v]) edgeSum += glm::dvec3(cage.positions[e]);
    limits.push_back(
        glm::vec3((n * n * glm::dvec3(cage.positions[v]) + 4.0 * edgeSum + faceSum[v]) / (n * (n + 5.0))));
  }
  return limits;
}

TEST(SubdivLimit, ExtraordinaryVertexLimitsMatchClosedForm) {
  for (const char* shape : {"catmark_cube.obj", "catmark_toroidal_tet.obj", "catmark_torus.obj"}) {
    SCOPED_TRACE(shape);
    DERMIS_REQUIRE_ASSET(kShapes + std::string(shape));
    const ControlMesh cage = loadShape(shape);
    const std::vector<glm::vec3> expected = catmarkVertexLimits(cage);
    for (bool adaptive : {false, true}) {
      SCOPED_TRACE(adaptive ? "adaptive" : "uniform");
      SubdivOptions options;
      options.level = 1;
      options.adaptive = adaptive;
      Result<RefinedTopology> topology = refine(cage, options);
      ASSERT_TRUE(topology.ok()) << topology.error().describe();
      // The vertex children of the control vertices are among the refined vertices, at the same limit points.
      EXPECT_LT(maxNearestDistance(expected, refinedPositions(*topology, cage)), 1e-5);
    }
  }
}

TEST(SubdivLimit, AdaptivePatchesMatchUniformLimitMasks) {
  std::vector<std::pair<std::string, ControlMesh>> cages;
  for (const char* shape : {"catmark_cube.obj", "catmark_toroidal_tet.obj", "catmark_righthanded.obj"}) {
    DERMIS_REQUIRE_ASSET(kShapes + std::string(shape));
    cages.emplace_back(shape, loadShape(shape));
  }
  cages.emplace_back("pentagonal prism (N-gon ptex faces)", prism(5));
  cages.emplace_back("triangulated cube (Loop)", triangulatedQuads(cages[0].second));
  for (const auto& [name, cage] : cages) {
    for (uint32_t level : {1u, 3u}) {
      SCOPED_TRACE(name + ", level " + std::to_string(level));
      SubdivOptions options;
      options.level = level;
      Result<RefinedTopology> uniform = refine(cage, options);
      options.adaptive = true;
      Result<RefinedTopology> adaptive = refine(cage, options);
      ASSERT_TRUE(uniform.ok()) << uniform.error().describe();
      ASSERT_TRUE(adaptive.ok()) << adaptive.error().describe();
      ASSERT_EQ(uniform->refinedVertexCount(), adaptive->refinedVertexCount());
      EXPECT_EQ(uniform->renderIndices, adaptive->renderIndices);
      // Same vertices in the same order: compare one by one, positions and normals.
      const std::vector<glm::vec3> a = refinedPositions(*uniform, cage),
                                   b = refinedPositions(*adaptive, cage);
      double worst = 0.0;
      for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, double(glm::length(a[i] - b[i])));
      EXPECT_LT(worst, 1e-5);
      Result<RenderMesh> ma = evaluate(*uniform, cage.positions, cage.uvs);
      Result<RenderMesh> mb = evaluate(*adaptive, cage.positions, cage.uvs);
      ASSERT_TRUE(ma.ok() && mb.ok());
      float leastDot = 1.0f;
      for (size_t i = 0; i < ma->normals.size(); ++i)
        leastDot = std::min(leastDot, glm::dot(ma->normals[i], mb->normals[i]));
      EXPECT_GT(leastDot, 1.0f - 1e-4f);
    }
  }
}

// Loop's limit point of a vertex of valence n: (1 - n chi) v + chi sum(neighbours), chi = 1 / (3 / (8 beta) +
// n), with Loop's beta = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n.
std::vector<glm::vec3> loopVertexLimits(const ControlMesh& cage) {
  std::vector<std::set<uint32_t>> neighbours(cage.positions.size());
  for (size_t f = 0; f < cage.faceCount(); ++f) {
    const uint32_t* face = cage.faceVertexIndices.data() + 3 * f;
    for (int i = 0; i < 3; ++i) neighbours[face[i]].insert({face[(i + 1) % 3], face[(i + 2) % 3]});
  }
  std::vector<glm::vec3> limits;
  for (size_t v = 0; v < cage.positions.size(); ++v) {
    const double n = double(neighbours[v].size());
    const double c = 3.0 / 8.0 + std::cos(2.0 * 3.14159265358979323846 / n) / 4.0;
    const double beta = (5.0 / 8.0 - c * c) / n;
    const double chi = 1.0 / (3.0 / (8.0 * beta) + n);
    glm::dvec3 sum(0.0);
    for (uint32_t w : neighbours[v]) sum += glm::dvec3(cage.positions[w]);
    limits.push_back(glm::vec3((1.0 - n * chi) * glm::dvec3(cage.positions[v]) + chi * sum));
  }
  return limits;
}

TEST(SubdivLimit, LoopOnTriangulatedShapes) {
  for (const char* shape : {"catmark_cube.obj", "catmark_torus.obj"}) {
    SCOPED_TRACE(shape);
    DERMIS_REQUIRE_ASSET(kShapes + std::string(shape));
    const ControlMesh cage = triangulatedQuads(loadShape(shape));
    const long euler = std::string(shape) == "catmark_torus.obj" ? 0 : 2;
    for (uint32_t level = 1; level <= 3; ++level) {
      SubdivOptions options;
      options.level = level;
      Result<RefinedTopology> topology = refine(cage, options);  // Auto: all triangles, so Loop
      ASSERT_TRUE(topology.ok()) << topology.error().describe();
      EXPECT_EQ(topology->scheme, SubdivScheme::Loop);
      // Loop splits each triangle into four; a closed triangle mesh has E = 3F/2, so V = chi + F/2.
      const size_t faces = cage.faceCount() << (2 * level);
      EXPECT_EQ(topology->triangleCount(), faces);
      EXPECT_EQ(long(topology->refinedVertexCount()), euler + long(faces / 2));
      if (level == 1) {
        EXPECT_LT(maxNearestDistance(loopVertexLimits(cage), refinedPositions(*topology, cage)), 1e-5);
      }
      Result<RenderMesh> mesh = evaluate(*topology, cage.positions, cage.uvs);
      ASSERT_TRUE(mesh.ok()) << mesh.error().describe();
    }
  }
}

}  // namespace
}  // namespace dermis::test
