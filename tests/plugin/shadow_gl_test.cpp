// The key light's shadow on OpenGL (llvmpipe): the shadow map (ShadowPass) against ray-cast depths, and the
// texture-space lighting pass's shadow test against analytic shadows of known occluders, texel by texel. Also
// the fit of the shadow projection (model/shadow_fit.h), on the CPU.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "checked_gl_device.h"
#include "dermis/default_scene.h"
#include "dermis/integrations/egl_context.h"
#include "dermis/readback.h"
#include "gpu/gpu_mesh.h"
#include "gpu/shader_cache.h"
#include "model/shadow_fit.h"
#include "passes/shadow_pass.h"
#include "passes/texture_light_pass.h"
#include "poison.h"
#include "texture_light_reference.h"

namespace dermis {
namespace {

constexpr float kPoison = -7.0f;     // exact in half float; no irradiance is negative
constexpr double kTolerance = 2e-3;  // RGBA16F rounding of irradiance below 2 is under 1e-3
constexpr uint32_t kShadowSize = 256;
// The scenes are built in world space and uploaded offset by -kModelOffset, so modelToWorld is exercised.
const glm::vec3 kModelOffset{0.05f, -0.03f, 0.02f};

// ---- scenes ----

// A quad with corners counter-clockwise seen from `normal`, its uvs the rectangle uvMin..uvMax.
void addQuad(RenderMesh& mesh, const std::array<glm::vec3, 4>& corners, glm::vec3 normal, glm::vec2 uvMin,
             glm::vec2 uvMax) {
  const uint32_t base = uint32_t(mesh.positions.size());
  const std::array<glm::vec2, 4> uvs = {uvMin, glm::vec2(uvMax.x, uvMin.y), uvMax,
                                        glm::vec2(uvMin.x, uvMax.y)};
  for (int i = 0; i < 4; ++i) {
    mesh.positions.push_back(corners[i] - kModelOffset);
    mesh.normals.push_back(normal);
    mesh.uvs.push_back(uvs[i]);
  }
  for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
}

// The occluder: a horizontal rectangle above the ground plane z = 0 (x, y in [-1, 1]), off centre so a
// flipped axis in the shadow lookup moves its shadow.
constexpr double kOccluderMinX = -0.1, kOccluderMaxX = 0.5, kOccluderMinY = -0.35, kOccluderMaxY = 0.05;
constexpr double kOccluderZ = 0.5;

// Both single-sided, facing +z. Ground chart uv [0, 1] x [0, 0.75], occluder chart [0.1, 0.9] x [0.8, 0.98].
RenderMesh quadOverPlane() {
  RenderMesh mesh;
  addQuad(mesh, {glm::vec3(-1, -1, 0), glm::vec3(1, -1, 0), glm::vec3(1, 1, 0), glm::vec3(-1, 1, 0)},
          {0, 0, 1}, {0.0f, 0.0f}, {1.0f, 0.75f});
  const float x0 = float(kOccluderMinX), x1 = float(kOccluderMaxX), y0 = float(kOccluderMinY),
              y1 = float(kOccluderMaxY), z = float(kOccluderZ);
  addQuad(mesh, {glm::vec3(x0, y0, z), glm::vec3(x1, y0, z), glm::vec3(x1, y1, z), glm::vec3(x0, y1, z)},
          {0, 0, 1}, {0.1f, 0.8f}, {0.9f, 0.98f});
  return mesh;
}

// Distance of q (on the occluder's plane) to the occluder's outline: positive inside, negative outside.
double insideOccluder(glm::dvec2 q) {
  const glm::dvec2 center(0.5 * (kOccluderMinX + kOccluderMaxX), 0.5 * (kOccluderMinY + kOccluderMaxY));
  const glm::dvec2 half(0.5 * (kOccluderMaxX - kOccluderMinX), 0.5 * (kOccluderMaxY - kOccluderMinY));
  const glm::dvec2 d = glm::abs(q - center) - half;
  return -(glm::length(glm::max(d, 0.0)) + std::min(std::max(d.x, d.y), 0.0));
}

// A latitude-longitude sphere about the origin (u around +z, v from the +z pole), counter-clockwise outside.
RenderMesh uvSphere(float radius, int segments, int rings) {
  RenderMesh mesh;
  for (int r = 0; r <= rings; ++r) {
    const double theta = std::numbers::pi * r / rings;
    for (int s = 0; s <= segments; ++s) {
      const double phi = 2.0 * std::numbers::pi * s / segments;
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      mesh.positions.push_back(radius * n - kModelOffset);
      mesh.normals.push_back(n);
      mesh.uvs.push_back({float(s) / segments, float(r) / rings});
    }
  }
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = uint32_t(r * (segments + 1) + s), b = a + 1, c = a + uint32_t(segments + 1),
                     d = c + 1;
      for (uint32_t i : {a, c, b, b, c, d}) mesh.indices.push_back(i);
    }
  }
  return mesh;
}

