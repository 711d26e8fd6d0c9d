// BC5: the reference decoder on hand-built blocks, the stb encoder's error on gradients and a real normal
// map, partial edge blocks and argument errors.
#include <array>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "dermis/image.h"
#include "image_test_util.h"

namespace dermis::image {
namespace {

using test::makeImage;

// A BC4 block: endpoints and sixteen 3-bit indices packed little-endian, texel 0 in the lowest bits.
std::array<std::byte, 8> bc4Block(uint8_t e0, uint8_t e1, const std::array<uint8_t, 16>& indices) {
  uint64_t bits = 0;
  for (size_t t = 0; t < 16; ++t) bits |= uint64_t(indices[t] & 7) << (3 * t);
  std::array<std::byte, 8> block{std::byte(e0), std::byte(e1)};
  for (size_t i = 0; i < 6; ++i) block[2 + i] = std::byte((bits >> (8 * i)) & 0xff);
  return block;
}

std::vector<std::byte> bc5Block(const std::array<std::byte, 8>& red, const std::array<std::byte, 8>& green) {
  std::vector<std::byte> block(red.begin(), red.end());
  block.insert(block.end(), green.begin(), green.end());
  return block;
}

// The RGTC palette written out by hand, in double.
double paletteValue(uint8_t e0, uint8_t e1, uint8_t index) {
  if (index == 0) return e0 / 255.0;
  if (index == 1) return e1 / 255.0;
  if (e0 > e1) return ((8 - index) * double(e0) + (index - 1) * double(e1)) / 7.0 / 255.0;
  if (index == 6) return 0.0;
  if (index == 7) return 1.0;
  return ((6 - index) * double(e0) + (index - 1) * double(e1)) / 5.0 / 255.0;
}

constexpr std::array<uint8_t, 16> kAllIndicesTwice = {0, 1, 2, 3, 4, 5, 6, 7, 7, 6, 5, 4, 3, 2, 1, 0};

// The BC4 bound for any content: the eight palette entries of a block are range/7 apart (stb_dxt takes the
// block's minimum and maximum as endpoints), so picking the nearest is off by at most range/14, plus half a
// level for quantising the input to 8 bits and a little for the encoder's integer index selection: range/14 +
// 1/255. Returns how far the worst texel is over range/14, in levels (must stay under 1).
float worstExcessOverBlockBound(const Image& input, const Image& decoded) {
  float worst = 0.f;
  for (uint32_t by = 0; by < input.height / 4; ++by) {
    for (uint32_t bx = 0; bx < input.width / 4; ++bx) {
      for (uint32_t c = 0; c < 2; ++c) {
        float lo = 255.f, hi = 0.f;
        for (uint32_t t = 0; t < 16; ++t) {
          const float level = std::round(input.at(bx * 4 + t % 4, by * 4 + t / 4, c) * 255.f);
          lo = std::min(lo, level);
          hi = std::max(hi, level);
        }
        for (uint32_t t = 0; t < 16; ++t) {
          const uint32_t x = bx * 4 + t % 4, y = by * 4 + t / 4;
          const float error = std::abs(input.at(x, y, c) - decoded.at(x, y, c)) * 255.f;
          worst = std::max(worst, error - (hi - lo) / 14.f);
        }
      }
    }
  }
  return worst;
}

void expectDecodes(uint8_t e0, uint8_t e1) {
  // Green gets the reversed index order so red and green are told apart.
  std::array<uint8_t, 16> reversed{};
  for (size_t t = 0; t < 16; ++t) reversed[t] = kAllIndicesTwice[15 - t];
  Result<Image> image =
      decompressBC5(bc5Block(bc4Block(e0, e1, kAllIndicesTwice), bc4Block(e0, e1, reversed)), 4, 4);
  ASSERT_TRUE(image.ok()) << image.error().describe();
  ASSERT_EQ(image->channels, 2u);
  for (uint32_t t = 0; t < 16; ++t) {
    EXPECT_FLOAT_EQ(image->at(t % 4, t / 4, 0), float(paletteValue(e0, e1, kAllIndicesTwice[t])))
        << "texel " << t;
    EXPECT_FLOAT_EQ(image->at(t % 4, t / 4, 1), float(paletteValue(e0, e1, reversed[t]))) << "texel " << t;
  }
}

TEST(BC5Decode, EightValuePalette) {
  expectDecodes(200, 10);
}

TEST(BC5Decode, SixValuePaletteWithZeroAndOne) {
  expectDecodes(40, 220);
  // The extremes of the six-value mode are exactly 0 and 1 whatever the endpoints.
  Result<Image> image = decompressBC5(bc5Block(bc4Block(90, 90, {6, 7}), bc4Block(0, 255, {7, 6})), 2, 1);
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image->at(0, 0, 0), 0.f);
  EXPECT_EQ(image->at(1, 0, 0), 1.f);
  EXPECT_EQ(image->at(0, 0, 1), 1.f);
  EXPECT_EQ(image->at(1, 0, 1), 0.f);
}

TEST(BC5Decode, BlocksAreRowsOfBlocksTopFirst) {
  // 8x8: four blocks, each a constant red (its block number) and green (its number * 2).
  std::vector<std::byte> blocks;
  for (uint8_t b = 0; b < 4; ++b) {
    const auto red = bc4Block(uint8_t(b * 10), uint8_t(b * 10), {});
    const auto green = bc4Block(uint8_t(b * 20), uint8_t(b * 20), {});
    const auto block = bc5Block(red, green);
    blocks.insert(blocks.end(), block.begin(), block.end());
  }
  Result<Image> image = decompressBC5(blocks, 8, 8);
  ASSERT_TRUE(image.ok());
  for (uint32_t y = 0; y < 8; ++y) {
    for (uint32_t x = 0; x < 8; ++x) {
      const uint32_t b = (y / 4) * 2 + x / 4;
      EXPECT_FLOAT_EQ(image->at(x, y, 0), float(b * 10) / 255.f);
      EXPECT_FLOAT_EQ(image->at(x, y, 1), float(b * 20) / 255.f);
    }
  }
}

TEST(BC5Compress, ConstantBlocksAreExact) {
  const Image image = makeImage(
      8, 4, 2, [](uint32_t x, uint32_t, uint32_t c) { return float(x < 4 ? 77 + c : 200 - c) / 255.f; });
  Result<std::vector<std::byte>> blocks = compressBC5(image);
  ASSERT_TRUE(blocks.ok()) << blocks.error().describe();
  EXPECT_EQ(blocks->size(), 32u);
  Result<Image> decoded = decompressBC5(*blocks, 8, 4);
  ASSERT_TRUE(decoded.ok());
  EXPECT_EQ(test::maxAbsDifference(image, *decoded, 2), 0.f);
}

// Smooth gradients: by the block bound above, a texel's error is at most range/14 + 1 level. Ramps across [0,
// 1] over 256 texels span 3 levels per 4x4 block; the curved field here (slope up to about 1.5 levels per
// texel along each axis) spans up to 8, so no texel may be off by more than 8/14 + 1 < 2 levels: the stated
// bound is 2/255 (measured 1.3/255).
TEST(BC5Compress, SmoothGradientsStayWithinTwoLevels) {
  constexpr uint32_t kSize = 256;
  const Image gradients = makeImage(kSize, kSize, 3, [](uint32_t x, uint32_t y, uint32_t c) {
    const float u = float(x) / float(kSize - 1);
    const float v = float(y) / float(kSize - 1);
    if (c == 0) return u;                                                  // horizontal
    if (c == 1) return v;                                                  // vertical
    return 0.5f + 0.5f * std::sin(3.f * u + 2.f * v) * std::cos(2.f * v);  // curved
  });
  const Image curvedAndDiagonal = makeImage(kSize, kSize, 2, [&](uint32_t x, uint32_t y, uint32_t c) {
    return c == 0 ? gradients.at(x, y, 2) : (gradients.at(x, y, 0) + gradients.at(x, y, 1)) * 0.5f;
  });
  float worst = 0.f;
  for (const Image* image : {&gradients, &curvedAndDiagonal}) {
    Result<std::vector<std::byte>> blocks = compressBC5(*image);
    ASSERT_TRUE(blocks.ok()) << blocks.error().describe();
    ASSERT_EQ(blocks->size(), size_t(kSize / 4) * (kSize / 4) * 16);
    Result<Image> decoded = decompressBC5(*blocks, kSize, kSize);
    ASSERT_TRUE(decoded.ok());
    worst = std::max(worst, test::maxAbsDifference(*image, *decoded, 2));
    EXPECT_LE(worstExcessOverBlockBound(*image, *decoded), 1.f);
  }
  std::printf("BC5 smooth gradients: max error %.3f/255\n", worst * 255.f);
  EXPECT_LE(worst, 2.f / 255.f);
}

// A real normal map has texel-scale detail (pores, eyelids), so some blocks span over 100 levels in x or y
// and BC4's eight levels cost more there. The bounds: every texel within its block's range/14 + 1/255; at
// most 10/255 absolute (measured 8.7); mean under 0.5/255 (measured 0.3).
TEST(BC5Compress, RealNormalMapStaysWithinTheBlockBound) {
  DERMIS_REQUIRE_ASSET("lee-perry-smith-head/Infinite-Level_02_Tangent_SmoothUV.jpg");
  Result<Image> normals =
      readImage(dermis::test::assetPath("lee-perry-smith-head/Infinite-Level_02_Tangent_SmoothUV.jpg"));
  ASSERT_TRUE(normals.ok()) << normals.error().describe();
  Result<std::vector<std::byte>> blocks = compressBC5(*normals);
  ASSERT_TRUE(blocks.ok()) << blocks.error().describe();
  Result<Image> decoded = decompressBC5(*blocks, normals->width, normals->height);
  ASSERT_TRUE(decoded.ok());
  double sum = 0.0;
  for (uint32_t y = 0; y < normals->height; ++y)
    for (uint32_t x = 0; x < normals->width; ++x)
      for (uint32_t c = 0; c < 2; ++c) sum += std::abs(normals->at(x, y, c) - decoded->at(x, y, c));
  const double mean = sum / (double(normals->width) * normals->height * 2);
  const float worst = test::maxAbsDifference(*normals, *decoded, 2);
  const float excess = worstExcessOverBlockBound(*normals, *decoded);
  std::printf(
      "BC5 Lee Perry-Smith normal map: max error %.3f/255, mean %.3f/255, worst excess over range/14 %.3f\n",
      worst * 255.f, mean * 255.0, excess);
  EXPECT_LE(excess, 1.f);
  EXPECT_LE(worst, 10.f / 255.f);
  EXPECT_LE(mean, 0.5 / 255.0);
}

TEST(BC5Compress, PartialBlocksRepeatTheLastRowAndColumn) {
  const Image image = makeImage(
      5, 3, 2, [](uint32_t x, uint32_t y, uint32_t c) { return float(x * 40 + y * 25 + c * 7) / 255.f; });
  Result<std::vector<std::byte>> blocks = compressBC5(image);
  ASSERT_TRUE(blocks.ok()) << blocks.error().describe();
  ASSERT_EQ(blocks->size(), 2u * 16u);  // 2x1 blocks
  Result<Image> decoded = decompressBC5(*blocks, 5, 3);
  ASSERT_TRUE(decoded.ok());
  EXPECT_EQ(decoded->width, 5u);
  EXPECT_EQ(decoded->height, 3u);
  // Steep on purpose: the first block spans 170 levels, so the block bound is 170/14 + 1, about 13 levels.
  EXPECT_LE(test::maxAbsDifference(image, *decoded, 2), 13.f / 255.f);

  // Decoding the same blocks as the full 8x4 shows the padding: identical inputs get identical codes, so
  // padded texels decode exactly like the edge texel they copy.
  Result<Image> padded = decompressBC5(*blocks, 8, 4);
  ASSERT_TRUE(padded.ok());
  for (uint32_t y = 0; y < 4; ++y) {
    for (uint32_t x = 0; x < 8; ++x) {
      for (uint32_t c = 0; c < 2; ++c)
        EXPECT_EQ(padded->at(x, y, c), padded->at(std::min(x, 4u), std::min(y, 2u), c)) << x << "," << y;
    }
  }
}

TEST(BC5Compress, OneTexelImageIsOneBlock) {
  const Image image =
      makeImage(1, 1, 2, [](uint32_t, uint32_t, uint32_t c) { return c == 0 ? 0.25f : 0.75f; });
  Result<std::vector<std::byte>> blocks = compressBC5(image);
  ASSERT_TRUE(blocks.ok());
  ASSERT_EQ(blocks->size(), 16u);
  Result<Image> decoded = decompressBC5(*blocks, 1, 1);
  ASSERT_TRUE(decoded.ok());
  EXPECT_NEAR(decoded->at(0, 0, 0), 0.25f, 0.5f / 255.f);
  EXPECT_NEAR(decoded->at(0, 0, 1), 0.75f, 0.5f / 255.f);
}

TEST(BC5Errors, ZeroSizeImageIsImageSize) {
  for (const Image& image : {Image{}, makeImage(0, 4, 2, [](uint32_t, uint32_t, uint32_t) { return 0.f; })}) {
    Result<std::vector<std::byte>> blocks = compressBC5(image);
    ASSERT_FALSE(blocks.ok());
    EXPECT_EQ(blocks.error().id, uint32_t(dermis::image::MessageId::ImageSize));
    EXPECT_NE(blocks.error().message.find("compressBC5"), std::string::npos) << blocks.error().message;
  }
}

TEST(BC5Errors, MismatchedPixelBufferIsImageSize) {
  Image image = makeImage(4, 4, 2, [](uint32_t, uint32_t, uint32_t) { return 0.f; });
  image.pixels.resize(10);
  Result<std::vector<std::byte>> blocks = compressBC5(image);
  ASSERT_FALSE(blocks.ok());
  EXPECT_EQ(blocks.error().id, uint32_t(dermis::image::MessageId::ImageSize));
}

TEST(BC5Errors, OneChannelIsImageFormat) {
  Result<std::vector<std::byte>> blocks =
      compressBC5(makeImage(4, 4, 1, [](uint32_t, uint32_t, uint32_t) { return 0.f; }));
  ASSERT_FALSE(blocks.ok());
  EXPECT_EQ(blocks.error().id, uint32_t(dermis::image::MessageId::ImageFormat));
}

TEST(BC5Errors, DecompressChecksSizes) {
  const std::vector<std::byte> oneBlock(16);
  EXPECT_TRUE(decompressBC5(oneBlock, 4, 4).ok());
  for (auto [w, h] :
       {std::pair{0u, 4u}, std::pair{4u, 0u}, std::pair{5u, 4u}, std::pair{kMaxImageExtent + 4, 4u}}) {
    Result<Image> image = decompressBC5(oneBlock, w, h);
    ASSERT_FALSE(image.ok()) << w << "x" << h;
    EXPECT_EQ(image.error().id, uint32_t(dermis::image::MessageId::ImageSize));
  }
  Result<Image> shortData = decompressBC5(std::span(oneBlock).first(15), 4, 4);
  ASSERT_FALSE(shortData.ok());
  EXPECT_EQ(shortData.error().id, uint32_t(dermis::image::MessageId::ImageSize));
}

}  // namespace
}  // namespace dermis::image
