#include "texture_load.h"

#include <string>
#include <utility>

#include "errors.h"

namespace dermis::import::detail {
namespace {

Result<image::Image> shape(image::Image image, TextureRole role, std::string_view name) {
  if (image.channels == 0 || image.pixels.size() != size_t(image.width) * image.height * image.channels)
    return importError(dermis::image::MessageId::ImageFormat,
                       "image '" + std::string(name) + "' decoded to inconsistent pixel data");
  switch (role) {
    case TextureRole::BaseColor:
      // glTF and the Dermis description both define base colour as sRGB-encoded, whatever the file declares.
      image.srgb = true;
      return image;
    case TextureRole::Normal:
      // xyz in RGB; a two-channel file is grey + alpha, not a normal map.
      if (image.channels < 3)
        return importError(dermis::image::MessageId::ImageFormat,
                           "normal map '" + std::string(name) + "' has " + std::to_string(image.channels) +
                               " channels; a tangent-space normal map needs RGB");
      image.srgb = false;
      return image;
    case TextureRole::Specular:
    case TextureRole::BlurSize: {
      // Single-channel data; files often store grey as RGB.
      image::Image first;
      first.width = image.width;
      first.height = image.height;
      first.channels = 1;
      first.srgb = false;
      first.pixels.resize(size_t(image.width) * image.height);
      for (size_t i = 0; i < first.pixels.size(); ++i) first.pixels[i] = image.pixels[i * image.channels];
      return first;
    }
  }
  return image;
}

}  // namespace

Result<image::Image> loadTextureFile(const std::filesystem::path& path, TextureRole role) {
  // readImage refuses what is missing or not a regular file, saying which.
  DERMIS_ASSIGN_OR_RETURN(image::Image image, image::readImage(path));
  return shape(std::move(image), role, path.string());
}

Result<image::Image> loadTextureBytes(std::span<const std::byte> bytes, std::string_view nameHint,
                                      TextureRole role) {
  DERMIS_ASSIGN_OR_RETURN(image::Image image, image::readImageFromMemory(bytes, nameHint));
  return shape(std::move(image), role, nameHint);
}

}  // namespace dermis::import::detail
