// A whole valid frame records with no faults, and the mock's data behaviour: buffer bytes, copies, GPU
// writes reading back as zeros, and fake timestamps.
#include <array>
#include <cstring>
#include <vector>

#include "mock_test_support.h"

namespace dermis::rhi::mock::test {
namespace {

class MockFrame : public MockTest {};

struct SkinConstants {
  float roughness = 0.5f;
  float scatter[3] = {1, 0.4f, 0.2f};
};

TEST_F(MockFrame, ComplexFrameRecordsWithoutFaults) {
  constexpr uint32_t kSize = 256;
  // -- load time --
  const TextureHandle albedo =
      texture("albedo", kSize, kSize, Format::RGBA8_SRGB, TextureUsage::Sampled | TextureUsage::CopyDst);
  const TextureHandle normals = texture("normals", kSize, kSize, Format::BC5, TextureUsage::Sampled, 9);
  ASSERT_TRUE(device->writeTexture(albedo, 0, std::vector<std::byte>(kSize * kSize * 4)).ok());
  for (uint32_t mip = 0; mip < 9; ++mip)
    ASSERT_TRUE(device
                    ->writeTexture(normals, mip,
                                   std::vector<std::byte>(textureLevelBytes(
                                       Format::BC5, mipExtent(kSize, mip), mipExtent(kSize, mip))))
                    .ok());
  const std::vector<std::byte> vertexData(4 * 12);
  const std::vector<std::byte> indexData(6 * 2);
  const BufferHandle verts = buffer("verts", vertexData.size(), BufferUsage::Vertex, vertexData);
  const BufferHandle indices = buffer("indices", indexData.size(), BufferUsage::Index, indexData);
  const BufferHandle camera = buffer("camera", 256, BufferUsage::Uniform | BufferUsage::CopyDst);
  ASSERT_TRUE(device->writeBuffer(camera, 0, std::vector<std::byte>(256, std::byte{1})).ok());
  const std::vector<std::byte> paramsData = bytes({9, 8, 7, 6, 5, 4, 3, 2, 1, 0, 1, 2, 3, 4, 5, 6});
  const BufferHandle params = buffer("params", 16, BufferUsage::CopySrc, paramsData);
  const BufferHandle histogram = buffer("histogram", 1024, BufferUsage::Storage | BufferUsage::CopySrc,
                                        std::vector<std::byte>(1024, std::byte{0xff}));
  const uint64_t lightBytes = textureLevelBytes(Format::RGBA16F, kSize, kSize);
  const BufferHandle readback =
      buffer("readback", lightBytes + 1024 + 16, BufferUsage::CopyDst | BufferUsage::Readback);

  const TextureHandle light =
      texture("light", kSize, kSize, Format::RGBA16F,
              TextureUsage::RenderTarget | TextureUsage::Sampled | TextureUsage::CopySrc);
  const TextureHandle depth = texture("depth", kSize, kSize, Format::D32F, TextureUsage::DepthTarget);
  const TextureHandle blurred =
      texture("blurred", kSize, kSize, Format::RGBA16F, TextureUsage::Storage | TextureUsage::Sampled);
  const SamplerHandle linear = sampler();
  const QueryPoolHandle timer = device->createTimestampPool(4).value();
  const PipelineHandle skin = graphicsPipeline("skin", {Format::RGBA16F}, Format::D32F,
                                               {{0, BindingType::UniformBuffer},
                                                {1, BindingType::SampledTexture},
                                                {2, BindingType::SampledTexture},
                                                {3, BindingType::UniformBuffer}},
                                               1);
  const PipelineHandle blur = computePipeline(
      "blur",
      {{0, BindingType::SampledTexture}, {1, BindingType::StorageTexture}, {2, BindingType::StorageBuffer}});

  // -- the frame --
  std::unique_ptr<CommandList> frame = newList();
  frame->writeTimestamp(timer, 0);
  {
    ScopedDebugLabel frameLabel(*frame, "frame");
    frame->transition(albedo, ResourceState::ShaderRead);
    frame->transition(normals, ResourceState::ShaderRead);
    frame->transition(verts, ResourceState::VertexBuffer);
    frame->transition(indices, ResourceState::IndexBuffer);
    frame->transition(camera, ResourceState::UniformBuffer);
    frame->transition(light, ResourceState::RenderTarget);
    frame->transition(depth, ResourceState::DepthWrite);
    {
      ScopedDebugLabel label(*frame, "skin");
      frame->beginRenderPass(pass("skin", {light}, depth));
      frame->setViewport({0, 0, float(kSize), float(kSize), 0, 1});
      frame->setScissor({0, 0, kSize, kSize});
      frame->bindPipeline(skin);
      frame->bindVertexBuffer(0, verts);
      frame->bindIndexBuffer(indices, IndexType::UInt16);
      frame->bindUniformBuffer(0, camera);
      frame->bindTexture(1, albedo, linear);
      frame->bindTexture(2, normals, linear);
      frame->pushUniforms(3, SkinConstants{});
      frame->drawIndexed(6);
      frame->endRenderPass();
    }
    frame->writeTimestamp(timer, 1);
    {
      ScopedDebugLabel label(*frame, "blur");
      frame->transition(light, ResourceState::ShaderRead);
      frame->transition(blurred, ResourceState::ShaderWrite);
      frame->transition(histogram, ResourceState::ShaderWrite);
      frame->bindPipeline(blur);
      frame->bindTexture(0, light, linear);
      frame->bindStorageTexture(1, blurred);
      frame->bindStorageBuffer(2, histogram);
      frame->dispatch(kSize / 8, kSize / 8);
    }
    frame->writeTimestamp(timer, 2);
    {
      ScopedDebugLabel label(*frame, "readback");
      frame->transition(light, ResourceState::CopySrc);
      frame->transition(histogram, ResourceState::CopySrc);
      frame->transition(params, ResourceState::CopySrc);
      frame->transition(readback, ResourceState::CopyDst);
      frame->copyTextureToBuffer(light, 0, readback, 0);
      frame->copyBuffer(histogram, 0, readback, lightBytes, 1024);
      frame->copyBuffer(params, 0, readback, lightBytes + 1024, 16);
    }
    frame->writeTimestamp(timer, 3);
  }
  EXPECT_TRUE(frame->status().ok());
  ASSERT_TRUE(device->submit(*frame).ok());
  ASSERT_TRUE(device->waitIdle().ok());
  EXPECT_TRUE(noFaults());
  EXPECT_TRUE(logs.empty());

  // The stream holds exactly the frame's work.
  EXPECT_EQ(device->count<DrawIndexedCall>(), 1u);
  EXPECT_EQ(device->count<DispatchCall>(), 1u);
  EXPECT_EQ(device->count<CopyBufferCall>(), 2u);
  EXPECT_EQ(device->count<BeginDebugLabelCall>(), device->count<EndDebugLabelCall>());
  EXPECT_EQ(device->callsOf<PushUniformsCall>().at(0)->data.size(), sizeof(SkinConstants));

  // GPU-written bytes (the light texture, the histogram after the dispatch) read back as zeros; copied
  // host bytes arrive intact.
  std::vector<std::byte> out(lightBytes + 1024 + 16, std::byte{0x55});
  ASSERT_TRUE(device->readBuffer(readback, 0, out).ok());
  EXPECT_EQ(out[0], std::byte{0});
  EXPECT_EQ(out[lightBytes - 1], std::byte{0});
  EXPECT_EQ(out[lightBytes], std::byte{0});
  EXPECT_EQ(std::memcmp(out.data() + lightBytes + 1024, paramsData.data(), 16), 0);

  Result<std::vector<uint64_t>> times = device->readTimestamps(timer, 0, 4);
  ASSERT_TRUE(times.ok());
  for (size_t i = 1; i < 4; ++i) EXPECT_GT(times.value()[i], times.value()[i - 1]);

  EXPECT_EQ(device->state(light), ResourceState::CopySrc);
  EXPECT_EQ(device->state(blurred), ResourceState::ShaderWrite);
  EXPECT_EQ(device->state(readback), ResourceState::CopyDst);
}

TEST_F(MockFrame, BuffersKeepInitialAndWrittenBytes) {
  const std::vector<std::byte> initial = bytes({1, 2, 3, 4, 5, 6, 7, 8});
  const BufferHandle b = buffer("b", 8, BufferUsage::Readback | BufferUsage::CopyDst, initial);
  std::array<std::byte, 8> out{};
  ASSERT_TRUE(device->readBuffer(b, 0, out).ok());
  EXPECT_EQ(std::memcmp(out.data(), initial.data(), 8), 0);
  ASSERT_TRUE(device->writeBuffer(b, 2, bytes({20, 30})).ok());
  std::array<std::byte, 4> part{};
  ASSERT_TRUE(device->readBuffer(b, 1, part).ok());
  EXPECT_EQ(part, (std::array<std::byte, 4>{std::byte{2}, std::byte{20}, std::byte{30}, std::byte{5}}));
}

TEST_F(MockFrame, UnwrittenBuffersReadAsZeros) {
  const BufferHandle b = buffer("b", 4, BufferUsage::Readback);
  std::array<std::byte, 4> out{std::byte{9}, std::byte{9}, std::byte{9}, std::byte{9}};
  ASSERT_TRUE(device->readBuffer(b, 0, out).ok());
  EXPECT_EQ(out, (std::array<std::byte, 4>{}));
}

TEST_F(MockFrame, CopyBufferRunsAtSubmit) {
  const BufferHandle src = buffer("src", 4, BufferUsage::CopySrc, bytes({1, 2, 3, 4}));
  const BufferHandle dst = buffer("dst", 8, BufferUsage::CopyDst | BufferUsage::Readback);
  std::unique_ptr<CommandList> list = newList();
  list->transition(src, ResourceState::CopySrc);
  list->transition(dst, ResourceState::CopyDst);
  list->copyBuffer(src, 1, dst, 4, 3);
  std::array<std::byte, 8> out{};
  ASSERT_TRUE(device->readBuffer(dst, 0, out).ok());
  EXPECT_EQ(out, (std::array<std::byte, 8>{}));  // recorded, not yet executed
  ASSERT_TRUE(device->submit(*list).ok());
  ASSERT_TRUE(device->waitIdle().ok());
  ASSERT_TRUE(device->readBuffer(dst, 0, out).ok());
  EXPECT_EQ(out, (std::array<std::byte, 8>{std::byte{0}, std::byte{0}, std::byte{0}, std::byte{0},
                                           std::byte{2}, std::byte{3}, std::byte{4}, std::byte{0}}));
}

TEST_F(MockFrame, StorageBufferWritesReadBackAsZeros) {
  const std::vector<std::byte> ones(16, std::byte{1});
  const BufferHandle written = buffer("written", 16, BufferUsage::Storage | BufferUsage::Readback, ones);
  const BufferHandle readOnly = buffer("readOnly", 16, BufferUsage::Storage | BufferUsage::Readback, ones);
  const BufferHandle carried = buffer("carried", 16, BufferUsage::Storage | BufferUsage::Readback, ones);
  const PipelineHandle pipeline = computePipeline(
      "c",
      {{0, BindingType::StorageBuffer}, {1, BindingType::StorageBuffer}, {2, BindingType::StorageBuffer}});

  std::unique_ptr<CommandList> prepare = newList();
  prepare->transition(carried, ResourceState::ShaderWrite);
  ASSERT_TRUE(device->submit(*prepare).ok());

  std::unique_ptr<CommandList> list = newList();
  list->transition(written, ResourceState::ShaderWrite);
  list->transition(readOnly, ResourceState::ShaderRead);
  list->bindPipeline(pipeline);
  list->bindStorageBuffer(0, written, 8);  // from offset 8 to the end
  list->bindStorageBuffer(1, readOnly);
  list->bindStorageBuffer(2, carried);  // in ShaderWrite from the earlier list
  list->dispatch(1);
  ASSERT_TRUE(device->submit(*list).ok());
  ASSERT_TRUE(device->waitIdle().ok());

  std::array<std::byte, 16> out{};
  ASSERT_TRUE(device->readBuffer(written, 0, out).ok());
  EXPECT_EQ(out[7], std::byte{1});
  EXPECT_EQ(out[8], std::byte{0});
  EXPECT_EQ(out[15], std::byte{0});
  ASSERT_TRUE(device->readBuffer(readOnly, 0, out).ok());
  EXPECT_EQ(out[0], std::byte{1});
  ASSERT_TRUE(device->readBuffer(carried, 0, out).ok());
  EXPECT_EQ(out[0], std::byte{0});
  EXPECT_TRUE(noFaults());
}

TEST_F(MockFrame, TimestampsIncreaseInSubmitOrder) {
  const QueryPoolHandle pool = device->createTimestampPool(3).value();
  std::unique_ptr<CommandList> late = newList();
  late->writeTimestamp(pool, 0);
  std::unique_ptr<CommandList> early = newList();
  early->writeTimestamp(pool, 2);
  early->writeTimestamp(pool, 1);
  ASSERT_TRUE(device->submit(*early).ok());
  ASSERT_TRUE(device->submit(*late).ok());
  ASSERT_TRUE(device->waitIdle().ok());
  Result<std::vector<uint64_t>> t = device->readTimestamps(pool, 0, 3);
  ASSERT_TRUE(t.ok());
  // Written in the order 2, 1, 0.
  EXPECT_LT(t.value()[2], t.value()[1]);
  EXPECT_LT(t.value()[1], t.value()[0]);
  EXPECT_GT(t.value()[2], 0u);
  Result<std::vector<uint64_t>> tail = device->readTimestamps(pool, 1, 2);
  ASSERT_TRUE(tail.ok());
  EXPECT_EQ(tail.value(), (std::vector<uint64_t>{t.value()[1], t.value()[2]}));
}

TEST_F(MockFrame, TimestampReadErrors) {
  const QueryPoolHandle pool = device->createTimestampPool(2).value();
  std::unique_ptr<CommandList> list = newList();
  list->writeTimestamp(pool, 0);
  ASSERT_TRUE(device->submit(*list).ok());

  Result<std::vector<uint64_t>> early = device->readTimestamps(pool, 0, 1);
  ASSERT_FALSE(early.ok());
  EXPECT_EQ(early.error().id, uint32_t(MessageId::QueryNotReady));
  ASSERT_TRUE(device->waitIdle().ok());
  EXPECT_TRUE(device->readTimestamps(pool, 0, 1).ok());

  Result<std::vector<uint64_t>> unwritten = device->readTimestamps(pool, 0, 2);
  ASSERT_FALSE(unwritten.ok());
  EXPECT_EQ(unwritten.error().id, uint32_t(MessageId::QueryNotReady));
  EXPECT_NE(unwritten.error().message.find("query 1"), std::string::npos);

  Result<std::vector<uint64_t>> outside = device->readTimestamps(pool, 1, 2);
  ASSERT_FALSE(outside.ok());
  EXPECT_EQ(outside.error().id, uint32_t(MessageId::QueryPoolInvalid));
}

}  // namespace
}  // namespace dermis::rhi::mock::test
