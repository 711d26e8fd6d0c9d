// Pose evaluation and joint matrices on hand-built skeletons, against matrices computed by hand.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "dermis/animation.h"
#include "dermis/skeleton.h"

namespace dermis {
namespace {

constexpr float kPi = 3.14159265358979323846f;

void expectMatrixNear(const glm::mat4& actual, const glm::mat4& expected, float tolerance = 1e-6f) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(actual[c][r], expected[c][r], tolerance) << "column " << c << " row " << r;
}

glm::quat aboutZ(float radians) {
  return glm::angleAxis(radians, glm::vec3(0, 0, 1));
}

// SimpleSkin's structure: a root joint at (0, 1, 0) with a child joint rotated about Z by the animation; both
// inverse bind matrices are translate(0, -1, 0).
Skeleton simpleSkinSkeleton() {
  Skeleton skeleton;
  skeleton.nodes.resize(3);
  skeleton.nodes[0].name = "mesh";
  skeleton.nodes[1].translation = glm::vec3(0, 1, 0);
  skeleton.nodes[2].parent = 1;
  skeleton.meshNode = 0;
  skeleton.skin.joints = {1, 2};
  skeleton.skin.inverseBindMatrices.assign(2, glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0)));
  return skeleton;
}

Animation bendAnimation() {
  const glm::quat q45 = aboutZ(kPi / 4);
  Animation animation;
  animation.name = "bend";
  animation.channels.push_back(
      {2,
       AnimationPath::Rotation,
       {Interpolation::Linear,
        {0.0f, 1.0f, 2.0f},
        {glm::vec4(0, 0, 0, 1), glm::vec4(q45.x, q45.y, q45.z, q45.w), glm::vec4(0, 0, 0, 1)}}});
  return animation;
}

TEST(Pose, LocalMatrixIsTranslateRotateScale) {
  SkeletonNode node;
  node.translation = glm::vec3(1, 2, 3);
  node.rotation = aboutZ(kPi / 2);
  node.scale = glm::vec3(2, 1, 1);
  // (1, 0, 0): scaled to (2, 0, 0), rotated to (0, 2, 0), translated to (1, 4, 3).
  const glm::vec4 p = localMatrix(node) * glm::vec4(1, 0, 0, 1);
  EXPECT_NEAR(p.x, 1.0f, 1e-6f);
  EXPECT_NEAR(p.y, 4.0f, 1e-6f);
  EXPECT_NEAR(p.z, 3.0f, 1e-6f);
  node.hasMatrix = true;
  node.matrix = glm::scale(glm::mat4(1.0f), glm::vec3(5.0f));
  EXPECT_EQ(localMatrix(node), node.matrix);
}

TEST(Pose, RestPoseComposesParentsBeforeChildren) {
  Skeleton skeleton = simpleSkinSkeleton();
  skeleton.nodes[2].translation = glm::vec3(0, 1, 0);
  skeleton.nodes[2].rotation = aboutZ(kPi / 2);
  const Pose pose = evaluatePose(skeleton, nullptr, 0.0);
  ASSERT_EQ(pose.global.size(), 3u);
  expectMatrixNear(pose.global[0], glm::mat4(1.0f));
  expectMatrixNear(pose.global[1], glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)));
  expectMatrixNear(pose.global[2], glm::translate(glm::mat4(1.0f), glm::vec3(0, 2, 0)) *
                                       glm::rotate(glm::mat4(1.0f), kPi / 2, glm::vec3(0, 0, 1)));
}

TEST(Pose, AnimatedJointMatricesMatchHandComputation) {
  const Skeleton skeleton = simpleSkinSkeleton();
  const Animation animation = bendAnimation();
  ASSERT_TRUE(validate(skeleton).ok());
  ASSERT_TRUE(validate(animation, skeleton).ok());
  const glm::mat4 up = glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0));
  const glm::mat4 down = glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0));
  // seconds -> bend angle: linear keys 0, 45, 0 degrees at 0, 1, 2 s; clamped outside.
  const std::pair<double, float> cases[] = {{-1.0, 0.0f},   {0.0, 0.0f}, {0.5, kPi / 8}, {1.0, kPi / 4},
                                            {1.5, kPi / 8}, {2.0, 0.0f}, {10.0, 0.0f}};
  for (const auto& [seconds, angle] : cases) {
    SCOPED_TRACE(seconds);
    const Pose pose = evaluatePose(skeleton, &animation, seconds);
    const std::vector<glm::mat4> joints = jointMatrices(skeleton, pose);
    ASSERT_EQ(joints.size(), 2u);
    expectMatrixNear(joints[0], glm::mat4(1.0f));
    expectMatrixNear(joints[1], up * glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0, 0, 1)) * down);
  }
}

TEST(Pose, MeshNodeTransformPlaysNoPartInJointMatrices) {
  Skeleton skeleton = simpleSkinSkeleton();
  skeleton.nodes[0].translation = glm::vec3(100, 0, 0);
  const std::vector<glm::mat4> joints = jointMatrices(skeleton, evaluatePose(skeleton, nullptr, 0.0));
  expectMatrixNear(joints[0], glm::mat4(1.0f));
  expectMatrixNear(joints[1], glm::mat4(1.0f));
}

TEST(Pose, ValidateRejectsBrokenSkeletons) {
  Skeleton childFirst = simpleSkinSkeleton();
  childFirst.nodes[1].parent = 2;
  EXPECT_FALSE(validate(childFirst).ok());
  Skeleton badJoint = simpleSkinSkeleton();
  badJoint.skin.joints[1] = 7;
  EXPECT_EQ(validate(badJoint).error().id, uint32_t(MessageId::GltfSkin));
  Skeleton badCount = simpleSkinSkeleton();
  badCount.skin.inverseBindMatrices.pop_back();
  EXPECT_EQ(validate(badCount).error().id, uint32_t(MessageId::GltfSkin));
  Skeleton nonFinite = simpleSkinSkeleton();
  nonFinite.nodes[1].translation.x = std::numeric_limits<float>::infinity();
  EXPECT_EQ(validate(nonFinite).error().id, uint32_t(MessageId::GltfHierarchy));
}

TEST(Pose, AnimationsMayOnlyTargetTrsNodesOnce) {
  Skeleton skeleton = simpleSkinSkeleton();
  Animation twice = bendAnimation();
  twice.channels.push_back(twice.channels[0]);
  EXPECT_NE(validate(twice, skeleton).error().message.find("second time"), std::string::npos);
  Animation outOfRange = bendAnimation();
  outOfRange.channels[0].node = 9;
  EXPECT_FALSE(validate(outOfRange, skeleton).ok());
  // A channel on a matrix node is rejected by validate() and ignored by evaluatePose().
  skeleton.nodes[2].hasMatrix = true;
  const Animation animation = bendAnimation();
  EXPECT_NE(validate(animation, skeleton).error().message.find("matrix"), std::string::npos);
  expectMatrixNear(evaluatePose(skeleton, &animation, 1.0).global[2],
                   glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)));
}

}  // namespace
}  // namespace dermis
