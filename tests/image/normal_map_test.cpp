// encodeNormalMapBC5 + reconstructNormal: unit normals back, within a stated angular error.
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "dermis/image.h"
#include "image_test_util.h"

namespace dermis::image {
namespace {

using test::makeImage;

constexpr float kDegrees = 180.f / 3.14159265f;

float angleDegrees(glm::vec3 a, glm::vec3 b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.f, 1.f)) * kDegrees;
}

glm::vec3 decodeTexel(const Image& image, uint32_t x, uint32_t y) {
  return glm::vec3(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)) * 2.f - 1.f;
}

struct AngularError {
  float max = 0.f;
  float maxAboveHorizon = 0.f;  // over texels whose input has z >= 0.3
  float mean = 0.f;
  float p999 = 0.f;  // 99.9th percentile
  float maxLengthError = 0.f;
};

// Encodes, decodes with the reference decoder, rebuilds each normal and compares it with the input direction.
AngularError roundTrip(const Image& normals) {
  AngularError error;
  Result<std::vector<std::byte>> blocks = encodeNormalMapBC5(normals);
  EXPECT_TRUE(blocks.ok()) << blocks.error().describe();
  if (!blocks.ok()) return error;
  Result<Image> xy = decompressBC5(*blocks, normals.width, normals.height);
  EXPECT_TRUE(xy.ok());
  if (!xy.ok()) return error;
  std::vector<float> angles;
  angles.reserve(size_t(normals.width) * normals.height);
  for (uint32_t y = 0; y < normals.height; ++y) {
    for (uint32_t x = 0; x < normals.width; ++x) {
      const glm::vec3 n = reconstructNormal(xy->at(x, y, 0), xy->at(x, y, 1));
      error.maxLengthError = std::max(error.maxLengthError, std::abs(glm::length(n) - 1.f));
      const glm::vec3 input = glm::normalize(decodeTexel(normals, x, y));
      const float angle = angleDegrees(n, input);
      if (input.z >= 0.3f) error.maxAboveHorizon = std::max(error.maxAboveHorizon, angle);
      angles.push_back(angle);
    }
  }
  double sum = 0.0;
  for (float a : angles) sum += a;
  error.mean = float(sum / double(angles.size()));
  std::sort(angles.begin(), angles.end());
  error.max = angles.back();
  error.p999 = angles[angles.size() * 999 / 1000];
  return error;
}

glm::vec3 encode(glm::vec3 n) {
  return n * 0.5f + 0.5f;
}

// A field of smooth bumps, as a baked height map gives: n = normalize(-dh/dx, -dh/dy, 1).
Image bumpyNormals(uint32_t size, float strength) {
  return makeImage(size, size, 3, [=](uint32_t x, uint32_t y, uint32_t c) {
    const float u = float(x) / float(size) * 6.2831853f;
    const float v = float(y) / float(size) * 6.2831853f;
    const glm::vec3 n = glm::normalize(glm::vec3(-strength * std::cos(3.f * u) * std::cos(2.f * v),
                                                 strength * std::sin(3.f * u) * std::sin(2.f * v), 1.f));
    return encode(n)[int(c)];
  });
}

TEST(ReconstructNormal, KnownDirections) {
  const auto expectNear = [](glm::vec3 a, glm::vec3 b) {
    EXPECT_NEAR(a.x, b.x, 1e-6f);
    EXPECT_NEAR(a.y, b.y, 1e-6f);
    EXPECT_NEAR(a.z, b.z, 1e-6f);
  };
  expectNear(reconstructNormal(0.5f, 0.5f), {0.f, 0.f, 1.f});
  expectNear(reconstructNormal(1.f, 0.5f), {1.f, 0.f, 0.f});
  expectNear(reconstructNormal(0.5f, 0.f), {0.f, -1.f, 0.f});
  const float s = std::sqrt(0.5f);
  expectNear(reconstructNormal(0.5f + 0.5f * 0.6f, 0.5f - 0.5f * 0.0f), {0.6f, 0.f, 0.8f});
  // Outside the unit disc, where block compression can land, z is 0 and the result is still unit length.
  expectNear(reconstructNormal(0.f, 0.f), {-s, -s, 0.f});
}

// The stated bound: 8-bit quantisation of x and y alone moves a normal by up to ~0.32 degrees (half a level
// is 1/255 in [-1, 1] units, on both axes); BC4 adds about one level on smooth content, so 1.5 degrees, about
// four levels of combined error, is the bound for smooth maps.
TEST(NormalMapBC5, SmoothBumpsComeBackWithinOneAndAHalfDegrees) {
  const AngularError error = roundTrip(bumpyNormals(256, 0.6f));
  std::printf("BC5 normals, smooth bumps: max %.3f deg, mean %.3f deg\n", error.max, error.mean);
  EXPECT_LE(error.maxLengthError, 1e-5f);
  EXPECT_LE(error.max, 1.5f);
  EXPECT_LE(error.mean, 0.5f);
}

