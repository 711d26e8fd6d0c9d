// The final camera pass on OpenGL (llvmpipe) against its CPU reference, pixel by pixel. The scene is a curved
// patch under a perspective camera, with a light texture filled by the test.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/packing.hpp>

#include "checked_gl_device.h"
#include "dermis/image.h"
#include "dermis/integrations/egl_context.h"
#include "dermis/readback.h"
#include "dermis/tangents.h"
#include "final_reference.h"
#include "gpu/gpu_material.h"
#include "passes/final_pass.h"
#include "poison.h"

namespace dermis {
namespace {

constexpr uint32_t kWidth = 160, kHeight = 120;  // non-square catches swapped axes
constexpr float kPoison = -7.0f;                 // exact in half float, and no colour is negative
constexpr double kTolerance = 1e-3;
constexpr double kEdgeMargin = 1.0;  // pixels: centres closer to a triangle edge are left to the rasterizer

constexpr double kTau = 2.0 * std::numbers::pi;

// A 6x6-quad dome over [-0.5, 0.5]^2 facing +Z, UVs in [0.1, 0.9]. Normals are the dome's, so they vary
// across each flat triangle, and tangents come from computeTangents.
RenderMesh domePatch() {
  constexpr int kQuads = 6;
  RenderMesh mesh;
  for (int j = 0; j <= kQuads; ++j)
    for (int i = 0; i <= kQuads; ++i) {
      const float x = float(i) / kQuads - 0.5f, y = float(j) / kQuads - 0.5f;
      mesh.positions.push_back({x, y, 0.25f * (0.5f - x * x - y * y)});
      mesh.normals.push_back(glm::normalize(glm::vec3(0.5f * x, 0.5f * y, 1.0f)));
      mesh.uvs.push_back({0.1f + 0.8f * float(i) / kQuads, 0.1f + 0.8f * float(j) / kQuads});
    }
  for (int j = 0; j < kQuads; ++j)
    for (int i = 0; i < kQuads; ++i) {
      const uint32_t a = uint32_t(j * (kQuads + 1) + i), b = a + 1, c = a + kQuads + 1, d = c + 1;
      mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
    }
  EXPECT_TRUE(computeTangents(mesh).ok());
  return mesh;
}

// Smooth maps (neighbouring texels differ by a few percent), so the GPU's fixed-point filter weights stay far
// below the tolerance.
Material testMaterial() {
  constexpr uint32_t kSize = 32;
  Material m;
  m.name = "test";
  m.baseColorFactor = {0.95f, 0.9f, 1.0f, 1.0f};
  m.specularIntensity = 0.12f;
  m.specularExponent = 30.0f;
  m.normal.green = NormalGreen::MinusV;
  m.normal.scale = 0.8f;
  m.baseColor = {kSize, kSize, {}};
  m.specular = {kSize, kSize, {}};
  m.normal.vectors = {kSize, kSize, {}};
  m.blurSize = {kSize, kSize, {}};
  m.blurSizeScale = 1.5f;
  for (uint32_t y = 0; y < kSize; ++y)
    for (uint32_t x = 0; x < kSize; ++x) {
      const double s = kTau * (x / 16.0 + y / 23.0), t = kTau * (x / 19.0 - y / 14.0);
      auto unorm = [](double v) { return uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
      m.baseColor.texels.push_back({unorm(0.78 + 0.08 * std::sin(s)), unorm(0.6 + 0.08 * std::cos(t)),
                                    unorm(0.52 + 0.06 * std::sin(t)), 255});
      m.specular.texels.push_back({unorm(0.75 + 0.2 * std::sin(t)), unorm(0.65 + 0.3 * std::cos(s))});
      m.normal.vectors.texels.push_back(glm::vec3(0.25 * std::sin(s), 0.25 * std::cos(t), 0.9));
      m.blurSize.texels.push_back(float(1.0 + 0.5 * std::sin(s)));
    }
  return m;
}

std::vector<Light> testLights() {
  Light key;
  key.direction = {0.3f, 0.5f, 1.0f};
  key.color = {1.0f, 0.95f, 0.9f};
  key.intensity = 0.7f;
  key.castsShadows = true;
  Light point;
  point.type = LightType::Point;
  point.position = {0.6f, 0.3f, 0.8f};
  point.color = {0.4f, 0.6f, 1.0f};
  point.intensity = 0.15f;
  Light fill;
  fill.direction = {-0.7f, 0.2f, 0.5f};
  fill.intensity = 0.25f;
  return {point, key, fill};  // the key light second: the shadow term must follow castsShadows, not the order
}

// Irradiance between 0.15 and 1.15: the key light's shadow term (luminance squared) is below 1 over part of
// it.
std::vector<float> lightTexels(uint32_t width, uint32_t height) {
  std::vector<float> texels;
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) {
      const double s = kTau * (x / 24.0 + y / 31.0), t = kTau * (x / 27.0 - y / 20.0);
      texels.insert(texels.end(), {float(0.65 + 0.5 * std::sin(s)), float(0.6 + 0.4 * std::cos(t)),
                                   float(0.5 + 0.3 * std::sin(t)), 1.0f});
    }
  return texels;
}

// Every texel of `texture` as the device decodes it (sRGB curve, BC5 palette, unorm), fetched at texel
// centres into RGBA32F. The reference filters and shades these: decoding is the texture unit's business, and
// llvmpipe's differs from the exact formulas (a cubic fit of the sRGB curve up to 1.6e-3 off, BC5 palettes
// rounded to 8 bits).
constexpr const char* kFetchVertex = R"(#version 450
void main() { gl_Position = vec4(vec2((gl_VertexID << 1) & 2, gl_VertexID & 2) * 2.0 - 1.0, 0.0, 1.0); }
)";
constexpr const char* kFetchFragment = R"(#version 450
layout(binding = 0) uniform sampler2D source;
layout(location = 0) out vec4 outColor;
void main() { outColor = texelFetch(source, ivec2(gl_FragCoord.xy), 0); }
)";

