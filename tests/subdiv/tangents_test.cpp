// computeTangents(): the MikkTSpace convention on meshes whose answer is known.
#include <cmath>

#include <gtest/gtest.h>

#include "dermis/tangents.h"

namespace dermis {
namespace {

// An n x n grid of unit cells in the z = 0 plane, normals +z, UVs from `uvOf(x, y)`.
template <class UvOf>
RenderMesh grid(int n, UvOf uvOf) {
  RenderMesh mesh;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      mesh.positions.push_back({float(x), float(y), 0.0f});
      mesh.normals.push_back({0, 0, 1});
      mesh.uvs.push_back(uvOf(float(x), float(y)));
    }
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const uint32_t a = uint32_t(y * (n + 1) + x), b = a + 1, c = a + uint32_t(n) + 2,
                     d = a + uint32_t(n) + 1;
      mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
    }
  return mesh;
}

void expectFrame(const RenderMesh& mesh, glm::vec3 tangent, float sign) {
  ASSERT_EQ(mesh.tangents.size(), mesh.vertexCount());
  for (size_t i = 0; i < mesh.vertexCount(); ++i) {
    EXPECT_LT(glm::length(glm::vec3(mesh.tangents[i]) - tangent), 1e-5f) << "vertex " << i;
    EXPECT_EQ(mesh.tangents[i].w, sign) << "vertex " << i;
  }
}

TEST(Tangents, AlignedUvsGivePlusXAndPositiveSign) {
  RenderMesh mesh = grid(3, [](float x, float y) { return glm::vec2(x, y) / 3.0f; });
  ASSERT_TRUE(computeTangents(mesh).ok());
  expectFrame(mesh, {1, 0, 0}, 1.0f);
}

TEST(Tangents, RotatedUvsRotateTheTangent) {
  // u runs along +y, v along -x: still a right-handed UV frame.
  RenderMesh mesh = grid(2, [](float x, float y) { return glm::vec2(y, -x); });
  ASSERT_TRUE(computeTangents(mesh).ok());
  expectFrame(mesh, {0, 1, 0}, 1.0f);
}

TEST(Tangents, MirroredUvsGiveNegativeSign) {
  RenderMesh mesh = grid(3, [](float x, float y) { return glm::vec2(-x, y); });
  ASSERT_TRUE(computeTangents(mesh).ok());
  expectFrame(mesh, {-1, 0, 0}, -1.0f);
  // The bitangent w * cross(n, t) runs along +v, i.e. +y.
  const glm::vec3 bitangent = mesh.tangents[0].w * glm::cross(mesh.normals[0], glm::vec3(mesh.tangents[0]));
  EXPECT_LT(glm::length(bitangent - glm::vec3(0, 1, 0)), 1e-5f);
}

TEST(Tangents, TangentIsOrthogonalToATiltedNormal) {
  RenderMesh mesh = grid(2, [](float x, float y) { return glm::vec2(x, y); });
  for (glm::vec3& n : mesh.normals) n = glm::normalize(glm::vec3(1, 0, 1));
  ASSERT_TRUE(computeTangents(mesh).ok());
  for (const glm::vec4& t : mesh.tangents) {
    EXPECT_NEAR(glm::dot(glm::vec3(t), mesh.normals[0]), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-5f);
    EXPECT_GT(t.x, 0.0f);  // still as close to +u as the normal allows
  }
}

TEST(Tangents, ZeroUvAreaGivesFiniteOrthogonalTangent) {
  RenderMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  mesh.uvs = {{0.5f, 0.5f}, {0.5f, 0.5f}, {0.5f, 0.5f}};
  mesh.indices = {0, 1, 2};
  ASSERT_TRUE(computeTangents(mesh).ok());
  for (const glm::vec4& t : mesh.tangents) {
    ASSERT_TRUE(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z));
    EXPECT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(glm::vec3(t), glm::vec3(0, 0, 1)), 0.0f, 1e-5f);
    EXPECT_TRUE(t.w == 1.0f || t.w == -1.0f);
  }
}

TEST(Tangents, DegenerateTriangleAndZeroNormalStayFinite) {
  RenderMesh mesh;
  mesh.positions = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {1, 0, 0}};
  mesh.normals = {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
  mesh.uvs = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  mesh.indices = {0, 1, 2, 1, 2, 3};
  ASSERT_TRUE(computeTangents(mesh).ok());
  for (size_t i = 0; i < mesh.vertexCount(); ++i) {
    const glm::vec4 t = mesh.tangents[i];
    ASSERT_TRUE(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z) && std::isfinite(t.w));
    EXPECT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-5f);
  }
}

TEST(Tangents, RejectsMeshWithoutNormals) {
  RenderMesh mesh = grid(1, [](float x, float y) { return glm::vec2(x, y); });
  mesh.normals.clear();
  const Status status = computeTangents(mesh);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().id, uint32_t(MessageId::MeshAttributeCount));
}

}  // namespace
}  // namespace dermis
