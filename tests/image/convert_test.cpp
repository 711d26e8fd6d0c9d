// toRGBA8 channel expansion and rounding, flipVertically.
#include <limits>

#include <gtest/gtest.h>

#include "dermis/image.h"
#include "image_test_util.h"

namespace dermis::image {
namespace {

using test::makeImage;

// Channel c of texel t holds (t * 4 + c + 1) / 255, so every output byte names where it came from.
Image labelled(uint32_t channels) {
  return makeImage(3, 2, channels,
                   [](uint32_t x, uint32_t y, uint32_t c) { return float((y * 3 + x) * 4 + c + 1) / 255.f; });
}

TEST(ToRGBA8, ExpandsEveryChannelCount) {
  for (uint32_t channels = 1; channels <= 4; ++channels) {
    SCOPED_TRACE(channels);
    const std::vector<uint8_t> rgba = toRGBA8(labelled(channels));
    ASSERT_EQ(rgba.size(), 6u * 4u);
    for (uint32_t t = 0; t < 6; ++t) {
      const auto label = [t](uint32_t c) { return uint8_t(t * 4 + c + 1); };
      const uint8_t* px = &rgba[t * 4];
      if (channels == 1) {  // grey replicated
        EXPECT_EQ(px[0], label(0));
        EXPECT_EQ(px[1], label(0));
        EXPECT_EQ(px[2], label(0));
      } else {
        EXPECT_EQ(px[0], label(0));
        EXPECT_EQ(px[1], label(1));
        EXPECT_EQ(px[2], channels >= 3 ? label(2) : 0);
      }
      EXPECT_EQ(px[3], channels == 4 ? label(3) : 255);
    }
  }
}

TEST(ToRGBA8, RoundsToNearestAndClamps) {
  Image image = makeImage(8, 1, 1, [](uint32_t, uint32_t, uint32_t) { return 0.f; });
  image.pixels = {-1.f,           0.f, 0.49f / 255.f, 0.51f / 255.f,
                  254.6f / 255.f, 1.f, 7.f,           std::numeric_limits<float>::quiet_NaN()};
  const std::vector<uint8_t> rgba = toRGBA8(image);
  ASSERT_EQ(rgba.size(), 32u);
  const uint8_t expected[] = {0, 0, 0, 1, 255, 255, 255, 0};
  for (size_t i = 0; i < 8; ++i) EXPECT_EQ(rgba[i * 4], expected[i]) << "texel " << i;
}

TEST(ToRGBA8, InconsistentImageGivesNothing) {
  Image image = labelled(3);
  image.pixels.pop_back();
  EXPECT_TRUE(toRGBA8(image).empty());
  EXPECT_TRUE(toRGBA8(Image{}).empty());
}

TEST(FlipVertically, ReversesRowOrder) {
  for (uint32_t height : {1u, 2u, 3u, 4u}) {
    SCOPED_TRACE(height);
    const Image original = makeImage(
        3, height, 2, [](uint32_t x, uint32_t y, uint32_t c) { return float(y * 100 + x * 10 + c); });
    Image flipped = original;
    flipVertically(flipped);
    for (uint32_t y = 0; y < height; ++y)
      for (uint32_t x = 0; x < 3; ++x)
        for (uint32_t c = 0; c < 2; ++c) EXPECT_EQ(flipped.at(x, y, c), original.at(x, height - 1 - y, c));
    flipVertically(flipped);
    EXPECT_EQ(flipped.pixels, original.pixels);
  }
}

}  // namespace
}  // namespace dermis::image