Light directionalKey(glm::vec3 direction) {
  Light key;
  key.direction = direction;
  key.castsShadows = true;
  return key;
}

// Unshadowed, and placed so the occluder would block it: other lights must not be shadow-tested.
Light fillLight() {
  Light fill;
  fill.type = LightType::Point;
  fill.position = {-0.1f, -0.2f, 0.9f};
  fill.color = {0.3f, 0.5f, 1.0f};
  fill.intensity = 0.15f;
  return fill;
}

// ---- the shadow test as the shader does it ----

// World size of one shadow-map texel at world point p (TextureLightPass: 2 w / (size P[0][0])).
double texelWorld(const ShadowProjection& projection, const glm::dvec3& p) {
  const glm::dvec4 clip = glm::dmat4(projection.viewProjection()) * glm::dvec4(p, 1.0);
  return 2.0 * clip.w / (kShadowSize * double(projection.projection[0][0]));
}

// The lookup point: p moved along the unit normal by k texels times sin(angle to the light).
glm::dvec3 lookupPoint(const ShadowProjection& projection, const glm::dvec3& p, const glm::dvec3& n,
                       const glm::dvec3& toLight, double k) {
  const double c = std::clamp(glm::dot(n, toLight), -1.0, 1.0);
  return p + n * (k * texelWorld(projection, p) * std::sqrt(1.0 - c * c));
}

glm::dvec3 toLightAt(const Light& light, const glm::dvec3& p) {
  return light.type == LightType::Point ? glm::normalize(glm::dvec3(light.position) - p)
                                        : glm::normalize(glm::dvec3(light.direction));
}

// Where the ray from the lookup point towards the light crosses the occluder's plane, and how many shadow
// texels from the occluder's outline that is (positive inside); nullopt when the ray does not reach the
// plane.
struct OccluderHit {
  double texelsInside;
};
std::optional<OccluderHit> occluderHit(const ShadowProjection& projection, const Light& key,
                                       const glm::dvec3& q0) {
  const glm::dvec3 ray = toLightAt(key, q0);
  if (q0.z >= kOccluderZ || ray.z <= 1e-9) return std::nullopt;
  const double t = (kOccluderZ - q0.z) / ray.z;
  if (key.type == LightType::Point && t >= glm::length(glm::dvec3(key.position) - q0)) return std::nullopt;
  const glm::dvec3 q = q0 + t * ray;
  // A texel across the ray covers 1 / cos(angle to the plane's normal) on the plane.
  const double texelOnPlane = texelWorld(projection, q) / ray.z;
  return OccluderHit{insideOccluder(glm::dvec2(q)) / texelOnPlane};
}

// ---- comparing ----

struct Comparison {
  size_t checked = 0, shadowed = 0, skipped = 0, mismatches = 0;
  double maxError = 0.0;
};

// `keyFactor` gives the key light's expected factor at a covered texel, or nullopt to leave it unchecked
// (near a shadow edge). Coverage is checked everywhere: uncovered texels (0, 0, 0, 0), covered alpha 1, no
// poison left.
Comparison compareTexels(
    const TexturePixels& pixels, const std::vector<test::ReferenceSurface>& surfaces,
    std::span<const Light> lights,
    const std::function<std::optional<double>(const test::ReferenceSurface&)>& keyFactor) {
  Comparison result;
  for (size_t i = 0; i < surfaces.size(); ++i) {
    const float* texel = &pixels.values[i * 4];
    const test::ReferenceSurface& surface = surfaces[i];
    if (texel[3] == kPoison) ++result.mismatches;
    if (surface.coverage == test::TexelCoverage::Uncovered) {
      if (texel[0] != 0.0f || texel[1] != 0.0f || texel[2] != 0.0f || texel[3] != 0.0f) ++result.mismatches;
      continue;
    }
    if (surface.coverage != test::TexelCoverage::Covered) continue;
    if (texel[3] != 1.0f) ++result.mismatches;
    const std::optional<double> factor = keyFactor(surface);
    if (!factor) {
      ++result.skipped;
      continue;
    }
    ++result.checked;
    if (*factor < 1.0) ++result.shadowed;
    test::ReferenceFeatures features;
    features.keyLightFactor = [&](const glm::dvec3&, const glm::dvec3&) { return *factor; };
    const glm::dvec3 expected = test::referenceIrradiance(lights, surface.position, surface.normal, features);
    for (int c = 0; c < 3; ++c) {
      const double error = std::abs(double(texel[c]) - expected[c]);
      result.maxError = std::max(result.maxError, std::isfinite(texel[c]) ? error : 1e30);
    }
  }
  return result;
}

// ---- the fixture ----

