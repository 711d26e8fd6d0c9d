// Geometry at the extremes, on the CPU (the references the GPU passes are tested against): OpenSubdiv at a
// 64-valent vertex, infinitely sharp creases (sharpness 10, 1e30 and +Inf), non-manifold input, degenerate
// positions, zero-length and NaN normals, degenerate UV triangles, and the skinning reference under joint
// matrices scaled by 1e+-6 or nearly singular. Every output must be finite with unit normals, or the input
// rejected with its message id.
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "dermis/mesh.h"
#include "dermis/skeleton.h"
#include "dermis/subdiv.h"
#include "dermis/tangents.h"

namespace dermis::stability {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Every attribute finite, normals and tangents unit (1e-5), tangents orthogonal to normals (1e-4).
::testing::AssertionResult wellFormed(const RenderMesh& m) {
  for (size_t i = 0; i < m.vertexCount(); ++i) {
    if (!finite(m.positions[i]) || !finite(m.normals[i]) || !std::isfinite(m.uvs[i].x) ||
        !std::isfinite(m.uvs[i].y))
      return ::testing::AssertionFailure() << "vertex " << i << " is not finite";
    if (std::abs(glm::length(m.normals[i]) - 1.0f) > 1e-5f)
      return ::testing::AssertionFailure() << "normal " << i << " has length " << glm::length(m.normals[i]);
    if (!m.tangents.empty()) {
      const glm::vec3 t(m.tangents[i]);
      if (!finite(t) || std::abs(glm::length(t) - 1.0f) > 1e-5f ||
          std::abs(glm::dot(t, m.normals[i])) > 1e-4f)
        return ::testing::AssertionFailure()
               << "tangent " << i << " is not a unit vector orthogonal to the normal";
    }
  }
  return ::testing::AssertionSuccess();
}

Result<RenderMesh> refineAndEvaluate(const ControlMesh& cage, const SubdivOptions& options) {
  DERMIS_ASSIGN_OR_RETURN(RefinedTopology topology, refine(cage, options));
  return evaluate(topology, cage.positions, cage.uvs);
}

// A flat disc in z = 0: one centre vertex of valence `valence`, a ring of `valence` vertices, triangles
// (Loop) or, with `quads`, a second ring and quads so the centre is an extraordinary Catmull-Clark vertex.
ControlMesh disc(uint32_t valence, bool quads) {
  ControlMesh cage;
  cage.positions.push_back({0, 0, 0});
  cage.uvs.push_back({0.5f, 0.5f});
  const int rings = quads ? 2 : 1;
  for (int ring = 1; ring <= rings; ++ring)
    for (uint32_t i = 0; i < valence; ++i) {
      const double a = 2.0 * std::numbers::pi * i / valence;
      const glm::vec2 p(float(ring * std::cos(a)), float(ring * std::sin(a)));
      cage.positions.push_back({p, 0.0f});
      cage.uvs.push_back(glm::vec2(0.5f) + 0.2f * p);
    }
  for (uint32_t i = 0; i < valence; ++i) {
    const uint32_t a = 1 + i, b = 1 + (i + 1) % valence;
    if (!quads) {
      cage.faceVertexCounts.push_back(3);
      cage.faceVertexIndices.insert(cage.faceVertexIndices.end(), {0, a, b});
    } else {
      // centre, a, outer a, b would not be a quad fan; use (centre, a, a', b) with a' between a and b
      // outside.
      cage.faceVertexCounts.push_back(4);
      cage.faceVertexIndices.insert(cage.faceVertexIndices.end(), {0, a, a + valence, b});
    }
  }
  cage.faceUvIndices = cage.faceVertexIndices;
  return cage;
}

TEST(GeometryStability, SixtyFourValentVertexRefinesFlatWithUnitNormals) {
  for (bool quads : {false, true}) {
    SCOPED_TRACE(quads ? "Catmull-Clark" : "Loop");
    for (bool adaptive : {false, true}) {
      SCOPED_TRACE(adaptive ? "adaptive" : "limit masks");
      SubdivOptions options;
      options.level = 2;
      options.adaptive = adaptive;
      auto mesh = refineAndEvaluate(disc(64, quads), options);
      ASSERT_TRUE(mesh.ok()) << mesh.error().describe();
      EXPECT_TRUE(wellFormed(mesh.value()));
      // A planar cage has a planar limit surface: z stays 0 and every normal is +Z, the 64-valent point's
      // too.
      for (size_t i = 0; i < mesh->vertexCount(); ++i) {
        ASSERT_NEAR(mesh->positions[i].z, 0.0f, 1e-6f) << "vertex " << i;
        ASSERT_GT(mesh->normals[i].z, 1.0f - 1e-5f) << "vertex " << i;
      }
    }
  }
}

// The unit cube [-1, 1]^3, quads wound outward, every edge creased with `sharpness`.
ControlMesh creasedCube(float sharpness) {
  ControlMesh cage;
  for (int i = 0; i < 8; ++i) cage.positions.push_back({i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1});
  const uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    cage.faceVertexCounts.push_back(4);
    for (uint32_t v : f) cage.faceVertexIndices.push_back(v);
  }
  for (const auto& f : faces)
    for (int k = 0; k < 4; ++k)
      if (f[k] < f[(k + 1) % 4]) cage.creases.push_back({f[k], f[(k + 1) % 4], sharpness});
  return cage;
}

