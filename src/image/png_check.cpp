#include "png_check.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dermis/image.h"

namespace dermis::image {
namespace {

constexpr std::array<uint8_t, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
// A chunk is length (4), type (4), data (length) and CRC (4).
constexpr size_t kChunkOverhead = 12;

uint32_t readBigEndian32(const std::byte* p) {
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

bool isLetter(std::byte b) {
  const auto c = uint8_t(b);
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}

struct PngHeader {
  uint32_t width = 0;
  uint32_t height = 0;
  uint8_t depth = 0;
  uint8_t colourType = 0;
  bool interlaced = false;
};

// Samples per pixel of each colour type, 0 where PNG defines none.
uint32_t samplesPerPixel(uint8_t colourType) {
  switch (colourType) {
    case 0:
      return 1;  // grey
    case 2:
      return 3;  // RGB
    case 3:
      return 1;  // palette index
    case 4:
      return 2;  // grey + alpha
    case 6:
      return 4;  // RGBA
    default:
      return 0;
  }
}

// Combinations PNG allows (libpng rejects the others, printing).
bool validColourTypeAndDepth(uint8_t colourType, uint8_t depth) {
  switch (colourType) {
    case 0:
      return depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16;
    case 3:
      return depth == 1 || depth == 2 || depth == 4 || depth == 8;
    case 2:
    case 4:
    case 6:
      return depth == 8 || depth == 16;
    default:
      return false;
  }
}

// The filtered scanlines the decompressed image data must hold: per pass (one, or Adam7's seven), how many
// rows and the bytes of each row including its leading filter-type byte.
struct Pass {
  uint64_t rows = 0;
  uint64_t rowBytes = 0;
};

std::vector<Pass> scanlineLayout(const PngHeader& header) {
  const uint64_t bitsPerPixel = uint64_t(samplesPerPixel(header.colourType)) * header.depth;
  const auto rowBytes = [&](uint64_t width) { return 1 + (width * bitsPerPixel + 7) / 8; };
  if (!header.interlaced) return {{header.height, rowBytes(header.width)}};
  constexpr std::array<uint32_t, 7> x0 = {0, 4, 0, 2, 0, 1, 0}, dx = {8, 8, 4, 4, 2, 2, 1};
  constexpr std::array<uint32_t, 7> y0 = {0, 0, 4, 0, 2, 0, 1}, dy = {8, 8, 8, 4, 4, 2, 2};
  std::vector<Pass> passes;
  for (size_t p = 0; p < 7; ++p) {
    const uint64_t w = header.width > x0[p] ? (header.width - x0[p] + dx[p] - 1) / dx[p] : 0;
    const uint64_t h = header.height > y0[p] ? (header.height - y0[p] + dy[p] - 1) / dy[p] : 0;
    if (w > 0 && h > 0)
      passes.push_back({h, rowBytes(w)});  // empty passes hold no rows, not even filter bytes
  }
  return passes;
}

class PngChecker {
 public:
  explicit PngChecker(std::string_view name) : prefix_("image '" + std::string(name) + "': ") {}

  Error truncated(const std::string& detail) const {
    return makeError(ErrorCode::InvalidData, MessageId::ImageRead, prefix_ + "truncated PNG data: " + detail);
  }
  Error corrupt(const std::string& detail) const {
    return makeError(ErrorCode::InvalidData, MessageId::ImageRead, prefix_ + "corrupt PNG data: " + detail);
  }
  Error malformed(const std::string& detail) const {
    return makeError(ErrorCode::InvalidData, MessageId::ImageFormat, prefix_ + "invalid PNG: " + detail);
  }
  Error size(const std::string& detail) const {
    return makeError(ErrorCode::InvalidData, MessageId::ImageSize, prefix_ + detail);
  }

  Result<PngHeader> parseHeader(std::span<const std::byte> ihdr) const {
    PngHeader header;
    header.width = readBigEndian32(ihdr.data());
    header.height = readBigEndian32(ihdr.data() + 4);
    header.depth = uint8_t(ihdr[8]);
    header.colourType = uint8_t(ihdr[9]);
    header.interlaced = uint8_t(ihdr[12]) == 1;
    const std::string extents = std::to_string(header.width) + "x" + std::to_string(header.height);
    if (header.width == 0 || header.height == 0)
      return size("PNG header declares " + extents + ", width and height must be > 0");
    if (header.width > kMaxImageExtent || header.height > kMaxImageExtent)
      return size("PNG header declares " + extents + ", above the limit of " +
                  std::to_string(kMaxImageExtent));
    if (!validColourTypeAndDepth(header.colourType, header.depth))
      return malformed("colour type " + std::to_string(header.colourType) + " with bit depth " +
                       std::to_string(header.depth));
    if (ihdr[10] != std::byte{0} || ihdr[11] != std::byte{0} || uint8_t(ihdr[12]) > 1)
      return malformed("unknown compression, filter or interlace method in IHDR");
    return header;
  }

  // Inflates the concatenated IDAT data, discarding the output, to find what libpng would fail on while it
  // reads the rows: a corrupt deflate stream, fewer bytes than the scanlines need, or a filter type above 4.
  // Whatever follows the last scanline libpng only warns about, so the check stops there. Costs one extra
  // inflate.
  Status checkImageData(const PngHeader& header, const std::vector<std::span<const std::byte>>& idat) const {
    const std::vector<Pass> passes = scanlineLayout(header);
    size_t pass = 0;
    uint64_t row = 0;
    uint64_t byteInRow = 0;
    const auto complete = [&] { return pass == passes.size(); };
    // Walks decompressed bytes through the layout, a row at a time; false at an invalid filter byte.
    const auto consume = [&](const unsigned char* bytes, size_t count) {
      size_t i = 0;
      while (i < count && !complete()) {
        if (byteInRow == 0 && bytes[i] > 4) return false;
        const uint64_t step = std::min<uint64_t>(passes[pass].rowBytes - byteInRow, count - i);
        i += size_t(step);
        byteInRow += step;
        if (byteInRow < passes[pass].rowBytes) continue;
        byteInRow = 0;
        if (++row < passes[pass].rows) continue;
        row = 0;
        ++pass;
      }
      return true;
    };

    z_stream stream{};
    if (inflateInit(&stream) != Z_OK) return corrupt("zlib could not start");
    std::array<unsigned char, 16384> sink{};
    int status = Z_OK;
    bool badFilter = false;
    // One inflate step; the input is whatever is left in `stream`.
    const auto step = [&] {
      stream.next_out = sink.data();
      stream.avail_out = uInt(sink.size());
      status = inflate(&stream, Z_NO_FLUSH);
      const size_t produced = sink.size() - stream.avail_out;
      badFilter = !consume(sink.data(), produced);
      return produced;
    };
    for (const auto& chunk : idat) {
      stream.next_in = reinterpret_cast<Bytef*>(const_cast<std::byte*>(chunk.data()));
      stream.avail_in = uInt(chunk.size());
      while (stream.avail_in > 0 && status == Z_OK && !badFilter && !complete()) step();
    }
    // zlib may still hold output once all input is in.
    while (status == Z_OK && !badFilter && !complete())
      if (step() == 0) break;
    const std::string zlibMessage = stream.msg ? stream.msg : "no message";
    inflateEnd(&stream);

    if (badFilter) return corrupt("invalid scanline filter type in the image data");
    if (complete()) return okStatus();
    if (status == Z_MEM_ERROR)
      return makeError(ErrorCode::OutOfMemory, MessageId::ImageRead,
                       prefix_ + "zlib ran out of memory checking the PNG data");
    if (status == Z_DATA_ERROR || status == Z_NEED_DICT)
      return corrupt("the compressed image data is damaged (zlib: " + zlibMessage + ")");
    return truncated("the compressed image data ends before the last scanline");
  }

 private:
  std::string prefix_;
};

}  // namespace

bool hasPngSignature(std::span<const std::byte> data) {
  if (data.size() < kSignature.size()) return false;
  for (size_t i = 0; i < kSignature.size(); ++i)
    if (uint8_t(data[i]) != kSignature[i]) return false;
  return true;
}

Status checkPngStream(std::span<const std::byte> data, std::string_view name) {
  const PngChecker check(name);
  if (!hasPngSignature(data)) return check.malformed("no PNG signature");

  PngHeader header;
  bool sawHeader = false;
  bool sawPalette = false;
  std::vector<std::span<const std::byte>> idat;
  size_t offset = kSignature.size();
  while (true) {
    const size_t remaining = data.size() - offset;
    const std::string at = " at byte " + std::to_string(offset);
    if (remaining < kChunkOverhead) return check.truncated("the file ends" + at + " before the IEND chunk");
    const uint32_t length = readBigEndian32(data.data() + offset);
    const std::span<const std::byte> type = data.subspan(offset + 4, 4);
    if (length > 0x7fffffffu) return check.corrupt("chunk length " + std::to_string(length) + at);
    for (std::byte b : type)
      if (!isLetter(b)) return check.corrupt("invalid chunk type" + at);
    const std::string typeName(reinterpret_cast<const char*>(type.data()), 4);
    if (remaining - kChunkOverhead < length)
      return check.truncated("chunk " + typeName + at + " needs " + std::to_string(length + kChunkOverhead) +
                             " bytes, " + std::to_string(remaining) + " remain");
    const std::span<const std::byte> body = data.subspan(offset + 8, length);

    // libpng fails on a bad CRC in a critical chunk (upper-case first letter) and quietly drops ancillary
    // ones.
    const bool critical = (uint8_t(type[0]) & 0x20) == 0;
    if (critical) {
      const auto* crcStart = reinterpret_cast<const Bytef*>(type.data());
      const uLong crc = crc32(crc32(0L, Z_NULL, 0), crcStart, uInt(4 + length));
      if (crc != readBigEndian32(data.data() + offset + 8 + length))
        return check.corrupt("CRC mismatch in chunk " + typeName + at);
    }

    if (!sawHeader) {
      if (typeName != "IHDR" || length != 13) return check.malformed("the first chunk is not a 13-byte IHDR");
      DERMIS_ASSIGN_OR_RETURN(header, check.parseHeader(body));
      sawHeader = true;
    } else if (typeName == "IHDR") {
      return check.malformed("second IHDR chunk" + at);
    } else if (typeName == "PLTE") {
      // libpng fails (printing) on an empty palette, on a second one and, for a paletted image, on one that
      // is not whole RGB entries or holds more than 256; a PLTE after the image data it ignores.
      if (idat.empty()) {
        if (sawPalette) return check.malformed("second PLTE chunk" + at);
        if (length == 0 || (header.colourType == 3 && (length % 3 != 0 || length > 3 * 256)))
          return check.malformed("PLTE chunk of " + std::to_string(length) + " bytes" + at +
                                 ", expected 1 to 256 RGB entries of 3 bytes");
      }
      sawPalette = true;
    } else if (typeName == "IDAT") {
      if (header.colourType == 3 && !sawPalette)
        return check.malformed("paletted image without a PLTE chunk");
      idat.push_back(body);
    } else if (typeName == "IEND") {
      if (idat.empty()) return check.malformed("no IDAT chunk before IEND");
      return check.checkImageData(header, idat);
    } else if (critical) {
      return check.malformed("unknown critical chunk " + typeName + at);
    }
    offset += kChunkOverhead + length;
  }
}

}  // namespace dermis::image