struct ShadowGl : ::testing::Test {
  void SetUp() override {
    auto created = test::createCheckedGlDevice();
    ASSERT_TRUE(created.ok()) << created.error().describe();
    gl = std::move(created.value());
    shaders = std::make_unique<ShaderCache>(*gl.device);
    auto shadow = ShadowPass::create(*gl.device, *shaders);
    ASSERT_TRUE(shadow.ok()) << shadow.error().describe();
    shadowPass.emplace(std::move(shadow.value()));
    auto light = TextureLightPass::create(*gl.device, *shaders);
    ASSERT_TRUE(light.ok()) << light.error().describe();
    lightPass.emplace(std::move(light.value()));
  }

  rhi::Device& device() { return *gl.device; }

  // Depth 0 everywhere, so a shadow map the pass failed to clear or draw reads as shadow over everything.
  void poisonDepth(rhi::TextureHandle map) {
    auto list = device().createCommandList();
    ASSERT_TRUE(list.ok());
    list.value()->transition(map, rhi::ResourceState::DepthWrite);
    rhi::RenderPassDesc pass;
    pass.depth = {map, rhi::LoadOp::Clear, rhi::StoreOp::Store, 0.0f};
    list.value()->beginRenderPass(pass);
    list.value()->endRenderPass();
    list.value()->transition(map, rhi::ResourceState::ShaderRead);
    auto submitted = device().submit(*list.value());
    ASSERT_TRUE(submitted.ok()) << submitted.error().describe();
  }

  struct Rendered {
    ShadowProjection projection;
    TexturePixels light;  // RGBA16F
    TexturePixels depth;  // the shadow map, D32F
  };

  // The shadow map of the first shadow-casting light, then texture-space lighting with `shadow`'s settings
  // (its map, projection and size are filled in here).
  Rendered render(const RenderMesh& mesh, std::span<const Light> lights, uint32_t width, uint32_t height,
                  TextureLightPass::Shadow shadow, const ShadowPass& pass) {
    Rendered out;
    const glm::mat4 model = glm::translate(glm::mat4(1.0f), kModelOffset);
    auto gpuMesh = GpuMesh::upload(device(), mesh, "scene");
    EXPECT_TRUE(gpuMesh.ok()) << gpuMesh.error().describe();
    auto sphere = boundingSphere(mesh.positions, model);
    EXPECT_TRUE(sphere.ok()) << sphere.error().describe();
    const Light* key = nullptr;
    for (const Light& light : lights)
      if (!key && light.castsShadows) key = &light;
    EXPECT_NE(key, nullptr);
    if (!gpuMesh.ok() || !sphere.ok() || !key) return out;
    auto projection = fitShadowProjection(*key, sphere->center, sphere->radius);
    EXPECT_TRUE(projection.ok()) << projection.error().describe();
    auto map = ShadowPass::createShadowMap(device(), kShadowSize, "test.shadow");
    EXPECT_TRUE(map.ok()) << map.error().describe();
    auto target = rhi::own(
        device(), device().createTexture({width, height, 1, TextureLightPass::kLightFormat,
                                          rhi::TextureUsage::Sampled | rhi::TextureUsage::RenderTarget |
                                              rhi::TextureUsage::CopySrc,
                                          "test.light"}));
    EXPECT_TRUE(target.ok()) << target.error().describe();
    if (!projection.ok() || !map.ok() || !target.ok()) return out;
    out.projection = projection.value();
    poisonDepth(map->get());
    test::poisonTexture(device(), target->get(), kPoison);

    shadow.map = map->get();
    shadow.projection = out.projection;
    shadow.size = kShadowSize;
    TextureLightPass::Inputs inputs{&gpuMesh.value(), model, lights, target->get(), width, height};
    inputs.shadow = shadow;
    const TextureLightPass::Features features = TextureLightPass::featuresOf(inputs);
    EXPECT_TRUE(features.shadows);
    auto prepared = lightPass->prepare(device(), *shaders, features);
    EXPECT_TRUE(prepared.ok()) << prepared.error().describe();

    auto list = device().createCommandList();
    EXPECT_TRUE(list.ok());
    if (!list.ok()) return out;
    pass.record(*list.value(),
                {&gpuMesh.value(), model, out.projection.viewProjection(), map->get(), kShadowSize});
    lightPass->record(*list.value(), inputs);
    auto submitted = device().submit(*list.value());
    EXPECT_TRUE(submitted.ok()) << submitted.error().describe();
    auto light = readTexture(device(), target->get(), width, height, TextureLightPass::kLightFormat);
    EXPECT_TRUE(light.ok()) << light.error().describe();
    auto depth = readTexture(device(), map->get(), kShadowSize, kShadowSize, ShadowPass::kDepthFormat);
    EXPECT_TRUE(depth.ok()) << depth.error().describe();
    if (light.ok()) out.light = std::move(light.value());
    if (depth.ok()) out.depth = std::move(depth.value());
    return out;
  }

  egl::HeadlessGl gl;
  std::unique_ptr<ShaderCache> shaders;
  std::optional<ShadowPass> shadowPass;
  std::optional<TextureLightPass> lightPass;
};

