#include "gpu/gpu_material.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <span>
#include <type_traits>

#include <glm/gtc/packing.hpp>

namespace dermis {
namespace {

static_assert(sizeof(glm::u8vec4) == 4 && sizeof(glm::u8vec2) == 2, "texels upload as tightly packed bytes");

using Bytes = std::vector<std::byte>;

Error invalid(const Material& material, const std::string& what) {
  return makeError(ErrorCode::InvalidArgument, MessageId::MaterialInvalid,
                   "material '" + material.name + "': " + what);
}

std::string extentText(uint32_t width, uint32_t height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

template <class Texel>
Status checkMap(const Material& material, const char* map, const TextureData<Texel>& data, uint32_t maxSize) {
  if (!data.present()) return okStatus();
  if (data.width == 0 || data.height == 0 || data.width > maxSize || data.height > maxSize)
    return invalid(material, std::string(map) + " is " + extentText(data.width, data.height) +
                                 "; extents must be 1.." + std::to_string(maxSize));
  if (data.texels.size() != size_t(data.width) * data.height)
    return invalid(material, std::string(map) + " has " + std::to_string(data.texels.size()) +
                                 " texels for " + extentText(data.width, data.height));
  return okStatus();
}

bool isFinite(float v) {
  return std::isfinite(v);
}
bool isFinite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

Status checkBc5(const Material& material, const Bc5Levels& bc5, const rhi::DeviceInfo& device) {
  if (!device.bc5) return invalid(material, "BC5 normal map, but the device cannot sample BC5");
  if (bc5.width == 0 || bc5.height == 0 || bc5.width % 4 || bc5.height % 4 ||
      bc5.width > device.maxTextureSize || bc5.height > device.maxTextureSize)
    return invalid(material, "BC5 normal map is " + extentText(bc5.width, bc5.height) +
                                 "; extents must be multiples of 4 up to " +
                                 std::to_string(device.maxTextureSize));
  const size_t chain = size_t(std::bit_width(std::max(bc5.width, bc5.height)));
  if (bc5.levels.size() > chain)
    return invalid(material, "BC5 normal map has " + std::to_string(bc5.levels.size()) + " levels; a " +
                                 extentText(bc5.width, bc5.height) + " map has at most " +
                                 std::to_string(chain));
  for (size_t level = 0; level < bc5.levels.size(); ++level) {
    const uint64_t expected =
        rhi::textureLevelBytes(rhi::Format::BC5, rhi::mipExtent(bc5.width, uint32_t(level)),
                               rhi::mipExtent(bc5.height, uint32_t(level)));
    if (bc5.levels[level].size() != expected)
      return invalid(material, "BC5 normal map level " + std::to_string(level) + " has " +
                                   std::to_string(bc5.levels[level].size()) + " bytes, expected " +
                                   std::to_string(expected));
  }
  return okStatus();
}

// Level 0 and, with `mipmaps`, the chain down to 1x1: each texel the average of a 2x2 box of the level above.
// Extents halve rounding down, as GL's do, so an odd last row or column only reaches the level below through
// its neighbour's box, and a level one texel wide or tall repeats that texel.
template <class T, class Average>
std::vector<TextureData<T>> mipChain(const TextureData<T>& base, bool mipmaps, Average average) {
  std::vector<TextureData<T>> levels = {base};
  while (mipmaps && (levels.back().width > 1 || levels.back().height > 1)) {
    const TextureData<T>& src = levels.back();
    TextureData<T> dst;
    dst.width = std::max(1u, src.width / 2);
    dst.height = std::max(1u, src.height / 2);
    dst.texels.resize(size_t(dst.width) * dst.height);
    for (uint32_t y = 0; y < dst.height; ++y) {
      const uint32_t y0 = std::min(2 * y, src.height - 1), y1 = std::min(2 * y + 1, src.height - 1);
      for (uint32_t x = 0; x < dst.width; ++x) {
        const uint32_t x0 = std::min(2 * x, src.width - 1), x1 = std::min(2 * x + 1, src.width - 1);
        const std::array<T, 4> four = {
            src.texels[size_t(y0) * src.width + x0], src.texels[size_t(y0) * src.width + x1],
            src.texels[size_t(y1) * src.width + x0], src.texels[size_t(y1) * src.width + x1]};
        dst.texels[size_t(y) * dst.width + x] = average(four);
      }
    }
    levels.push_back(std::move(dst));
  }
  return levels;
}

uint8_t unorm8(double v) {
  return uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

double srgbToLinear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double linearToSrgb(double l) {
  return l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
}

const std::array<double, 256>& srgbTable() {
  static const std::array<double, 256> table = [] {
    std::array<double, 256> t{};
    for (int i = 0; i < 256; ++i) t[size_t(i)] = srgbToLinear(i / 255.0);
    return t;
  }();
  return table;
}

// Colour averages in linear light, so dark pores do not grey out in the distance.
glm::u8vec4 averageSrgb(const std::array<glm::u8vec4, 4>& four) {
  const std::array<double, 256>& linear = srgbTable();
  glm::u8vec4 out;
  for (int c = 0; c < 3; ++c) {
    double sum = 0.0;
    for (const glm::u8vec4& t : four) sum += linear[t[c]];
    out[c] = unorm8(linearToSrgb(sum / 4.0));
  }
  out[3] = uint8_t((unsigned(four[0][3]) + four[1][3] + four[2][3] + four[3][3] + 2) / 4);
  return out;
}

glm::u8vec2 averageUnorm(const std::array<glm::u8vec2, 4>& four) {
  glm::u8vec2 out;
  for (int c = 0; c < 2; ++c)
    out[c] = uint8_t((unsigned(four[0][c]) + four[1][c] + four[2][c] + four[3][c] + 2) / 4);
  return out;
}

// Unit length with z >= 0: only x and y are stored, and the shader rebuilds a non-negative z.
glm::vec3 foldedUnit(glm::vec3 v) {
  v.z = std::abs(v.z);
  const float length = glm::length(v);
  return length > 1e-12f ? v / length : glm::vec3(0.0f, 0.0f, 1.0f);
}

glm::vec3 averageNormals(const std::array<glm::vec3, 4>& four) {
  return foldedUnit(four[0] + four[1] + four[2] + four[3]);
}

// Each level encoded texel by texel.
template <class T, class Encode>
std::vector<Bytes> encodeLevels(const std::vector<TextureData<T>>& levels, size_t texelBytes, Encode encode) {
  std::vector<Bytes> out;
  for (const TextureData<T>& level : levels) {
    Bytes bytes(level.texels.size() * texelBytes);
    for (size_t i = 0; i < level.texels.size(); ++i) encode(level.texels[i], bytes.data() + i * texelBytes);
    out.push_back(std::move(bytes));
  }
  return out;
}

using LevelBytes = std::span<const std::byte>;

template <class T>
std::vector<LevelBytes> bytesOf(const std::vector<T>& levels) {
  std::vector<LevelBytes> out;
  for (const T& level : levels) {
    if constexpr (std::is_same_v<T, Bytes>)
      out.push_back(level);
    else
      out.push_back(std::as_bytes(std::span(level.texels)));
  }
  return out;
}

Result<rhi::OwnedTexture> createTexture(rhi::Device& device, rhi::Format format, uint32_t width,
                                        uint32_t height, const std::vector<LevelBytes>& levels,
                                        const std::string& name) {
  // CopySrc so tools and tests can read a material back (readTexture).
  const rhi::TextureDesc desc{
      width,
      height,
      uint32_t(levels.size()),
      format,
      rhi::TextureUsage::Sampled | rhi::TextureUsage::CopyDst | rhi::TextureUsage::CopySrc,
      name};
  DERMIS_ASSIGN_OR_RETURN(rhi::OwnedTexture texture, rhi::own(device, device.createTexture(desc)));
  for (size_t level = 0; level < levels.size(); ++level)
    DERMIS_TRY(device.writeTexture(texture.get(), uint32_t(level), levels[level]));
  return texture;
}

template <class T>
TextureData<T> single(T value) {
  return {1, 1, {value}};
}

}  // namespace

Status validate(const Material& material, const rhi::DeviceInfo& device) {
  const uint32_t maxSize = device.maxTextureSize;
  DERMIS_TRY(checkMap(material, "base colour map", material.baseColor, maxSize));
  DERMIS_TRY(checkMap(material, "specular map", material.specular, maxSize));
  DERMIS_TRY(checkMap(material, "normal map", material.normal.vectors, maxSize));
  DERMIS_TRY(checkMap(material, "blur-size map", material.blurSize, maxSize));
  const glm::vec4& factor = material.baseColorFactor;
  if (!(isFinite(factor.x) && isFinite(factor.y) && isFinite(factor.z) && isFinite(factor.w)))
    return invalid(material, "baseColorFactor is not finite");
  if (!isFinite(material.specularIntensity) || material.specularIntensity < 0.0f)
    return invalid(material, "specularIntensity must be finite and >= 0");
  if (!isFinite(material.specularExponent) || material.specularExponent < 0.0f)
    return invalid(material, "specularExponent must be finite and >= 0");
  if (!isFinite(material.normal.scale)) return invalid(material, "normal scale is not finite");
  if (!isFinite(material.blurSizeScale) || material.blurSizeScale < 0.0f)
    return invalid(material, "blurSizeScale must be finite and >= 0");
  if (material.normal.vectors.present() && material.normal.bc5.present())
    return invalid(material, "normal map given both as vectors and as BC5; give one");
  if (material.normal.bc5.present()) DERMIS_TRY(checkBc5(material, material.normal.bc5, device));
  for (const glm::vec3& v : material.normal.vectors.texels)
    if (!isFinite(v)) return invalid(material, "normal map has a non-finite vector");
  for (float v : material.blurSize.texels)
    if (!isFinite(v) || v < 0.0f)
      return invalid(material, "blur-size map has a value that is negative or not finite");
  return okStatus();
}

Result<GpuMaterial> GpuMaterial::upload(rhi::Device& device, const Material& material,
                                        const MaterialUploadOptions& options) {
  DERMIS_TRY(validate(material, device.info()));
  const std::string& name = material.name;
  GpuMaterial out;

  static const TextureData<glm::u8vec4> kWhite = single(glm::u8vec4(255));
  const TextureData<glm::u8vec4>& base = material.baseColor.present() ? material.baseColor : kWhite;
  DERMIS_ASSIGN_OR_RETURN(out.baseColor, createTexture(device, kBaseColorFormat, base.width, base.height,
                                                       bytesOf(mipChain(base, options.mipmaps, averageSrgb)),
                                                       name + ".base_color"));

  static const TextureData<glm::u8vec2> kFullScale = single(glm::u8vec2(255));
  const TextureData<glm::u8vec2>& specular = material.specular.present() ? material.specular : kFullScale;
  DERMIS_ASSIGN_OR_RETURN(
      out.specular,
      createTexture(device, kSpecularFormat, specular.width, specular.height,
                    bytesOf(mipChain(specular, options.mipmaps, averageUnorm)), name + ".specular"));

  const NormalMap& normal = material.normal;
  if (normal.bc5.present()) {
    DERMIS_ASSIGN_OR_RETURN(out.normal,
                            createTexture(device, rhi::Format::BC5, normal.bc5.width, normal.bc5.height,
                                          bytesOf(normal.bc5.levels), name + ".normal"));
  } else if (normal.vectors.present()) {
    TextureData<glm::vec3> unit = normal.vectors;
    for (glm::vec3& v : unit.texels) v = foldedUnit(v);
    const auto encode = [](const glm::vec3& n, std::byte* dst) {
      dst[0] = std::byte(unorm8(n.x * 0.5 + 0.5));
      dst[1] = std::byte(unorm8(n.y * 0.5 + 0.5));
    };
    const std::vector<Bytes> levels =
        encodeLevels(mipChain(unit, options.mipmaps, averageNormals), 2, encode);
    DERMIS_ASSIGN_OR_RETURN(out.normal, createTexture(device, rhi::Format::RG8, unit.width, unit.height,
                                                      bytesOf(levels), name + ".normal"));
  } else {
    // Unorm 8 cannot hold 0.5 exactly; half floats can, so the flat default tilts nothing.
    const uint16_t half = glm::packHalf1x16(0.5f);
    const std::vector<uint16_t> texel = {half, half, 0, 0};
    DERMIS_ASSIGN_OR_RETURN(out.normal, createTexture(device, rhi::Format::RGBA16F, 1, 1,
                                                      {std::as_bytes(std::span(texel))}, name + ".normal"));
  }

  // One level: the blur pass reads it at the light texture's own resolution.
  static const TextureData<float> kOne = single(1.0f);
  const TextureData<float>& blur = material.blurSize.present() ? material.blurSize : kOne;
  const auto encodeBlur = [scale = material.blurSizeScale](float v, std::byte* dst) {
    const uint16_t half = glm::packHalf1x16(v * scale);
    std::memcpy(dst, &half, 2);
  };
  const std::vector<Bytes> blurLevel = encodeLevels(std::vector{blur}, 2, encodeBlur);
  DERMIS_ASSIGN_OR_RETURN(out.blurSize, createTexture(device, kBlurSizeFormat, blur.width, blur.height,
                                                      bytesOf(blurLevel), name + ".blur_size"));
  out.blurSizeWidth = blur.width;
  out.blurSizeHeight = blur.height;

  out.baseColorFactor = material.baseColorFactor;
  out.specularIntensity = material.specularIntensity;
  out.specularExponent = material.specularExponent;
  out.normalScale = normal.scale;
  out.normalGreen = normal.green;
  out.doubleSided = material.doubleSided;
  out.hasSpecularMap = material.specular.present();
  out.hasNormalMap = normal.present();
  out.blurSizeIsOne = !material.blurSize.present() && material.blurSizeScale == 1.0f;
  return out;
}

}  // namespace dermis
