// Creation and destruction of every resource kind, handle staleness, and the creation-time errors.
#include "gl_test_support.h"

namespace dermis::test {
namespace {

using namespace rhi;
using rhi::MessageId;  // not dermis::MessageId, the plugin's ids

constexpr const char* kComputeSource = R"(#version 450
layout(local_size_x = 1) in;
layout(std430, binding = 0) buffer Out { uint value; };
void main() { value = 7u; }
)";

TEST_F(GlBackend, CreatesAndDestroysEveryResourceKind) {
  ASSERT_OK_AND_ASSIGN(BufferHandle buffer, dev().createBuffer({256, BufferUsage::Vertex, "vertices"}));
  ASSERT_OK_AND_ASSIGN(TextureHandle texture,
                       dev().createTexture({64, 32, 7, Format::RGBA16F, TextureUsage::Sampled, "mips"}));
  ASSERT_OK_AND_ASSIGN(SamplerHandle sampler, dev().createSampler({}));
  SamplerDesc shadow;
  shadow.compareEnable = true;
  shadow.addressU = shadow.addressV = AddressMode::ClampToBorder;
  shadow.maxAnisotropy = 8.0f;
  ASSERT_OK_AND_ASSIGN(SamplerHandle shadowSampler, dev().createSampler(shadow));
  ASSERT_OK_AND_ASSIGN(ShaderHandle compute,
                       dev().createShader({ShaderStage::Compute, "one.comp", kComputeSource}));
  ASSERT_OK_AND_ASSIGN(PipelineHandle pipeline,
                       dev().createComputePipeline({compute, {{0, BindingType::StorageBuffer}}, "one"}));
  PipelineHandle rects = rectPipeline({Format::RGBA8});
  ASSERT_OK_AND_ASSIGN(QueryPoolHandle pool, dev().createTimestampPool(4));

  dev().destroy(buffer);
  dev().destroy(texture);
  dev().destroy(sampler);
  dev().destroy(shadowSampler);
  dev().destroy(compute);
  dev().destroy(pipeline);
  dev().destroy(rects);
  dev().destroy(pool);
  EXPECT_EQ(countLogged(MessageId::HandleStale), 0u);

  // Null handles are ignored; stale ones are reported and change nothing.
  dev().destroy(BufferHandle{});
  EXPECT_EQ(countLogged(MessageId::HandleStale), 0u);
  dev().destroy(buffer);
  dev().destroy(texture);
  dev().destroy(sampler);
  dev().destroy(compute);
  dev().destroy(pipeline);
  dev().destroy(pool);
  EXPECT_EQ(countLogged(MessageId::HandleStale), 6u);
}

TEST_F(GlBackend, StaleHandlesNeverReachNewObjects) {
  ASSERT_OK_AND_ASSIGN(BufferHandle first,
                       dev().createBuffer({16, BufferUsage::Storage | BufferUsage::Readback}));
  dev().destroy(first);
  ASSERT_OK_AND_ASSIGN(BufferHandle second,
                       dev().createBuffer({16, BufferUsage::Storage | BufferUsage::Readback}));
  EXPECT_EQ(first.index, second.index);  // the slot is reused...
  EXPECT_NE(first, second);              // ...under a new generation
  std::vector<std::byte> out(16);
  EXPECT_TRUE(failsWith(dev().readBuffer(first, 0, out), MessageId::HandleStale));
  EXPECT_TRUE(failsWith(dev().writeBuffer(first, 0, out), MessageId::HandleStale));
  EXPECT_TRUE(failsWith(dev().writeBuffer(BufferHandle{}, 0, out), MessageId::HandleNull));
  EXPECT_TRUE(dev().readBuffer(second, 0, out).ok());
  dev().destroy(BufferHandle{first.index, first.generation + 7});  // never issued
  EXPECT_EQ(countLogged(MessageId::HandleStale), 1u);
}

TEST_F(GlBackend, TextureCreationErrorsNameTheProblem) {
  auto make = [&](uint32_t w, uint32_t h, uint32_t mips, Format format, TextureUsage usage) {
    return dev().createTexture({w, h, mips, format, usage, "light"});
  };
  EXPECT_TRUE(failsWith(make(0, 16, 1, Format::RGBA8, TextureUsage::Sampled), MessageId::TextureZeroSize,
                        {"'light'", "width and height must be > 0"}));
  const uint32_t tooLarge = dev().info().maxTextureSize + 1;
  EXPECT_TRUE(failsWith(make(tooLarge, 4, 1, Format::RGBA8, TextureUsage::Sampled),
                        MessageId::TextureTooLarge, {"GL_MAX_TEXTURE_SIZE"}));
  EXPECT_TRUE(failsWith(make(16, 16, 1, Format::BC5, TextureUsage::RenderTarget),
                        MessageId::TextureFormatUsage, {"BC5", "render target"}));
  EXPECT_TRUE(failsWith(make(16, 16, 1, Format::BC5, TextureUsage::Storage), MessageId::TextureFormatUsage,
                        {"BC5", "storage"}));
  EXPECT_TRUE(failsWith(make(16, 16, 1, Format::RGBA8_SRGB, TextureUsage::Storage),
                        MessageId::TextureFormatUsage, {"RGBA8_SRGB", "storage"}));
  EXPECT_TRUE(failsWith(make(16, 16, 1, Format::D32F, TextureUsage::Storage), MessageId::TextureFormatUsage,
                        {"D32F", "storage"}));
  EXPECT_TRUE(failsWith(make(16, 16, 1, Format::D32F, TextureUsage::RenderTarget),
                        MessageId::TextureFormatUsage, {"colour render target"}));
  EXPECT_TRUE(failsWith(make(16, 16, 1, Format::RGBA8, TextureUsage::DepthTarget),
                        MessageId::TextureFormatUsage, {"depth target"}));
  EXPECT_TRUE(failsWith(make(16, 16, 1, Format::Undefined, TextureUsage::Sampled),
                        MessageId::TextureUnsupportedFormat, {"Undefined"}));
  EXPECT_TRUE(failsWith(make(16, 16, 6, Format::RGBA8, TextureUsage::Sampled), MessageId::TextureBadMip,
                        {"6 mip levels", "1 to 5"}));
  EXPECT_TRUE(failsWith(make(16, 16, 0, Format::RGBA8, TextureUsage::Sampled), MessageId::TextureBadMip));
  EXPECT_TRUE(failsWith(make(16, 16, 1, Format::RGBA8, TextureUsage::None), MessageId::TextureNoUsage));
  EXPECT_TRUE(failsWith(make(6, 8, 1, Format::BC5, TextureUsage::Sampled), MessageId::TextureBlockAlignment,
                        {"4x4 blocks", "6x8"}));
}

TEST_F(GlBackend, TextureUploadErrors) {
  ASSERT_OK_AND_ASSIGN(TextureHandle t,
                       dev().createTexture({8, 4, 2, Format::RGBA8, TextureUsage::Sampled, "t"}));
  EXPECT_TRUE(failsWith(dev().writeTexture(t, 0, poison(8 * 4 * 4 - 1)), MessageId::TextureUploadSize,
                        {"takes 128 bytes, got 127"}));
  EXPECT_TRUE(failsWith(dev().writeTexture(t, 2, poison(4)), MessageId::TextureBadMip, {"mip level 2 of 2"}));
  EXPECT_TRUE(dev().writeTexture(t, 1, poison(4 * 2 * 4)).ok());
  ASSERT_OK_AND_ASSIGN(TextureHandle bc5,
                       dev().createTexture({8, 8, 4, Format::BC5, TextureUsage::Sampled, "n"}));
  // Mips below the block size still take one whole 16-byte block.
  EXPECT_TRUE(dev().writeTexture(bc5, 3, poison(16)).ok());
  EXPECT_TRUE(
      failsWith(dev().writeTexture(bc5, 0, poison(16)), MessageId::TextureUploadSize, {"takes 64 bytes"}));
}

TEST_F(GlBackend, BufferErrorsNameTheProblem) {
  EXPECT_TRUE(failsWith(dev().createBuffer({0, BufferUsage::Vertex, "mesh"}), MessageId::BufferZeroSize,
                        {"'mesh'", "size is 0"}));
  EXPECT_TRUE(failsWith(dev().createBuffer({16, BufferUsage::None, "mesh"}), MessageId::BufferNoUsage));
  EXPECT_TRUE(failsWith(dev().createBuffer({16, BufferUsage::Vertex, "mesh"}, poison(8)),
                        MessageId::BufferInitialDataSize, {"8 bytes"}));
  ASSERT_OK_AND_ASSIGN(BufferHandle b, dev().createBuffer({16, BufferUsage::Uniform, "ubo"}));
  EXPECT_TRUE(
      failsWith(dev().writeBuffer(b, 12, poison(8)), MessageId::BufferOutOfRange, {"[12, 20)", "16 bytes"}));
  EXPECT_TRUE(failsWith(dev().writeBuffer(b, UINT64_MAX, poison(8)), MessageId::BufferOutOfRange));
  std::vector<std::byte> out(4);
  EXPECT_TRUE(failsWith(dev().readBuffer(b, 0, out), MessageId::BufferNotReadable, {"Readback"}));
  ASSERT_OK_AND_ASSIGN(BufferHandle r, dev().createBuffer({16, BufferUsage::Readback}));
  EXPECT_TRUE(failsWith(dev().readBuffer(r, 14, out), MessageId::BufferOutOfRange));
}

TEST_F(GlBackend, BufferWriteReadRoundTrip) {
  std::vector<uint32_t> data(64);
  for (uint32_t i = 0; i < data.size(); ++i) data[i] = i * 2654435761u;
  BufferHandle b = buffer(256, BufferUsage::Storage | BufferUsage::Readback, poison(256));
  ASSERT_OK(dev().writeBuffer(b, 16, bytesOf(std::vector<uint32_t>(data.begin(), data.begin() + 8))));
  ASSERT_OK_AND_ASSIGN(auto bytes, readBuffer(b, 256));
  const auto words = valuesOf<uint32_t>(bytes);
  for (uint32_t i = 0; i < 64; ++i) EXPECT_EQ(words[i], i >= 4 && i < 12 ? data[i - 4] : 0xDEADBEEFu) << i;
}

TEST_F(GlBackend, SamplerErrors) {
  SamplerDesc desc;
  desc.maxAnisotropy = 0.5f;
  desc.debugName = "aniso";
  EXPECT_TRUE(failsWith(dev().createSampler(desc), MessageId::SamplerInvalid, {"'aniso'", "maxAnisotropy"}));
}

TEST_F(GlBackend, TimestampPoolErrors) {
  EXPECT_TRUE(failsWith(dev().createTimestampPool(0), MessageId::QueryPoolInvalid));
  ASSERT_OK_AND_ASSIGN(QueryPoolHandle pool, dev().createTimestampPool(2));
  EXPECT_TRUE(failsWith(dev().readTimestamps(pool, 0, 1), MessageId::QueryNotReady, {"never written"}));
  EXPECT_TRUE(failsWith(dev().readTimestamps(pool, 1, 2), MessageId::CmdQueryOutOfRange));
}

}  // namespace
}  // namespace dermis::test
