#include "image_format.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>

#include "dermis/image.h"

namespace dermis::image {
namespace {

constexpr ReadableFormat kPng{"PNG", "png"};
constexpr ReadableFormat kJpeg{"JPEG", "jpeg"};
constexpr ReadableFormat kExr{"OpenEXR", "openexr"};
constexpr ReadableFormat kHdr{"Radiance HDR", "hdr"};
constexpr ReadableFormat kTiff{"TIFF", "tiff"};
constexpr ReadableFormat kDds{"DDS", "dds"};
constexpr ReadableFormat kBmp{"BMP", "bmp"};
constexpr ReadableFormat kGif{"GIF", "gif"};
constexpr ReadableFormat kTga{"TGA", "targa"};

struct Signature {
  std::string_view bytes;
  const ReadableFormat* format;
};

// Leading bytes as the formats' specifications define them. Radiance HDR headers begin "#?" followed by the
// writing program's name (RADIANCE, RGBE, ...), which OpenImageIO does not check either.
constexpr std::array<Signature, 11> kSignatures{{
    {std::string_view("\x89PNG\r\n\x1a\n", 8), &kPng},
    {std::string_view("\xff\xd8\xff", 3), &kJpeg},
    {std::string_view("\x76\x2f\x31\x01", 4), &kExr},
    {std::string_view("#?", 2), &kHdr},
    {std::string_view("II*\0", 4), &kTiff},
    {std::string_view("MM\0*", 4), &kTiff},
    {std::string_view("II+\0", 4), &kTiff},  // BigTIFF
    {std::string_view("MM\0+", 4), &kTiff},
    {std::string_view("DDS ", 4), &kDds},
    {std::string_view("BM", 2), &kBmp},
    {std::string_view("GIF8", 4), &kGif},  // GIF87a and GIF89a
}};

struct Extension {
  std::string_view extension;  // lower case, with the dot
  const ReadableFormat* format;
};

// OpenImageIO 2.4's extension list for each of these readers.
constexpr std::array<Extension, 17> kExtensions{{
    {".png", &kPng},
    {".jpg", &kJpeg},
    {".jpeg", &kJpeg},
    {".jpe", &kJpeg},
    {".jif", &kJpeg},
    {".jfif", &kJpeg},
    {".jfi", &kJpeg},
    {".exr", &kExr},
    {".hdr", &kHdr},
    {".rgbe", &kHdr},
    {".tif", &kTiff},
    {".tiff", &kTiff},
    {".dds", &kDds},
    {".bmp", &kBmp},
    {".dib", &kBmp},
    {".gif", &kGif},
    {".tga", &kTga},
}};

const ReadableFormat* bySignature(std::span<const std::byte> head) {
  for (const Signature& signature : kSignatures)
    if (head.size() >= signature.bytes.size() &&
        std::equal(signature.bytes.begin(), signature.bytes.end(), head.begin(),
                   [](char expected, std::byte seen) { return std::byte(expected) == seen; }))
      return signature.format;
  return nullptr;
}

// TGA has no signature; its 18-byte header is the nearest thing: a colour-map type of 0 or 1, an image type
// TGA defines (colour-mapped, true-colour or grey, raw or run-length), a non-zero size and a pixel depth TGA
// allows. Random bytes pass with a probability of about 1e-6.
bool looksLikeTga(std::span<const std::byte> head) {
  if (head.size() < 18) return false;
  const auto byte = [&](size_t i) { return std::to_integer<unsigned>(head[i]); };
  const unsigned mapType = byte(1);
  const unsigned imageType = byte(2) & ~8u;  // bit 3: run-length encoded
  const bool known = (mapType == 1 && imageType == 1) || (mapType <= 1 && (imageType == 2 || imageType == 3));
  const unsigned width = byte(12) | byte(13) << 8;
  const unsigned height = byte(14) | byte(15) << 8;
  const unsigned depth = byte(16);
  const bool depthAllowed = depth == 8 || depth == 15 || depth == 16 || depth == 24 || depth == 32;
  return known && (byte(2) & ~11u) == 0 && width > 0 && height > 0 && depthAllowed && (byte(17) & 0xc0) == 0;
}

std::string lowerExtension(std::string_view name) {
  std::string extension = std::filesystem::path(name).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](char c) { return char(std::tolower(static_cast<unsigned char>(c))); });
  return extension;
}

const ReadableFormat* byExtension(std::string_view extension) {
  for (const Extension& known : kExtensions)
    if (known.extension == extension) return known.format;
  return nullptr;
}

