// Every failure is an error value with the right id, a message naming the file, no crash and no output from
// OpenImageIO or the libraries under it.
#include <algorithm>
#include <cstring>
#include <string_view>

#include <gtest/gtest.h>

#include "dermis/image.h"
#include "image_test_util.h"

namespace dermis::image {
namespace {

using test::makeImage;
using test::scratchPath;
using test::stderrOf;

void expectError(const Error& error, MessageId id, const std::string& mustMention) {
  EXPECT_EQ(error.id, uint32_t(id)) << error.describe();
  EXPECT_NE(error.message.find(mustMention), std::string::npos) << error.describe();
}

// readImage on `path`, which must fail with `id`, naming the path and printing nothing.
Error expectReadFails(const std::filesystem::path& path, MessageId id) {
  Error error;
  const std::string printed = stderrOf([&] {
    Result<Image> image = readImage(path);
    ASSERT_FALSE(image.ok());
    error = image.error();
  });
  expectError(error, id, path.string());
  EXPECT_EQ(printed, "");
  return error;
}

Error expectMemoryReadFails(std::span<const std::byte> data, const std::string& hint, MessageId id) {
  Error error;
  const std::string printed = stderrOf([&] {
    Result<Image> image = readImageFromMemory(data, hint);
    ASSERT_FALSE(image.ok());
    error = image.error();
  });
  expectError(error, id, hint);
  EXPECT_EQ(printed, "");
  return error;
}

std::vector<std::byte> writtenFile(const std::string& name, uint32_t channels = 3) {
  const auto path = scratchPath(name);
  const Image image = makeImage(64, 64, channels, [](uint32_t x, uint32_t y, uint32_t c) {
    return float((x * 7 + y * 3 + c * 50) % 256) / 255.f;
  });
  const Status written = writeImage(path, image);
  EXPECT_TRUE(written.ok()) << written.error().describe();
  return test::readBytes(path);
}

std::filesystem::path cutCopy(const std::string& name, std::span<const std::byte> bytes, size_t keep) {
  const auto path = scratchPath(name);
  test::writeBytes(path, bytes.first(keep));
  return path;
}

TEST(ImageErrors, MissingFileIsImageRead) {
  const auto path = scratchPath("does-not-exist.png");
  const Error error = expectReadFails(path, dermis::image::MessageId::ImageRead);
  EXPECT_NE(error.message.find("not found"), std::string::npos) << error.message;
  expectReadFails(dermis::test::outputDir(), dermis::image::MessageId::ImageRead);  // a directory
}

TEST(ImageErrors, TextFileNamedPngIsImageFormatWithOiiosMessage) {
  const auto path = scratchPath("notes.png");
  test::writeText(path, "These are not the pixels you are looking for.\n");
  const Error error = expectReadFails(path, dermis::image::MessageId::ImageFormat);
  EXPECT_NE(error.message.find("Not a PNG file"), std::string::npos) << error.message;  // OIIO's own words
}

TEST(ImageErrors, UnknownTypeIsImageFormat) {
  const auto path = scratchPath("notes.txt");
  test::writeText(path, "plain text\n");
  expectReadFails(path, dermis::image::MessageId::ImageFormat);
  const std::string text = "plain text\n";
  expectMemoryReadFails(std::as_bytes(std::span(text)), "notes.txt", dermis::image::MessageId::ImageFormat);
}

TEST(ImageErrors, EmptyDataIsImageRead) {
  const auto path = scratchPath("empty.png");
  test::writeText(path, "");
  expectReadFails(path, dermis::image::MessageId::ImageRead);
  expectMemoryReadFails({}, "empty.png", dermis::image::MessageId::ImageRead);
}

TEST(ImageErrors, TruncatedPngIsImageRead) {
  const auto png = writtenFile("whole.png");
  ASSERT_GT(png.size(), 100u);
  // Cut inside the pixel data, inside IHDR, and right after the signature.
  for (size_t keep : {png.size() / 2, size_t(20), size_t(8), png.size() - 1}) {
    SCOPED_TRACE(keep);
    const Error error = expectReadFails(cutCopy("cut.png", png, keep), dermis::image::MessageId::ImageRead);
    EXPECT_NE(error.message.find("truncated"), std::string::npos) << error.message;
    expectMemoryReadFails(std::span(png).first(keep), "cut-in-memory.png",
                          dermis::image::MessageId::ImageRead);
  }
}

TEST(ImageErrors, CorruptPngIsImageRead) {
  auto png = writtenFile("corrupt.png");
  // Flip a byte in the middle of the first IDAT's data: the chunk structure stays intact, its CRC does not.
  const std::string_view idat = "IDAT";
  const auto type = std::search(png.begin(), png.end(), idat.begin(), idat.end(),
                                [](std::byte b, char c) { return b == std::byte(c); });
  ASSERT_NE(type, png.end());
  const size_t dataStart = size_t(type - png.begin()) + 4;
  const size_t length = (size_t(png[dataStart - 8]) << 24) | (size_t(png[dataStart - 7]) << 16) |
                        (size_t(png[dataStart - 6]) << 8) | size_t(png[dataStart - 5]);
  ASSERT_GT(length, 8u);
  png[dataStart + length / 2] ^= std::byte{0x5a};
  const auto path = scratchPath("corrupt.png");
  test::writeBytes(path, png);
  const Error error = expectReadFails(path, dermis::image::MessageId::ImageRead);
  EXPECT_NE(error.message.find("CRC"), std::string::npos) << error.message;
}

// Damage under valid CRCs, which only inflating the image data shows. libpng would fail on each of these
// while reading rows, and OIIO 2.4 lets libpng print such failures, so the reader must catch them first.
TEST(ImageErrors, DamagedPngImageDataIsImageRead) {
  const auto value = [](uint32_t x, uint32_t y, uint32_t c) { return uint8_t(x * 9 + y * 5 + c); };
  const test::PngLayout layout{32, 16};
  std::vector<uint8_t> rows = test::scanlines8(32, 16, 3, value);

  std::vector<uint8_t> short_rows(rows.begin(), rows.begin() + std::ptrdiff_t(rows.size() / 2));
  Error error = expectMemoryReadFails(test::framePng(layout, short_rows), "short.png",
                                      dermis::image::MessageId::ImageRead);
  EXPECT_NE(error.message.find("ends before the last scanline"), std::string::npos) << error.message;

  std::vector<uint8_t> badFilter = rows;
  badFilter[(1 + 32 * 3) * 5] = 9;  // the filter byte of row 5
  error = expectMemoryReadFails(test::framePng(layout, badFilter), "filter.png",
                                dermis::image::MessageId::ImageRead);
  EXPECT_NE(error.message.find("filter"), std::string::npos) << error.message;

  // Garbage for a deflate stream, with a correct CRC.
  std::vector<std::byte> png;
  for (uint8_t b : {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a}) png.push_back(std::byte(b));
  test::appendPngChunk(png, "IHDR", test::pngHeaderChunkData(32, 16, 8, 2));
  test::appendPngChunk(png, "IDAT", std::vector<std::byte>(64, std::byte{0xff}));
  test::appendPngChunk(png, "IEND", {});
  error = expectMemoryReadFails(png, "deflate.png", dermis::image::MessageId::ImageRead);
  EXPECT_NE(error.message.find("damaged"), std::string::npos) << error.message;
}

// Palettes libpng fails on, printing "libpng error: PLTE: invalid" and the like (found while timing damaged
// PNGs for image_format.h); the stream check must refuse them first.
TEST(ImageErrors, InvalidPngPaletteIsImageFormat) {
  const auto index = [](uint32_t x, uint32_t y, uint32_t) { return uint8_t((x + y) % 2); };
  const auto paletteOf = [](size_t bytes) {
    std::vector<std::byte> chunk;
    test::appendPngChunk(chunk, "PLTE", std::vector<std::byte>(bytes, std::byte{0x40}));
    return chunk;
  };
  const test::PngLayout paletted{16, 16, 8, 3};
  const std::vector<uint8_t> rows = test::scanlines8(16, 16, 1, index);
  std::vector<std::byte> twice = paletteOf(6);
  const std::vector<std::byte> second = paletteOf(6);
  twice.insert(twice.end(), second.begin(), second.end());
  struct Case {
    const char* name;
    std::vector<std::byte> chunks;
    const char* mention;
  };
  const Case cases[] = {{"partial-entry.png", paletteOf(767), "PLTE chunk of 767 bytes"},
                        {"too-many-entries.png", paletteOf(771), "PLTE chunk of 771 bytes"},
                        {"empty.png", paletteOf(0), "PLTE chunk of 0 bytes"},
                        {"twice.png", twice, "second PLTE chunk"}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const Error error = expectMemoryReadFails(test::framePng(paletted, rows, c.chunks), c.name,
                                              dermis::image::MessageId::ImageFormat);
    EXPECT_NE(error.message.find(c.mention), std::string::npos) << error.message;
  }
  // The same sizes are fine as a suggested palette of an RGB image, which libpng only warns about quietly.
  const test::PngLayout rgb{16, 16, 8, 2};
  const std::vector<uint8_t> rgbRows = test::scanlines8(16, 16, 3, index);
  Result<Image> suggested = readImageFromMemory(test::framePng(rgb, rgbRows, paletteOf(767)), "rgb.png");
  EXPECT_TRUE(suggested.ok()) << suggested.error().describe();
}

TEST(ImageErrors, AbsurdPngHeaderIsImageSizeBeforeAnyAllocation) {
  // A well-formed stream whose IHDR (with a correct CRC) claims 100000 x 100000 RGB: 30 GB as 8-bit, 120 GB
  // as float. The one small IDAT could not fill it; the reader must refuse from the header alone.
  const auto pixel = [](uint32_t, uint32_t, uint32_t) { return uint8_t(0); };
  auto png = test::handMadePng(1, 1, pixel);
  std::vector<std::byte> huge;
  test::appendPngChunk(huge, "IHDR", test::pngHeaderChunkData(100000, 100000, 8, 2));
  std::copy(huge.begin(), huge.end(), png.begin() + 8);  // same length: replaces the 1x1 IHDR in place
  const auto path = scratchPath("huge.png");
  test::writeBytes(path, png);
  const Error error = expectReadFails(path, dermis::image::MessageId::ImageSize);
  EXPECT_NE(error.message.find("100000x100000"), std::string::npos) << error.message;
  expectMemoryReadFails(png, "huge-in-memory.png", dermis::image::MessageId::ImageSize);

  std::vector<std::byte> zero;
  test::appendPngChunk(zero, "IHDR", test::pngHeaderChunkData(0, 16, 8, 2));
  std::copy(zero.begin(), zero.end(), png.begin() + 8);
  expectMemoryReadFails(png, "zero-width.png", dermis::image::MessageId::ImageSize);
}

TEST(ImageErrors, AbsurdHeaderInOtherFormatsIsImageSize) {
  // An uncompressed 24-bit TGA header claiming 60000 x 60000 followed by a few bytes: no magic number, so
  // only the extents check stands between it and a 40 GB float buffer.
  std::vector<std::byte> tga(18 + 64, std::byte{0});
  tga[2] = std::byte{2};  // uncompressed true-colour
  tga[12] = std::byte(60000 & 0xff);
  tga[13] = std::byte(60000 >> 8);
  tga[14] = std::byte(60000 & 0xff);
  tga[15] = std::byte(60000 >> 8);
  tga[16] = std::byte{24};
  const auto path = scratchPath("huge.tga");
  test::writeBytes(path, tga);
  expectReadFails(path, dermis::image::MessageId::ImageSize);
}

TEST(ImageErrors, TruncatedJpegAndExrAreImageRead) {
  for (const char* name : {"whole.jpg", "whole.exr", "whole.tga"}) {
    SCOPED_TRACE(name);
    const auto bytes = writtenFile(name);
    const std::string cutName = std::string("cut-") + name;
    const Error error =
        expectReadFails(cutCopy(cutName, bytes, bytes.size() / 2), dermis::image::MessageId::ImageRead);
    EXPECT_NE(error.message.find("truncated or damaged"), std::string::npos) << error.message;
  }
}

// OpenEXR allocates a header attribute at its declared size before reading it (image_decode_fuzzer found a
// 395-byte file that made it allocate 2 GB); exr_check.h refuses sizes beyond the end of the data.
TEST(ImageErrors, ExrAttributeLargerThanTheFileIsImageReadBeforeAnyAllocation) {
  std::vector<std::byte> bytes = writtenFile("attribute.exr");
  // The "channels" attribute: name, type, then its int32 size. Not always the first attribute: OpenImageIO
  // writes others (e.g. capDate) before it when the spec carries them.
  const std::string_view channels("channels\0chlist\0", 16);
  const auto* begin = reinterpret_cast<const char*>(bytes.data());
  const std::string_view header(begin, bytes.size());
  const size_t at = header.find(channels);
  ASSERT_NE(at, std::string_view::npos);
  const size_t sizeAt = at + channels.size();
  const int32_t huge = 0x7fffffff;
  std::memcpy(bytes.data() + sizeAt, &huge, 4);
  const auto path = scratchPath("attribute-huge.exr");
  test::writeBytes(path, bytes);
  for (const Error& error :
       {expectReadFails(path, dermis::image::MessageId::ImageRead),
        expectMemoryReadFails(bytes, "attribute-huge.exr", dermis::image::MessageId::ImageRead)})
    EXPECT_NE(error.message.find("declares 2147483647 bytes"), std::string::npos) << error.message;
}

TEST(ImageErrors, UnsupportedOutputExtensionIsImageWrite) {
  const Image image = makeImage(4, 4, 3, [](uint32_t, uint32_t, uint32_t) { return 0.5f; });
  for (const char* name : {"picture.bmp", "picture", "picture.png.txt"}) {
    const auto path = scratchPath(name);
    Status status = okStatus();
    const std::string printed = stderrOf([&] { status = writeImage(path, image); });
    ASSERT_FALSE(status.ok()) << name;
    expectError(status.error(), dermis::image::MessageId::ImageWrite, path.string());
    EXPECT_EQ(printed, "");
    EXPECT_FALSE(std::filesystem::exists(path));
  }
}

TEST(ImageErrors, WriteIntoMissingDirectoryIsImageWrite) {
  const auto path = scratchPath("no-such-directory") / "picture.png";
  const Image image = makeImage(4, 4, 3, [](uint32_t, uint32_t, uint32_t) { return 0.5f; });
  Status status = okStatus();
  const std::string printed = stderrOf([&] { status = writeImage(path, image); });
  ASSERT_FALSE(status.ok());
  expectError(status.error(), dermis::image::MessageId::ImageWrite, path.string());
  EXPECT_EQ(printed, "");
}

TEST(ImageErrors, WritingAnInvalidImageIsImageWrite) {
  Image inconsistent = makeImage(4, 4, 3, [](uint32_t, uint32_t, uint32_t) { return 0.5f; });
  inconsistent.pixels.pop_back();
  Image tooManyChannels = makeImage(2, 2, 5, [](uint32_t, uint32_t, uint32_t) { return 0.5f; });
  for (const Image* image : {&inconsistent, &tooManyChannels}) {
    const auto path = scratchPath("invalid.png");
    const Status status = writeImage(path, *image);
    ASSERT_FALSE(status.ok());
    expectError(status.error(), dermis::image::MessageId::ImageWrite, path.string());
    EXPECT_FALSE(std::filesystem::exists(path));
  }
  const Status empty = writeImage(scratchPath("empty-image.exr"), Image{});
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().id, uint32_t(dermis::image::MessageId::ImageWrite));
}

}  // namespace
}  // namespace dermis::image
