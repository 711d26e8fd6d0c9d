// Every texture format: upload and readback round trips, and what shaders see when they sample (BC5 blocks
// built by hand, sRGB decoding).
#include <array>

#include "gl_test_support.h"

namespace dermis::test {
namespace {

using namespace rhi;
using rhi::MessageId;  // not dermis::MessageId, the plugin's ids

// Bytes of one mip level whose values are valid for the format (finite floats, depth in [0, 1]).
std::vector<std::byte> levelData(Format format, uint32_t width, uint32_t height, uint32_t seed) {
  const size_t size = textureLevelBytes(format, width, height);
  std::vector<std::byte> data(size);
  switch (format) {
    case Format::RGBA16F:
    case Format::R16F: {
      std::vector<uint16_t> halves(size / 2);
      for (size_t i = 0; i < halves.size(); ++i)
        halves[i] = floatToHalf(float(i % 97) * 0.37f - 9.0f + float(seed));
      std::memcpy(data.data(), halves.data(), size);
      break;
    }
    case Format::R32F:
    case Format::RGBA32F:
    case Format::D32F: {
      std::vector<float> floats(size / 4);
      for (size_t i = 0; i < floats.size(); ++i)
        floats[i] =
            format == Format::D32F ? float((i * 37 + seed) % 1000) / 999.0f : float(i) * 1.5f - 100.0f;
      std::memcpy(data.data(), floats.data(), size);
      break;
    }
    default:
      for (size_t i = 0; i < size; ++i) data[i] = std::byte((i * 131 + seed * 7 + 3) & 0xFF);
  }
  return data;
}

class GlFormatRoundTrip : public GlBackend, public ::testing::WithParamInterface<Format> {};

TEST_P(GlFormatRoundTrip, UploadThenReadBackEveryMip) {
  const Format format = GetParam();
  const bool depth = formatInfo(format).isDepth;
  const TextureDesc desc{16,
                         8,
                         3,
                         format,
                         (depth ? TextureUsage::DepthTarget : TextureUsage::Sampled) | TextureUsage::CopySrc |
                             TextureUsage::CopyDst,
                         formatName(format)};
  TextureHandle t = texture(desc);
  for (uint32_t mip = 0; mip < desc.mipLevels; ++mip)
    ASSERT_OK(dev().writeTexture(t, mip, levelData(format, mipExtent(16, mip), mipExtent(8, mip), mip)));
  for (uint32_t mip = 0; mip < desc.mipLevels; ++mip) {
    ASSERT_OK_AND_ASSIGN(auto read, readTexture(t, desc, mip));
    EXPECT_EQ(read, levelData(format, mipExtent(16, mip), mipExtent(8, mip), mip))
        << formatName(format) << " mip " << mip;
  }
}

INSTANTIATE_TEST_SUITE_P(AllFormats, GlFormatRoundTrip,
                         ::testing::Values(Format::RGBA8, Format::RGBA8_SRGB, Format::RG8, Format::RGBA16F,
                                           Format::R16F, Format::R32F, Format::RGBA32F, Format::D32F,
                                           Format::BC5),
                         [](const ::testing::TestParamInfo<Format>& param) {
                           return formatName(param.param);
                         });

// ---- what shaders see -------------------------------------------------------------------------------------

constexpr const char* kFetchSource = R"(#version 450
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D source;
layout(std430, binding = 1) buffer Texels { vec4 texels[]; };
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = textureSize(source, 0);
  if (p.x < size.x && p.y < size.y) texels[p.y * size.x + p.x] = texelFetch(source, p, 0);
}
)";

class GlSampledTexels : public GlBackend {
 protected:
  // Every texel of mip 0 as the shader reads it, row 0 first (the first row of the uploaded data).
  std::vector<std::array<float, 4>> fetch(TextureHandle source, uint32_t width, uint32_t height) {
    const uint64_t size = uint64_t(width) * height * 16;
    OwnedShader computeShader(dev(), shader(ShaderStage::Compute, kFetchSource, "fetch.comp"));
    auto pipeline =
        own(dev(),
            dev().createComputePipeline({computeShader.get(),
                                         {{0, BindingType::SampledTexture}, {1, BindingType::StorageBuffer}},
                                         "fetch"}));
    auto sampler = own(dev(), dev().createSampler({Filter::Nearest, Filter::Nearest, Filter::Nearest}));
    EXPECT_TRUE(pipeline.ok() && sampler.ok());
    if (!pipeline.ok() || !sampler.ok()) return {};
    OwnedBuffer out(dev(), buffer(size, BufferUsage::Storage | BufferUsage::Readback, poison(size)));
    run([&](CommandList& list) {
      list.transition(source, ResourceState::ShaderRead);
      list.transition(out.get(), ResourceState::ShaderWrite);
      list.bindPipeline(pipeline.value().get());
      list.bindTexture(0, source, sampler.value().get());
      list.bindStorageBuffer(1, out.get());
      list.dispatch((width + 7) / 8, (height + 7) / 8);
      list.transition(out.get(), ResourceState::CopySrc);
    });
    auto bytes = readBuffer(out.get(), size);
    EXPECT_TRUE(bytes.ok());
    return bytes.ok() ? valuesOf<std::array<float, 4>>(bytes.value()) : std::vector<std::array<float, 4>>{};
  }
};