Result<test::RefTexture> fetchTexels(rhi::Device& device, rhi::TextureHandle texture, uint32_t width,
                                     uint32_t height) {
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedTexture target,
      rhi::own(device, device.createTexture({width, height, 1, rhi::Format::RGBA32F,
                                             rhi::TextureUsage::RenderTarget | rhi::TextureUsage::CopySrc,
                                             "test.fetched"})));
  DERMIS_ASSIGN_OR_RETURN(rhi::OwnedSampler sampler, rhi::own(device, device.createSampler({})));
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedShader vs,
      rhi::own(device, device.createShader({rhi::ShaderStage::Vertex, "fetch.vert", kFetchVertex, {}, {}})));
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedShader fs,
      rhi::own(device,
               device.createShader({rhi::ShaderStage::Fragment, "fetch.frag", kFetchFragment, {}, {}})));
  rhi::GraphicsPipelineDesc desc;
  desc.vertexShader = vs.get();
  desc.fragmentShader = fs.get();
  desc.colorFormats = {rhi::Format::RGBA32F};
  desc.bindings = {{0, rhi::BindingType::SampledTexture, rhi::StageFlags::Fragment}};
  DERMIS_ASSIGN_OR_RETURN(rhi::OwnedPipeline pipeline, rhi::own(device, device.createGraphicsPipeline(desc)));
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::CommandList> list, device.createCommandList());
  list->transition(texture, rhi::ResourceState::ShaderRead);
  list->transition(target.get(), rhi::ResourceState::RenderTarget);
  rhi::RenderPassDesc pass;
  pass.colors.push_back({target.get(), 0, rhi::LoadOp::Clear, rhi::StoreOp::Store, {}});
  list->beginRenderPass(pass);
  list->setViewport({0, 0, float(width), float(height), 0, 1});
  list->bindPipeline(pipeline.get());
  list->bindTexture(0, texture, sampler.get());
  list->draw(3);
  list->endRenderPass();
  list->transition(target.get(), rhi::ResourceState::ShaderRead);
  DERMIS_TRY(device.submit(*list));
  DERMIS_ASSIGN_OR_RETURN(TexturePixels pixels,
                          readTexture(device, target.get(), width, height, rhi::Format::RGBA32F));
  return test::refTexture(pixels, test::Wrap::Repeat);
}

struct Scene {
  RenderMesh mesh = domePatch();
  std::vector<Light> lights = testLights();
  glm::mat4 model =
      glm::scale(glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.05f, -0.03f, 0.0f)), 0.3f,
                             glm::normalize(glm::vec3(0.3f, 1.0f, 0.2f))),
                 glm::vec3(1.1f, 0.9f, 1.0f));  // non-uniform: normals and tangents transform apart
  glm::vec3 camera{0.35f, 0.45f, 1.9f};
  glm::mat4 viewProjection = glm::perspectiveRH_ZO(glm::radians(38.0f), float(kWidth) / kHeight, 0.5f, 5.0f) *
                             glm::lookAt(camera, glm::vec3(0.0f, 0.0f, 0.05f), glm::vec3(0.0f, 1.0f, 0.0f));
};

