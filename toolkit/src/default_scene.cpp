// The embedded default scene. The head is a lathe of elliptical rings (top of the head to the base of the
// neck) with smooth bumps for nose, brow, chin and ears; coarse on purpose, since subdivision refines it.
#include "dermis/default_scene.h"

#include <cmath>
#include <numbers>

namespace dermis {
namespace {

constexpr uint32_t kSegments = 24;  // around the head; segment 0 is at the back (the UV seam)
constexpr float kUvMargin = 0.03f;  // empty border in UV space for dilation to fill

struct Ring {
  float y, radiusX, radiusZ;
};

// Top of the head to the base of the neck, in metres-like units (the head is about 0.24 tall).
constexpr Ring kRings[] = {
    {0.115f, 0.030f, 0.035f},  {0.100f, 0.055f, 0.065f},  {0.075f, 0.070f, 0.085f},
    {0.045f, 0.076f, 0.095f},  {0.015f, 0.076f, 0.095f},  {-0.015f, 0.072f, 0.092f},
    {-0.045f, 0.066f, 0.088f}, {-0.070f, 0.055f, 0.080f}, {-0.090f, 0.048f, 0.052f},
    {-0.120f, 0.050f, 0.050f}, {-0.160f, 0.056f, 0.056f},
};
constexpr uint32_t kRingCount = sizeof(kRings) / sizeof(kRings[0]);
constexpr float kTopY = 0.122f;
constexpr float kBottomY = -0.166f;

float gaussian(float d, float width) {
  return std::exp(-(d * d) / (width * width));
}

// Outward displacement of ring `r` at angle `phi` (0 = facing +Z).
glm::vec3 features(uint32_t r, float phi) {
  const float ring = float(r);
  const float frontness = gaussian(phi, 0.35f);
  glm::vec3 offset(0.0f);
  offset.z += 0.026f * gaussian(ring - 5.0f, 0.7f) * gaussian(phi, 0.2f);                    // nose
  offset.z += 0.006f * gaussian(ring - 3.6f, 0.6f) * frontness;                              // brow
  offset.z -= 0.008f * gaussian(ring - 4.3f, 0.4f) * gaussian(std::abs(phi) - 0.45f, 0.2f);  // eye sockets
  offset.z += 0.010f * gaussian(ring - 7.0f, 0.6f) * frontness;                              // chin
  const float ear = 0.016f * gaussian(ring - 4.8f, 0.8f);
  offset.x += ear * (gaussian(phi - 0.5f * std::numbers::pi_v<float>, 0.3f) -
                     gaussian(phi + 0.5f * std::numbers::pi_v<float>, 0.3f));  // ears
  return offset;
}

float segmentU(float segment) {
  return kUvMargin + (1.0f - 2.0f * kUvMargin) * segment / float(kSegments);
}
// Rows run from the crown (v high) to the neck (v low); the poles sit one row beyond the first and last ring.
float rowV(float row) {
  return 1.0f - kUvMargin - (1.0f - 2.0f * kUvMargin) * row / float(kRingCount + 1);
}

}  // namespace

ControlMesh makeDefaultHeadCage() {
  ControlMesh mesh;
  auto ringVertex = [](uint32_t r, uint32_t s) { return 1 + r * kSegments + (s % kSegments); };

  mesh.positions.push_back({0.0f, kTopY, 0.0f});
  for (uint32_t r = 0; r < kRingCount; ++r) {
    for (uint32_t s = 0; s < kSegments; ++s) {
      const float phi = -std::numbers::pi_v<float> + 2.0f * std::numbers::pi_v<float> * float(s) / kSegments;
      const glm::vec3 base(kRings[r].radiusX * std::sin(phi), kRings[r].y, kRings[r].radiusZ * std::cos(phi));
      mesh.positions.push_back(base + features(r, phi));
    }
  }
  const uint32_t bottomPole = uint32_t(mesh.positions.size());
  mesh.positions.push_back({0.0f, kBottomY, 0.0f});

  // UVs: a (kSegments + 1) x kRingCount grid (the seam column is duplicated), then one pole UV per segment.
  auto gridUv = [](uint32_t r, uint32_t s) { return r * (kSegments + 1) + s; };
  for (uint32_t r = 0; r < kRingCount; ++r)
    for (uint32_t s = 0; s <= kSegments; ++s) mesh.uvs.push_back({segmentU(float(s)), rowV(float(r + 1))});
  const uint32_t topPoleUvs = uint32_t(mesh.uvs.size());
  for (uint32_t s = 0; s < kSegments; ++s) mesh.uvs.push_back({segmentU(s + 0.5f), rowV(0.0f)});
  const uint32_t bottomPoleUvs = uint32_t(mesh.uvs.size());
  for (uint32_t s = 0; s < kSegments; ++s)
    mesh.uvs.push_back({segmentU(s + 0.5f), rowV(float(kRingCount + 1))});

  auto addCorner = [&](uint32_t vertex, uint32_t uv) {
    mesh.faceVertexIndices.push_back(vertex);
    mesh.faceUvIndices.push_back(uv);
  };
  // Counter-clockwise seen from outside: down the ring, then along +phi (towards +X at the front).
  for (uint32_t s = 0; s < kSegments; ++s) {
    mesh.faceVertexCounts.push_back(3);
    addCorner(0, topPoleUvs + s);
    addCorner(ringVertex(0, s), gridUv(0, s));
    addCorner(ringVertex(0, s + 1), gridUv(0, s + 1));
  }
  for (uint32_t r = 0; r + 1 < kRingCount; ++r) {
    for (uint32_t s = 0; s < kSegments; ++s) {
      mesh.faceVertexCounts.push_back(4);
      addCorner(ringVertex(r, s), gridUv(r, s));
      addCorner(ringVertex(r + 1, s), gridUv(r + 1, s));
      addCorner(ringVertex(r + 1, s + 1), gridUv(r + 1, s + 1));
      addCorner(ringVertex(r, s + 1), gridUv(r, s + 1));
    }
  }
  const uint32_t lastRing = kRingCount - 1;
  for (uint32_t s = 0; s < kSegments; ++s) {
    mesh.faceVertexCounts.push_back(3);
    addCorner(ringVertex(lastRing, s), gridUv(lastRing, s));
    addCorner(bottomPole, bottomPoleUvs + s);
    addCorner(ringVertex(lastRing, s + 1), gridUv(lastRing, s + 1));
  }
  return mesh;
}

std::vector<Light> makeDefaultLights() {
  Light key;
  key.direction = {0.55f, 0.55f, 0.75f};
  key.color = {1.0f, 0.95f, 0.88f};
  key.intensity = 1.2f;
  key.castsShadows = true;
  Light fill;
  fill.direction = {-0.85f, 0.1f, 0.4f};
  fill.color = {0.65f, 0.75f, 1.0f};
  fill.intensity = 0.3f;
  Light rim;
  rim.direction = {0.0f, 0.45f, -1.0f};
  rim.color = {1.0f, 1.0f, 1.0f};
  rim.intensity = 0.45f;
  return {key, fill, rim};
}

}  // namespace dermis
