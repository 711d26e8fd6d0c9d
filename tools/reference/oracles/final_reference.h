// CPU reference of the final camera pass in double precision: the mesh rasterised at pixel centres
// (perspective- correct barycentrics, nearest front face), textures sampled with the GPU's bilinear rule, and
// the shading of shaders/final.frag term by term.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/lights.h"
#include "dermis/mesh.h"
#include "dermis/readback.h"

namespace dermis::test {

enum class Wrap : uint8_t { Clamp, Repeat };

// One texture level as the shader sees it after decoding (sRGB decoded to linear, unorm in [0, 1], halves as
// floats), `channels` per texel. Row 0 is v = 0.
struct RefTexture {
  uint32_t width = 0, height = 0, channels = 0;
  std::vector<double> texels;
  Wrap wrap = Wrap::Repeat;
};

double srgbToLinear(double encoded);
double linearToSrgb(double linear);

// From a readback (readTexture).
RefTexture refTexture(const TexturePixels& pixels, Wrap wrap);

// GL_LINEAR on one level: texel coordinates uv * size - 0.5, the four neighbours weighted by the fractions.
// Missing channels read 0 (alpha 1), as GL's do.
glm::dvec4 sampleBilinear(const RefTexture& texture, const glm::dvec2& uv);

// Krzysztof Narkowicz's ACES filmic fit, as tonemap.glsl.
glm::dvec3 acesFit(const glm::dvec3& color);

struct RefMaterial {
  RefTexture baseColor;  // linear RGBA
  RefTexture specular;   // rg: intensity scale, exponent scale
  RefTexture normal;     // rg: encoded (n + 1) / 2
  glm::dvec4 baseColorFactor{1.0};
  double specularIntensity = 0.0;
  double specularExponent = 1.0;
  double normalScale = 1.0;
  double greenSign = 1.0;
};

struct RefScene {
  const RenderMesh* mesh = nullptr;  // with tangents
  glm::dmat4 model{1.0};
  glm::dmat4 viewProjection{1.0};
  glm::dvec3 camera{0.0};
  std::span<const Light> lights;
  const RefTexture* light = nullptr;  // blurred light, rgb irradiance
  const RefMaterial* material = nullptr;
  bool specular = true;
  bool normalMap = true;
  bool toneMap = false;
  double exposure = 1.0;
  uint32_t width = 0, height = 0;
  double clipYSign = 1.0;  // -1 on top-left-origin devices (see final_pass.h)
};

struct RefPixel {
  bool covered = false;
  double edgeDistance = 0.0;  // pixels from the centre to the nearest edge of the covering triangle
  double depth = 1.0;         // window depth in [0, 1]
  glm::dvec3 color{0.0};      // linear (tone-mapped to [0, 1] when RefScene::toneMap)
};

// Pixels in the device's row order (row 0 first, as readTexture returns them).
std::vector<RefPixel> referenceFinal(const RefScene& scene);

}  // namespace dermis::test
