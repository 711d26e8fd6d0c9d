// Write-then-read round trips through OpenImageIO, memory reads and the sRGB rule.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "dermis/image.h"
#include "image_test_util.h"

namespace dermis::image {
namespace {

using test::makeImage;
using test::scratchPath;

// Values on the 8-bit grid, different per texel and channel, including 0 and 255.
float gridValue(uint32_t x, uint32_t y, uint32_t c) {
  return float((x * 37 + y * 11 + c * 91) % 256) / 255.f;
}

// 8-bit data must come back on the same level, and as the float the reader documents (k / 255).
void expectSame8Bit(const Image& written, const Image& read) {
  ASSERT_EQ(read.width, written.width);
  ASSERT_EQ(read.height, written.height);
  ASSERT_EQ(read.channels, written.channels);
  for (size_t i = 0; i < written.pixels.size(); ++i) {
    ASSERT_EQ(std::lround(read.pixels[i] * 255.f), std::lround(written.pixels[i] * 255.f)) << "float " << i;
    ASSERT_NEAR(read.pixels[i], written.pixels[i], 1e-6f) << "float " << i;
  }
}

Image writeAndRead(const std::string& name, const Image& image) {
  const auto path = scratchPath(name);
  const Status written = writeImage(path, image);
  EXPECT_TRUE(written.ok()) << written.error().describe();
  Result<Image> read = readImage(path);
  EXPECT_TRUE(read.ok()) << read.error().describe();
  return read.ok() ? std::move(read).value() : Image{};
}

TEST(ImageIo, PngRoundTripIsExactFor8BitValues) {
  for (uint32_t channels : {1u, 2u, 3u, 4u}) {
    SCOPED_TRACE(channels);
    // Straight alpha, including colour under alpha 0: the reader must not premultiply nor the writer divide.
    const Image image = makeImage(37, 19, channels, gridValue);
    expectSame8Bit(image, writeAndRead("roundtrip" + std::to_string(channels) + ".png", image));
  }
}

TEST(ImageIo, TgaRoundTripIsExactFor8BitValues) {
  for (uint32_t channels : {1u, 3u, 4u}) {
    SCOPED_TRACE(channels);
    const Image image = makeImage(23, 17, channels, gridValue);
    expectSame8Bit(image, writeAndRead("roundtrip" + std::to_string(channels) + ".tga", image));
  }
}

TEST(ImageIo, ExrRoundTripIsWithinHalfPrecision) {
  // HDR values, negatives and small values: half keeps 11 significant bits, so the relative error of a
  // normal half is at most 2^-11; the absolute term covers half's subnormals (spacing 2^-24).
  const Image image = makeImage(31, 13, 4, [](uint32_t x, uint32_t y, uint32_t c) {
    return std::sin(float(x * 3 + y * 7 + c)) * std::pow(10.f, float(int(c) - 2)) * float(y + 1);
  });
  const Image read = writeAndRead("roundtrip.exr", image);
  ASSERT_EQ(read.width, image.width);
  ASSERT_EQ(read.height, image.height);
  ASSERT_EQ(read.channels, 4u);
  EXPECT_FALSE(read.srgb);
  for (size_t i = 0; i < image.pixels.size(); ++i)
    ASSERT_NEAR(read.pixels[i], image.pixels[i], std::abs(image.pixels[i]) * 0x1p-11f + 0x1p-24f)
        << "float " << i;
}

TEST(ImageIo, JpegRoundTripIsCloseAndStoresRgb) {
  // JPEG is lossy; a smooth image at the writer's default quality stays within a few levels.
  const auto smooth = [](uint32_t x, uint32_t y, uint32_t c) {
    return 0.5f + 0.4f * std::sin(float(x) * 0.05f + float(c)) * std::cos(float(y) * 0.04f);
  };
  const Image rgb = makeImage(64, 48, 3, smooth);
  const Image read = writeAndRead("roundtrip.jpg", rgb);
  ASSERT_EQ(read.channels, 3u);
  EXPECT_TRUE(read.srgb);
  EXPECT_LE(test::maxAbsDifference(rgb, read, 3), 6.f / 255.f);

  // Four channels lose alpha; two become RGB with blue 0.
  const Image rgba = makeImage(64, 48, 4, smooth);
  const Image readRgba = writeAndRead("rgba.jpg", rgba);
  ASSERT_EQ(readRgba.channels, 3u);
  EXPECT_LE(test::maxAbsDifference(rgba, readRgba, 3), 6.f / 255.f);
  const Image rg = makeImage(64, 48, 2, smooth);
  const Image readRg = writeAndRead("rg.jpg", rg);
  ASSERT_EQ(readRg.channels, 3u);
  EXPECT_LE(test::maxAbsDifference(rg, readRg, 2), 6.f / 255.f);
  for (uint32_t y = 0; y < readRg.height; ++y)
    for (uint32_t x = 0; x < readRg.width; ++x) ASSERT_LE(readRg.at(x, y, 2), 6.f / 255.f);
}

TEST(ImageIo, EightBitWritersClampAndMapNanToZero) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Image image = makeImage(4, 1, 1, [](uint32_t, uint32_t, uint32_t) { return 0.f; });
  image.pixels = {-0.5f, 1.5f, nan, 0.5f};
  const Image read = writeAndRead("clamped.png", image);
  ASSERT_EQ(read.pixels.size(), 4u);
  EXPECT_EQ(read.pixels[0], 0.f);
  EXPECT_EQ(read.pixels[1], 1.f);
  EXPECT_EQ(read.pixels[2], 0.f);
  EXPECT_EQ(std::lround(read.pixels[3] * 255.f), 128);  // 127.5 rounds up
}

TEST(ImageIo, UpperCaseExtensionsAreRecognised) {
  const Image image = makeImage(8, 8, 3, gridValue);
  expectSame8Bit(image, writeAndRead("UPPER.PNG", image));
}

// The PNG checks run before OIIO (see src/image/png_check.h) must pass every valid layout: Adam7 interlacing
// (including sizes where passes are empty) and bit depths below 8 (rows padded to whole bytes).
TEST(ImageIo, InterlacedAndLowBitDepthPngsRead) {
  const auto value = [](uint32_t x, uint32_t y, uint32_t c) {
    return uint8_t((x * 29 + y * 13 + c * 71) % 256);
  };
  for (auto [width, height] : {std::pair{13u, 11u}, std::pair{1u, 1u}, std::pair{3u, 2u}}) {
    SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
    const auto png =
        test::framePng({width, height, 8, 2, true}, test::scanlines8(width, height, 3, value, true));
    Result<Image> read = readImageFromMemory(png, "interlaced.png");
    ASSERT_TRUE(read.ok()) << read.error().describe();
    ASSERT_EQ(read->width, width);
    for (uint32_t y = 0; y < height; ++y)
      for (uint32_t x = 0; x < width; ++x)
        for (uint32_t c = 0; c < 3; ++c) ASSERT_EQ(std::lround(read->at(x, y, c) * 255.f), value(x, y, c));
  }

  // 1-bit grey, 13 wide: two bytes per row, the last three bits padding. Texel x is set when x is odd.
  const std::vector<uint8_t> row = {0, 0b01010101, 0b01010000};
  std::vector<uint8_t> rows;
  for (uint32_t y = 0; y < 3; ++y)
    for (uint8_t b : row) rows.push_back(b);
  Result<Image> bits = readImageFromMemory(test::framePng({13, 3, 1, 0, false}, rows), "bits.png");
  ASSERT_TRUE(bits.ok()) << bits.error().describe();
  ASSERT_EQ(bits->channels, 1u);
  for (uint32_t x = 0; x < 13; ++x) EXPECT_EQ(bits->at(x, 2, 0), x % 2 == 1 ? 1.f : 0.f) << x;
}

TEST(ImageIo, ReadFromMemoryMatchesReadFromFile) {
  const Image image = makeImage(33, 21, 4, gridValue);
  const auto path = scratchPath("memory.png");
  ASSERT_TRUE(writeImage(path, image).ok());
  const auto bytes = test::readBytes(path);
  Result<Image> fromMemory = readImageFromMemory(bytes, "memory.png");
  ASSERT_TRUE(fromMemory.ok()) << fromMemory.error().describe();
  Result<Image> fromFile = readImage(path);
  ASSERT_TRUE(fromFile.ok()) << fromFile.error().describe();
  EXPECT_EQ(fromMemory->pixels, fromFile->pixels);
  EXPECT_EQ(fromMemory->srgb, fromFile->srgb);
  expectSame8Bit(image, *fromMemory);
}

TEST(ImageIo, ReadFromMemoryFindsTheFormatWhateverTheHint) {
  const Image image =
      makeImage(16, 8, 3, [](uint32_t x, uint32_t y, uint32_t c) { return float(x + y + c) / 8.f; });
  for (const char* extension : {".exr", ".tga", ".png"}) {
    SCOPED_TRACE(extension);
    const auto path = scratchPath(std::string("hint") + extension);
    ASSERT_TRUE(writeImage(path, image).ok());
    // None of these hints names the format (nor, for OIIO, a valid file name); the data decides.
    for (const char* hint : {"texture.jpg", "", "no-extension", "odd:name?.png"}) {
      SCOPED_TRACE(hint);
      Result<Image> read = readImageFromMemory(test::readBytes(path), hint);
      ASSERT_TRUE(read.ok()) << read.error().describe();
      EXPECT_EQ(read->width, 16u);
      EXPECT_EQ(read->channels, 3u);
    }
  }
}

TEST(ImageIo, SrgbFlagSurvivesPngAndTga) {
  for (const char* extension : {".png", ".tga"}) {
    for (bool srgb : {true, false}) {
      SCOPED_TRACE(std::string(extension) + (srgb ? " sRGB" : " linear"));
      Image image = makeImage(8, 8, 3, gridValue);
      image.srgb = srgb;
      EXPECT_EQ(writeAndRead(std::string(srgb ? "srgb" : "linear") + extension, image).srgb, srgb);
    }
  }
}

TEST(ImageIo, SrgbFlagFollowsTheContainer) {
  Image image = makeImage(8, 8, 3, gridValue);
  image.srgb = true;
  EXPECT_FALSE(writeAndRead("srgb.exr", image).srgb) << "EXR is scene-linear";
  image.srgb = false;
  EXPECT_TRUE(writeAndRead("linear.jpg", image).srgb) << "JPEG is always read as sRGB";
}

TEST(ImageIo, PngColourChunksDecideSrgb) {
  const auto grey = [](uint32_t x, uint32_t y, uint32_t) { return uint8_t(x * 16 + y); };
  std::vector<std::byte> gamma22, gamma10, srgbChunk;
  std::vector<std::byte> value;
  test::appendBigEndian32(value, 45455);  // gAMA stores 100000 / gamma
  test::appendPngChunk(gamma22, "gAMA", value);
  value.clear();
  test::appendBigEndian32(value, 100000);
  test::appendPngChunk(gamma10, "gAMA", value);
  test::appendPngChunk(srgbChunk, "sRGB", std::vector<std::byte>{std::byte{0}});

  const auto srgbOf = [&](std::span<const std::byte> chunks) {
    Result<Image> read = readImageFromMemory(test::handMadePng(8, 8, grey, chunks), "chunks.png");
    EXPECT_TRUE(read.ok()) << read.error().describe();
    return read.ok() && read->srgb;
  };
  EXPECT_TRUE(srgbOf({})) << "an untagged 8-bit PNG";
  EXPECT_TRUE(srgbOf(srgbChunk));
  EXPECT_TRUE(srgbOf(gamma22));
  EXPECT_FALSE(srgbOf(gamma10));
}

}  // namespace
}  // namespace dermis::image
