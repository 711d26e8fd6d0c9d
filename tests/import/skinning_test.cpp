// CPU linear-blend skinning, the reference for GPU skinning, against results computed by hand.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "dermis/skeleton.h"

namespace dermis {
namespace {

constexpr float kPi = 3.14159265358979323846f;

void expectVecNear(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-6f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

struct Input {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::uvec4> joints;
  std::vector<glm::vec4> weights;
  std::vector<glm::mat4> matrices;
};

SkinnedVertices skin(const Input& in) {
  Result<SkinnedVertices> out = skinVertices(in.positions, in.normals, in.joints, in.weights, in.matrices);
  EXPECT_TRUE(out.ok()) << (out.ok() ? "" : out.error().describe());
  return out.ok() ? std::move(out).value() : SkinnedVertices{};
}

TEST(Skinning, IdentityLeavesVerticesUnchanged) {
  const Input in{{{1, 2, 3}, {-4, 5, 6}},
                 {{0, 0, 1}, {0, 1, 0}},
                 {{0, 0, 0, 0}, {0, 0, 0, 0}},
                 {{1, 0, 0, 0}, {1, 0, 0, 0}},
                 {glm::mat4(1.0f)}};
  const SkinnedVertices out = skin(in);
  ASSERT_EQ(out.positions.size(), 2u);
  EXPECT_EQ(out.positions[0], glm::vec3(1, 2, 3));
  EXPECT_EQ(out.positions[1], glm::vec3(-4, 5, 6));
  EXPECT_EQ(out.normals[0], glm::vec3(0, 0, 1));
  EXPECT_EQ(out.normals[1], glm::vec3(0, 1, 0));
}

TEST(Skinning, PureTranslationMovesPositionsNotNormals) {
  const Input in{{{1, 2, 3}},
                 {{0, 0, 1}},
                 {{1, 0, 0, 0}},
                 {{1, 0, 0, 0}},
                 {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(10, -1, 0.5f))}};
  const SkinnedVertices out = skin(in);
  expectVecNear(out.positions[0], {11, 1, 3.5f});
  expectVecNear(out.normals[0], {0, 0, 1});
}

TEST(Skinning, FiftyFiftyBlend) {
  // Half identity, half translate(0, 2, 0): the vertex moves by (0, 1, 0).
  const Input translate{{{1, 1, 0}},
                        {},
                        {{0, 1, 0, 0}},
                        {{0.5f, 0.5f, 0, 0}},
                        {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(0, 2, 0))}};
  const SkinnedVertices moved = skin(translate);
  expectVecNear(moved.positions[0], {1, 2, 0});
  EXPECT_TRUE(moved.normals.empty());
  // Half identity, half a 90-degree turn about Z: linear blending averages the matrices, so (1, 0, 0) lands
  // on (0.5, 0.5, 0), inside the arc (the known LBS shrinkage), and the normal (1, 0, 0) turns 45 degrees.
  const Input rotate{{{1, 0, 0}},
                     {{1, 0, 0}},
                     {{0, 1, 0, 0}},
                     {{0.5f, 0.5f, 0, 0}},
                     {glm::mat4(1.0f), glm::rotate(glm::mat4(1.0f), kPi / 2, glm::vec3(0, 0, 1))}};
  const SkinnedVertices turned = skin(rotate);
  expectVecNear(turned.positions[0], {0.5f, 0.5f, 0});
  expectVecNear(turned.normals[0], glm::normalize(glm::vec3(1, 1, 0)));
}

TEST(Skinning, NormalsUseTheInverseTransposeUnderNonUniformScale) {
  // scale(2, 1, 1): the surface x + y = 2 through (1, 1, 0) becomes x/2 + y = 2 through (2, 1, 0); its normal
  // (1, 1, 0)/sqrt(2) becomes inverse-transpose * n = (0.5, 1, 0), i.e. (1, 2, 0)/sqrt(5). The matrix itself
  // would give (2, 1, 0), which is not perpendicular to the scaled surface.
  const Input in{{{1, 1, 0}},
                 {glm::normalize(glm::vec3(1, 1, 0))},
                 {{0, 0, 0, 0}},
                 {{1, 0, 0, 0}},
                 {glm::scale(glm::mat4(1.0f), glm::vec3(2, 1, 1))}};
  const SkinnedVertices out = skin(in);
  expectVecNear(out.positions[0], {2, 1, 0});
  expectVecNear(out.normals[0], glm::normalize(glm::vec3(1, 2, 0)));
}

TEST(Skinning, MirroringFlipsNormalsLikeTheInverseTranspose) {
  const Input in{{{1, 0, 0}},
                 {{1, 0, 0}},
                 {{0, 0, 0, 0}},
                 {{1, 0, 0, 0}},
                 {glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1))}};
  expectVecNear(skin(in).normals[0], {-1, 0, 0});
}

TEST(Skinning, DegenerateNormalsStayFinite) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Input in{{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}},
                 {{0, 0, 0}, {nan, 0, 1}, {1, 0, 0}},
                 {{0, 0, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}},
                 {{1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}},
                 {glm::mat4(1.0f), glm::scale(glm::mat4(1.0f), glm::vec3(0.0f))}};
  const SkinnedVertices out = skin(in);
  for (const glm::vec3& n : out.normals) expectVecNear(n, {0, 0, 1});  // the documented +Z fallback
}

TEST(Skinning, RejectsMismatchedCountsAndJointsBeyondTheMatrices) {
  const std::vector<glm::vec3> positions{{0, 0, 0}};
  const std::vector<glm::uvec4> joints{{0, 3, 0, 0}};
  const std::vector<glm::vec4> weights{{1, 0, 0, 0}};
  const std::vector<glm::mat4> matrices{glm::mat4(1.0f)};
  const auto outOfRange = skinVertices(positions, {}, joints, weights, matrices);
  ASSERT_FALSE(outOfRange.ok());
  EXPECT_EQ(outOfRange.error().id, uint32_t(MessageId::MeshIndexOutOfRange));
  const std::vector<glm::vec4> noWeights;
  const auto mismatch = skinVertices(positions, {}, joints, noWeights, matrices);
  ASSERT_FALSE(mismatch.ok());
  EXPECT_EQ(mismatch.error().id, uint32_t(MessageId::MeshAttributeCount));
}

}  // namespace
}  // namespace dermis
