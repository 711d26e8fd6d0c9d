#include "dermis/import/material_convert.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace dermis::import {
namespace {

Error invalid(const MaterialDesc& desc, const std::string& map, const std::string& problem) {
  return makeError(ErrorCode::InvalidArgument, MessageId::MaterialInvalid,
                   "material '" + desc.name + "' " + map + ": " + problem);
}

uint8_t unorm8(float v) {
  return uint8_t(std::lround(std::clamp(std::isnan(v) ? 0.0f : v, 0.0f, 1.0f) * 255.0f));
}

// The image behind a map, checked; null when the map is absent.
Result<const image::Image*> loadedImage(const MaterialDesc& desc, const MaterialTexture& texture,
                                        const char* map, uint32_t minChannels) {
  if (!texture.present()) return static_cast<const image::Image*>(nullptr);
  if (!texture.loaded())
    return invalid(desc, map, "'" + texture.source + "' was not loaded (ImportOptions::loadTextures is off)");
  const image::Image& image = texture.image;
  if (image.channels < minChannels || image.channels > image::kMaxImageChannels)
    return invalid(desc, map,
                   "has " + std::to_string(image.channels) + " channels, needs " +
                       std::to_string(minChannels) + " to " + std::to_string(image::kMaxImageChannels));
  if (image.pixels.size() != size_t(image.width) * image.height * image.channels)
    return invalid(desc, map, "pixel buffer does not match its extents");
  return &image;
}

template <class Texel, class Convert>
TextureData<Texel> convertMap(const image::Image& image, Convert convert) {
  TextureData<Texel> out{image.width, image.height, std::vector<Texel>(size_t(image.width) * image.height)};
  for (size_t i = 0; i < out.texels.size(); ++i) out.texels[i] = convert(&image.pixels[i * image.channels]);
  return out;
}

}  // namespace

Result<Material> toCoreMaterial(const MaterialDesc& desc) {
  Material material;
  material.name = desc.name;
  material.baseColorFactor = desc.baseColorFactor;
  material.specularIntensity = desc.specularIntensity;
  material.specularExponent = desc.specularExponent;
  material.normal.scale = desc.normalScale;
  material.normal.green = NormalGreen::MinusV;
  material.blurSizeScale = desc.blurSizeScale;

  DERMIS_ASSIGN_OR_RETURN(const image::Image* base, loadedImage(desc, desc.baseColor, "base colour map", 1));
  if (base) {
    const uint32_t channels = base->channels;
    material.baseColor = convertMap<glm::u8vec4>(*base, [channels](const float* p) {
      const bool grey = channels < 3;
      const float alpha = channels == 2 ? p[1] : channels == 4 ? p[3] : 1.0f;
      return glm::u8vec4(unorm8(p[0]), unorm8(grey ? p[0] : p[1]), unorm8(grey ? p[0] : p[2]), unorm8(alpha));
    });
  }
  DERMIS_ASSIGN_OR_RETURN(const image::Image* specular, loadedImage(desc, desc.specular, "specular map", 1));
  if (specular)
    material.specular =
        convertMap<glm::u8vec2>(*specular, [](const float* p) { return glm::u8vec2(unorm8(p[0]), 255); });
  DERMIS_ASSIGN_OR_RETURN(const image::Image* normal, loadedImage(desc, desc.normal, "normal map", 2));
  if (normal) {
    // Two-channel maps store x and y only; z is rebuilt as the shader does for BC5 and RG8.
    const bool twoChannel = normal->channels == 2;
    material.normal.vectors = convertMap<glm::vec3>(*normal, [twoChannel](const float* p) {
      const glm::vec2 xy = glm::vec2(p[0], p[1]) * 2.0f - 1.0f;
      return glm::vec3(xy,
                       twoChannel ? std::sqrt(std::max(0.0f, 1.0f - glm::dot(xy, xy))) : p[2] * 2.0f - 1.0f);
    });
  }
  DERMIS_ASSIGN_OR_RETURN(const image::Image* blur, loadedImage(desc, desc.blurSize, "blur-size map", 1));
  if (blur) material.blurSize = convertMap<float>(*blur, [](const float* p) { return p[0]; });
  return material;
}

}  // namespace dermis::import
