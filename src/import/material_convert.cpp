#include "dermis/import/material_convert.h"

#include "dermis/image.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace dermis::import {
namespace {

Error invalid(const MaterialDesc& desc, const std::string& map, const std::string& problem) {
  return makeError(ErrorCode::InvalidArgument, dermis::MessageId::MaterialInvalid,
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

// Box-filters unit normals to the next mip and renormalises (a zero sum, from opposing normals, becomes +Z).
TextureData<glm::vec3> downsample(const TextureData<glm::vec3>& level) {
  TextureData<glm::vec3> next{std::max(1u, level.width / 2), std::max(1u, level.height / 2), {}};
  next.texels.resize(size_t(next.width) * next.height);
  for (uint32_t y = 0; y < next.height; ++y)
    for (uint32_t x = 0; x < next.width; ++x) {
      glm::vec3 sum(0.0f);
      for (uint32_t dy = 0; dy < 2; ++dy)
        for (uint32_t dx = 0; dx < 2; ++dx) {
          const uint32_t sx = std::min(level.width - 1, 2 * x + dx),
                         sy = std::min(level.height - 1, 2 * y + dy);
          sum += level.texels[size_t(sy) * level.width + sx];
        }
      const float length = glm::length(sum);
      next.texels[size_t(y) * next.width + x] = length > 1e-6f ? sum / length : glm::vec3(0, 0, 1);
    }
  return next;
}

// BC5 levels of a normal map, mip 0 down to 1x1, each through image::encodeNormalMapBC5.
Result<Bc5Levels> compressNormals(const TextureData<glm::vec3>& vectors) {
  Bc5Levels out{vectors.width, vectors.height, {}};
  TextureData<glm::vec3> level = vectors;
  while (true) {
    image::Image encoded{level.width, level.height, 3, false, std::vector<float>(level.texels.size() * 3)};
    for (size_t i = 0; i < level.texels.size(); ++i)
      for (int c = 0; c < 3; ++c) encoded.pixels[i * 3 + c] = level.texels[i][c] * 0.5f + 0.5f;
    DERMIS_ASSIGN_OR_RETURN(std::vector<std::byte> blocks, image::encodeNormalMapBC5(encoded));
    out.levels.push_back(std::move(blocks));
    if (level.width == 1 && level.height == 1) break;
    level = downsample(level);
  }
  return out;
}

}  // namespace

Result<Material> toCoreMaterial(const MaterialDesc& desc, const ConvertOptions& options) {
  Material material;
  material.name = desc.name;
  material.baseColorFactor = desc.baseColorFactor;
  material.specularIntensity = desc.specularIntensity;
  material.specularExponent = desc.specularExponent;
  material.normal.scale = desc.normalScale;
  material.normal.green = NormalGreen::MinusV;
  material.blurSizeScale = desc.blurSizeScale;
  material.doubleSided = desc.doubleSided;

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
  const TextureData<glm::vec3>& vectors = material.normal.vectors;
  if (options.compressNormalMap && vectors.present() && vectors.width % 4 == 0 && vectors.height % 4 == 0) {
    DERMIS_ASSIGN_OR_RETURN(material.normal.bc5, compressNormals(vectors));
    material.normal.vectors = {};
  }
  DERMIS_ASSIGN_OR_RETURN(const image::Image* blur, loadedImage(desc, desc.blurSize, "blur-size map", 1));
  if (blur) material.blurSize = convertMap<float>(*blur, [](const float* p) { return p[0]; });
  return material;
}

}  // namespace dermis::import
