// readImage and readImageFromMemory through OpenImageIO.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/strutil.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <exception>
#include <fstream>
#include <new>
#include <string>
#include <vector>

#include "dermis/foundation/file_type_name.h"
#include "dermis/image.h"
#include "exr_check.h"
#include "image_format.h"
#include "oiio_errors.h"
#include "png_check.h"

namespace dermis::image {
namespace {

// Larger files are refused before they are read: the largest image within kMaxImageExtent, four float
// channels uncompressed, stays below it.
constexpr uint64_t kMaxImageFileBytes = uint64_t(5) << 30;

Error readError(ErrorCode code, MessageId id, std::string_view name, const std::string& problem) {
  return makeError(code, id, "image '" + std::string(name) + "': " + problem);
}

// The sRGB rule documented on Image::srgb. OIIO 2.4 itself reports "sRGB" for untagged PNGs and for every
// JPEG; the last clause keeps that behaviour for builds that leave the attribute empty.
bool declaresSrgb(const OIIO::ImageSpec& spec, std::string_view formatName) {
  const std::string colourSpace = spec.get_string_attribute("oiio:ColorSpace");
  if (OIIO::Strutil::iequals(colourSpace, "sRGB")) return true;
  // A PNG gAMA of 1/2.2 or a TGA gamma of 2.2: the GPU's sRGB decode is the closest transfer it has.
  if (std::abs(spec.get_float_attribute("oiio:Gamma", 0.f) - 2.2f) < 0.05f) return true;
  const bool eightBit = spec.format == OIIO::TypeDesc::UINT8;
  return colourSpace.empty() && eightBit && (formatName == "png" || formatName == "jpeg");
}

// Checks the header of an opened input, then reads all channels of subimage 0 as float. `readAs` says which
// reader decodes it and why, for messages.
Result<Image> decode(OIIO::ImageInput& input, std::string_view name, const std::string& readAs) {
  const OIIO::ImageSpec& spec = input.spec();
  const std::string extents = std::to_string(spec.width) + "x" + std::to_string(spec.height);
  if (spec.width <= 0 || spec.height <= 0 || spec.depth != 1)
    return readError(ErrorCode::InvalidData, MessageId::ImageSize, name,
                     "header declares " + extents + "x" + std::to_string(spec.depth) +
                         ", expected a 2D image of at least 1x1");
  if (uint32_t(spec.width) > kMaxImageExtent || uint32_t(spec.height) > kMaxImageExtent)
    return readError(
        ErrorCode::InvalidData, MessageId::ImageSize, name,
        "header declares " + extents + ", above the limit of " + std::to_string(kMaxImageExtent));
  if (spec.nchannels < 1 || uint32_t(spec.nchannels) > kMaxImageChannels)
    return readError(ErrorCode::UnsupportedFormat, MessageId::ImageFormat, name,
                     std::to_string(spec.nchannels) + " channels, at most " +
                         std::to_string(kMaxImageChannels) + " are supported");

  Image image;
  image.width = uint32_t(spec.width);
  image.height = uint32_t(spec.height);
  image.channels = uint32_t(spec.nchannels);
  image.srgb = declaresSrgb(spec, input.format_name());
  image.pixels.resize(size_t(image.width) * image.height * image.channels);
  // OIIO 2.4's read_image allocates a scratch buffer of 64 MB (a chunk of scanlines) per call, whatever the
  // image's size; reading a scanline file row by row converts through a one-row buffer instead. Tiled files
  // go through read_image.
  bool read = true;
  if (spec.tile_width == 0) {
    const size_t rowValues = size_t(image.width) * image.channels;
    for (uint32_t row = 0; row < image.height && read; ++row)
      read = input.read_scanline(spec.y + int(row), spec.z, OIIO::TypeFloat, &image.pixels[row * rowValues]);
  } else {
    read = input.read_image(0, 0, 0, spec.nchannels, OIIO::TypeFloat, image.pixels.data());
  }
  // The JPEG and TIFF readers return true for truncated data and only record the problem, so look at both.
  const std::string problem = takeOiioError(input);
  if (!read || !problem.empty())
    return readError(ErrorCode::InvalidData, MessageId::ImageRead, name,
                     "truncated or damaged data, read as " + readAs + " (" + problem + ")");
  return image;
}

// Opens `oiioName` (a path, or any name when `proxy` supplies the bytes) with the one reader `choice` names
// and decodes it. OIIO and allocation can throw; nothing may cross the API, so every exception becomes an
// ImageRead error.
Result<Image> openAndDecode(const std::string& oiioName, OIIO::Filesystem::IOProxy* proxy,
                            std::string_view name, const FormatChoice& choice) {
  const std::string format(choice.format->label);
  const std::string readAs = format + " (chosen " + choice.reason + ")";
  try {
    OIIO::ImageSpec config;
    // PNG and TGA store straight alpha, which OIIO would premultiply; Image keeps values as stored.
    config.attribute("oiio:UnassociatedAlpha", 1);
    // OIIO 2.4's open() with a config opens the name as a file unless the config carries the proxy too.
    if (proxy) config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    // Created by its bare format name, not a file name: OIIO 2.4 then neither looks at the data nor, when
    // that reader refuses it, tries every other reader it has (see image_format.h).
    auto input = OIIO::ImageInput::create(std::string(choice.format->oiioFormat), false, &config, proxy);
    if (!input)
      return readError(ErrorCode::Backend, MessageId::ImageFormat, name,
                       "OpenImageIO has no " + format + " reader (" + takeOiioError() + ")");
    if (proxy && !input->set_ioproxy(proxy))
      return readError(
          ErrorCode::Backend, MessageId::ImageFormat, name,
          "OpenImageIO's " + format + " reader cannot read from memory (" + takeOiioError(*input) + ")");
    OIIO::ImageSpec spec;
    if (!input->open(oiioName, spec, config)) {
      // Refused with the format's signature present: a damaged header. Without it: likely not that format.
      if (choice.bySignature)
        return readError(ErrorCode::InvalidData, MessageId::ImageRead, name,
                         "truncated or damaged header, read as " + readAs + ": " + takeOiioError(*input));
      return readError(ErrorCode::UnsupportedFormat, MessageId::ImageFormat, name,
                       "not readable as " + readAs + ": " + takeOiioError(*input));
    }
    Result<Image> image = decode(*input, name, readAs);
    input->close();
    takeOiioError(*input);  // nothing a close of a read-only file says changes the outcome
    return image;
  } catch (const std::exception& e) {
    takeOiioError();
    return readError(ErrorCode::Backend, MessageId::ImageRead, name,
                     "reading failed with an exception, read as " + readAs + ": " + e.what());
  }
}

Result<Image> decodeMemory(std::span<const std::byte> data, std::string_view name) {
  if (data.empty()) return readError(ErrorCode::InvalidData, MessageId::ImageRead, name, "no data (0 bytes)");
  const std::span<const std::byte> head = data.first(std::min(data.size(), kSignatureBytes));
  Result<FormatChoice> choice = formatOf(head, name);
  if (!choice.ok()) return choice.error();
  DERMIS_TRY(checkDeclaredExtents(choice.value(), head, data.size(), name));
  if (hasPngSignature(data)) DERMIS_TRY(checkPngStream(data, name));
  if (hasExrSignature(data)) DERMIS_TRY(checkExrHeader(data, name));
  OIIO::Filesystem::IOMemReader proxy(data.data(), data.size());
  // The reader is chosen already, so the name OIIO sees only has to be one it does not misparse as a path.
  return openAndDecode("memory", &proxy, name, choice.value());
}

}  // namespace

Result<Image> readImage(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status))
    return readError(ErrorCode::Io, MessageId::ImageRead, name, "file not found");
  if (!std::filesystem::is_regular_file(status))
    return readError(ErrorCode::Io, MessageId::ImageRead, name,
                     std::string(fileTypeName(status.type())) + ", not a regular file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec)
    return readError(ErrorCode::Io, MessageId::ImageRead, name, "cannot read the size: " + ec.message());
  if (size == 0) return readError(ErrorCode::InvalidData, MessageId::ImageRead, name, "the file is empty");
  if (size > kMaxImageFileBytes)
    return readError(ErrorCode::InvalidData, MessageId::ImageSize, name,
                     "the file has " + std::to_string(size) + " bytes, more than the limit of " +
                         std::to_string(kMaxImageFileBytes));

  std::ifstream file(path, std::ios::binary);
  if (!file)
    return readError(ErrorCode::Io, MessageId::ImageRead, name,
                     std::string("cannot open: ") + std::strerror(errno));
  std::array<std::byte, kSignatureBytes> headBuffer{};
  file.read(reinterpret_cast<char*>(headBuffer.data()), headBuffer.size());
  const std::span<const std::byte> head(headBuffer.data(), size_t(file.gcount()));
  if (!(hasPngSignature(head) || hasExrSignature(head))) {
    file.close();
    Result<FormatChoice> choice = formatOf(head, name);
    if (!choice.ok()) return choice.error();
    DERMIS_TRY(checkDeclaredExtents(choice.value(), head, size, name));
    return openAndDecode(name, nullptr, name, choice.value());
  }

  // PNGs and EXRs are checked before libpng or OpenEXR see them (png_check.h, exr_check.h), which needs the
  // whole file in memory.
  std::vector<std::byte> bytes;
  try {
    bytes.resize(size);
  } catch (const std::bad_alloc&) {
    return readError(ErrorCode::OutOfMemory, MessageId::ImageRead, name,
                     "file of " + std::to_string(size) + " bytes does not fit in memory");
  }
  file.clear();
  file.seekg(0);
  file.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size()));
  if (!file) return readError(ErrorCode::Io, MessageId::ImageRead, name, "read failed");
  return decodeMemory(bytes, name);
}

Result<Image> readImageFromMemory(std::span<const std::byte> data, std::string_view nameHint) {
  return decodeMemory(data, nameHint.empty() ? "(memory)" : nameHint);
}

}  // namespace dermis::image
