// Materials: the upload to the GPU (encodings and mip chains, read back on OpenGL), validation, the converter
// from the glTF importer's description, and the default head's procedural maps.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "checked_gl_device.h"
#include "dermis/default_scene.h"
#include "dermis/import/material_convert.h"
#include "dermis/integrations/egl_context.h"
#include "dermis/readback.h"
#include "final_reference.h"
#include "gpu/gpu_material.h"
#include "passes/final_pass.h"

namespace dermis {
namespace {

// Deterministic noise in [0, 1).
struct Noise {
  uint32_t state = 12345;
  double next() {
    state = state * 1664525u + 1013904223u;
    return double(state >> 8) / double(1u << 24);
  }
};

// Every map filled with noise on a non-square extent; some normals point below the surface (z < 0) to be
// folded.
Material noisyMaterial(uint32_t width, uint32_t height) {
  Noise noise;
  auto byte = [&] { return uint8_t(noise.next() * 256.0); };
  Material m;
  m.name = "noisy";
  m.blurSizeScale = 1.5f;
  m.baseColor = {width, height, {}};
  m.specular = {width, height, {}};
  m.normal.vectors = {width, height, {}};
  m.blurSize = {width, height, {}};
  for (uint32_t i = 0; i < width * height; ++i) {
    m.baseColor.texels.push_back({byte(), byte(), byte(), byte()});
    m.specular.texels.push_back({byte(), byte()});
    m.normal.vectors.texels.push_back(
        glm::vec3(noise.next() * 2 - 1, noise.next() * 2 - 1, noise.next() * 1.5 - 0.5) * 3.0f);
    m.blurSize.texels.push_back(float(noise.next() * 1.5));
  }
  return m;
}

struct Fixture : ::testing::Test {
  void SetUp() override {
    auto created = test::createCheckedGlDevice();
    ASSERT_TRUE(created.ok()) << created.error().describe();
    gl = std::move(created.value());
  }

  // Mip `level` of an uncompressed texture, tightly packed bytes (readTexture reads level 0 only).
  std::vector<uint8_t> readLevel(rhi::TextureHandle texture, uint32_t level, uint64_t bytes) {
    auto buffer = rhi::own(
        *gl.device,
        gl.device->createBuffer({bytes, rhi::BufferUsage::Readback | rhi::BufferUsage::CopyDst, "level"}));
    EXPECT_TRUE(buffer.ok());
    auto list = gl.device->createCommandList();
    EXPECT_TRUE(list.ok());
    if (!buffer.ok() || !list.ok()) return {};
    list.value()->transition(texture, rhi::ResourceState::CopySrc);
    list.value()->transition(buffer->get(), rhi::ResourceState::CopyDst);
    list.value()->copyTextureToBuffer(texture, level, buffer->get(), 0);
    std::vector<uint8_t> out(bytes);
    EXPECT_TRUE(gl.device->submit(*list.value()).ok());
    EXPECT_TRUE(gl.device->waitIdle().ok());
    EXPECT_TRUE(gl.device->readBuffer(buffer->get(), 0, std::as_writable_bytes(std::span(out))).ok());
    return out;
  }