constexpr uint32_t kQuadWidth = 256, kQuadHeight = 256;

// The expected key factor on the quad scene with a hard shadow (one tap): ground texels whose lookup ray
// crosses the occluder are shadowed (factor 1 - faceShadowFactor), those whose ray misses it lit; texels
// within `marginTexels` shadow texels of the outline are skipped. Occluder texels see the light.
std::function<std::optional<double>(const test::ReferenceSurface&)> hardShadow(
    const ShadowProjection& projection, const Light& key, double k, double faceShadowFactor,
    double marginTexels) {
  return [=](const test::ReferenceSurface& s) -> std::optional<double> {
    const glm::dvec3 q0 = lookupPoint(projection, s.position, s.normal, toLightAt(key, s.position), k);
    const std::optional<OccluderHit> hit = occluderHit(projection, key, q0);
    if (!hit || hit->texelsInside < -marginTexels) return 1.0;
    if (hit->texelsInside < marginTexels) return std::nullopt;
    return 1.0 - faceShadowFactor;
  };
}

TEST_F(ShadowGl, ShadowMapHoldsTheNearestSurfaceDepthPlusSlopeBias) {
  const std::vector<Light> lights = {directionalKey({0.3f, -0.2f, 1.0f})};
  const Rendered r = render(quadOverPlane(), lights, 64, 64, {}, *shadowPass);
  ASSERT_EQ(r.depth.values.size(), size_t(kShadowSize) * kShadowSize);
  const glm::dmat4 viewProjection(r.projection.viewProjection());
  const glm::dmat4 inverse = glm::inverse(viewProjection);
  // Ray-cast each texel centre: 0 none, 1 ground, 2 occluder, with the clip depth of the nearest hit.
  std::vector<int> surface(r.depth.values.size(), 0);
  std::vector<double> depth(r.depth.values.size(), 1.0);
  for (uint32_t y = 0; y < kShadowSize; ++y) {
    for (uint32_t x = 0; x < kShadowSize; ++x) {
      const double nx = (x + 0.5) / kShadowSize * 2.0 - 1.0, ny = (y + 0.5) / kShadowSize * 2.0 - 1.0;
      glm::dvec4 a = inverse * glm::dvec4(nx, ny, 0.0, 1.0), b = inverse * glm::dvec4(nx, ny, 1.0, 1.0);
      const glm::dvec3 from = glm::dvec3(a) / a.w, to = glm::dvec3(b) / b.w;
      const size_t index = size_t(y) * kShadowSize + x;
      for (const auto& [id, z] : {std::pair{2, kOccluderZ}, std::pair{1, 0.0}}) {
        const double t = (z - from.z) / (to.z - from.z);
        const glm::dvec3 p = from + t * (to - from);
        const bool inside =
            id == 2 ? insideOccluder(glm::dvec2(p)) > 0.0 : std::abs(p.x) < 1.0 && std::abs(p.y) < 1.0;
        if (!inside || surface[index] != 0) continue;
        surface[index] = id;
        const glm::dvec4 clip = viewProjection * glm::dvec4(p, 1.0);
        depth[index] = clip.z / clip.w;
      }
    }
  }
  size_t checked = 0, cleared = 0, mismatches = 0;
  double maxBiasRatio = 0.0;
  for (uint32_t y = 1; y + 1 < kShadowSize; ++y) {
    for (uint32_t x = 1; x + 1 < kShadowSize; ++x) {
      const size_t index = size_t(y) * kShadowSize + x;
      bool edge = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          edge = edge || surface[index + dy * int(kShadowSize) + dx] != surface[index];
      if (edge) continue;
      const double stored = r.depth.values[index];
      if (surface[index] == 0) {
        ++cleared;
        if (stored != 1.0) ++mismatches;
        continue;
      }
      ++checked;
      // The rasteriser adds depthBiasSlope x m, m the depth slope per texel: between max(|dz/dx|, |dz/dy|)
      // and their sum, depending on the implementation, plus a few units of float depth resolution.
      const double mx = std::abs(depth[index + 1] - depth[index]),
                   my = std::abs(depth[index + kShadowSize] - depth[index]);
      const double slope = shadowPass->options().depthBiasSlope;
      const double low = slope * std::max(mx, my) - 1e-6, high = slope * (mx + my) + 1e-5;
      const double bias = stored - depth[index];
      if (!(bias >= low && bias <= high)) ++mismatches;
      maxBiasRatio = std::max(maxBiasRatio, bias / std::max(slope * std::max(mx, my), 1e-12));
    }
  }
  EXPECT_EQ(mismatches, 0u) << "shadow texels off the ray-cast depth + slope bias; max bias / (slope m) "
                            << maxBiasRatio;
  EXPECT_GT(checked, size_t(kShadowSize) * kShadowSize / 3);
  EXPECT_GT(cleared, 0u);
}

