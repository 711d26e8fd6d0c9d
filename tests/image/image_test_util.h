// Helpers for the dermis::image tests: synthetic images, scratch files, hand-made PNG streams and a check
// that nothing was printed to stderr.
#pragma once

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "dermis/image.h"
#include "test_assets.h"

namespace dermis::image::test {

inline Image makeImage(uint32_t width, uint32_t height, uint32_t channels,
                       const std::function<float(uint32_t x, uint32_t y, uint32_t c)>& value) {
  Image image;
  image.width = width;
  image.height = height;
  image.channels = channels;
  image.pixels.resize(size_t(width) * height * channels);
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x)
      for (uint32_t c = 0; c < channels; ++c) image.at(x, y, c) = value(x, y, c);
  return image;
}

// A fresh path under the test output directory; the file is removed if it exists.
inline std::filesystem::path scratchPath(const std::string& name) {
  const std::filesystem::path dir = dermis::test::outputDir() / "image";
  std::filesystem::create_directories(dir);
  std::filesystem::remove(dir / name);
  return dir / name;
}

inline std::vector<std::byte> readBytes(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  const std::vector<char> chars{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  std::vector<std::byte> bytes(chars.size());
  for (size_t i = 0; i < chars.size(); ++i) bytes[i] = std::byte(chars[i]);
  return bytes;
}

inline void writeBytes(const std::filesystem::path& path, std::span<const std::byte> bytes) {
  std::ofstream file(path, std::ios::binary);
  file.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

inline void writeText(const std::filesystem::path& path, std::string_view text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
}

inline void appendBigEndian32(std::vector<std::byte>& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(std::byte((v >> shift) & 0xff));
}

// One PNG chunk: length, type, data and the CRC of type + data.
inline void appendPngChunk(std::vector<std::byte>& out, std::string_view type,
                           std::span<const std::byte> data) {
  appendBigEndian32(out, uint32_t(data.size()));
  std::vector<std::byte> typed;
  for (char c : type) typed.push_back(std::byte(c));
  typed.insert(typed.end(), data.begin(), data.end());
  out.insert(out.end(), typed.begin(), typed.end());
  appendBigEndian32(out,
                    uint32_t(crc32(0, reinterpret_cast<const Bytef*>(typed.data()), uInt(typed.size()))));
}

inline std::vector<std::byte> pngHeaderChunkData(uint32_t width, uint32_t height, uint8_t depth,
                                                 uint8_t colourType) {
  std::vector<std::byte> ihdr;
  appendBigEndian32(ihdr, width);
  appendBigEndian32(ihdr, height);
  for (uint8_t b : {depth, colourType, uint8_t(0), uint8_t(0), uint8_t(0)}) ihdr.push_back(std::byte(b));
  return ihdr;
}

struct PngLayout {
  uint32_t width = 0;
  uint32_t height = 0;
  uint8_t depth = 8;
  uint8_t colourType = 2;  // RGB
  bool interlaced = false;
};

// Deflates `scanlines` (filtered rows, each led by its filter byte, Adam7 passes in order) and frames them as
// a PNG with `extraChunks` (already framed) between IHDR and IDAT, so a test controls every byte that
// matters.
inline std::vector<std::byte> framePng(const PngLayout& layout, const std::vector<uint8_t>& scanlines,
                                       std::span<const std::byte> extraChunks = {}) {
  uLongf packedSize = compressBound(uLong(scanlines.size()));
  std::vector<std::byte> packed(packedSize);
  compress(reinterpret_cast<Bytef*>(packed.data()), &packedSize, scanlines.data(), uLong(scanlines.size()));
  packed.resize(packedSize);

  std::vector<std::byte> png;
  constexpr uint8_t kSignature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  for (uint8_t b : kSignature) png.push_back(std::byte(b));
  std::vector<std::byte> ihdr =
      pngHeaderChunkData(layout.width, layout.height, layout.depth, layout.colourType);
  ihdr[12] = std::byte(layout.interlaced ? 1 : 0);
  appendPngChunk(png, "IHDR", ihdr);
  png.insert(png.end(), extraChunks.begin(), extraChunks.end());
  appendPngChunk(png, "IDAT", packed);
  appendPngChunk(png, "IEND", {});
  return png;
}

// Unfiltered 8-bit scanlines of `samples` per pixel, whole or as the seven Adam7 passes.
inline std::vector<uint8_t> scanlines8(
    uint32_t width, uint32_t height, uint32_t samples,
    const std::function<uint8_t(uint32_t x, uint32_t y, uint32_t c)>& value, bool interlaced = false) {
  struct Pass {
    uint32_t x0, y0, dx, dy;
  };
  const std::vector<Pass> passes =
      interlaced ? std::vector<Pass>{{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                                     {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}}
                 : std::vector<Pass>{{0, 0, 1, 1}};
  std::vector<uint8_t> raw;
  for (const Pass& p : passes) {
    if (p.x0 >= width) continue;  // an empty pass has no rows at all
    for (uint32_t y = p.y0; y < height; y += p.dy) {
      raw.push_back(0);  // filter type None
      for (uint32_t x = p.x0; x < width; x += p.dx)
        for (uint32_t c = 0; c < samples; ++c) raw.push_back(value(x, y, c));
    }
  }
  return raw;
}

// An 8-bit RGB PNG written by hand (see framePng).
inline std::vector<std::byte> handMadePng(
    uint32_t width, uint32_t height, const std::function<uint8_t(uint32_t x, uint32_t y, uint32_t c)>& value,
    std::span<const std::byte> extraChunks = {}) {
  return framePng({width, height}, scanlines8(width, height, 3, value), extraChunks);
}

// What `action` printed to stderr (at the file-descriptor level, so C libraries' output is caught too).
inline std::string stderrOf(const std::function<void()>& action) {
  testing::internal::CaptureStderr();
  action();
  return testing::internal::GetCapturedStderr();
}

// Largest absolute difference over the first `channels` channels of two images of equal extents.
inline float maxAbsDifference(const Image& a, const Image& b, uint32_t channels) {
  float worst = 0.f;
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = 0; x < a.width; ++x)
      for (uint32_t c = 0; c < channels; ++c)
        worst = std::max(worst, std::abs(a.at(x, y, c) - b.at(x, y, c)));
  return worst;
}

}  // namespace dermis::image::test