  egl::HeadlessGl gl;
};

glm::dvec3 foldedUnit(glm::dvec3 v) {
  v.z = std::abs(v.z);
  return glm::normalize(v);
}

// Level 0 of every map: colour and specular bytes unchanged, normals folded to z >= 0, renormalised and
// encoded, the blur-size map times its scale.
TEST_F(Fixture, UploadEncodesEveryMap) {
  constexpr uint32_t kW = 12, kH = 10;
  const Material material = noisyMaterial(kW, kH);
  auto uploaded = GpuMaterial::upload(*gl.device, material);
  ASSERT_TRUE(uploaded.ok()) << uploaded.error().describe();
  const GpuMaterial& gpu = uploaded.value();
  EXPECT_TRUE(gpu.hasNormalMap);
  EXPECT_TRUE(gpu.hasSpecularMap);
  EXPECT_FALSE(gpu.blurSizeIsOne);

  auto base = readTexture(*gl.device, gpu.baseColor.get(), kW, kH, GpuMaterial::kBaseColorFormat);
  auto specular = readTexture(*gl.device, gpu.specular.get(), kW, kH, GpuMaterial::kSpecularFormat);
  auto normal = readTexture(*gl.device, gpu.normal.get(), kW, kH, rhi::Format::RG8);
  auto blur = readTexture(*gl.device, gpu.blurSize.get(), kW, kH, GpuMaterial::kBlurSizeFormat);
  ASSERT_TRUE(base.ok() && specular.ok() && normal.ok() && blur.ok());
  size_t wrongBytes = 0, wrongNormals = 0;
  double maxBlurError = 0.0;
  for (size_t i = 0; i < size_t(kW) * kH; ++i) {
    for (int c = 0; c < 4; ++c)
      wrongBytes += std::lround(base->values[i * 4 + c] * 255.0f) != material.baseColor.texels[i][c];
    for (int c = 0; c < 2; ++c)
      wrongBytes += std::lround(specular->values[i * 2 + c] * 255.0f) != material.specular.texels[i][c];
    const glm::dvec3 unit = foldedUnit(glm::dvec3(material.normal.vectors.texels[i]));
    for (int c = 0; c < 2; ++c)  // float rounding may flip a tie: half a step plus a hair
      wrongNormals +=
          std::abs(normal->values[i * 2 + c] * 255.0 - (unit[c] * 0.5 + 0.5) * 255.0) > 0.5 + 1e-4;
    maxBlurError = std::max(maxBlurError, std::abs(blur->values[i] - 1.5 * material.blurSize.texels[i]));
  }
  EXPECT_EQ(wrongBytes, 0u);
  EXPECT_EQ(wrongNormals, 0u);
  EXPECT_LE(maxBlurError, 1e-3);  // half float: 11 significant bits on values below 2.25
}

// Level 1 of each mipmapped map is the 2x2 box of level 0: colour averaged in linear light, specular bytes
// rounded, normals averaged and renormalised; the chain runs down to 1x1.
TEST_F(Fixture, UploadBuildsMipChains) {
  constexpr uint32_t kW = 12, kH = 10, kW1 = 6, kH1 = 5;
  const Material material = noisyMaterial(kW, kH);
  auto uploaded = GpuMaterial::upload(*gl.device, material);
  ASSERT_TRUE(uploaded.ok()) << uploaded.error().describe();
  const std::vector<uint8_t> base = readLevel(uploaded->baseColor.get(), 1, kW1 * kH1 * 4);
  const std::vector<uint8_t> specular = readLevel(uploaded->specular.get(), 1, kW1 * kH1 * 2);
  const std::vector<uint8_t> normal = readLevel(uploaded->normal.get(), 1, kW1 * kH1 * 2);
  ASSERT_FALSE(base.empty() || specular.empty() || normal.empty());
  size_t wrong = 0;
  for (uint32_t y = 0; y < kH1; ++y)
    for (uint32_t x = 0; x < kW1; ++x) {
      size_t box[4];
      for (uint32_t k = 0; k < 4; ++k) box[k] = size_t(2 * y + k / 2) * kW + 2 * x + k % 2;
      const size_t dst = size_t(y) * kW1 + x;
      for (int c = 0; c < 4; ++c) {
        double linear = 0.0, bytes = 0.0;
        for (size_t src : box) {
          linear += test::srgbToLinear(material.baseColor.texels[src][c] / 255.0);
          bytes += material.baseColor.texels[src][c];
        }
        const double expected = c < 3 ? test::linearToSrgb(linear / 4.0) * 255.0 : bytes / 4.0;
        wrong += std::abs(base[dst * 4 + size_t(c)] - expected) > 0.5 + 1e-6;
      }
      glm::dvec3 normalSum(0.0);
      for (size_t src : box) normalSum += foldedUnit(glm::dvec3(material.normal.vectors.texels[src]));
      for (int c = 0; c < 2; ++c) {
        double bytes = 0.0;
        for (size_t src : box) bytes += material.specular.texels[src][c];
        wrong += std::abs(specular[dst * 2 + size_t(c)] - bytes / 4.0) > 0.5 + 1e-6;
        const double unit = glm::normalize(normalSum)[c];
        wrong += std::abs(normal[dst * 2 + size_t(c)] - (unit * 0.5 + 0.5) * 255.0) > 0.5 + 1e-4;
      }
    }
  EXPECT_EQ(wrong, 0u);
  // bit_width(12) = 4 levels: 12x10, 6x5, 3x2, 1x1.
  EXPECT_EQ(readLevel(uploaded->baseColor.get(), 3, 4).size(), 4u);
}

TEST_F(Fixture, AbsentMapsLeaveTheScalars) {
  Material material;
  material.baseColorFactor = {0.5f, 0.4f, 0.3f, 1.0f};
  material.blurSizeScale = 2.0f;
  auto uploaded = GpuMaterial::upload(*gl.device, material);
  ASSERT_TRUE(uploaded.ok()) << uploaded.error().describe();
  EXPECT_FALSE(uploaded->hasNormalMap);
  EXPECT_FALSE(uploaded->hasSpecularMap);
  EXPECT_FALSE(uploaded->blurSizeIsOne);  // the scale is 2
  auto base = readTexture(*gl.device, uploaded->baseColor.get(), 1, 1, GpuMaterial::kBaseColorFormat);
  auto specular = readTexture(*gl.device, uploaded->specular.get(), 1, 1, GpuMaterial::kSpecularFormat);
  auto normal = readTexture(*gl.device, uploaded->normal.get(), 1, 1, rhi::Format::RGBA16F);
  auto blur = readTexture(*gl.device, uploaded->blurSize.get(), 1, 1, GpuMaterial::kBlurSizeFormat);
  ASSERT_TRUE(base.ok() && specular.ok() && normal.ok() && blur.ok());
  EXPECT_EQ(base->values, std::vector<float>(4, 1.0f));
  EXPECT_EQ(specular->values, std::vector<float>(2, 1.0f));
  EXPECT_EQ(normal->values[0], 0.5f);  // decodes to exactly (0, 0, 1)
  EXPECT_EQ(normal->values[1], 0.5f);
  EXPECT_EQ(blur->values[0], 2.0f);
  const FinalPass::Config config = FinalPass::configFor(uploaded.value(), FinalPass::Output::LinearHdr);
  EXPECT_TRUE(config.specular);
  EXPECT_FALSE(config.normalMap);
}

TEST_F(Fixture, InvalidMaterialsAreErrors) {
  auto expectInvalid = [&](const Material& material, const char* needle) {
    auto uploaded = GpuMaterial::upload(*gl.device, material);
    ASSERT_FALSE(uploaded.ok()) << needle;
    EXPECT_EQ(uploaded.error().id, uint32_t(MessageId::MaterialInvalid)) << uploaded.error().describe();
    EXPECT_NE(uploaded.error().message.find(needle), std::string::npos) << uploaded.error().describe();
  };
  Material m;
  m.baseColor = {4, 4, std::vector<glm::u8vec4>(15)};
  expectInvalid(m, "base colour map has 15 texels for 4x4");
  m = {};
  m.specular = {0, 4, {}};
  expectInvalid(m, "specular map is 0x4");
  m = {};
  m.normal.vectors = {4, 4, std::vector<glm::vec3>(16, glm::vec3(0, 0, 1))};
  m.normal.bc5 = {4, 4, {std::vector<std::byte>(16)}};
  expectInvalid(m, "both as vectors and as BC5");
  m = {};
  m.normal.bc5 = {6, 4, {std::vector<std::byte>(32)}};
  expectInvalid(m, "multiples of 4");
  m = {};
  m.normal.bc5 = {8, 8, {std::vector<std::byte>(64), std::vector<std::byte>(64)}};
  expectInvalid(m, "level 1 has 64 bytes, expected 16");
  m = {};
  m.normal.bc5 = {4, 4, std::vector<std::vector<std::byte>>(4, std::vector<std::byte>(16))};
  expectInvalid(m, "has 4 levels");
  m = {};
  m.normal.vectors = {1, 1, {glm::vec3(std::nanf(""), 0, 1)}};
  expectInvalid(m, "non-finite");
  m = {};
  m.blurSize = {1, 1, {-1.0f}};
  expectInvalid(m, "blur-size map");
  m = {};
  m.specularExponent = -2.0f;
  expectInvalid(m, "specularExponent");
}

image::Image imageOf(uint32_t channels, std::vector<float> pixels) {
  return {uint32_t(pixels.size() / channels), 1, channels, false, std::move(pixels)};
}

TEST(MaterialConvert, ConvertsEveryMapAndScalar) {
  import::MaterialDesc desc;
  desc.name = "skin";
  desc.baseColorFactor = {0.9f, 0.8f, 0.7f, 1.0f};
  desc.specularIntensity = 0.3f;
  desc.specularExponent = 25.0f;
  desc.normalScale = 0.5f;
  desc.blurSizeScale = 2.0f;
  desc.baseColor = {"base.png", imageOf(2, {0.5f, 0.25f, 1.0f, 0.0f})};  // grey + alpha
  desc.specular = {"spec.png", imageOf(1, {0.2f, 1.0f})};
  desc.normal = {"normal.png", imageOf(3, {0.5f, 1.0f, 0.5f, 0.75f, 0.5f, 1.0f})};
  desc.blurSize = {"blur.png", imageOf(1, {0.25f, 3.0f})};
  auto converted = import::toCoreMaterial(desc);
  ASSERT_TRUE(converted.ok()) << converted.error().describe();
  const Material& m = converted.value();
  EXPECT_EQ(m.name, "skin");
  EXPECT_EQ(m.baseColorFactor, desc.baseColorFactor);
  EXPECT_EQ(m.specularIntensity, 0.3f);
  EXPECT_EQ(m.specularExponent, 25.0f);
  EXPECT_EQ(m.normal.scale, 0.5f);
  EXPECT_EQ(m.normal.green, NormalGreen::MinusV);
  EXPECT_EQ(m.blurSizeScale, 2.0f);
  ASSERT_EQ(m.baseColor.width, 2u);
  EXPECT_EQ(m.baseColor.texels[0], glm::u8vec4(128, 128, 128, 64));
  EXPECT_EQ(m.baseColor.texels[1], glm::u8vec4(255, 255, 255, 0));
  EXPECT_EQ(m.specular.texels[0], glm::u8vec2(51, 255));
  EXPECT_EQ(m.normal.vectors.texels[0], glm::vec3(0.0f, 1.0f, 0.0f));
  EXPECT_EQ(m.normal.vectors.texels[1], glm::vec3(0.5f, 0.0f, 1.0f));
  EXPECT_EQ(m.blurSize.texels, (std::vector<float>{0.25f, 3.0f}));

  desc.normal.image = imageOf(2, {0.5f, 0.5f});  // x and y only: z rebuilt
  converted = import::toCoreMaterial(desc);
  ASSERT_TRUE(converted.ok()) << converted.error().describe();
  EXPECT_EQ(converted->normal.vectors.texels[0], glm::vec3(0.0f, 0.0f, 1.0f));
}

TEST(MaterialConvert, DoubleSidedCarriesOver) {
  import::MaterialDesc desc;
  auto converted = import::toCoreMaterial(desc);
  ASSERT_TRUE(converted.ok()) << converted.error().describe();
  EXPECT_FALSE(converted->doubleSided);
  desc.doubleSided = true;
  converted = import::toCoreMaterial(desc);
  ASSERT_TRUE(converted.ok()) << converted.error().describe();
  EXPECT_TRUE(converted->doubleSided);
}

TEST(MaterialConvert, NormalMapsBecomeBc5WithAFullMipChain) {
  // An 8x4 map tilted along +x by a known angle: every level must decode back to that normal.
  const glm::vec3 tilted = glm::normalize(glm::vec3(0.3f, -0.2f, 1.0f));
  image::Image normals{8, 4, 3, false, {}};
  for (int i = 0; i < 32; ++i)
    for (int c = 0; c < 3; ++c) normals.pixels.push_back(tilted[c] * 0.5f + 0.5f);
  import::MaterialDesc desc;
  desc.normal = {"normal.png", normals};
  auto converted = import::toCoreMaterial(desc);
  ASSERT_TRUE(converted.ok()) << converted.error().describe();
  const Bc5Levels& bc5 = converted->normal.bc5;
  EXPECT_FALSE(converted->normal.vectors.present());
  ASSERT_EQ(bc5.levels.size(), 4u);  // 8x4, 4x2, 2x1, 1x1
  EXPECT_EQ(bc5.width, 8u);
  EXPECT_EQ(bc5.height, 4u);
  for (size_t level = 0; level < bc5.levels.size(); ++level) {
    const uint32_t w = std::max(1u, 8u >> level), h = std::max(1u, 4u >> level);
    auto decoded = image::decompressBC5(bc5.levels[level], w, h);
    ASSERT_TRUE(decoded.ok()) << decoded.error().describe();
    const glm::vec3 n = image::reconstructNormal(decoded->at(0, 0, 0), decoded->at(0, 0, 1));
    EXPECT_GT(glm::dot(n, tilted), std::cos(glm::radians(1.0f))) << "level " << level;
  }

  import::ConvertOptions uncompressed;
  uncompressed.compressNormalMap = false;
  converted = import::toCoreMaterial(desc, uncompressed);
  ASSERT_TRUE(converted.ok());
  EXPECT_TRUE(converted->normal.vectors.present());
  EXPECT_FALSE(converted->normal.bc5.present());
}

TEST(MaterialConvert, UnloadedOrMalformedMapsAreErrors) {
  import::MaterialDesc desc;
  desc.name = "skin";
  desc.normal.source = "normal.png";  // ImportOptions::loadTextures off
  auto converted = import::toCoreMaterial(desc);
  ASSERT_FALSE(converted.ok());
  EXPECT_EQ(converted.error().id, uint32_t(MessageId::MaterialInvalid));
  EXPECT_NE(converted.error().message.find("normal map: 'normal.png' was not loaded"), std::string::npos);

  desc.normal = {"normal.png", imageOf(1, {0.5f})};
  converted = import::toCoreMaterial(desc);
  ASSERT_FALSE(converted.ok());
  EXPECT_NE(converted.error().message.find("has 1 channels, needs 2 to 4"), std::string::npos);

  desc.normal = {};
  desc.baseColor = {"base.png", imageOf(3, {0.5f, 0.5f, 0.5f})};
  desc.baseColor.image.width = 2;  // pixels for one
  converted = import::toCoreMaterial(desc);
  ASSERT_FALSE(converted.ok());
  EXPECT_NE(converted.error().message.find("does not match its extents"), std::string::npos);
}

// The default head's maps at the cage's feature positions (default_scene.cpp): angle phi around the head (0
// at the front) and ring r from the crown map to u = 0.03 + 0.94 (phi + pi) / 2pi, v = 0.97 - 0.94 (r + 1)
// / 12.
TEST(ProceduralMaterial, DefaultHeadPlacesItsFeatures) {
  constexpr uint32_t kSize = 256;
  const Material m = makeDefaultHeadMaterial(kSize);
  ASSERT_EQ(m.baseColor.width, kSize);
  ASSERT_EQ(m.normal.vectors.texels.size(), size_t(kSize) * kSize);
  EXPECT_EQ(makeDefaultHeadMaterial(4).baseColor.width, 16u);  // clamped
  auto at = [&](double phi, double ring) {
    const double u = 0.03 + 0.94 * (phi + std::numbers::pi) / (2 * std::numbers::pi);
    const double v = 0.97 - 0.94 * (ring + 1.0) / 12.0;
    return size_t(std::floor(v * kSize)) * kSize + size_t(std::floor(u * kSize));
  };
  const size_t lips = at(0.0, 6.15), cheek = at(0.75, 5.3), nose = at(0.0, 5.0), forehead = at(0.0, 2.5);
  const size_t ear = at(0.5 * std::numbers::pi, 4.8), neck = at(0.0, 9.0);
  auto redness = [&](size_t i) { return double(m.baseColor.texels[i].x) / m.baseColor.texels[i].y; };
  EXPECT_GT(redness(lips), redness(cheek) + 0.3);
  EXPECT_GT(redness(cheek), redness(neck));
  EXPECT_GT(m.specular.texels[nose].x, m.specular.texels[cheek].x);
  EXPECT_GT(m.specular.texels[forehead].x, m.specular.texels[cheek].x);
  EXPECT_GT(m.specular.texels[lips].y, m.specular.texels[cheek].y);  // glossier
  EXPECT_GT(m.blurSize.texels[ear], 1.7f);
  EXPECT_GT(m.blurSize.texels[nose], 1.3f);
  EXPECT_NEAR(m.blurSize.texels[forehead], 1.0f, 0.05f);
  size_t bumpy = 0;
  for (const glm::vec3& n : m.normal.vectors.texels) {
    ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f);
    bumpy += n.z < 0.999f;  // tilted by more than 2.5 degrees
  }
  EXPECT_GT(bumpy, m.normal.vectors.texels.size() / 4);
}

}  // namespace
}  // namespace dermis