TEST_F(ShadowGl, QuadShadowsThePlaneUnderADirectionalLight) {
  const Light key = directionalKey({0.3f, -0.2f, 1.0f});
  const std::vector<Light> lights = {key, fillLight()};
  TextureLightPass::Shadow settings;
  const Rendered r = render(quadOverPlane(), lights, kQuadWidth, kQuadHeight, settings, *shadowPass);
  ASSERT_FALSE(r.light.values.empty());
  const auto surfaces = test::referenceSurfaces(
      quadOverPlane(), glm::translate(glm::mat4(1.0f), kModelOffset), kQuadWidth, kQuadHeight);
  const Comparison c = compareTexels(r.light, surfaces, lights,
                                     hardShadow(r.projection, key, settings.normalOffsetTexels, 1.0, 2.0));
  EXPECT_EQ(c.mismatches, 0u) << "texels with wrong coverage or left poisoned";
  EXPECT_LE(c.maxError, kTolerance) << "over " << c.checked << " texels (" << c.shadowed << " shadowed), "
                                    << c.skipped << " near the shadow's edge skipped";
  EXPECT_GT(c.shadowed, 2000u);
  EXPECT_GT(c.checked, 40000u);
  EXPECT_LT(c.skipped, 1500u);
}

TEST_F(ShadowGl, QuadShadowsThePlaneUnderAPointLight) {
  Light key;
  key.type = LightType::Point;
  key.position = {0.15f, -0.1f, 2.2f};
  key.intensity = 2.5f;
  key.castsShadows = true;
  const std::vector<Light> lights = {fillLight(), key};  // the key light need not come first
  TextureLightPass::Shadow settings;
  const Rendered r = render(quadOverPlane(), lights, kQuadWidth, kQuadHeight, settings, *shadowPass);
  ASSERT_FALSE(r.light.values.empty());
  const auto surfaces = test::referenceSurfaces(
      quadOverPlane(), glm::translate(glm::mat4(1.0f), kModelOffset), kQuadWidth, kQuadHeight);
  const Comparison c = compareTexels(r.light, surfaces, lights,
                                     hardShadow(r.projection, key, settings.normalOffsetTexels, 1.0, 2.0));
  EXPECT_EQ(c.mismatches, 0u);
  EXPECT_LE(c.maxError, kTolerance) << "over " << c.checked << " texels (" << c.shadowed << " shadowed), "
                                    << c.skipped << " skipped";
  EXPECT_GT(c.shadowed, 2000u);
  EXPECT_GT(c.checked, 40000u);
}

TEST_F(ShadowGl, FaceShadowFactorZeroRemovesTheShadowAndHalfHalvesIt) {
  const Light key = directionalKey({0.3f, -0.2f, 1.0f});
  const std::vector<Light> lights = {key, fillLight()};
  const RenderMesh mesh = quadOverPlane();
  const auto surfaces =
      test::referenceSurfaces(mesh, glm::translate(glm::mat4(1.0f), kModelOffset), kQuadWidth, kQuadHeight);
  for (double factor : {0.0, 0.5}) {
    TextureLightPass::Shadow settings;
    settings.faceShadowFactor = float(factor);
    const Rendered r = render(mesh, lights, kQuadWidth, kQuadHeight, settings, *shadowPass);
    ASSERT_FALSE(r.light.values.empty());
    // Factor 0: every covered texel, edges included, is lit.
    const auto expected = factor == 0.0
                              ? std::function<std::optional<double>(const test::ReferenceSurface&)>(
                                    [](const test::ReferenceSurface&) { return 1.0; })
                              : hardShadow(r.projection, key, settings.normalOffsetTexels, factor, 2.0);
    const Comparison c = compareTexels(r.light, surfaces, lights, expected);
    EXPECT_EQ(c.mismatches, 0u) << "factor " << factor;
    EXPECT_LE(c.maxError, kTolerance) << "factor " << factor << ": over " << c.checked << " texels, "
                                      << c.shadowed << " expected at half the key light";
    if (factor == 0.0) {
      EXPECT_EQ(c.skipped, 0u);
    } else {
      EXPECT_GT(c.shadowed, 2000u);
    }
  }
}