struct Fixture : ::testing::Test {
  void SetUp() override {
    // llvmpipe's AoS fast path returns bilinear samples of 8-bit textures rounded to 8 bits (up to 0.5/255
    // off, which pow(N.H, 30) turns into 3e-3 of specular); its SoA path filters in float, as hardware does.
    // Mesa reads the flag when the first context starts; an explicit GALLIVM_PERF in the environment wins.
    setenv("GALLIVM_PERF", "no_aos_sampling", 0);
    auto created = test::createCheckedGlDevice();
    ASSERT_TRUE(created.ok()) << created.error().describe();
    gl = std::move(created.value());
    shaders = std::make_unique<ShaderCache>(*gl.device);
    auto mesh = GpuMesh::upload(*gl.device, scene.mesh, "dome");
    ASSERT_TRUE(mesh.ok()) << mesh.error().describe();
    gpuMesh = std::move(mesh.value());
    light = makeTexture(kLightWidth, kLightHeight, rhi::Format::RGBA16F,
                        rhi::TextureUsage::Sampled | rhi::TextureUsage::CopyDst);
    std::vector<uint16_t> halves;
    for (float v : lightTexels(kLightWidth, kLightHeight)) halves.push_back(glm::packHalf1x16(v));
    ASSERT_TRUE(gl.device->writeTexture(light.get(), 0, std::as_bytes(std::span(halves))).ok());
    refLight = {kLightWidth, kLightHeight, 4, {}, test::Wrap::Clamp};
    for (uint16_t h : halves) refLight.texels.push_back(glm::unpackHalf1x16(h));
    color = makeTexture(kWidth, kHeight, rhi::Format::RGBA16F,
                        rhi::TextureUsage::RenderTarget | rhi::TextureUsage::CopySrc);
    colorSrgb = makeTexture(kWidth, kHeight, rhi::Format::RGBA8_SRGB,
                            rhi::TextureUsage::RenderTarget | rhi::TextureUsage::CopySrc);
    depth = makeTexture(kWidth, kHeight, rhi::Format::D32F,
                        rhi::TextureUsage::DepthTarget | rhi::TextureUsage::CopySrc);
  }

  rhi::OwnedTexture makeTexture(uint32_t w, uint32_t h, rhi::Format format, rhi::TextureUsage usage) {
    auto texture = rhi::own(*gl.device, gl.device->createTexture({w, h, 1, format, usage, "test"}));
    EXPECT_TRUE(texture.ok()) << texture.error().describe();
    return texture.ok() ? std::move(texture.value()) : rhi::OwnedTexture();
  }

  // Uploads without mips: the reference filters level 0 only.
  GpuMaterial upload(const Material& material) {
    auto uploaded = GpuMaterial::upload(*gl.device, material, {.mipmaps = false});
    EXPECT_TRUE(uploaded.ok()) << uploaded.error().describe();
    return uploaded.ok() ? std::move(uploaded.value()) : GpuMaterial();
  }

  test::RefTexture fetch(rhi::TextureHandle texture, uint32_t w, uint32_t h) {
    auto fetched = fetchTexels(*gl.device, texture, w, h);
    EXPECT_TRUE(fetched.ok()) << fetched.error().describe();
    return fetched.ok() ? std::move(fetched.value()) : test::RefTexture();
  }

  // The reference material from the maps as the GPU decodes them (the encoding itself is checked by
  // gpu_material_gl_test.cpp).
  test::RefMaterial refMaterial(const GpuMaterial& gpu, const Material& material) {
    test::RefMaterial ref;
    ref.baseColor = fetch(gpu.baseColor.get(), material.baseColor.width, material.baseColor.height);
    ref.specular = fetch(gpu.specular.get(), material.specular.width, material.specular.height);
    const NormalMap& normal = material.normal;
    ref.normal = normal.bc5.present() ? fetch(gpu.normal.get(), normal.bc5.width, normal.bc5.height)
                                      : fetch(gpu.normal.get(), normal.vectors.width, normal.vectors.height);
    ref.baseColorFactor = glm::dvec4(material.baseColorFactor);
    ref.specularIntensity = material.specularIntensity;
    ref.specularExponent = material.specularExponent;
    ref.normalScale = material.normal.scale;
    ref.greenSign = material.normal.green == NormalGreen::PlusV ? 1.0 : -1.0;
    return ref;
  }

