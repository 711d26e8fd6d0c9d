// The skin material the renderer takes, as plain data: pixels are vectors the host fills from its own image
// pipeline (dermis::import's toCoreMaterial() fills them from a glTF material). No image or GPU type appears
// here.
//
// Every map is laid out in the mesh's UV space with the plugin's texture-space convention: texel (x, y) is
// centred at uv ((x + 0.5) / width, (y + 0.5) / height), row 0 (texels[0 .. width-1]) is v = 0. For glTF
// assets, whose UV origin is the image's top-left, that is the image's top row first, as image files store
// it. Every map is optional; an absent map behaves as a constant (see each one).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace dermis {

// Skin-like defaults: 0.18 is the specular reflectance d'Eon and Luebke use for skin (GPU Gems 3, ch. 14); 20
// is the Blinn-Phong exponent (2 / m^2 - 2) equivalent to their Beckmann roughness m = 0.3.
inline constexpr float kDefaultSpecularIntensity = 0.18f;
inline constexpr float kDefaultSpecularExponent = 20.0f;

// A map of `width` x `height` texels, row 0 first. Empty (width 0) means absent.
template <class Texel>
struct TextureData {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<Texel> texels;

  bool present() const { return width > 0 || height > 0 || !texels.empty(); }
};

// Which way the normal map's green (second) channel points in the mesh's UV space. Tangent frames from
// computeTangents() have their bitangent along +v; a map baked with green along -v has its y negated on
// sampling. glTF ("OpenGL", Y+) maps have green pointing up the image, which is -v for glTF's top-left UV
// origin.
enum class NormalGreen : uint8_t { PlusV, MinusV };

// Pre-compressed BC5 (RGTC2) normal-map levels: red = x, green = y, both (n + 1) / 2. levels[i] is mip i in
// whole 4x4 blocks of 16 bytes, block rows v = 0 first (image::compressBC5's layout for a map stored row 0 =
// v = 0). width and height (of mip 0) must be multiples of 4; any number of levels from 1 to the full chain.
struct Bc5Levels {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<std::vector<std::byte>> levels;

  bool present() const { return !levels.empty(); }
};

struct NormalMap {
  // Give one of the two forms, or neither for no normal map:
  //  - vectors: tangent-space normals in [-1, 1] (x along +u, y along the green axis, z out of the surface).
  //  The
  //    plugin renormalises each (folding z to >= 0, since only x and y are stored), uploads x and y as RG8
  //    and builds the mip chain. Twice the memory of BC5, but no block error.
  //  - bc5: compressed by the host, uploaded as given (the device must report DeviceInfo::bc5).
  TextureData<glm::vec3> vectors;
  Bc5Levels bc5;
  NormalGreen green = NormalGreen::PlusV;
  float scale = 1.0f;  // scales the decoded normal's xy before renormalising (glTF normalTexture.scale)

  bool present() const { return vectors.present() || bc5.present(); }
};

struct Material {
  std::string name = "material";

  // Diffuse albedo: baseColorFactor (linear RGBA) times the map, decoded from sRGB. Absent map: white.
  glm::vec4 baseColorFactor{1.0f};
  TextureData<glm::u8vec4> baseColor;  // sRGB-encoded RGB, linear alpha (unused by the skin shader)

  // Blinn-Phong specular. One two-channel map, both channels linear unorm: red scales specularIntensity,
  // green scales specularExponent (exponent = max(1, specularExponent * green)), so a host with a
  // single-channel intensity mask sets green to 255. Absent map: (255, 255), i.e. the two values as they are.
  float specularIntensity = kDefaultSpecularIntensity;
  float specularExponent = kDefaultSpecularExponent;
  TextureData<glm::u8vec2> specular;

  NormalMap normal;

  // Diffusion blur radius multiplier per texel, times blurSizeScale (the blur pass reads the product). Absent
  // map: blurSizeScale everywhere.
  TextureData<float> blurSize;
  float blurSizeScale = 1.0f;

  // Drawn from both sides (glTF doubleSided): the camera pass culls no faces and shades a back face with its
  // normal reversed. Texture-space lighting keeps one texel per surface point, so the diffuse light a back
  // face shows is the front's; the specular (and the per-pixel light of RenderSettings without subsurface
  // blur) is the back's own. Off: back faces are culled, as for the closed skin meshes the technique is made
  // for.
  bool doubleSided = false;
};

}  // namespace dermis
