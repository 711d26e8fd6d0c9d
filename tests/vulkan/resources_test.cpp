// Buffers and textures: uploads, copies and readbacks byte for byte, every format (BC5 included) and mip
// level, and the creation errors shared with the other backends.
#include <numeric>

#include "vulkan_test_support.h"

namespace dermis::vulkan_test {
namespace {

using namespace rhi;

std::vector<std::byte> pattern(size_t bytes, uint32_t seed) {
  std::vector<std::byte> data(bytes);
  uint32_t state = seed * 2654435761u + 1;
  for (std::byte& b : data) {
    state = state * 1664525u + 1013904223u;
    b = std::byte(state >> 24);
  }
  return data;
}

// Values every format stores exactly: halves and floats from small integers, depth in [0, 1].
std::vector<std::byte> exactTexels(Format format, uint32_t width, uint32_t height, uint32_t seed) {
  const uint64_t bytes = textureLevelBytes(format, width, height);
  if (format == Format::RGBA16F || format == Format::R16F) {
    std::vector<uint16_t> halves(bytes / 2);
    for (size_t i = 0; i < halves.size(); ++i)
      halves[i] = uint16_t(0x3C00u + ((i * 7 + seed) % 512u));  // 1..2
    return std::vector<std::byte>(bytesOf(halves).begin(), bytesOf(halves).end());
  }
  if (format == Format::R32F || format == Format::RGBA32F || format == Format::D32F) {
    std::vector<float> floats(bytes / 4);
    for (size_t i = 0; i < floats.size(); ++i) floats[i] = float((i * 13 + seed) % 1000u) / 1024.0f;
    return std::vector<std::byte>(bytesOf(floats).begin(), bytesOf(floats).end());
  }
  return pattern(bytes, seed);  // unorm, sRGB and BC5 blocks round-trip any bytes
}

class FormatRoundTrip : public VulkanBackend, public ::testing::WithParamInterface<Format> {};

TEST_P(FormatRoundTrip, EveryMipLevelReadsBackWhatWasWritten) {
  const Format format = GetParam();
  const TextureDesc desc{64, 32, 4, format, TextureUsage::Sampled | TextureUsage::CopySrc, "round trip"};
  const TextureHandle tex = texture(desc);
  ASSERT_FALSE(tex.isNull());
  std::vector<std::vector<std::byte>> levels;
  for (uint32_t level = 0; level < desc.mipLevels; ++level) {
    const uint32_t w = mipExtent(desc.width, level), h = mipExtent(desc.height, level);
    // BC5 levels below a block are uploaded as one whole block.
    levels.push_back(exactTexels(format, w, h, level + 1));
    ASSERT_OK(dev().writeTexture(tex, level, levels.back()));
  }
  for (uint32_t level = 0; level < desc.mipLevels; ++level) {
    ASSERT_OK_AND_ASSIGN(std::vector<std::byte> read, readTexture(tex, desc, level));
    EXPECT_TRUE(read == levels[level]) << formatName(format) << " level " << level;
  }
  dev().destroy(tex);
}

INSTANTIATE_TEST_SUITE_P(AllFormats, FormatRoundTrip,
                         ::testing::Values(Format::RGBA8, Format::RGBA8_SRGB, Format::RG8, Format::RGBA16F,
                                           Format::R16F, Format::R32F, Format::RGBA32F, Format::D32F,
                                           Format::BC5),
                         [](const auto& param) { return std::string(formatName(param.param)); });

TEST_F(VulkanBackend, BuffersUploadCopyUpdateAndReadBack) {
  const std::vector<std::byte> initial = pattern(1000, 1);
  const BufferHandle source = buffer(1000, BufferUsage::CopySrc | BufferUsage::Storage, initial);
  const BufferHandle target = buffer(1000, BufferUsage::CopyDst | BufferUsage::Readback, poison(1000));
  const std::vector<std::byte> patch = pattern(37, 2);  // unaligned size and offset
  ASSERT_OK(dev().writeBuffer(source, 101, patch));
  std::vector<std::byte> expected = initial;
  std::copy(patch.begin(), patch.end(), expected.begin() + 101);
  const std::vector<std::byte> update = pattern(13, 3);
  run([&](CommandList& list) {
    list.transition(source, ResourceState::CopySrc);
    list.transition(target, ResourceState::CopyDst);
    list.copyBuffer(source, 0, target, 0, 1000);
    list.updateBuffer(target, 3, update);  // after the copy, in command order
    list.transition(target, ResourceState::CopySrc);
  });
  std::copy(update.begin(), update.end(), expected.begin() + 3);
  ASSERT_OK_AND_ASSIGN(std::vector<std::byte> read, readBuffer(target, 1000));
  EXPECT_TRUE(read == expected);
  dev().destroy(source);
  dev().destroy(target);
}

TEST_F(VulkanBackend, CopyTextureCopiesEveryLevel) {
  const TextureDesc desc{
      32,    32, 3, Format::RGBA8, TextureUsage::Sampled | TextureUsage::CopySrc | TextureUsage::CopyDst,
      "copy"};
  const TextureHandle src = texture(desc), dst = texture(desc);
  std::vector<std::vector<std::byte>> levels;
  for (uint32_t level = 0; level < 3; ++level) {
    levels.push_back(
        pattern(textureLevelBytes(Format::RGBA8, mipExtent(32, level), mipExtent(32, level)), level + 9));
    ASSERT_OK(dev().writeTexture(src, level, levels.back()));
  }
  run([&](CommandList& list) {
    list.transition(src, ResourceState::CopySrc);
    list.transition(dst, ResourceState::CopyDst);
    list.copyTexture(src, dst);
  });
  for (uint32_t level = 0; level < 3; ++level) {
    ASSERT_OK_AND_ASSIGN(std::vector<std::byte> read, readTexture(dst, desc, level));
    EXPECT_TRUE(read == levels[level]) << "level " << level;
  }
  dev().destroy(src);
  dev().destroy(dst);
}

TEST_F(VulkanBackend, CreationErrorsUseTheSharedIds) {
  EXPECT_TRUE(
      failsWith(dev().createBuffer({0, BufferUsage::Vertex, "empty"}), MessageId::BufferZeroSize, {"empty"}));
  EXPECT_TRUE(failsWith(dev().createBuffer({16, BufferUsage::None, "unused"}), MessageId::BufferNoUsage));
  EXPECT_TRUE(failsWith(dev().createTexture({0, 4, 1, Format::RGBA8, TextureUsage::Sampled, "flat"}),
                        MessageId::TextureZeroSize, {"flat"}));
  EXPECT_TRUE(failsWith(dev().createTexture({8, 8, 5, Format::RGBA8, TextureUsage::Sampled, "deep"}),
                        MessageId::TextureBadMip));
  EXPECT_TRUE(failsWith(dev().createTexture({8, 8, 1, Format::BC5, TextureUsage::RenderTarget, "bc5 rt"}),
                        MessageId::TextureFormatUsage));
  EXPECT_TRUE(failsWith(dev().createTexture({6, 8, 1, Format::BC5, TextureUsage::Sampled, "bc5 odd"}),
                        MessageId::TextureBlockAlignment));
  EXPECT_TRUE(failsWith(dev().createTexture({1u << 20, 8, 1, Format::RGBA8, TextureUsage::Sampled, "huge"}),
                        MessageId::TextureTooLarge));
  const BufferHandle plain = buffer(16, BufferUsage::Storage);
  std::vector<std::byte> out(16);
  EXPECT_TRUE(failsWith(dev().readBuffer(plain, 0, out), MessageId::BufferNotReadable));
  EXPECT_TRUE(failsWith(dev().writeBuffer(plain, 8, pattern(9, 1)), MessageId::BufferOutOfRange));
  const TextureHandle tex = texture({8, 8, 1, Format::RGBA8, TextureUsage::Sampled, "small"});
  EXPECT_TRUE(failsWith(dev().writeTexture(tex, 0, pattern(10, 1)), MessageId::TextureUploadSize));
  dev().destroy(tex);
  dev().destroy(plain);
  dev().destroy(plain);  // stale: logged, not fatal
}

}  // namespace
}  // namespace dermis::vulkan_test
