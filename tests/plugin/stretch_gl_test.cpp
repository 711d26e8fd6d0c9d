// StretchPass on OpenGL (llvmpipe) against the analytic stretch of known meshes: a plane with a known uv
// scale (under a scaling transform and a millimetres-per-unit other than glTF's) and a faceted cylinder.
#include <cmath>
#include <cstring>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "gpu/gpu_mesh.h"
#include "light_texture_support.h"
#include "passes/dilation_pass.h"
#include "passes/stretch_pass.h"

namespace dermis::test {
namespace {

constexpr double kPi = std::numbers::pi;
// Half-float storage (2^-11 relative, 2^-10 where llvmpipe rounds towards zero) over float derivatives.
constexpr double kTolerance = 1.5e-3;

struct StretchGl : LightTextureGl {
  TexturePixels run(const RenderMesh& mesh, const glm::mat4& modelToWorld, float mmPerUnit, uint32_t width,
                    uint32_t height) {
    auto gpuMesh = GpuMesh::upload(device(), mesh, "mesh");
    EXPECT_TRUE(gpuMesh.ok()) << gpuMesh.error().describe();
    auto pass = StretchPass::create(device(), *shaders);
    EXPECT_TRUE(pass.ok()) << pass.error().describe();
    if (!gpuMesh.ok() || !pass.ok()) return {};
    rhi::OwnedTexture target = createTexture(width, height, {}, "stretch");  // poisoned
    auto list = device().createCommandList();
    EXPECT_TRUE(list.ok());
    pass->record(*list.value(), {&gpuMesh.value(), modelToWorld, mmPerUnit, target.get(), width, height});
    auto submitted = device().submit(*list.value());
    EXPECT_TRUE(submitted.ok()) << submitted.error().describe();
    return read(target.get(), width, height);
  }
};

RenderMesh plane(glm::vec2 sizeUnits, glm::vec2 uvMin, glm::vec2 uvMax) {
  RenderMesh m;
  m.positions = {{0, 0, 0}, {sizeUnits.x, 0, 0}, {sizeUnits.x, sizeUnits.y, 0}, {0, sizeUnits.y, 0}};
  m.normals.assign(4, {0, 0, 1});
  m.uvs = {uvMin, {uvMax.x, uvMin.y}, uvMax, {uvMin.x, uvMax.y}};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

TEST_F(StretchGl, PlaneGivesItsUvScaleEverywhereItCovers) {
  constexpr uint32_t kWidth = 256, kHeight = 192;
  const glm::vec2 uvMin(0.1f, 0.2f), uvMax(0.9f, 0.7f);
  // 0.2 x 0.1 units, scaled 2x by the transform, 10 mm per unit: 4 mm x 2 mm over 0.8 u x 0.5 v.
  const RenderMesh mesh = plane({0.2f, 0.1f}, uvMin, uvMax);
  const glm::mat4 model = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
  const TexturePixels out = run(mesh, model, 10.0f, kWidth, kHeight);
  const double expectedU = 4.0 / (0.8 * kWidth), expectedV = 2.0 / (0.5 * kHeight);
  size_t covered = 0, wrong = 0, garbage = 0;
  for (uint32_t y = 0; y < kHeight; ++y) {
    for (uint32_t x = 0; x < kWidth; ++x) {
      const float* s = &out.values[(size_t(y) * kWidth + x) * 4];
      const double u = (x + 0.5) / kWidth, v = (y + 0.5) / kHeight;
      if (u > uvMin.x && u < uvMax.x && v > uvMin.y && v < uvMax.y) {
        ++covered;
        if (!(std::abs(s[0] - expectedU) <= kTolerance * expectedU &&
              std::abs(s[1] - expectedV) <= kTolerance * expectedV && s[2] == 0.0f && s[3] == 1.0f))
          ++wrong;
      } else if (s[0] != 0.0f || s[1] != 0.0f || s[2] != 0.0f || s[3] != 0.0f) {
        ++garbage;  // uncovered texels are cleared, never left poisoned
      }
    }
  }
  EXPECT_GT(covered, size_t(0.39 * kWidth * kHeight));
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(garbage, 0u);
  // The CPU per-triangle stretch agrees.
  glm::dvec3 p[3];
  glm::dvec2 uv[3];
  for (int k = 0; k < 3; ++k) {
    p[k] = glm::dvec3(model * glm::vec4(mesh.positions[mesh.indices[size_t(k)]], 1.0f));
    uv[k] = glm::dvec2(mesh.uvs[mesh.indices[size_t(k)]]);
  }
  const glm::dvec2 cpu = StretchPass::triangleStretch(p, uv, 10.0, kWidth, kHeight);
  EXPECT_NEAR(cpu.x, expectedU, 1e-6 * expectedU);
  EXPECT_NEAR(cpu.y, expectedV, 1e-6 * expectedV);
}

// A cylinder of radius R and height H with u = angle / 2 pi and v over [0.05, 0.95] of the height, N
// facets: along u a facet spans the chord 2 R sin(pi / N) over 1 / N of u; along v, H over 0.9.
TEST_F(StretchGl, CylinderGivesItsChordAndHeightStretch) {
  constexpr uint32_t kSize = 256, kFacets = 48;
  constexpr float kRadius = 0.05f, kHeightUnits = 0.12f;  // metres
  RenderMesh m;
  for (uint32_t i = 0; i <= kFacets; ++i) {
    const double angle = 2.0 * kPi * i / kFacets;
    for (int ring = 0; ring < 2; ++ring) {
      m.positions.push_back(
          {float(kRadius * std::cos(angle)), float(kRadius * std::sin(angle)), ring * kHeightUnits});
      m.normals.push_back({float(std::cos(angle)), float(std::sin(angle)), 0.0f});
      m.uvs.push_back({float(i) / kFacets, ring == 0 ? 0.05f : 0.95f});
    }
  }
  for (uint32_t i = 0; i < kFacets; ++i) {
    const uint32_t a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
    m.indices.insert(m.indices.end(), {a, c, d, a, d, b});
  }
  const TexturePixels out = run(m, glm::mat4(1.0f), 1000.0f, kSize, kSize);
  const double chord = 2.0 * kRadius * std::sin(kPi / kFacets) * 1000.0;
  const double expectedU = chord * kFacets / kSize;
  const double expectedV = kHeightUnits * 1000.0 / (0.9 * kSize);
  const double smoothU = 2.0 * kPi * kRadius * 1000.0 / kSize;  // the true cylinder
  size_t covered = 0, wrong = 0, garbage = 0;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const float* s = &out.values[(size_t(y) * kSize + x) * 4];
      const double v = (y + 0.5) / kSize;
      if (v > 0.05 && v < 0.95) {
        ++covered;
        if (!(std::abs(s[0] - expectedU) <= kTolerance * expectedU &&
              std::abs(s[1] - expectedV) <= kTolerance * expectedV && s[3] == 1.0f))
          ++wrong;
      } else if (s[0] != 0.0f || s[1] != 0.0f || s[2] != 0.0f || s[3] != 0.0f) {
        ++garbage;
      }
    }
  }
  EXPECT_EQ(covered, size_t(kSize) * 230);  // rows 13..242 have centres inside (0.05, 0.95)
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(garbage, 0u);
  // 48 facets are within 0.1 % of the smooth cylinder's circumference.
  EXPECT_NEAR(expectedU, smoothU, 1e-3 * smoothU);
}

// The renderer dilates the stretch map with the seeds the light's dilation left (recordResolve): for a
// texture of the same coverage that is bit for bit the texture's own full dilation.
TEST_F(StretchGl, ResolvingWithTheLightsSeedsIsTheFullDilation) {
  constexpr uint32_t kWidth = 256, kHeight = 192, kBand = 9;
  const TexturePixels light = headLightWithBlurSizes(kWidth, kHeight);
  std::vector<float> other = varyingStretch(kWidth, kHeight);
  for (size_t i = 0; i < other.size(); i += 4)
    if (!(light.values[i + 3] > 0.0f)) other[i] = other[i + 1] = other[i + 3] = 0.0f;  // the light's coverage
  rhi::OwnedTexture lightTexture = createTexture(kWidth, kHeight, light.values, "light");
  rhi::OwnedTexture stretch = createTexture(kWidth, kHeight, other, "stretch");
  const TexturePixels full = read(dilate(stretch.get(), kWidth, kHeight, kBand).get(), kWidth, kHeight);

  auto pass = DilationPass::create(device(), *shaders);
  auto seeds = DilationPass::createSeedBuffers(device(), kWidth, kHeight, "seeds");
  ASSERT_TRUE(pass.ok() && seeds.ok());
  rhi::OwnedTexture dilatedLight = createTexture(kWidth, kHeight, {}, "dilated_light");
  rhi::OwnedTexture resolved = createTexture(kWidth, kHeight, {}, "resolved");
  auto list = device().createCommandList();
  ASSERT_TRUE(list.ok());
  pass->record(*list.value(), {lightTexture.get(), dilatedLight.get(), seeds->ping.get(), seeds->pong.get(),
                               kWidth, kHeight, kBand});
  pass->recordResolve(*list.value(), {stretch.get(), resolved.get(), seeds->ping.get(), seeds->pong.get(),
                                      kWidth, kHeight, kBand});
  ASSERT_TRUE(device().submit(*list.value()).ok());
  const TexturePixels out = read(resolved.get(), kWidth, kHeight);
  ASSERT_EQ(out.values.size(), full.values.size());
  size_t differing = 0, filled = 0;
  for (size_t i = 0; i < out.values.size(); i += 4) {
    if (std::memcmp(&out.values[i], &full.values[i], 4 * sizeof(float)) != 0) ++differing;
    if (full.values[i + 3] > 0.0f && !(light.values[i + 3] > 0.0f)) ++filled;
  }
  EXPECT_EQ(differing, 0u);
  EXPECT_GT(filled, 1000u);  // the band really was filled
}

}  // namespace
}  // namespace dermis::test
