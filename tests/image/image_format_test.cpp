// The data's signature picks the one reader that decodes it (src/image/image_format.h): a misnamed file still
// decodes, damaged data of a known format fails with that format named instead of going through every
// reader OpenImageIO has, and data of no known format is image.format.
#include <chrono>
#include <cstring>
#include <initializer_list>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dermis/image.h"
#include "image_test_util.h"

namespace dermis::image {
namespace {

using test::makeImage;
using test::scratchPath;
using test::stderrOf;

Image gradient(uint32_t channels) {
  return makeImage(16, 8, channels, [](uint32_t x, uint32_t y, uint32_t c) {
    return float((x * 13 + y * 29 + c * 60) % 256) / 255.f;
  });
}

std::vector<std::byte> writtenBytes(const std::string& name, const Image& image) {
  const auto path = scratchPath(name);
  const Status written = writeImage(path, image);
  EXPECT_TRUE(written.ok()) << written.error().describe();
  return test::readBytes(path);
}

// Reads `bytes` from memory under `hint` and from a file called `fileName`; both must agree.
Result<Image> readBothWays(std::span<const std::byte> bytes, const std::string& fileName) {
  const auto path = scratchPath(fileName);
  test::writeBytes(path, bytes);
  Result<Image> fromFile = readImage(path);
  Result<Image> fromMemory = readImageFromMemory(bytes, fileName);
  EXPECT_EQ(fromFile.ok(), fromMemory.ok());
  if (fromFile.ok() && fromMemory.ok()) {
    EXPECT_EQ(fromFile.value().pixels, fromMemory.value().pixels);
  }
  if (!fromFile.ok() && !fromMemory.ok()) {
    EXPECT_EQ(fromFile.error().id, fromMemory.error().id);
  }
  return fromMemory;
}

TEST(ImageFormat, PngNamedJpgDecodesByItsSignature) {
  const Image original = gradient(3);
  const auto png = writtenBytes("real.png", original);
  Result<Image> image = readBothWays(png, "misnamed.jpg");
  ASSERT_TRUE(image.ok()) << image.error().describe();
  EXPECT_EQ(image.value().width, 16u);
  EXPECT_EQ(image.value().channels, 3u);
  // Within 8-bit rounding: decoded as the PNG it is, which is exact, not as a JPEG.
  EXPECT_LE(test::maxAbsDifference(image.value(), original, 3), 0.5f / 255.f);
  EXPECT_EQ(image.value().srgb, original.srgb);
}

TEST(ImageFormat, ExrNamedPngAndJpegNamedTgaDecodeByTheirSignatures) {
  const Image original = gradient(3);
  Result<Image> exr = readBothWays(writtenBytes("real.exr", original), "misnamed.png");
  ASSERT_TRUE(exr.ok()) << exr.error().describe();
  EXPECT_LE(test::maxAbsDifference(exr.value(), original, 3), 1e-3f);
  EXPECT_FALSE(exr.value().srgb);  // read as EXR, which is linear, not as the PNG the name says
  const auto jpegBytes = writtenBytes("real.jpg", original);
  Result<Image> jpeg = readBothWays(jpegBytes, "misnamed.tga");
  ASSERT_TRUE(jpeg.ok()) << jpeg.error().describe();
  Result<Image> named = readImageFromMemory(jpegBytes, "real.jpg");
  ASSERT_TRUE(named.ok()) << named.error().describe();
  EXPECT_EQ(jpeg.value().pixels, named.value().pixels);
  EXPECT_TRUE(jpeg.value().srgb);  // as every JPEG, not as an untagged TGA
}

// TGA has no signature: a plausible header selects its reader whatever the name, else only the extension.
TEST(ImageFormat, TgaIsChosenByItsHeaderOrExtension) {
  const Image original = gradient(4);
  const auto tga = writtenBytes("real.tga", original);
  for (const char* name : {"named.TGA", "texture.bin", "misnamed.png"}) {
    SCOPED_TRACE(name);
    Result<Image> image = readBothWays(tga, name);
    ASSERT_TRUE(image.ok()) << image.error().describe();
    EXPECT_LE(test::maxAbsDifference(image.value(), original, 4), 1e-6f);
  }

  // Colour-map type 7 is no TGA header: only the name sends it to the TGA reader, which refuses it.
  std::vector<std::byte> odd = tga;
  odd[1] = std::byte{7};
  Result<Image> refused = readBothWays(odd, "odd.tga");
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().id, uint32_t(dermis::image::MessageId::ImageFormat))
      << refused.error().describe();
  EXPECT_NE(refused.error().message.find("not readable as TGA (chosen by the extension '.tga'"),
            std::string::npos)
      << refused.error().message;
  Result<Image> unknown = readBothWays(odd, "odd.bin");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().id, uint32_t(dermis::image::MessageId::ImageFormat))
      << unknown.error().describe();
  EXPECT_NE(unknown.error().message.find("'.bin'"), std::string::npos) << unknown.error().message;
}