TEST_F(ShadowGl, PcfIsIntermediateOnlyNearTheShadowEdge) {
  const Light key = directionalKey({0.3f, -0.2f, 1.0f});
  const std::vector<Light> lights = {key};
  const auto surfaces = test::referenceSurfaces(
      quadOverPlane(), glm::translate(glm::mat4(1.0f), kModelOffset), kQuadWidth, kQuadHeight);
  TextureLightPass::Shadow hard;
  TextureLightPass::Shadow pcf;
  pcf.pcfTaps = 16;
  pcf.pcfRadiusTexels = 1.5f;
  pcf.normalOffsetTexels = 3.0f;
  std::array<size_t, 2> intermediate{};
  for (int variant = 0; variant < 2; ++variant) {
    const TextureLightPass::Shadow& settings = variant == 0 ? hard : pcf;
    const Rendered r = render(quadOverPlane(), lights, kQuadWidth, kQuadHeight, settings, *shadowPass);
    ASSERT_FALSE(r.light.values.empty());
    // Taps reach the disc radius (none for one tap) plus a bilinear footprint (sqrt 2) from the lookup point;
    // one texel more for the rasterised outline.
    const double reach = (settings.pcfTaps > 1 ? settings.pcfRadiusTexels : 0.0) + std::sqrt(2.0) + 1.0;
    size_t intermediateFar = 0, hardWrong = 0, far = 0;
    for (size_t i = 0; i < surfaces.size(); ++i) {
      const test::ReferenceSurface& s = surfaces[i];
      if (s.coverage != test::TexelCoverage::Covered || s.position.z > 0.25) continue;  // the ground only
      const glm::dvec3 unshadowed = test::referenceIrradiance(lights, s.position, s.normal);
      const double visibility = r.light.values[i * 4] / unshadowed.x;
      const bool isIntermediate = visibility > 0.01 && visibility < 0.99;
      const glm::dvec3 q0 = lookupPoint(r.projection, s.position, s.normal, toLightAt(key, s.position),
                                        settings.normalOffsetTexels);
      const std::optional<OccluderHit> hit = occluderHit(r.projection, key, q0);
      const double distance = hit ? std::abs(hit->texelsInside) : 1e9;
      if (isIntermediate) ++intermediate[variant];
      if (distance <= reach) continue;
      ++far;
      if (isIntermediate) ++intermediateFar;
      const double expected = hit && hit->texelsInside > 0.0 ? 0.0 : 1.0;
      if (std::abs(visibility - expected) > 0.01) ++hardWrong;
    }
    EXPECT_EQ(intermediateFar, 0u) << settings.pcfTaps << " taps: partial shadow farther than " << reach
                                   << " shadow texels from the edge";
    EXPECT_EQ(hardWrong, 0u) << settings.pcfTaps << " taps, of " << far << " texels away from the edge";
  }
  // One tap is already a bilinear comparison, with a penumbra about a shadow texel wide; the disc widens it.
  EXPECT_GT(intermediate[0], 100u);
  EXPECT_GT(intermediate[1], 2 * intermediate[0]) << "16 taps over 1.5 texels should widen the penumbra";
}

// The key light lit at grazing angles across the whole lit hemisphere of a sphere.
struct AcneCounts {
  size_t region = 0, darkened = 0, terminator = 0, mismatches = 0;
  double maxError = 0.0;
};
AcneCounts countAcne(const TexturePixels& pixels, const std::vector<test::ReferenceSurface>& surfaces,
                     std::span<const Light> lights) {
  // Checked: every covered texel whose normal is within 85 degrees of the light (N.L >= cos 85 deg, all of
  // the lit hemisphere but its last 5 degrees), which must be fully lit, and every texel facing away (N.L <=
  // 0), which must be 0. The terminator band (0 < N.L < cos 85 deg) is left out: there the facets of the
  // tessellated sphere really do shadow texels whose interpolated normal still faces the light.
  const double cos85 = std::cos(85.0 * std::numbers::pi / 180.0);
  const glm::dvec3 toLight = glm::normalize(glm::dvec3(lights[0].direction));
  AcneCounts counts;
  for (size_t i = 0; i < surfaces.size(); ++i) {
    const test::ReferenceSurface& s = surfaces[i];
    if (s.coverage != test::TexelCoverage::Covered) continue;
    const double nDotL = glm::dot(s.normal, toLight);
    if (nDotL > 0.0 && nDotL < cos85) {
      ++counts.terminator;
      continue;
    }
    if (nDotL >= cos85) ++counts.region;
    const glm::dvec3 expected = test::referenceIrradiance(lights, s.position, s.normal);
    const double error = std::abs(double(pixels.values[i * 4]) - expected.x);
    counts.maxError = std::max(counts.maxError, error);
    if (error > kTolerance) ++counts.mismatches;
    if (nDotL >= cos85 && pixels.values[i * 4] < expected.x - 0.01) ++counts.darkened;
  }
  return counts;
}

constexpr uint32_t kSphereWidth = 256, kSphereHeight = 128;

TEST_F(ShadowGl, NoAcneOnASphereUpTo85DegreesFromTheLight) {
  const std::vector<Light> lights = {directionalKey({0.3f, 0.5f, 0.8f})};
  const RenderMesh sphere = uvSphere(0.5f, 64, 32);
  const auto surfaces = test::referenceSurfaces(sphere, glm::translate(glm::mat4(1.0f), kModelOffset),
                                                kSphereWidth, kSphereHeight);
  TextureLightPass::Shadow hard;
  TextureLightPass::Shadow pcf;
  pcf.pcfTaps = 16;
  pcf.pcfRadiusTexels = 1.0f;
  pcf.normalOffsetTexels = 2.5f;
  for (const TextureLightPass::Shadow& settings : {hard, pcf}) {
    const Rendered r = render(sphere, lights, kSphereWidth, kSphereHeight, settings, *shadowPass);
    ASSERT_FALSE(r.light.values.empty());
    const AcneCounts counts = countAcne(r.light, surfaces, lights);
    EXPECT_EQ(counts.darkened, 0u) << settings.pcfTaps
                                   << " taps: shadowed texels within 85 degrees of the light";
    EXPECT_EQ(counts.mismatches, 0u) << settings.pcfTaps << " taps, max error " << counts.maxError;
    EXPECT_GT(counts.region, size_t(kSphereWidth) * kSphereHeight / 3);
    EXPECT_LT(counts.terminator, size_t(kSphereWidth) * kSphereHeight / 20);
  }
}

