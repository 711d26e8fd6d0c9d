// The skin material the passes need, as plain data: base colour, specular intensity and exponent, a
// tangent-space normal map and a blur-size map. glTF's metallic-roughness model has no slot for the last
// three, so they come from a Dermis material description (see gltf.h); everything has a default.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "dermis/image.h"

namespace dermis::import {

// Skin-like defaults. 0.18 is the specular reflectance d'Eon and Luebke use for skin (GPU Gems 3, ch. 14); 20
// is the Blinn-Phong exponent (2 / m^2 - 2) equivalent to their Beckmann roughness m = 0.3.
inline constexpr float kDefaultSpecularIntensity = 0.18f;
inline constexpr float kDefaultSpecularExponent = 20.0f;

// A texture of the material. `image` is left empty (width 0) when ImportOptions::loadTextures is off, so a
// host with its own texture pipeline can load `source` itself.
struct MaterialTexture {
  std::string
      source;  // the file's path, or "<asset>#images[N]" for an image embedded in the glTF; empty: none
  image::Image image;

  bool present() const { return !source.empty(); }
  bool loaded() const { return image.width > 0; }
};

struct MaterialDesc {
  std::string name;

  glm::vec4 baseColorFactor{1.0f};  // linear RGBA, multiplies baseColor (glTF baseColorFactor)
  MaterialTexture baseColor;        // sRGB-encoded colour: image.srgb is set, whatever the file declared

  // Blinn-Phong specular: `specular` times specularIntensity (the intensity itself where there is no map).
  float specularIntensity = kDefaultSpecularIntensity;
  float specularExponent = kDefaultSpecularExponent;
  MaterialTexture specular;  // one channel (the file's first), linear

  // Tangent space, linear, RGB = (xyz + 1) / 2. Green points up the image, i.e. toward -v of the imported UVs
  // (top-left origin): the glTF / OpenGL "Y+" convention. computeTangents() gives bitangents along +v, so a
  // shader using them negates the decoded y. RGB at least (image::encodeNormalMapBC5 keeps x and y).
  MaterialTexture normal;
  float normalScale = 1.0f;  // scales the decoded normal's xy (glTF normalTexture.scale)

  // Scales the diffusion blur radius per texel; 1 keeps the diffusion profile as given.
  MaterialTexture blurSize;  // one channel (the file's first), linear, multiplies blurSizeScale
  float blurSizeScale = 1.0f;

  bool doubleSided = false;  // glTF doubleSided; glTF's default material is single-sided
};

}  // namespace dermis::import
