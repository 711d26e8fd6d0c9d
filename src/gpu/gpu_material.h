// A Material on the GPU: its four maps as sampled textures plus the scalars the camera pass pushes. Absent
// maps become 1x1 textures of the value that leaves shading as the scalars say, so every pass variant can
// bind every map whatever the material provides.
#pragma once

#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include "dermis/material.h"
#include "dermis/result.h"
#include "dermis/rhi/owned.h"

namespace dermis {

struct MaterialUploadOptions {
  // Builds and uploads full mip chains (box filter; sRGB colour averaged in linear, normals renormalised) for
  // the base colour, specular and vector normal maps. BC5 normal maps keep the levels the host gave.
  bool mipmaps = true;
};

struct GpuMaterial {
  static constexpr rhi::Format kBaseColorFormat = rhi::Format::RGBA8_SRGB;
  static constexpr rhi::Format kSpecularFormat = rhi::Format::RG8;
  static constexpr rhi::Format kBlurSizeFormat = rhi::Format::R16F;

  rhi::OwnedTexture baseColor;  // kBaseColorFormat
  rhi::OwnedTexture specular;   // kSpecularFormat: red scales the intensity, green the exponent
  rhi::OwnedTexture normal;     // RG8 (from vectors), BC5 (as given), or a 1x1 RGBA16F (0.5, 0.5): flat
  rhi::OwnedTexture blurSize;   // kBlurSizeFormat: the map times blurSizeScale, one level
  uint32_t blurSizeWidth = 1, blurSizeHeight = 1;

  glm::vec4 baseColorFactor{1.0f};
  float specularIntensity = kDefaultSpecularIntensity;
  float specularExponent = kDefaultSpecularExponent;
  float normalScale = 1.0f;
  NormalGreen normalGreen = NormalGreen::PlusV;
  bool hasSpecularMap = false;
  bool hasNormalMap = false;
  bool doubleSided = false;  // Material::doubleSided
  // No blur-size map and a scale of 1: texture lighting can skip the map
  // (TextureLightPass::Inputs::blurSizeMap null) and get the same blur size of 1.
  bool blurSizeIsOne = true;

  // Validates `material` (MaterialInvalid naming the map and the problem: extents, texel count, non-finite
  // values, both normal forms, BC5 level sizes, BC5 on a device without it) and uploads it. Textures are left
  // in no particular state; the passes that sample them transition them.
  static Result<GpuMaterial> upload(rhi::Device& device, const Material& material,
                                    const MaterialUploadOptions& options = {});
};

// The checks upload() makes before touching the device.
Status validate(const Material& material, const rhi::DeviceInfo& device);

}  // namespace dermis