TEST(ImageFormat, UnknownDataIsImageFormatNamingWhatWasSeen) {
  const std::string text = "plain text, no image";
  for (const char* name : {"notes.txt", "no-extension"}) {
    SCOPED_TRACE(name);
    Error error;
    const std::string printed = stderrOf([&] {
      Result<Image> image = readImageFromMemory(std::as_bytes(std::span(text)), name);
      ASSERT_FALSE(image.ok());
      error = image.error();
    });
    EXPECT_EQ(printed, "");
    EXPECT_EQ(error.id, uint32_t(dermis::image::MessageId::ImageFormat)) << error.describe();
    EXPECT_NE(error.message.find(name), std::string::npos) << error.message;
    EXPECT_NE(error.message.find("70 6c 61 69 6e"), std::string::npos) << error.message;  // "plain" in hex
    EXPECT_NE(error.message.find("'plain te'"), std::string::npos) << error.message;
  }
}

// 4 KB of noise behind each format's signature. OpenImageIO 2.4 would try every other reader it has on each
// (15 s for the GIF one in a release build); with only the signature's reader it must fail at once, saying
// which reader refused it.
TEST(ImageFormat, DamagedDataOfAKnownFormatFailsFastNamingTheFormat) {
  struct Case {
    std::string_view signature;
    const char* name;
    const char* format;
  };
  const Case cases[] = {
      {std::string_view("\xff\xd8\xff", 3), "damaged.jpg", "JPEG"},
      {std::string_view("II*\0", 4), "damaged.tif", "TIFF"},
      {std::string_view("MM\0*", 4), "damaged.tif", "TIFF"},
      {std::string_view("DDS ", 4), "damaged.dds", "DDS"},
      {std::string_view("BM", 2), "damaged.bmp", "BMP"},
      {std::string_view("GIF89a\x40\0\x40\0", 10), "damaged.gif", "GIF"},  // a 64 x 64 screen
      {std::string_view("#?RADIANCE\n", 11), "damaged.hdr", "Radiance HDR"},
      {std::string_view("GIF89a\x40\0\x40\0", 10), "damaged-gif-named.png", "GIF"},  // the signature wins
  };
  std::vector<std::byte> noise(4096);
  uint32_t seed = 12345;
  for (std::byte& b : noise) {
    seed = seed * 1103515245u + 12345u;
    b = std::byte(seed >> 24);
  }
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    std::vector<std::byte> data = noise;
    std::memcpy(data.data(), c.signature.data(), c.signature.size());
    Error error;
    const auto start = std::chrono::steady_clock::now();
    const std::string printed = stderrOf([&] {
      Result<Image> image = readImageFromMemory(data, c.name);
      ASSERT_FALSE(image.ok());
      error = image.error();
    });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(printed, "");
    EXPECT_EQ(error.id, uint32_t(dermis::image::MessageId::ImageRead)) << error.describe();
    EXPECT_NE(error.message.find(c.name), std::string::npos) << error.message;
    EXPECT_NE(error.message.find(std::string("read as ") + c.format + " (chosen by its signature"),
              std::string::npos)
        << error.message;
    // Generous for a loaded machine or a sanitizer build; the readers themselves take milliseconds.
    EXPECT_LT(seconds, 5.0) << error.message;
  }
}

// Headers whose extents would make a reader allocate far more than the data can fill are refused from the
// header: a GIF screen (OIIO allocates its canvas while opening) and a TGA's pixels (Image is allocated
// before reading). image_decode_fuzzer found the 36-byte TGA, which cost 6 s and 1.25 GB before.
TEST(ImageFormat, HeaderExtentsTheDataCannotHoldAreRefusedBeforeAnyAllocation) {
  const auto bytesOf = [](std::initializer_list<unsigned> values) {
    std::vector<std::byte> bytes;
    for (unsigned v : values) bytes.push_back(std::byte(v));
    return bytes;
  };
  const auto tga = bytesOf({0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x24, 0x00, 0x00, 0x00, 0x00, 0x00,
                            0x03, 0x26, 0x02, 0x2a, 0x18, 0x20, 0x00, 0x00, 0xc8, 0x50, 0x00, 0x63,
                            0x00, 0xff, 0xf6, 0x00, 0x50, 0xc8, 0x50, 0x50, 0xc8, 0xa0, 0x50, 0xc8});
  Result<Image> truncated = readBothWays(tga, "fuzz.tga");
  ASSERT_FALSE(truncated.ok());
  EXPECT_EQ(truncated.error().id, uint32_t(dermis::image::MessageId::ImageRead))
      << truncated.error().describe();
  EXPECT_NE(truncated.error().message.find("declares 104647174 pixels"), std::string::npos)
      << truncated.error().message;

  std::vector<std::byte> gif = bytesOf({'G', 'I', 'F', '8', '9', 'a', 0xff, 0xff, 0xff, 0xff, 0xf7, 0, 0});
  gif.resize(4096, std::byte{0x2c});
  Result<Image> huge = readBothWays(gif, "huge.gif");
  ASSERT_FALSE(huge.ok());
  EXPECT_EQ(huge.error().id, uint32_t(dermis::image::MessageId::ImageSize)) << huge.error().describe();
  EXPECT_NE(huge.error().message.find("65535x65535"), std::string::npos) << huge.error().message;
}

}  // namespace
}  // namespace dermis::image
