// Sampling of animation keys: step, linear, spherical linear (shortest arc), glTF cubic spline, clamping.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include "dermis/animation.h"

namespace dermis {
namespace {

constexpr double kPi = 3.14159265358979323846;

glm::vec4 axisAngle(glm::vec3 axis, double radians) {
  const glm::vec3 a = glm::normalize(axis) * float(std::sin(radians / 2));
  return glm::vec4(a, float(std::cos(radians / 2)));
}

// q and -q are the same rotation.
void expectSameRotation(glm::vec4 actual, glm::vec4 expected, float tolerance = 1e-6f) {
  EXPECT_NEAR(std::abs(glm::dot(actual, expected)), 1.0f, tolerance)
      << "actual (" << actual.x << ", " << actual.y << ", " << actual.z << ", " << actual.w << ")";
}

AnimationSampler sampler(Interpolation interpolation, std::vector<float> times,
                         std::vector<glm::vec4> values) {
  return AnimationSampler{interpolation, std::move(times), std::move(values)};
}

TEST(Interpolation, StepHoldsEachKeyUntilTheNext) {
  const AnimationSampler s =
      sampler(Interpolation::Step, {0, 1, 2}, {{1, 0, 0, 0}, {2, 0, 0, 0}, {3, 0, 0, 0}});
  EXPECT_EQ(sample(s, AnimationPath::Translation, 0.0).x, 1.0f);
  EXPECT_EQ(sample(s, AnimationPath::Translation, 0.999).x, 1.0f);
  EXPECT_EQ(sample(s, AnimationPath::Translation, 1.0).x, 2.0f);
  EXPECT_EQ(sample(s, AnimationPath::Translation, 1.5).x, 2.0f);
  EXPECT_EQ(sample(s, AnimationPath::Translation, 2.0).x, 3.0f);
}

TEST(Interpolation, LinearTranslationAndScale) {
  const AnimationSampler s = sampler(Interpolation::Linear, {1, 3}, {{0, 10, -2, 0}, {4, 20, 2, 0}});
  const glm::vec4 quarter = sample(s, AnimationPath::Translation, 1.5);
  EXPECT_FLOAT_EQ(quarter.x, 1.0f);
  EXPECT_FLOAT_EQ(quarter.y, 12.5f);
  EXPECT_FLOAT_EQ(quarter.z, -1.0f);
  EXPECT_EQ(quarter.w, 0.0f);
  EXPECT_FLOAT_EQ(sample(s, AnimationPath::Scale, 2.0).y, 15.0f);
}

TEST(Interpolation, ClampsBeforeTheFirstAndAfterTheLastKey) {
  const AnimationSampler s = sampler(Interpolation::Linear, {1, 2}, {{5, 0, 0, 0}, {7, 0, 0, 0}});
  EXPECT_EQ(sample(s, AnimationPath::Translation, -10.0).x, 5.0f);
  EXPECT_EQ(sample(s, AnimationPath::Translation, 0.5).x, 5.0f);
  EXPECT_EQ(sample(s, AnimationPath::Translation, 2.0).x, 7.0f);
  EXPECT_EQ(sample(s, AnimationPath::Translation, 1e9).x, 7.0f);
  EXPECT_EQ(sample(s, AnimationPath::Translation, std::numeric_limits<double>::quiet_NaN()).x, 5.0f);
  const AnimationSampler single = sampler(Interpolation::Linear, {3}, {{9, 0, 0, 0}});
  EXPECT_EQ(sample(single, AnimationPath::Translation, 0.0).x, 9.0f);
  EXPECT_EQ(sample(single, AnimationPath::Translation, 5.0).x, 9.0f);
}

TEST(Interpolation, SlerpMatchesTheHandComputedAngle) {
  const AnimationSampler s =
      sampler(Interpolation::Linear, {0, 1}, {axisAngle({0, 1, 0}, 0.0), axisAngle({0, 1, 0}, kPi / 2)});
  expectSameRotation(sample(s, AnimationPath::Rotation, 0.25), axisAngle({0, 1, 0}, kPi / 8));
  expectSameRotation(sample(s, AnimationPath::Rotation, 0.5), axisAngle({0, 1, 0}, kPi / 4));
}

TEST(Interpolation, SlerpTakesTheShortestPath) {
  // The second key is stored as -q: the same 90-degree rotation, but on the far hemisphere. A naive slerp
  // would turn the long way (through 225 degrees); the shortest arc passes 45 degrees at the midpoint.
  const glm::vec4 q90 = axisAngle({0, 0, 1}, kPi / 2);
  const AnimationSampler s = sampler(Interpolation::Linear, {0, 1}, {axisAngle({0, 0, 1}, 0.0), -q90});
  expectSameRotation(sample(s, AnimationPath::Rotation, 0.5), axisAngle({0, 0, 1}, kPi / 4));
}

TEST(Interpolation, RotationsAreNormalised) {
  // SimpleSkin's keys are rounded to |q| = 0.9998..1.0002.
  const AnimationSampler s =
      sampler(Interpolation::Linear, {0, 1},
              {glm::vec4(0, 0, 0, 0.9998f), glm::vec4(0, 0, 0.707f, 0.7072f) * 1.0002f});
  for (double t : {-1.0, 0.0, 0.3, 0.5, 1.0, 2.0})
    EXPECT_NEAR(glm::length(sample(s, AnimationPath::Rotation, t)), 1.0f, 1e-6f) << "t = " << t;
  const AnimationSampler step = sampler(Interpolation::Step, {0}, {glm::vec4(0, 0, 0, 2)});
  EXPECT_EQ(sample(step, AnimationPath::Rotation, 0.0), glm::vec4(0, 0, 0, 1));
}

TEST(Interpolation, CubicSplineMatchesAHandComputation) {
  // Keys (in-tangent, value, out-tangent): t=0: (0, 0, 1); t=2: (3, 10, 0). At 0.5 s, t = 0.25 of td = 2:
  //   h00 = 0.84375, h10 = 0.140625, h01 = 0.15625, h11 = -0.046875
  //   p = h00*0 + td*h10*1 + h01*10 + td*h11*3 = 0.28125 + 1.5625 - 0.28125 = 1.5625
  const AnimationSampler s =
      sampler(Interpolation::CubicSpline, {0, 2},
              {{0, 0, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}, {3, 0, 0, 0}, {10, 0, 0, 0}, {0, 0, 0, 0}});
  EXPECT_NEAR(sample(s, AnimationPath::Translation, 0.5).x, 1.5625f, 1e-6f);
  // At the keys and beyond them the value is the key's value, never a tangent.
  EXPECT_EQ(sample(s, AnimationPath::Translation, 0.0).x, 0.0f);
  EXPECT_EQ(sample(s, AnimationPath::Translation, 2.0).x, 10.0f);
  EXPECT_EQ(sample(s, AnimationPath::Translation, -1.0).x, 0.0f);
  EXPECT_EQ(sample(s, AnimationPath::Translation, 3.0).x, 10.0f);
}

TEST(Interpolation, CubicSplineRotationIsNormalised) {
  const glm::vec4 zero(0.0f);
  const AnimationSampler s =
      sampler(Interpolation::CubicSpline, {0, 1},
              {zero, axisAngle({1, 0, 0}, 0.0), zero, zero, axisAngle({1, 0, 0}, kPi / 2), zero});
  const glm::vec4 mid = sample(s, AnimationPath::Rotation, 0.5);
  EXPECT_NEAR(glm::length(mid), 1.0f, 1e-6f);
  // Zero tangents and h01(0.5) = 0.5: the normalised average of the two keys, i.e. 45 degrees.
  expectSameRotation(mid, axisAngle({1, 0, 0}, kPi / 4));
}

TEST(Interpolation, ValidateRejectsBadSamplers) {
  EXPECT_FALSE(validate(sampler(Interpolation::Linear, {}, {}), AnimationPath::Translation).ok());
  const Status notIncreasing =
      validate(sampler(Interpolation::Linear, {0, 1, 1}, {{}, {}, {}}), AnimationPath::Translation);
  ASSERT_FALSE(notIncreasing.ok());
  EXPECT_EQ(notIncreasing.error().id, uint32_t(MessageId::GltfAnimation));
  EXPECT_NE(notIncreasing.error().message.find("not strictly increasing"), std::string::npos);
  const Status cubicCount =
      validate(sampler(Interpolation::CubicSpline, {0, 1}, {{}, {}}), AnimationPath::Scale);
  ASSERT_FALSE(cubicCount.ok());
  EXPECT_NE(cubicCount.error().message.find("needs 6"), std::string::npos) << cubicCount.error().message;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(validate(sampler(Interpolation::Linear, {0, nan}, {{}, {}}), AnimationPath::Scale).ok());
  EXPECT_FALSE(validate(sampler(Interpolation::Linear, {0}, {{nan, 0, 0, 0}}), AnimationPath::Scale).ok());
  EXPECT_FALSE(
      validate(sampler(Interpolation::Linear, {0}, {glm::vec4(0.0f)}), AnimationPath::Rotation).ok());
  EXPECT_TRUE(
      validate(sampler(Interpolation::Linear, {0}, {glm::vec4(0.0f)}), AnimationPath::Translation).ok());
}

TEST(Interpolation, DurationIsTheLastKeyOverAllChannels) {
  Animation animation;
  EXPECT_EQ(animation.duration(), 0.0);
  animation.channels.push_back(
      {0, AnimationPath::Translation, sampler(Interpolation::Linear, {0, 2}, {{}, {}})});
  animation.channels.push_back({0, AnimationPath::Scale, sampler(Interpolation::Step, {1, 3.5f}, {{}, {}})});
  EXPECT_DOUBLE_EQ(animation.duration(), 3.5);
}

}  // namespace
}  // namespace dermis