  test::RefScene refScene(const test::RefMaterial& material, const FinalPass::Config& config) const {
    test::RefScene ref;
    ref.mesh = &scene.mesh;
    ref.model = glm::dmat4(scene.model);
    ref.viewProjection = glm::dmat4(scene.viewProjection);
    ref.camera = glm::dvec3(scene.camera);
    ref.lights = scene.lights;
    ref.light = &refLight;
    ref.material = &material;
    ref.specular = config.specular;
    ref.normalMap = config.specular && config.normalMap;
    ref.toneMap = config.output == FinalPass::Output::ToneMappedSrgb;
    ref.width = kWidth;
    ref.height = kHeight;
    ref.clipYSign = gl.device->info().originTopLeft ? -1.0 : 1.0;
    return ref;
  }

  FinalPass::Inputs inputs(const GpuMaterial& material, rhi::TextureHandle target) const {
    FinalPass::Inputs in;
    in.mesh = &gpuMesh;
    in.material = &material;
    in.modelToWorld = scene.model;
    in.viewProjection = scene.viewProjection;
    in.cameraPosition = scene.camera;
    in.lights = scene.lights;
    in.blurredLight = light.get();
    in.colorTarget = target;
    in.depthTarget = depth.get();
    in.width = kWidth;
    in.height = kHeight;
    return in;
  }

  void render(const FinalPass& pass, const FinalPass::Inputs& in) {
    auto list = gl.device->createCommandList();
    ASSERT_TRUE(list.ok());
    pass.record(*list.value(), in);
    auto submitted = gl.device->submit(*list.value());
    ASSERT_TRUE(submitted.ok()) << submitted.error().describe();
  }

  FinalPass makePass(const FinalPass::Config& config) {
    auto pass = FinalPass::create(*gl.device, *shaders, config);
    EXPECT_TRUE(pass.ok()) << pass.error().describe();
    return pass.ok() ? std::move(pass.value()) : FinalPass();
  }

  static constexpr uint32_t kLightWidth = 48, kLightHeight = 40;
  Scene scene;
  egl::HeadlessGl gl;
  std::unique_ptr<ShaderCache> shaders;
  GpuMesh gpuMesh;
  rhi::OwnedTexture light, color, colorSrgb, depth;
  test::RefTexture refLight;
};

FinalPass::Config config(bool specular, bool normalMap,
                         FinalPass::Output output = FinalPass::Output::LinearHdr) {
  FinalPass::Config c;
  c.output = output;
  c.specular = specular;
  c.normalMap = normalMap;
  c.maxAnisotropy = 1.0f;  // the reference filters isotropically
  return c;
}

bool interior(const std::vector<test::RefPixel>& ref, size_t index) {
  return ref[index].covered && ref[index].edgeDistance >= kEdgeMargin;
}

// Uncovered with all eight neighbours uncovered: no rasterizer puts a fragment there.
bool clearlyOutside(const std::vector<test::RefPixel>& ref, uint32_t x, uint32_t y) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = std::clamp(int(x) + dx, 0, int(kWidth) - 1),
                ny = std::clamp(int(y) + dy, 0, int(kHeight) - 1);
      if (ref[size_t(ny) * kWidth + size_t(nx)].covered) return false;
    }
  return true;
}

struct Comparison {
  size_t compared = 0, outside = 0, wrongOutside = 0, wrongAlpha = 0;
  double maxError = 0.0;
  uint32_t worstX = 0, worstY = 0;
};

// Interior pixels against the reference colour (`encode` maps it to what the target stores); clearly outside
// pixels must hold `background`.
template <class Encode>
Comparison compare(const TexturePixels& actual, const std::vector<test::RefPixel>& ref, float background,
                   Encode encode) {
  Comparison c;
  for (uint32_t y = 0; y < kHeight; ++y)
    for (uint32_t x = 0; x < kWidth; ++x) {
      const size_t i = size_t(y) * kWidth + x;
      const float* pixel = &actual.values[i * 4];
      if (interior(ref, i)) {
        ++c.compared;
        if (pixel[3] != 1.0f) ++c.wrongAlpha;
        const glm::dvec3 expected = encode(ref[i].color);
        for (int ch = 0; ch < 3; ++ch) {
          const double error = std::isfinite(pixel[ch]) ? std::abs(pixel[ch] - expected[ch]) : 1e30;
          if (error > c.maxError) c = {c.compared, c.outside, c.wrongOutside, c.wrongAlpha, error, x, y};
        }
      } else if (clearlyOutside(ref, x, y)) {
        ++c.outside;
        for (int ch = 0; ch < 4; ++ch)
          if (pixel[ch] != background) {
            ++c.wrongOutside;
            break;
          }
      }
    }
  return c;
}

