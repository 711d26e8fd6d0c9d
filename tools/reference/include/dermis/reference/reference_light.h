// The CPU reference of a character's diffuse light transport, in its light texture's layout: per texel the
// irradiance E (what the GPU's texture-space lighting pass computes, with exact shadows) and the exitance M,
// the exact surface convolution of E with a diffusion profile (what the GPU's blur approximates). Double
// precision, multi-threaded; stored as floats.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/diffusion_profile.h"
#include "dermis/lights.h"
#include "dermis/mesh.h"
#include "dermis/reference/irradiance.h"
#include "dermis/reference/message_id.h"
#include "dermis/reference/texel_surfaces.h"
#include "dermis/result.h"

namespace dermis::reference {

struct ReferenceScene {
  const RenderMesh* mesh = nullptr;  // refined and posed, model space: what the GPU draws
  glm::mat4 modelToWorld{1.0f};
  std::span<const Light> lights;
  double millimetresPerUnit = 1000.0;  // world units to millimetres
};

struct ReferenceOptions {
  DiffusionProfile profile = DiffusionProfile::sixGaussianSkin();
  double spacingMm = 0.5;  // surface sample spacing (see surface_convolution.h for what it resolves)
  double cutoffFraction = 0.999;
  IrradianceOptions irradiance;
  unsigned threads = 0;                  // 0: std::thread::hardware_concurrency()
  std::function<void(double)> progress;  // called with the fraction done, from one thread at a time
};

struct ReferenceLight {
  uint32_t width = 0, height = 0;
  std::vector<TexelCoverage> coverage;
  std::vector<uint32_t> chart;
  std::vector<float> areaMm2;
  std::vector<glm::vec3> irradiance;  // E per texel (0 where not covered)
  std::vector<glm::vec3> exitance;    // M per texel
  uint64_t sampleCount = 0;
  double cutoffMm = 0.0;

  size_t texelCount() const { return size_t(width) * height; }
};

Result<ReferenceLight> computeReferenceLight(const ReferenceScene& scene, const ReferenceOptions& options,
                                             uint32_t width, uint32_t height);

// Cache files: a header naming `key` (whatever identifies scene, level, size, profile and options), then the
// arrays. readReferenceCache fails with ReferenceCache when the file is missing, truncated or for another
// key.
Status writeReferenceCache(const std::filesystem::path& path, const std::string& key,
                           const ReferenceLight& light);
Result<ReferenceLight> readReferenceCache(const std::filesystem::path& path, const std::string& key);

}  // namespace dermis::reference