// The check above is not vacuous: without any bias the same sphere has acne across the region it checks.
TEST_F(ShadowGl, WithoutBiasTheSameSphereHasAcne) {
  auto unbiased = ShadowPass::create(device(), *shaders, ShadowPass::Options{0.0f, 0.0f});
  ASSERT_TRUE(unbiased.ok()) << unbiased.error().describe();
  const std::vector<Light> lights = {directionalKey({0.3f, 0.5f, 0.8f})};
  const RenderMesh sphere = uvSphere(0.5f, 64, 32);
  TextureLightPass::Shadow settings;
  settings.normalOffsetTexels = 0.0f;
  settings.depthBias = 0.0f;
  const Rendered r = render(sphere, lights, kSphereWidth, kSphereHeight, settings, unbiased.value());
  ASSERT_FALSE(r.light.values.empty());
  const auto surfaces = test::referenceSurfaces(sphere, glm::translate(glm::mat4(1.0f), kModelOffset),
                                                kSphereWidth, kSphereHeight);
  EXPECT_GT(countAcne(r.light, surfaces, lights).darkened, 100u);
}

// ---- the fit, on the CPU ----

// Points on the sphere: a Fibonacci spiral, the six axis extremes and the eight corners of the cube inscribed
// in it.
std::vector<glm::dvec3> spherePoints(const glm::dvec3& center, double radius) {
  std::vector<glm::dvec3> points;
  constexpr int kSpiral = 4096;
  for (int i = 0; i < kSpiral; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / kSpiral, r = std::sqrt(1.0 - z * z), a = i * 2.399963229728653;
    points.push_back(center + radius * glm::dvec3(r * std::cos(a), r * std::sin(a), z));
  }
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0}) {
      glm::dvec3 d(0.0);
      d[axis] = sign;
      points.push_back(center + radius * d);
    }
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 d(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
    points.push_back(center + radius / std::sqrt(3.0) * d);
  }
  return points;
}

// Every point inside the clip volume (-w <= x, y <= w, 0 <= z <= w, w > 0), and the fit tight: some point
// within 1% of the side planes, and the nearest and farthest within 1% of the depth range (in view depth,
// which unlike perspective clip depth is linear) of the near and far planes.
void expectContainsTightly(const ShadowProjection& fit, const glm::dvec3& center, double radius,
                           const std::string& what) {
  const glm::dmat4 viewProjection(fit.viewProjection()), view(fit.view);
  const glm::dmat4 inverseProjection = glm::inverse(glm::dmat4(fit.projection));
  auto planeDepth = [&](double ndcZ) {
    const glm::dvec4 p = inverseProjection * glm::dvec4(0.0, 0.0, ndcZ, 1.0);
    return -p.z / p.w;
  };
  const double nearPlane = planeDepth(0.0), farPlane = planeDepth(1.0);
  double maxSide = 0.0, minDepth = farPlane, maxDepth = nearPlane;
  size_t outside = 0;
  for (const glm::dvec3& p : spherePoints(center, radius)) {
    const glm::dvec4 clip = viewProjection * glm::dvec4(p, 1.0);
    if (!(clip.w > 0.0)) {
      ++outside;
      continue;
    }
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    if (std::abs(ndc.x) > 1.0 || std::abs(ndc.y) > 1.0 || ndc.z < 0.0 || ndc.z > 1.0) ++outside;
    maxSide = std::max({maxSide, std::abs(ndc.x), std::abs(ndc.y)});
    const double depth = -(view * glm::dvec4(p, 1.0)).z;
    minDepth = std::min(minDepth, depth);
    maxDepth = std::max(maxDepth, depth);
  }
  EXPECT_EQ(outside, 0u) << what;
  EXPECT_GT(maxSide, 0.99) << what;
  EXPECT_LT((minDepth - nearPlane) / (farPlane - nearPlane), 0.01) << what;
  EXPECT_LT((farPlane - maxDepth) / (farPlane - nearPlane), 0.01) << what;
}