glm::dvec3 linear(const glm::dvec3& c) {
  return c;
}
// What an RGBA8_SRGB target stores, read back as unorm.
glm::dvec3 srgbEncoded(const glm::dvec3& c) {
  return {test::linearToSrgb(c.x), test::linearToSrgb(c.y), test::linearToSrgb(c.z)};
}

std::string text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3g", value);
  return buffer;
}

// The measured error goes into the test report (--gtest_output=xml) as "<what>: max error".
void expectMatch(const Comparison& c, double tolerance, const std::string& what) {
  ::testing::Test::RecordProperty(what + ": max error",
                                  text(c.maxError) + " over " + std::to_string(c.compared) + " pixels");
  EXPECT_GE(c.compared, 2000u) << what;
  EXPECT_LE(c.maxError, tolerance) << what << ": worst at pixel (" << c.worstX << ", " << c.worstY << ") of "
                                   << c.compared;
  EXPECT_EQ(c.wrongAlpha, 0u) << what;
  EXPECT_GT(c.outside, 1000u) << what;
  EXPECT_EQ(c.wrongOutside, 0u) << what << ": background pixels not cleared";
}

TEST_F(Fixture, LinearHdrMatchesCpuReference) {
  const Material material = testMaterial();
  const GpuMaterial gpu = upload(material);
  const FinalPass::Config cfg = config(true, true);
  const FinalPass pass = makePass(cfg);
  test::poisonTexture(*gl.device, color.get(), kPoison);
  render(pass, inputs(gpu, color.get()));
  auto pixels = readTexture(*gl.device, color.get(), kWidth, kHeight, rhi::Format::RGBA16F);
  ASSERT_TRUE(pixels.ok()) << pixels.error().describe();

  const test::RefMaterial refMat = refMaterial(gpu, material);
  const std::vector<test::RefPixel> ref = test::referenceFinal(refScene(refMat, cfg));
  expectMatch(compare(*pixels, ref, 0.0f, linear), kTolerance, "linear HDR");

  // Depth is the [0, 1] clip depth on GL too (glClipControl), cleared to 1 where nothing was drawn.
  auto depths = readTexture(*gl.device, depth.get(), kWidth, kHeight, rhi::Format::D32F,
                            rhi::ResourceState::DepthWrite);
  ASSERT_TRUE(depths.ok()) << depths.error().describe();
  double maxDepthError = 0.0;
  size_t farPixels = 0, wrongFar = 0;
  for (uint32_t y = 0; y < kHeight; ++y)
    for (uint32_t x = 0; x < kWidth; ++x) {
      const size_t i = size_t(y) * kWidth + x;
      if (interior(ref, i))
        maxDepthError = std::max(maxDepthError, std::abs(depths->values[i] - ref[i].depth));
      if (!clearlyOutside(ref, x, y)) continue;
      ++farPixels;
      wrongFar += depths->values[i] != 1.0f;
    }
  RecordProperty("depth: max error", text(maxDepthError));
  EXPECT_LE(maxDepthError, 1e-5);
  EXPECT_GT(farPixels, 0u);
  EXPECT_EQ(wrongFar, 0u);
}

// GL's framebuffer row 0 is the bottom: with no flip (originTopLeft false), the patch's top edge (world +y)
// lands in the last rows. The reference asserts the same through clipYSign; this pins the rule down on its
// own.
TEST_F(Fixture, GlImageIsUprightWithRowZeroAtTheBottom) {
  ASSERT_FALSE(gl.device->info().originTopLeft);
  const Material material = testMaterial();
  const GpuMaterial gpu = upload(material);
  const FinalPass pass = makePass(config(false, false));
  scene.viewProjection =
      glm::perspectiveRH_ZO(glm::radians(38.0f), float(kWidth) / kHeight, 0.5f, 5.0f) *
      glm::lookAt(glm::vec3(0.0f, -0.6f, 1.9f), glm::vec3(0.0f, -0.6f, 0.0f), glm::vec3(0, 1, 0));
  render(pass, inputs(gpu, color.get()));  // the patch fills the upper half of the view only
  auto pixels = readTexture(*gl.device, color.get(), kWidth, kHeight, rhi::Format::RGBA16F);
  ASSERT_TRUE(pixels.ok());
  size_t lowRows = 0, highRows = 0;
  for (uint32_t y = 0; y < kHeight; ++y)
    for (uint32_t x = 0; x < kWidth; ++x)
      if (pixels->values[(size_t(y) * kWidth + x) * 4 + 3] == 1.0f) ++(y < kHeight / 2 ? lowRows : highRows);
  EXPECT_EQ(lowRows, 0u);
  EXPECT_GT(highRows, size_t(kWidth * kHeight) / 8);
}