// "89 50 4e 47 'PNG'": hex, then the printable characters, so both binary and text data read clearly.
std::string describeBytes(std::span<const std::byte> head) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  std::string text;
  for (std::byte b : head.first(std::min<size_t>(head.size(), 8))) {
    const auto value = std::to_integer<unsigned>(b);
    if (!hex.empty()) hex += ' ';
    hex += kHex[value >> 4];
    hex += kHex[value & 15];
    text += value >= 0x20 && value < 0x7f ? char(value) : '.';
  }
  return hex + " '" + text + "'";
}

unsigned littleEndian16(std::span<const std::byte> head, size_t at) {
  return std::to_integer<unsigned>(head[at]) | std::to_integer<unsigned>(head[at + 1]) << 8;
}

Error sizeError(std::string_view name, const std::string& problem) {
  return makeError(ErrorCode::InvalidData, MessageId::ImageSize,
                   "image '" + std::string(name) + "': " + problem);
}

}  // namespace

Status checkDeclaredExtents(const FormatChoice& choice, std::span<const std::byte> head, uint64_t dataSize,
                            std::string_view name) {
  if (choice.format == &kGif && head.size() >= 10) {
    // OIIO 2.4's GIF reader allocates a canvas of the logical screen's size (up to 65535 x 65535 x 4 bytes)
    // while opening, before Dermis sees the extents.
    const unsigned width = littleEndian16(head, 6);
    const unsigned height = littleEndian16(head, 8);
    if (width == 0 || height == 0 || width > kMaxImageExtent || height > kMaxImageExtent)
      return sizeError(name, "GIF screen declares " + std::to_string(width) + "x" + std::to_string(height) +
                                 ", expected 1 to " + std::to_string(kMaxImageExtent) + " each");
  }
  if (choice.format == &kTga && head.size() >= 18) {
    // Image is allocated at the header's extents before the pixels are read: a few bytes claiming
    // 16384 x 16384 would cost 4 GB. Run-length packets hold at most 128 pixels in at least 2 bytes; raw
    // pixels take their depth's bytes each.
    const unsigned width = littleEndian16(head, 12);
    const unsigned height = littleEndian16(head, 14);
    if (width > kMaxImageExtent || height > kMaxImageExtent) return okStatus();  // decode's ImageSize says so
    const uint64_t pixels = uint64_t(width) * height;
    const uint64_t bytesPerPixel = (std::to_integer<unsigned>(head[16]) + 7) / 8;
    const bool runLength = (std::to_integer<unsigned>(head[2]) & 8) != 0;
    const uint64_t available = dataSize - 18;
    const uint64_t most = runLength ? available / 2 * 128 : available / std::max<uint64_t>(bytesPerPixel, 1);
    if (pixels > most)
      return makeError(ErrorCode::InvalidData, MessageId::ImageRead,
                       "image '" + std::string(name) +
                           "': truncated or damaged TGA data: the header declares " + std::to_string(pixels) +
                           " pixels, the " + std::to_string(available) + " bytes after it hold at most " +
                           std::to_string(most));
  }
  return okStatus();
}

Result<FormatChoice> formatOf(std::span<const std::byte> head, std::string_view name) {
  const std::string extension = lowerExtension(name);
  const ReadableFormat* named = byExtension(extension);
  const auto butNamed = [&](const ReadableFormat* format) {
    return named && named != format ? ", although the name says " + std::string(named->label) : std::string();
  };
  if (const ReadableFormat* signatureFormat = bySignature(head))
    return FormatChoice{signatureFormat, true, "by its signature" + butNamed(signatureFormat)};
  // Whatever the name says: the reader of a format with a signature would refuse data without it.
  if (looksLikeTga(head)) return FormatChoice{&kTga, false, "by its header" + butNamed(&kTga)};
  if (named) return FormatChoice{named, false, "by the extension '" + extension + "', no known signature"};
  const std::string namedAs = extension.empty() ? "no extension" : "the extension '" + extension + "'";
  return makeError(
      ErrorCode::UnsupportedFormat, MessageId::ImageFormat,
      "image '" + std::string(name) + "': not a format Dermis reads (first bytes " + describeBytes(head) +
          " match no known signature, and " + namedAs +
          " names none); it reads PNG, JPEG, OpenEXR, Radiance HDR, TIFF, DDS, BMP, GIF and TGA");
}

}  // namespace dermis::image