TEST(NormalMapBC5, InputIsRenormalised) {
  // The same directions at a third and at twice unit length (as filtering or a sloppy export leaves them)
  // must encode like the unit ones, up to a level flipped by float rounding here and there.
  const Image unit = bumpyNormals(64, 0.6f);
  const AngularError unitError = roundTrip(unit);
  for (float scale : {1.f / 3.f, 2.f}) {
    SCOPED_TRACE(scale);
    const Image scaled = makeImage(64, 64, 3, [&](uint32_t x, uint32_t y, uint32_t c) {
      return encode(decodeTexel(unit, x, y) * scale)[int(c)];
    });
    const AngularError error = roundTrip(scaled);  // against the scaled input's direction, which is unit's
    EXPECT_LE(error.maxLengthError, 1e-5f);
    EXPECT_NEAR(error.max, unitError.max, 0.05f);
    EXPECT_NEAR(error.mean, unitError.mean, 0.01f);
  }
}

TEST(NormalMapBC5, BelowTheSurfaceFoldsToTheHorizonAndZeroBecomesFlat) {
  Image image = makeImage(4, 4, 3, [](uint32_t, uint32_t, uint32_t) { return 0.5f; });  // the zero vector
  const glm::vec3 below = encode({0.6f, 0.f, -0.8f});
  for (uint32_t c = 0; c < 3; ++c) image.at(0, 0, c) = below[int(c)];
  Result<std::vector<std::byte>> blocks = encodeNormalMapBC5(image);
  ASSERT_TRUE(blocks.ok()) << blocks.error().describe();
  Result<Image> xy = decompressBC5(*blocks, 4, 4);
  ASSERT_TRUE(xy.ok());
  EXPECT_LE(angleDegrees(reconstructNormal(xy->at(0, 0, 0), xy->at(0, 0, 1)), {1.f, 0.f, 0.f}), 1.f);
  EXPECT_LE(angleDegrees(reconstructNormal(xy->at(3, 3, 0), xy->at(3, 3, 1)), {0.f, 0.f, 1.f}), 1.f);
}

// The scanned head's map has pore-level detail, so blocks span many levels and the error is larger than on
// smooth bumps. Stated bounds: mean under 0.3 degrees (measured 0.24), 99.9% of texels under 3 degrees
// (measured 2.3), and every texel within 72 degrees of the surface normal (z >= 0.3) under 10 degrees
// (measured 8.0). The few texels nearer the horizon (23 of 1M, in the eye corners) are left out of the
// maximum: there z = sqrt(1 - x^2 - y^2) turns a level of x/y error into tens of degrees, a limit of any
// two-channel encoding.
TEST(NormalMapBC5, RealNormalMapComesBackWithinStatedAngles) {
  DERMIS_REQUIRE_ASSET("lee-perry-smith-head/Infinite-Level_02_Tangent_SmoothUV.jpg");
  Result<Image> normals =
      readImage(dermis::test::assetPath("lee-perry-smith-head/Infinite-Level_02_Tangent_SmoothUV.jpg"));
  ASSERT_TRUE(normals.ok()) << normals.error().describe();
  const AngularError error = roundTrip(*normals);
  std::printf(
      "BC5 normals, Lee Perry-Smith: p99.9 %.3f deg, mean %.3f deg, max %.3f deg (z >= 0.3), %.3f deg "
      "(all)\n",
      error.p999, error.mean, error.maxAboveHorizon, error.max);
  EXPECT_LE(error.maxLengthError, 1e-5f);
  EXPECT_LE(error.mean, 0.3f);
  EXPECT_LE(error.p999, 3.f);
  EXPECT_LE(error.maxAboveHorizon, 10.f);
}

TEST(NormalMapBC5, NeedsThreeChannels) {
  Result<std::vector<std::byte>> blocks =
      encodeNormalMapBC5(makeImage(4, 4, 2, [](uint32_t, uint32_t, uint32_t) { return 0.5f; }));
  ASSERT_FALSE(blocks.ok());
  EXPECT_EQ(blocks.error().id, uint32_t(dermis::image::MessageId::ImageFormat));
  Result<std::vector<std::byte>> empty = encodeNormalMapBC5(Image{});
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().id, uint32_t(dermis::image::MessageId::ImageSize));
}

}  // namespace
}  // namespace dermis::image