TEST_F(Fixture, VariantsMatchCpuReference) {
  const Material material = testMaterial();
  const GpuMaterial gpu = upload(material);
  const test::RefMaterial refMat = refMaterial(gpu, material);
  for (const auto& [specular, normalMap] : {std::pair{false, false}, std::pair{true, false}}) {
    const FinalPass::Config cfg = config(specular, normalMap);
    const FinalPass pass = makePass(cfg);
    test::poisonTexture(*gl.device, color.get(), kPoison);
    render(pass, inputs(gpu, color.get()));
    auto pixels = readTexture(*gl.device, color.get(), kWidth, kHeight, rhi::Format::RGBA16F);
    ASSERT_TRUE(pixels.ok());
    expectMatch(compare(*pixels, test::referenceFinal(refScene(refMat, cfg)), 0.0f, linear), kTolerance,
                specular ? "specular without normal map" : "diffuse only");
  }
  EXPECT_EQ(shaders->variantCount(), 3u) << "one vertex shader, one fragment variant per config";
}

// Tone-mapped into an sRGB target: the GPU encodes on write, so allow the rounding to 8 bits (half a step)
// plus the linear tolerance times the sRGB curve's slope (about 2.3 at the darkest colours of this scene).
TEST_F(Fixture, ToneMappedSrgbMatchesCpuReference) {
  const Material material = testMaterial();
  const GpuMaterial gpu = upload(material);
  const FinalPass::Config cfg = config(true, true, FinalPass::Output::ToneMappedSrgb);
  const FinalPass pass = makePass(cfg);
  test::poisonTexture(*gl.device, colorSrgb.get(), 0.5f);
  FinalPass::Inputs in = inputs(gpu, colorSrgb.get());
  in.exposure = 1.6f;
  render(pass, in);
  auto pixels = readTexture(*gl.device, colorSrgb.get(), kWidth, kHeight, rhi::Format::RGBA8_SRGB);
  ASSERT_TRUE(pixels.ok());
  const test::RefMaterial refMat = refMaterial(gpu, material);  // named: RefScene only points at it
  test::RefScene refs = refScene(refMat, cfg);
  refs.exposure = 1.6;
  expectMatch(compare(*pixels, test::referenceFinal(refs), 0.0f, srgbEncoded), 0.5 / 255.0 + 2.5e-3,
              "tone-mapped");
}

// A host's colour and depth loaded rather than cleared: the patch is drawn only where it is nearer than the
// host's depth (less), everything else keeps the host's colour.
TEST_F(Fixture, LoadKeepsHostColourAndDepth) {
  const Material material = testMaterial();
  const GpuMaterial gpu = upload(material);
  const FinalPass::Config cfg = config(true, true);
  const FinalPass pass = makePass(cfg);
  const test::RefMaterial refMat = refMaterial(gpu, material);
  const std::vector<test::RefPixel> ref = test::referenceFinal(refScene(refMat, cfg));
  std::vector<double> depths;
  for (const test::RefPixel& p : ref)
    if (p.covered) depths.push_back(p.depth);
  ASSERT_FALSE(depths.empty());
  std::nth_element(depths.begin(), depths.begin() + long(depths.size() / 2), depths.end());
  const float hostDepth = float(depths[depths.size() / 2]);

  {  // the host's frame so far: poison colour, depth at the patch's median depth
    auto list = gl.device->createCommandList();
    ASSERT_TRUE(list.ok());
    list.value()->transition(color.get(), rhi::ResourceState::RenderTarget);
    list.value()->transition(depth.get(), rhi::ResourceState::DepthWrite);
    rhi::RenderPassDesc host;
    host.colors.push_back(
        {color.get(), 0, rhi::LoadOp::Clear, rhi::StoreOp::Store, {kPoison, kPoison, kPoison, kPoison}});
    host.depth = {depth.get(), rhi::LoadOp::Clear, rhi::StoreOp::Store, hostDepth};
    list.value()->beginRenderPass(host);
    list.value()->endRenderPass();
    ASSERT_TRUE(gl.device->submit(*list.value()).ok());
  }
  FinalPass::Inputs in = inputs(gpu, color.get());
  in.clearColor = false;
  in.clearDepth = false;
  render(pass, in);
  auto pixels = readTexture(*gl.device, color.get(), kWidth, kHeight, rhi::Format::RGBA16F);
  ASSERT_TRUE(pixels.ok());

  size_t drawn = 0, kept = 0, wrong = 0;
  double maxError = 0.0;
  for (size_t i = 0; i < ref.size(); ++i) {
    if (!interior(ref, i) || std::abs(ref[i].depth - hostDepth) < 1e-4) continue;
    const float* pixel = &pixels->values[i * 4];
    if (ref[i].depth < hostDepth) {
      ++drawn;
      for (int c = 0; c < 3; ++c) maxError = std::max(maxError, std::abs(pixel[c] - ref[i].color[c]));
    } else {
      ++kept;
      wrong += pixel[0] != kPoison || pixel[3] != kPoison;
    }
  }
  EXPECT_GT(drawn, 1000u);
  EXPECT_GT(kept, 1000u);
  EXPECT_EQ(wrong, 0u) << "pixels behind the host's depth were drawn";
  EXPECT_LE(maxError, kTolerance);
}