// One BC4 channel block: two endpoints and a 3-bit index per texel, texel 0 in the lowest bits.
std::array<uint8_t, 8> bc4Block(uint8_t e0, uint8_t e1, const std::array<uint8_t, 16>& indices) {
  std::array<uint8_t, 8> block{e0, e1};
  uint64_t bits = 0;
  for (int i = 0; i < 16; ++i) bits |= uint64_t(indices[size_t(i)] & 7) << (3 * i);
  for (int i = 0; i < 6; ++i) block[size_t(2 + i)] = uint8_t(bits >> (8 * i));
  return block;
}

// The reference decoding of the RGTC specification (unsigned).
float bc4Decode(uint8_t e0, uint8_t e1, uint8_t index) {
  if (index == 0) return e0 / 255.0f;
  if (index == 1) return e1 / 255.0f;
  if (e0 > e1) return (float(8 - index) * e0 + float(index - 1) * e1) / 7.0f / 255.0f;
  if (index == 6) return 0.0f;
  if (index == 7) return 1.0f;
  return (float(6 - index) * e0 + float(index - 1) * e1) / 5.0f / 255.0f;
}

TEST_F(GlSampledTexels, Bc5DecodesHandBuiltBlocks) {
  struct Channel {
    uint8_t e0, e1;
    std::array<uint8_t, 16> indices;
  };
  struct Block {
    Channel red, green;
  };
  std::array<uint8_t, 16> ramp{}, reverse{}, flat{};
  for (uint8_t i = 0; i < 16; ++i) ramp[i] = i % 8, reverse[i] = uint8_t(7 - i % 8), flat[i] = 1;
  // Both interpolation modes (e0 > e1: eight levels; e0 <= e1: six levels plus 0 and 1), endpoints only, and
  // a block of one value.
  const std::array<Block, 4> blocks = {{{{255, 0, ramp}, {0, 255, ramp}},
                                        {{40, 200, reverse}, {200, 40, reverse}},
                                        {{17, 99, flat}, {99, 17, flat}},
                                        {{128, 128, ramp}, {0, 0, flat}}}};
  std::vector<std::byte> data;
  for (const Block& b : blocks)
    for (const Channel& c : {b.red, b.green})
      for (uint8_t byte : bc4Block(c.e0, c.e1, c.indices)) data.push_back(std::byte(byte));

  const TextureDesc desc{8, 8, 1, Format::BC5, TextureUsage::Sampled | TextureUsage::CopySrc, "normals"};
  TextureHandle t = texture(desc);
  ASSERT_OK(dev().writeTexture(t, 0, data));
  ASSERT_OK_AND_ASSIGN(auto raw, readTexture(t, desc));
  EXPECT_EQ(raw, data);  // compressed readback returns the blocks unchanged

  const auto texels = fetch(t, 8, 8);
  ASSERT_EQ(texels.size(), 64u);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const Block& b = blocks[size_t((y / 4) * 2 + x / 4)];
      const size_t i = size_t((y % 4) * 4 + x % 4);
      const auto& texel = texels[size_t(y * 8 + x)];
      // The specification allows interpolation at more than 8-bit precision.
      EXPECT_NEAR(texel[0], bc4Decode(b.red.e0, b.red.e1, b.red.indices[i]), 0.004f) << x << "," << y;
      EXPECT_NEAR(texel[1], bc4Decode(b.green.e0, b.green.e1, b.green.indices[i]), 0.004f) << x << "," << y;
      EXPECT_EQ(texel[2], 0.0f);
      EXPECT_EQ(texel[3], 1.0f);
    }
}

TEST_F(GlSampledTexels, SrgbIsDecodedOnSampling) {
  std::vector<std::byte> data(4 * 4 * 4);
  for (size_t i = 0; i < data.size(); ++i) data[i] = std::byte((i * 17) & 0xFF);
  TextureHandle t = texture({4, 4, 1, Format::RGBA8_SRGB, TextureUsage::Sampled, "albedo"});
  ASSERT_OK(dev().writeTexture(t, 0, data));
  const auto texels = fetch(t, 4, 4);
  ASSERT_EQ(texels.size(), 16u);
  for (size_t p = 0; p < 16; ++p) {
    // 2e-3 is a fraction of one 8-bit step where the check is tightest; llvmpipe's decode is off by ~1.2e-3.
    for (size_t c = 0; c < 3; ++c)
      EXPECT_NEAR(texels[p][c], srgbToLinear(uint8_t(data[p * 4 + c]) / 255.0f), 2e-3f) << p << "." << c;
    EXPECT_NEAR(texels[p][3], uint8_t(data[p * 4 + 3]) / 255.0f, 1e-5f);  // alpha stays linear
  }
}

TEST_F(GlSampledTexels, Rg8IsUnorm) {
  std::vector<std::byte> data(8 * 2 * 2);
  for (size_t i = 0; i < data.size(); ++i) data[i] = std::byte((i * 29 + 5) & 0xFF);
  TextureHandle t = texture({8, 2, 1, Format::RG8, TextureUsage::Sampled, "rg"});
  ASSERT_OK(dev().writeTexture(t, 0, data));
  const auto texels = fetch(t, 8, 2);
  ASSERT_EQ(texels.size(), 16u);
  for (size_t p = 0; p < 16; ++p) {
    EXPECT_NEAR(texels[p][0], uint8_t(data[p * 2]) / 255.0f, 1e-6f);
    EXPECT_NEAR(texels[p][1], uint8_t(data[p * 2 + 1]) / 255.0f, 1e-6f);
    EXPECT_EQ(texels[p][2], 0.0f);
    EXPECT_EQ(texels[p][3], 1.0f);
  }
}

}  // namespace
}  // namespace dermis::test