TEST(GeometryStability, InfinitelySharpCreasesAtSharpness10And1e30AndInfinityKeepTheCube) {
  SubdivOptions options;
  options.level = 3;
  auto reference = refineAndEvaluate(creasedCube(10.0f), options);
  ASSERT_TRUE(reference.ok()) << reference.error().describe();
  EXPECT_TRUE(wellFormed(reference.value()));
  // Every edge infinitely sharp: the limit surface is the cube itself, so every vertex lies on its surface.
  for (const glm::vec3& p : reference->positions) {
    const float extent = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    ASSERT_NEAR(extent, 1.0f, 1e-5f);
  }
  for (float sharpness : {1e30f, kInf}) {
    SCOPED_TRACE(sharpness);
    auto mesh = refineAndEvaluate(creasedCube(sharpness), options);
    ASSERT_TRUE(mesh.ok()) << mesh.error().describe();
    ASSERT_EQ(mesh->vertexCount(), reference->vertexCount());
    for (size_t i = 0; i < mesh->vertexCount(); ++i) {
      ASSERT_EQ(mesh->positions[i], reference->positions[i]) << "vertex " << i;
      ASSERT_EQ(mesh->normals[i], reference->normals[i]) << "vertex " << i;
    }
  }
  auto nan = refine(creasedCube(kNaN), options);
  ASSERT_FALSE(nan.ok());
  EXPECT_EQ(nan.error().id, uint32_t(MessageId::MeshIndexOutOfRange)) << nan.error().describe();
}

TEST(GeometryStability, NonManifoldEdgeIsAClearErrorAndABowtieVertexRefinesFinite) {
  // Three triangles on edge (0, 1).
  ControlMesh fin;
  fin.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  fin.faceVertexCounts = {3, 3, 3};
  fin.faceVertexIndices = {0, 1, 2, 1, 0, 3, 0, 1, 4};
  auto edge = refine(fin);
  ASSERT_FALSE(edge.ok());
  EXPECT_EQ(edge.error().id, uint32_t(MessageId::SubdivTopology));
  EXPECT_NE(edge.error().message.find("non-manifold edge (0, 1)"), std::string::npos)
      << edge.error().describe();

  // Two triangle fans touching at vertex 0 only: accepted, OpenSubdiv makes the vertex sharp.
  ControlMesh bowtie;
  bowtie.positions = {{0, 0, 0}, {1, 0.5f, 0}, {1, -0.5f, 0}, {-1, -0.5f, 0}, {-1, 0.5f, 0}};
  bowtie.faceVertexCounts = {3, 3};
  bowtie.faceVertexIndices = {0, 2, 1, 0, 4, 3};
  for (uint32_t level : {0u, 1u, 3u}) {
    SubdivOptions options;
    options.level = level;
    auto mesh = refineAndEvaluate(bowtie, options);
    ASSERT_TRUE(mesh.ok()) << "level " << level << ": " << mesh.error().describe();
    EXPECT_TRUE(wellFormed(mesh.value())) << "level " << level;
  }
}

TEST(GeometryStability, CollapsedPositionsRefineFiniteAndNonFiniteOnesAreRejected) {
  // Every control vertex at the origin (a character scaled to zero): no area anywhere, so normals fall back
  // to +Z; nothing may turn NaN.
  ControlMesh collapsed = disc(8, true);
  for (glm::vec3& p : collapsed.positions) p = glm::vec3(0.0f);
  for (uint32_t level : {0u, 2u}) {
    SubdivOptions options;
    options.level = level;
    auto mesh = refineAndEvaluate(collapsed, options);
    ASSERT_TRUE(mesh.ok()) << mesh.error().describe();
    EXPECT_TRUE(wellFormed(mesh.value())) << "level " << level;
  }
  for (float bad : {kNaN, kInf}) {
    ControlMesh broken = disc(8, true);
    broken.positions[3].y = bad;
    auto refined = refine(broken);
    ASSERT_FALSE(refined.ok());
    EXPECT_EQ(refined.error().id, uint32_t(MessageId::MeshNonFinite)) << refined.error().describe();
    EXPECT_NE(refined.error().message.find("position 3"), std::string::npos) << refined.error().describe();
  }
}