// The same normal map as BC5 (dermis::image's encoder) and as RG8: the BC5 render matches the reference
// shading with the decoded blocks, and differs from the RG8 render by no more than the two references differ.
TEST_F(Fixture, Bc5NormalMapMatchesReferenceAndRg8) {
  Material material = testMaterial();
  const GpuMaterial rg8 = upload(material);
  const test::RefMaterial refRg8 = refMaterial(rg8, material);

  const TextureData<glm::vec3>& vectors = material.normal.vectors;
  image::Image encoded{vectors.width, vectors.height, 3, false, {}};
  for (const glm::vec3& v : vectors.texels)
    for (int c = 0; c < 3; ++c) encoded.pixels.push_back(v[c] * 0.5f + 0.5f);
  auto blocks = image::encodeNormalMapBC5(encoded);
  ASSERT_TRUE(blocks.ok()) << blocks.error().describe();
  auto decoded = image::decompressBC5(*blocks, vectors.width, vectors.height);
  ASSERT_TRUE(decoded.ok());
  material.normal.vectors = {};
  material.normal.bc5 = {encoded.width, encoded.height, {*blocks}};
  const GpuMaterial bc5 = upload(material);
  const test::RefMaterial refBc5 = refMaterial(bc5, material);
  // The GPU's blocks decode as dermis::image's do, to the texture unit's 8-bit palette rounding: rows and
  // channels are where the encoder put them.
  double decodeError = 0.0;
  for (size_t i = 0; i < decoded->pixels.size() / 2; ++i)
    for (size_t c = 0; c < 2; ++c)
      decodeError =
          std::max(decodeError, std::abs(refBc5.normal.texels[i * 4 + c] - decoded->pixels[i * 2 + c]));
  RecordProperty("BC5 decode vs image::decompressBC5: max difference", text(decodeError));
  EXPECT_LE(decodeError, 1.0 / 255.0);

  const FinalPass::Config cfg = config(true, true);
  const FinalPass pass = makePass(cfg);
  auto renderRead = [&](const GpuMaterial& m) {
    test::poisonTexture(*gl.device, color.get(), kPoison);
    render(pass, inputs(m, color.get()));
    return readTexture(*gl.device, color.get(), kWidth, kHeight, rhi::Format::RGBA16F);
  };
  auto actualRg8 = renderRead(rg8);
  auto actualBc5 = renderRead(bc5);
  ASSERT_TRUE(actualRg8.ok() && actualBc5.ok());
  const std::vector<test::RefPixel> expectedRg8 = test::referenceFinal(refScene(refRg8, cfg));
  const std::vector<test::RefPixel> expectedBc5 = test::referenceFinal(refScene(refBc5, cfg));
  expectMatch(compare(*actualBc5, expectedBc5, 0.0f, linear), kTolerance, "BC5");

  double referenceGap = 0.0, renderGap = 0.0;
  for (size_t i = 0; i < expectedRg8.size(); ++i) {
    if (!interior(expectedRg8, i)) continue;
    for (int c = 0; c < 3; ++c) {
      referenceGap = std::max(referenceGap, std::abs(expectedRg8[i].color[c] - expectedBc5[i].color[c]));
      renderGap =
          std::max(renderGap, double(std::abs(actualRg8->values[i * 4 + c] - actualBc5->values[i * 4 + c])));
    }
  }
  RecordProperty("BC5 vs RG8: max difference",
                 text(renderGap) + " rendered, " + text(referenceGap) + " in the references");
  EXPECT_GT(referenceGap, 0.0) << "BC5 should not be lossless on this map";
  EXPECT_LE(renderGap, referenceGap + 2.0 * kTolerance);
}

