// writeImage through OpenImageIO.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "dermis/image.h"
#include "image_shape.h"
#include "oiio_errors.h"
#include "unorm8.h"

namespace dermis::image {
namespace {

enum class Container { Png, Exr, Jpeg, Tga };

std::optional<Container> containerFor(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".png") return Container::Png;
  if (ext == ".exr") return Container::Exr;
  if (ext == ".jpg" || ext == ".jpeg") return Container::Jpeg;
  if (ext == ".tga") return Container::Tga;
  return std::nullopt;
}

Error writeError(ErrorCode code, const std::string& name, const std::string& problem) {
  return makeError(code, MessageId::ImageWrite, "writeImage '" + name + "': " + problem);
}

// JPEG holds grey or RGB only; map 2 channels to RGB with blue 0 (as toRGBA8 does) and drop alpha, rather
// than leave the choice to the plugin.
uint32_t storedChannels(Container container, uint32_t channels) {
  if (container != Container::Jpeg) return channels;
  return channels == 1 ? 1 : 3;
}

// The pixels in the stored channel layout: 8-bit containers get values quantised here (see unorm8.h), so
// every 8-bit path rounds alike; EXR takes the floats as they are and OIIO converts them to half.
struct StoredPixels {
  OIIO::TypeDesc type;
  const float* floats = nullptr;  // EXR: the caller's pixels
  std::vector<uint8_t> unorm8;    // everything else
  const void* data() const { return floats ? static_cast<const void*>(floats) : unorm8.data(); }
};

StoredPixels storedPixels(const Image& image, Container container, uint32_t channels) {
  StoredPixels stored;
  if (container == Container::Exr) {
    stored.type = OIIO::TypeDesc::FLOAT;
    stored.floats = image.pixels.data();
    return stored;
  }
  const size_t texels = size_t(image.width) * image.height;
  stored.type = OIIO::TypeDesc::UINT8;
  stored.unorm8.resize(texels * channels);
  for (size_t t = 0; t < texels; ++t)
    for (uint32_t c = 0; c < channels; ++c)
      stored.unorm8[t * channels + c] =
          c < image.channels ? toUnorm8(image.pixels[t * image.channels + c]) : 0;
  return stored;
}

OIIO::ImageSpec specFor(const Image& image, Container container, uint32_t channels) {
  OIIO::ImageSpec spec(int(image.width), int(image.height), int(channels),
                       container == Container::Exr ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
  // Image holds straight alpha; without this OIIO's PNG writer would divide colour by alpha first.
  spec.attribute("oiio:UnassociatedAlpha", 1);
  if (container == Container::Png) {
    // OIIO writes an sRGB chunk for "sRGB" and gAMA 1.0 for "linear", both of which it reads back.
    spec.attribute("oiio:ColorSpace", image.srgb ? "sRGB" : "linear");
  } else if (container == Container::Tga && image.srgb) {
    // TGA has no sRGB flag, only a gamma in its extension area, which the reader's gamma-2.2 rule maps back.
    spec.attribute("oiio:ColorSpace", "Gamma2.2");
    spec.attribute("oiio:Gamma", 2.2f);
  }
  return spec;
}

// Encodes into memory: OIIO's writers do not all report a failed flush or close of a file, and libjpeg's
// default error handler calls exit() when its destination fails, which in memory it cannot.
Result<std::vector<unsigned char>> encodeWithOiio(const std::string& name, const OIIO::ImageSpec& spec,
                                                  const StoredPixels& pixels) {
  auto output = OIIO::ImageOutput::create(name);
  if (!output)
    return writeError(ErrorCode::UnsupportedFormat, name, "no OpenImageIO writer (" + takeOiioError() + ")");
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput memory(encoded);
  if (!output->supports("ioproxy") || !output->set_ioproxy(&memory))
    return writeError(ErrorCode::UnsupportedFormat, name,
                      "OpenImageIO's writer cannot write to memory (" + takeOiioError(*output) + ")");
  const bool opened = output->open(name, spec);
  const bool written = opened && output->write_image(pixels.type, pixels.data());
  const bool closed = opened && output->close();
  const std::string problem = takeOiioError(*output);
  if (!written || !closed || !problem.empty())
    return writeError(ErrorCode::Io, name, "encoding failed (" + problem + ")");
  return encoded;
}

// Every step's result is checked, the flush and close included: a full disk often fails only there.
Status writeFile(const std::string& name, const std::vector<unsigned char>& bytes) {
  std::FILE* file = std::fopen(name.c_str(), "wb");
  if (!file)
    return writeError(ErrorCode::Io, name, std::string("cannot create the file: ") + std::strerror(errno));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  const bool flushed = written && std::fflush(file) == 0;
  const int flushErrno = errno;
  const bool closed = std::fclose(file) == 0;
  if (written && flushed && closed) return okStatus();
  const std::string reason = std::strerror(flushed ? errno : flushErrno);
  // A half-written file would read back as truncated; better none at all. Only a regular file is removed:
  // the name may be a link to, or be, a device.
  std::error_code ignored;
  if (std::filesystem::symlink_status(name, ignored).type() == std::filesystem::file_type::regular)
    std::filesystem::remove(name, ignored);
  return writeError(ErrorCode::Io, name, "writing the file failed: " + reason);
}

}  // namespace

Status writeImage(const std::filesystem::path& path, const Image& image) {
  const std::string name = path.string();
  const std::optional<Container> container = containerFor(path);
  if (!container)
    return writeError(
        ErrorCode::UnsupportedFormat, name,
        "unsupported extension '" + path.extension().string() + "' (use .png, .exr, .jpg or .tga)");
  DERMIS_TRY(checkImageShape(image, MessageId::ImageWrite, "writeImage '" + name + "'"));
  if (image.channels < 1 || image.channels > kMaxImageChannels)
    return writeError(
        ErrorCode::InvalidArgument, name,
        std::to_string(image.channels) + " channels, expected 1 to " + std::to_string(kMaxImageChannels));

  try {
    const uint32_t channels = storedChannels(*container, image.channels);
    DERMIS_ASSIGN_OR_RETURN(const std::vector<unsigned char> encoded,
                            encodeWithOiio(name, specFor(image, *container, channels),
                                           storedPixels(image, *container, channels)));
    return writeFile(name, encoded);
  } catch (const std::exception& e) {
    takeOiioError();
    return writeError(ErrorCode::Backend, name, std::string("writing failed with an exception: ") + e.what());
  }
}

}  // namespace dermis::image
