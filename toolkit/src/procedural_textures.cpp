// The default head's procedural material. Features are placed in the cage's own coordinates (angle around the
// head, ring from the crown) recovered from each texel's uv, so they land where default_scene.cpp puts nose,
// lips, brows and ears.
#include "procedural_textures.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dermis/default_scene.h"

namespace dermis {
namespace {

uint32_t hash(int32_t x, int32_t y, uint32_t seed) {
  uint32_t h = uint32_t(x) * 0x8da6b343u ^ uint32_t(y) * 0xd8163841u ^ seed * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

float unitHash(int32_t x, int32_t y, uint32_t seed) {
  return float(hash(x, y, seed) >> 8) / float(1u << 24);
}

int32_t wrap(int32_t i, int32_t period) {
  return ((i % period) + period) % period;
}

float fade(float t) {
  return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}

}  // namespace

namespace procedural {

float valueNoise(glm::vec2 p, int periodX, uint32_t seed) {
  const float fx = std::floor(p.x), fy = std::floor(p.y);
  const int32_t x0 = wrap(int32_t(fx), periodX), x1 = wrap(int32_t(fx) + 1, periodX);
  const int32_t y0 = int32_t(fy), y1 = y0 + 1;
  const float tx = fade(p.x - fx), ty = fade(p.y - fy);
  const float a = unitHash(x0, y0, seed), b = unitHash(x1, y0, seed);
  const float c = unitHash(x0, y1, seed), d = unitHash(x1, y1, seed);
  return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

float fractalNoise(glm::vec2 p, int periodX, int octaves, uint32_t seed) {
  float sum = 0.0f, amplitude = 1.0f, total = 0.0f;
  for (int octave = 0; octave < octaves; ++octave) {
    sum += amplitude * valueNoise(p, periodX, seed + uint32_t(octave));
    total += amplitude;
    amplitude *= 0.5f;
    p *= 2.0f;
    periodX *= 2;
  }
  return sum / total;
}

std::vector<glm::vec3> normalsFromHeights(const TextureData<float>& heights) {
  const int32_t w = int32_t(heights.width), h = int32_t(heights.height);
  auto at = [&](int32_t x, int32_t y) {
    return heights.texels[size_t(std::clamp(y, 0, h - 1)) * size_t(w) + size_t(wrap(x, w))];
  };
  std::vector<glm::vec3> normals(heights.texels.size());
  for (int32_t y = 0; y < h; ++y)
    for (int32_t x = 0; x < w; ++x) {
      const float dx = 0.5f * (at(x + 1, y) - at(x - 1, y));
      const float dy = 0.5f * (at(x, y + 1) - at(x, y - 1));
      normals[size_t(y) * size_t(w) + size_t(x)] = glm::normalize(glm::vec3(-dx, -dy, 1.0f));
    }
  return normals;
}

}  // namespace procedural

namespace {

using procedural::fractalNoise;

constexpr float kPi = std::numbers::pi_v<float>;

// The cage's unwrap (default_scene.cpp): u runs around the head from the seam at the back (phi = -pi) through
// the front (u = 0.5, phi = 0, facing +Z) inside a 0.03 margin; v runs from the neck up to the crown, ring r
// of 11 sitting at row r + 1 of 12 inside the same margin.
constexpr float kUvMargin = 0.03f;
constexpr float kRows = 12.0f;

struct HeadPoint {
  float phi;   // radians around the head, 0 at the front, + towards +X
  float ring;  // 0 at the crown's first ring, 10 at the base of the neck
};

HeadPoint headPoint(float u, float v) {
  const float span = 1.0f - 2.0f * kUvMargin;
  return {-kPi + 2.0f * kPi * (u - kUvMargin) / span, (1.0f - kUvMargin - v) / span * kRows - 1.0f};
}

float bump(float d, float width) {
  return std::exp(-(d * d) / (width * width));
}
float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// Where each feature is, in [0, 1], from the cage's feature bumps (nose ring 5, brow 3.6, eyes 4.3, chin 7,
// ears 4.8 at phi = +-pi/2); the mouth sits between nose and chin.
struct Features {
  float lips, mouthLine, nose, cheeks, forehead, ears, brows, sockets, neck;
};

Features features(const HeadPoint& p) {
  const float side = std::abs(p.phi);
  Features f{};
  const float lipShape =
      (p.ring - 6.15f) * (p.ring - 6.15f) / (0.32f * 0.32f) + p.phi * p.phi / (0.30f * 0.30f);
  f.lips = 1.0f - smoothstep(0.55f, 1.0f, lipShape);
  f.mouthLine = bump(p.ring - 6.12f, 0.05f) * f.lips;
  f.nose = bump(p.ring - 5.0f, 0.6f) * bump(p.phi, 0.18f);
  f.cheeks = bump(p.ring - 5.3f, 0.9f) * bump(side - 0.65f, 0.3f);
  f.forehead = bump(p.ring - 2.5f, 0.9f) * bump(p.phi, 0.75f);
  f.ears = bump(p.ring - 4.8f, 0.8f) * bump(side - 0.5f * kPi, 0.28f);
  f.brows = bump(p.ring - 3.55f, 0.16f) * bump(side - 0.38f, 0.2f);
  f.sockets = bump(p.ring - 4.3f, 0.35f) * bump(side - 0.45f, 0.2f);
  f.neck = smoothstep(7.5f, 8.5f, p.ring);
  return f;
}

glm::vec3 mix(const glm::vec3& a, const glm::vec3& b, float t) {
  return a + (b - a) * std::clamp(t, 0.0f, 1.0f);
}

// Pores: pits at one jittered point per cell of about 3 texels (Worley's cellular basis), depth in texel
// widths.
float pores(float x, float y, float cellsX, float cellSize) {
  const int32_t periodX = int32_t(cellsX);
  const int32_t cx = int32_t(std::floor(x / cellSize)), cy = int32_t(std::floor(y / cellSize));
  float depth = 0.0f;
  for (int32_t j = -1; j <= 1; ++j)
    for (int32_t i = -1; i <= 1; ++i) {
      const int32_t gx = cx + i, gy = cy + j;
      const int32_t hx = wrap(gx, periodX);
      const float px = (float(gx) + 0.2f + 0.6f * unitHash(hx, gy, 11)) * cellSize;
      const float py = (float(gy) + 0.2f + 0.6f * unitHash(hx, gy, 12)) * cellSize;
      const float d2 = (x - px) * (x - px) + (y - py) * (y - py);
      depth = std::max(depth, (0.6f + 0.4f * unitHash(hx, gy, 13)) * std::exp(-d2 / 0.8f));
    }
  return depth;
}

}  // namespace

Material makeDefaultHeadMaterial(uint32_t size) {
  size = std::clamp(size, 16u, 4096u);
  Material material;
  material.name = "default_head";
  // Exponent 40 at full gloss: the map's green (about 0.5 on most skin) brings it to the skin default of 20.
  material.specularIntensity = 0.2f;
  material.specularExponent = 40.0f;
  material.normal.green = NormalGreen::PlusV;
  const size_t count = size_t(size) * size;
  auto allocate = [&](auto& map) {
    map.width = map.height = size;
    map.texels.resize(count);
  };
  allocate(material.baseColor);
  allocate(material.specular);
  allocate(material.blurSize);
  TextureData<float> heights{size, size, std::vector<float>(count)};

  // Noise lattices in roughly centimetres of skin: the head is about 53 cm around and a ring 2.75 cm tall.
  constexpr int kMottlePeriod = 36;  // cells around the head, about 1.5 cm each
  const float poreCells = std::floor(float(size) / 3.0f);
  const float poreCell = float(size) / poreCells;
  for (uint32_t y = 0; y < size; ++y) {
    for (uint32_t x = 0; x < size; ++x) {
      const size_t index = size_t(y) * size + x;
      const HeadPoint p = headPoint((float(x) + 0.5f) / float(size), (float(y) + 0.5f) / float(size));
      const Features f = features(p);
      const glm::vec2 mottleAt((p.phi + kPi) / (2.0f * kPi) * kMottlePeriod, p.ring * 2.75f / 1.5f);
      const float mottle = fractalNoise(mottleAt, kMottlePeriod, 4, 1) - 0.5f;
      const float blotch = fractalNoise(mottleAt * 0.5f, kMottlePeriod / 2, 3, 2) - 0.5f;
      const float pore = pores(float(x) + 0.5f, float(y) + 0.5f, poreCells, poreCell) * (1.0f - f.lips);
      const float fine = fractalNoise(glm::vec2(float(x), float(y)) / 2.0f, int(size) / 2, 2, 3) - 0.5f;

      // Base colour, sRGB-encoded: a light skin tone, redder on cheeks, nose and ears, darker at the brows
      // and in the eye sockets, with lips and the line of the mouth.
      glm::vec3 color(0.84f, 0.64f, 0.54f);
      color *= 1.0f + 0.07f * mottle;
      color += glm::vec3(0.05f, -0.015f, -0.01f) * blotch;
      color = mix(color, {0.85f, 0.55f, 0.49f}, 0.55f * f.cheeks + 0.45f * f.nose + 0.5f * f.ears);
      color = mix(color, {0.80f, 0.62f, 0.56f}, 0.5f * f.neck);
      color = mix(color, {0.42f, 0.31f, 0.25f}, 0.75f * f.brows * (0.7f + 0.6f * fine));
      color *= glm::vec3(1.0f) - glm::vec3(0.12f, 0.14f, 0.1f) * f.sockets;
      color = mix(color, glm::vec3(0.72f, 0.39f, 0.39f) * (1.0f + 0.05f * mottle), f.lips);
      color *= 1.0f - 0.55f * f.mouthLine;
      color *= 1.0f - 0.05f * pore;
      material.baseColor.texels[index] = glm::u8vec4(glm::round(glm::clamp(color, 0.0f, 1.0f) * 255.0f), 255);

      // Specular: an oily T-zone (forehead, nose) and moist lips are brighter and glossier; pores break it
      // up.
      float intensity = 0.45f + 0.12f * mottle + 0.3f * f.forehead + 0.4f * f.nose + 0.1f * f.cheeks;
      intensity = (intensity + (0.95f - intensity) * f.lips) * (1.0f - 0.35f * pore) * (1.0f - f.mouthLine);
      const float gloss = 0.5f + 0.12f * (f.forehead + f.nose) + 0.32f * f.lips;
      material.specular.texels[index] =
          glm::u8vec2(uint8_t(std::lround(std::clamp(intensity, 0.0f, 1.0f) * 255.0f)),
                      uint8_t(std::lround(std::clamp(gloss, 0.0f, 1.0f) * 255.0f)));

      // Light diffuses further through the thin, blood-rich ears and nose.
      material.blurSize.texels[index] = 1.0f + 1.0f * f.ears + 0.5f * f.nose + 0.15f * f.lips;

      // Heights in texel widths: pores, fine grain, forehead lines and vertical creases on the lips.
      float height = -0.3f * pore + 0.15f * fine;
      height += 0.22f * f.forehead * std::sin(p.ring * 2.0f * kPi * 2.2f + 3.0f * blotch);
      height += 0.15f * f.lips * std::sin(p.phi * 110.0f);
      heights.texels[index] = height;
    }
  }
  material.normal.vectors = {size, size, procedural::normalsFromHeights(heights)};
  return material;
}

}  // namespace dermis