// The dome seen from behind, lit from the camera's side. Back faces of a double-sided material are shaded as
// the surface facing that way: the reference renders the dome with its normals reversed and its winding
// turned, which is what the back faces must look like (specular and normal map included).
struct BackView {
  glm::vec3 camera{0.35f, 0.45f, -1.9f};
  glm::mat4 viewProjection = glm::perspectiveRH_ZO(glm::radians(38.0f), float(kWidth) / kHeight, 0.5f, 5.0f) *
                             glm::lookAt(camera, glm::vec3(0.0f, 0.0f, 0.05f), glm::vec3(0.0f, 1.0f, 0.0f));
};

RenderMesh reversed(RenderMesh mesh) {
  for (glm::vec3& n : mesh.normals) n = -n;
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) std::swap(mesh.indices[i + 1], mesh.indices[i + 2]);
  return mesh;
}

void viewFromBehind(Scene& scene) {
  const BackView back;
  scene.camera = back.camera;
  scene.viewProjection = back.viewProjection;
  for (Light& light : scene.lights) {
    light.direction.z = -light.direction.z;
    light.position.z = -light.position.z;
  }
}

TEST_F(Fixture, DoubleSidedBackFacesMatchReversedSurface) {
  Material material = testMaterial();
  material.doubleSided = true;
  const GpuMaterial gpu = upload(material);
  FinalPass::Config cfg = FinalPass::configFor(gpu, FinalPass::Output::LinearHdr);
  EXPECT_FALSE(cfg.cullBackFaces);
  cfg.maxAnisotropy = 1.0f;
  const FinalPass pass = makePass(cfg);
  viewFromBehind(scene);
  test::poisonTexture(*gl.device, color.get(), kPoison);
  render(pass, inputs(gpu, color.get()));
  auto pixels = readTexture(*gl.device, color.get(), kWidth, kHeight, rhi::Format::RGBA16F);
  ASSERT_TRUE(pixels.ok()) << pixels.error().describe();

  const RenderMesh back = reversed(scene.mesh);
  const test::RefMaterial refMat = refMaterial(gpu, material);
  test::RefScene refs = refScene(refMat, cfg);
  refs.mesh = &back;
  const std::vector<test::RefPixel> ref = test::referenceFinal(refs);
  expectMatch(compare(*pixels, ref, 0.0f, linear), kTolerance, "double-sided back faces");

  // The lights reach the back faces' specular only through the reversed normal: the comparison above would
  // fail on a shader that kept the front normal.
  refs.specular = false;
  const std::vector<test::RefPixel> diffuseOnly = test::referenceFinal(refs);
  double specularShare = 0.0;
  for (size_t i = 0; i < ref.size(); ++i)
    if (interior(ref, i)) specularShare = std::max(specularShare, ref[i].color.x - diffuseOnly[i].color.x);
  EXPECT_GT(specularShare, 0.02);
}

TEST_F(Fixture, SingleSidedBackFacesAreCulled) {
  const Material material = testMaterial();
  const GpuMaterial gpu = upload(material);
  FinalPass::Config cfg = FinalPass::configFor(gpu, FinalPass::Output::LinearHdr);
  EXPECT_TRUE(cfg.cullBackFaces);
  const FinalPass pass = makePass(cfg);
  viewFromBehind(scene);
  test::poisonTexture(*gl.device, color.get(), kPoison);
  render(pass, inputs(gpu, color.get()));
  auto pixels = readTexture(*gl.device, color.get(), kWidth, kHeight, rhi::Format::RGBA16F);
  ASSERT_TRUE(pixels.ok()) << pixels.error().describe();

  const RenderMesh back = reversed(scene.mesh);
  const test::RefMaterial refMat = refMaterial(gpu, material);
  test::RefScene refs = refScene(refMat, cfg);
  refs.mesh = &back;
  const std::vector<test::RefPixel> ref = test::referenceFinal(refs);
  size_t behind = 0, drawn = 0;
  for (size_t i = 0; i < ref.size(); ++i) {
    behind += interior(ref, i);
    for (int c = 0; c < 4; ++c)
      if (pixels->values[i * 4 + c] != 0.0f) {
        ++drawn;
        break;
      }
  }
  EXPECT_GT(behind, 2000u) << "the dome must cover the view from behind";
  EXPECT_EQ(drawn, 0u) << "back faces of a single-sided material were drawn";
}

}  // namespace
}  // namespace dermis