TEST(ShadowFit, PointLightFrustumContainsTheSphereTightly) {
  const glm::dvec3 center(0.3, -0.2, 0.1);
  const double radius = 0.4;
  for (double distance : {1.05, 1.5, 3.0, 20.0}) {
    for (const glm::dvec3& direction :
         {glm::dvec3(0, 0, 1), glm::dvec3(0, 1, 0), glm::dvec3(0.3, -0.8, 0.5)}) {
      Light light;
      light.type = LightType::Point;
      light.position = glm::vec3(center + glm::normalize(direction) * (distance * radius));
      auto fit = fitShadowProjection(light, glm::vec3(center), float(radius));
      ASSERT_TRUE(fit.ok()) << fit.error().describe();
      expectContainsTightly(fit.value(), center, radius,
                            "point light at " + std::to_string(distance) + " radii");
    }
  }
}

TEST(ShadowFit, DirectionalBoxContainsTheSphereTightly) {
  const glm::dvec3 center(-0.1, 0.25, 0.05);
  for (const glm::vec3& direction :
       {glm::vec3(0, 0, 1), glm::vec3(0, -2, 0), glm::vec3(0.55f, 0.55f, 0.75f)}) {
    Light light;
    light.direction = direction;
    auto fit = fitShadowProjection(light, glm::vec3(center), 0.3f);
    ASSERT_TRUE(fit.ok()) << fit.error().describe();
    expectContainsTightly(fit.value(), center, 0.3, "directional light");
    // It looks along -direction: the sphere's point nearest the light has the smallest depth.
    const glm::dvec4 near = glm::dmat4(fit->viewProjection()) *
                            glm::dvec4(center + 0.3 * glm::normalize(glm::dvec3(direction)), 1.0);
    EXPECT_LT(near.z / near.w, 0.01);
    // The orthographic box is the sphere's bounding box in light space: its 8 corners project inside the clip
    // volume, on its boundary. (A perspective frustum tangent to the sphere cannot hold that box's corners
    // nearest the light; the point-light test checks the sphere itself.)
    const glm::dmat4 view(fit->view), toClip(fit->viewProjection());
    const glm::dvec3 centerInView(view * glm::dvec4(center, 1.0));
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 offset(corner & 1 ? 0.3 : -0.3, corner & 2 ? 0.3 : -0.3, corner & 4 ? 0.3 : -0.3);
      const glm::dvec4 world = glm::inverse(view) * glm::dvec4(centerInView + offset, 1.0);
      const glm::dvec4 clip = toClip * world;
      const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
      EXPECT_TRUE(std::abs(ndc.x) <= 1.0 && std::abs(ndc.y) <= 1.0 && ndc.z >= 0.0 && ndc.z <= 1.0)
          << "corner " << corner << " at ndc " << ndc.x << ", " << ndc.y << ", " << ndc.z;
      EXPECT_GT(std::abs(ndc.x), 0.99);
    }
  }
}

TEST(ShadowFit, BadLightsAndSpheresAreErrors) {
  Light inside;
  inside.type = LightType::Point;
  inside.position = {0.1f, 0.0f, 0.0f};
  auto fit = fitShadowProjection(inside, glm::vec3(0.0f), 0.5f);
  ASSERT_FALSE(fit.ok());
  EXPECT_EQ(fit.error().id, uint32_t(MessageId::RendererShadow));
  EXPECT_NE(fit.error().message.find("point key light at (0.1"), std::string::npos) << fit.error().message;
  EXPECT_NE(fit.error().message.find("inside the bounding sphere"), std::string::npos) << fit.error().message;

  Light zero;
  zero.direction = glm::vec3(0.0f);
  EXPECT_FALSE(fitShadowProjection(zero, glm::vec3(0.0f), 1.0f).ok());
  EXPECT_FALSE(fitShadowProjection(Light{}, glm::vec3(0.0f), 0.0f).ok());
  EXPECT_FALSE(fitShadowProjection(Light{}, glm::vec3(NAN), 1.0f).ok());
  EXPECT_FALSE(boundingSphere({}, glm::mat4(1.0f)).ok());
}

TEST(ShadowFit, BoundingSphereHoldsEveryVertex) {
  auto mesh = triangulate(makeDefaultHeadCage());
  ASSERT_TRUE(mesh.ok()) << mesh.error().describe();
  const glm::mat4 model = glm::scale(
      glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.3f, -1.0f, 2.0f)), 0.7f, glm::vec3(1, 1, 0)),
      glm::vec3(1.5f, 0.5f, 2.0f));
  auto sphere = boundingSphere(mesh->positions, model);
  ASSERT_TRUE(sphere.ok()) << sphere.error().describe();
  double farthest = 0.0;
  for (const glm::vec3& p : mesh->positions)
    farthest =
        std::max(farthest, glm::length(glm::dvec3(model * glm::vec4(p, 1.0f)) - glm::dvec3(sphere->center)));
  EXPECT_LE(farthest, sphere->radius);
  EXPECT_GE(farthest, sphere->radius * (1.0 - 1e-4));  // the farthest vertex is on it
}

}  // namespace
}  // namespace dermis