TEST(GeometryStability, ZeroLengthHostNormalsFallBackAndNaNOnesAreRejected) {
  ControlMesh cage = disc(6, false);
  cage.normals.assign(cage.positions.size(), glm::vec3(0.0f, 0.0f, 2.0f));
  cage.normals[0] = glm::vec3(0.0f);  // zero length: no direction to normalise
  auto mesh = triangulate(cage);
  ASSERT_TRUE(mesh.ok()) << mesh.error().describe();
  EXPECT_TRUE(wellFormed(mesh.value()));
  for (const glm::vec3& n : mesh->normals)
    EXPECT_EQ(n, glm::vec3(0, 0, 1));  // given ones normalised, the
                                       // zero one from the faces
  cage.normals[2] = glm::vec3(kNaN, 0.0f, 1.0f);
  auto rejected = triangulate(cage);
  ASSERT_FALSE(rejected.ok());
  EXPECT_EQ(rejected.error().id, uint32_t(MessageId::MeshNonFinite)) << rejected.error().describe();
}

TEST(GeometryStability, DegenerateUvTrianglesGiveFiniteTangents) {
  // Zero UV area (every corner at one uv), a sliver (area 1e-12) and a huge stretch (1e6:1).
  for (glm::vec2 scale : {glm::vec2(0.0f), glm::vec2(1e-6f), glm::vec2(1.0f, 1e-6f)}) {
    SCOPED_TRACE(std::to_string(scale.x) + " x " + std::to_string(scale.y));
    ControlMesh cage = disc(8, true);
    for (glm::vec2& uv : cage.uvs) uv = glm::vec2(0.5f) + (uv - glm::vec2(0.5f)) * scale;
    for (uint32_t level : {0u, 2u}) {
      SubdivOptions options;
      options.level = level;
      auto mesh = refineAndEvaluate(cage, options);
      ASSERT_TRUE(mesh.ok()) << mesh.error().describe();
      EXPECT_TRUE(wellFormed(mesh.value())) << "level " << level;
    }
  }
}

// Skinning reference under extreme joint matrices: a uniform scale s must leave every normal as it is; a
// matrix flattening z by 1e-7 turns every normal with a z component towards +-Z (cofactors: diag(e, e, 1)).
TEST(GeometryStability, SkinningNormalsSurviveScale1e6And1eMinus6AndNearSingularMatrices) {
  const std::vector<glm::vec3> positions = {{0.3f, -0.2f, 0.1f}, {1, 2, 3}};
  const std::vector<glm::vec3> normals = {glm::normalize(glm::vec3(0.3f, 0.4f, 0.5f)), {0, 1, 0}};
  const std::vector<glm::uvec4> joints(2, glm::uvec4(0, 1, 0, 0));
  const std::vector<glm::vec4> weights(2, glm::vec4(0.5f, 0.5f, 0, 0));
  const glm::mat4 rotation = glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0, 1, 0));
  for (float s : {1e6f, 1e-6f}) {
    SCOPED_TRACE(s);
    const std::vector<glm::mat4> matrices(2, glm::scale(rotation, glm::vec3(s)));
    auto skinned = skinVertices(positions, normals, joints, weights, matrices);
    ASSERT_TRUE(skinned.ok()) << skinned.error().describe();
    for (size_t v = 0; v < positions.size(); ++v) {
      const glm::vec3 expected = glm::mat3(rotation) * normals[v];
      EXPECT_LT(glm::length(skinned->normals[v] - expected), 1e-6f) << "vertex " << v;
      EXPECT_LT(glm::length(skinned->positions[v] - s * glm::vec3(rotation * glm::vec4(positions[v], 1.0f))),
                1e-6f * s * 4.0f)
          << "vertex " << v;
    }
  }
  const std::vector<glm::mat4> flat(2, glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 1.0f, 1e-7f)));
  auto skinned = skinVertices(positions, normals, joints, weights, flat);
  ASSERT_TRUE(skinned.ok()) << skinned.error().describe();
  EXPECT_GT(skinned->normals[0].z, 1.0f - 1e-6f);  // (0.3e-7, 0.4e-7, 0.5) normalised
  EXPECT_LT(glm::length(skinned->normals[1] - glm::vec3(0, 1, 0)), 1e-6f);  // no z: stays in the plane
  const std::vector<glm::mat4> singular(2, glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 1.0f, 0.0f)));
  auto collapsed = skinVertices(positions, normals, joints, weights, singular);
  ASSERT_TRUE(collapsed.ok()) << collapsed.error().describe();
  for (const glm::vec3& n : collapsed->normals)
    EXPECT_TRUE(finite(n) && std::abs(glm::length(n) - 1.0f) < 1e-6f);
}

}  // namespace
}  // namespace dermis::stability
