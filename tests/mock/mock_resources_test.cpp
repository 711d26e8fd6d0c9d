// Resource accounting (live objects, bytes, peak), stale handles after destroy, and injected faults: out of
// memory on the Nth allocation or over a budget, and a device lost after N submits.
#include <array>
#include <vector>

#include "mock_test_support.h"

namespace dermis::rhi::mock::test {
namespace {

class MockResources : public MockTest {};

TEST_F(MockResources, CountsLiveObjectsPerKind) {
  const BufferHandle b = buffer("b", 16, BufferUsage::Uniform);
  texture("t", 4, 4, Format::RGBA8, TextureUsage::Sampled);
  sampler();
  const PipelineHandle p = computePipeline("c");  // and its shader
  const QueryPoolHandle q = device->createTimestampPool(2).value();
  EXPECT_EQ(device->liveObjects(), (LiveObjectCounts{1, 1, 1, 1, 1, 1}));
  device->destroy(b);
  device->destroy(p);
  device->destroy(q);
  EXPECT_EQ(device->liveObjects(), (LiveObjectCounts{0, 1, 1, 1, 0, 0}));
}

TEST_F(MockResources, TextureBytesSumEveryMip) {
  texture("mipped", 256, 256, Format::RGBA8, TextureUsage::Sampled, 9);
  uint64_t expected = 0;
  for (uint32_t size = 256; size >= 1; size /= 2) expected += uint64_t(size) * size * 4;
  EXPECT_EQ(device->liveTextureBytes(), expected);
  const TextureHandle bc5 = texture("bc5", 8, 8, Format::BC5, TextureUsage::Sampled, 4);
  EXPECT_EQ(device->liveTextureBytes(), expected + 64 + 16 + 16 + 16);  // 2x2, 1x1, partial, partial blocks
  device->destroy(bc5);
  EXPECT_EQ(device->liveTextureBytes(), expected);
  EXPECT_EQ(device->liveBufferBytes(), 0u);
}

TEST_F(MockResources, BufferBytesAndPeak) {
  const BufferHandle a = buffer("a", 1000, BufferUsage::Storage);
  const BufferHandle b = buffer("b", 2000, BufferUsage::Storage);
  const TextureHandle t = texture("t", 10, 10, Format::R32F, TextureUsage::Sampled);  // 400 bytes
  EXPECT_EQ(device->liveBufferBytes(), 3000u);
  EXPECT_EQ(device->liveBytes(), 3400u);
  EXPECT_EQ(device->peakBytes(), 3400u);
  device->destroy(a);
  device->destroy(t);
  EXPECT_EQ(device->liveBytes(), 2000u);
  EXPECT_EQ(device->peakBytes(), 3400u);
  device->resetPeakBytes();
  EXPECT_EQ(device->peakBytes(), 2000u);
  const BufferHandle c = buffer("c", 500, BufferUsage::Storage);
  EXPECT_EQ(device->peakBytes(), 2500u);
  device->destroy(b);
  device->destroy(c);
  EXPECT_EQ(device->liveBytes(), 0u);
  EXPECT_EQ(device->peakBytes(), 2500u);
}

TEST_F(MockResources, LargeBuffersCostNoHostMemoryUntilWritten) {
  const BufferHandle huge = buffer("huge", uint64_t(64) << 30, BufferUsage::Storage);
  EXPECT_EQ(device->liveBufferBytes(), uint64_t(64) << 30);
  device->destroy(huge);
}

TEST_F(MockResources, LiveDescriptionsInSlotOrder) {
  const TextureHandle first = texture("first", 8, 8, Format::RGBA8, TextureUsage::Sampled);
  texture("second", 16, 4, Format::RG8, TextureUsage::Storage);
  buffer("buf", 32, BufferUsage::Index);
  device->destroy(first);
  texture("third", 2, 2, Format::R16F, TextureUsage::Sampled);  // reuses the first slot
  const std::vector<TextureDesc> textures = device->liveTextures();
  ASSERT_EQ(textures.size(), 2u);
  EXPECT_EQ(textures[0].debugName, "third");
  EXPECT_EQ(textures[1].debugName, "second");
  EXPECT_EQ(textures[1].format, Format::RG8);
  ASSERT_EQ(device->liveBuffers().size(), 1u);
  EXPECT_EQ(device->liveBuffers()[0].size, 32u);
}

TEST_F(MockResources, HandlesGoStaleOnDestroyAndNeverAlias) {
  const BufferHandle old = buffer("old", 16, BufferUsage::Uniform | BufferUsage::Readback);
  device->destroy(old);
  const BufferHandle reused =
      buffer("new", 16, BufferUsage::Uniform | BufferUsage::Readback, std::vector<std::byte>(16));
  EXPECT_EQ(reused.index, old.index);
  EXPECT_NE(reused.generation, old.generation);

  std::array<std::byte, 4> out{};
  Status stale = device->readBuffer(old, 0, out);
  ASSERT_FALSE(stale.ok());
  EXPECT_EQ(stale.error().id, uint32_t(MessageId::HandleStale));
  EXPECT_NE(stale.error().message.find("buffer 'old' was destroyed"), std::string::npos);
  EXPECT_TRUE(device->readBuffer(reused, 0, out).ok());

  std::unique_ptr<CommandList> list = newList();
  list->bindUniformBuffer(0, old);
  EXPECT_EQ(device->faults().back().id, MessageId::CmdUseAfterDestroy);
  device->destroy(old);  // stale: reported, the new object survives
  EXPECT_EQ(device->faults().back().id, MessageId::HandleStale);
  EXPECT_EQ(device->liveObjects().buffers, 1u);
}

// ---- fault injection ----

class MockOutOfMemory : public MockTest {
 protected:
  MockDeviceDesc deviceDesc() override {
    MockDeviceDesc desc;
    desc.faults.failAllocation = 3;
    return desc;
  }
};

TEST_F(MockOutOfMemory, TheNthAllocationFailsAndCreatesNothing) {
  buffer("one", 16, BufferUsage::Uniform);
  // Invalid descriptions fail validation before allocating, so they do not count.
  EXPECT_FALSE(device->createBuffer({0, BufferUsage::Uniform, "invalid"}).ok());
  texture("two", 4, 4, Format::RGBA8, TextureUsage::Sampled);
  const LiveObjectCounts before = device->liveObjects();
  const uint64_t bytesBefore = device->liveBytes();
  const size_t faultsBefore = device->faults().size();

  Result<TextureHandle> third =
      device->createTexture({512, 512, 1, Format::RGBA16F, TextureUsage::Sampled, "third"});
  ASSERT_FALSE(third.ok());
  EXPECT_EQ(third.error().code, ErrorCode::OutOfMemory);
  EXPECT_EQ(third.error().id, uint32_t(MessageId::DeviceOutOfMemory));
  EXPECT_NE(third.error().message.find("'third'"), std::string::npos);
  EXPECT_EQ(device->liveObjects(), before);
  EXPECT_EQ(device->liveBytes(), bytesBefore);
  EXPECT_EQ(device->peakBytes(), bytesBefore);
  EXPECT_EQ(device->faults().size(), faultsBefore);  // not a usage fault
  EXPECT_EQ(logs.back().id, uint32_t(MessageId::DeviceOutOfMemory));
  EXPECT_EQ(logs.back().level, LogLevel::Error);
  EXPECT_EQ(device->callsOf<CreateTextureCall>().back()->error, MessageId::DeviceOutOfMemory);

  EXPECT_TRUE(device->createTexture({512, 512, 1, Format::RGBA16F, TextureUsage::Sampled, "fourth"}).ok());
}

TEST_F(MockOutOfMemory, SetFaultInjectionRestartsTheCount) {
  buffer("one", 16, BufferUsage::Uniform);
  device->setFaultInjection({.failAllocation = 1});
  Result<BufferHandle> failed = device->createBuffer({16, BufferUsage::Uniform, "first after arming"});
  ASSERT_FALSE(failed.ok());
  EXPECT_EQ(failed.error().code, ErrorCode::OutOfMemory);
  device->setFaultInjection({});
  for (int i = 0; i < 4; ++i) buffer("free", 16, BufferUsage::Uniform);
}

TEST_F(MockResources, MemoryBudgetFailsAllocationsOverIt) {
  device->setFaultInjection({.memoryBudget = 1000});
  const BufferHandle a = buffer("a", 600, BufferUsage::Storage);
  Result<BufferHandle> b = device->createBuffer({600, BufferUsage::Storage, "b"});
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().code, ErrorCode::OutOfMemory);
  device->destroy(a);
  EXPECT_TRUE(device->createBuffer({600, BufferUsage::Storage, "b"}).ok());
  EXPECT_EQ(device->liveBytes(), 600u);
}

class MockDeviceLost : public MockTest {
 protected:
  MockDeviceDesc deviceDesc() override {
    MockDeviceDesc desc;
    desc.faults.loseDeviceAfterSubmits = 2;
    return desc;
  }
};

TEST_F(MockDeviceLost, LostAfterNSubmitsEveryCallReturnsDeviceLost) {
  const BufferHandle b = buffer("b", 16, BufferUsage::Readback);
  const TextureHandle t = texture("t", 4, 4, Format::RGBA8, TextureUsage::Sampled);
  const QueryPoolHandle q = device->createTimestampPool(1).value();
  std::unique_ptr<CommandList> first = newList();
  std::unique_ptr<CommandList> second = newList();
  std::unique_ptr<CommandList> third = newList();
  ASSERT_TRUE(device->submit(*first).ok());
  EXPECT_FALSE(device->isLost());
  ASSERT_TRUE(device->submit(*second).ok());
  EXPECT_TRUE(device->isLost());
  ASSERT_EQ(logs.size(), 1u);
  EXPECT_EQ(logs[0].id, uint32_t(MessageId::DeviceLost));

  auto lost = [](const auto& result) {
    return !result.ok() && result.error().code == ErrorCode::DeviceLost &&
           result.error().id == uint32_t(MessageId::DeviceLost);
  };
  std::array<std::byte, 4> out{};
  EXPECT_TRUE(lost(device->submit(*third)));
  EXPECT_TRUE(lost(device->waitIdle()));
  EXPECT_TRUE(lost(device->createBuffer({16, BufferUsage::Uniform, "x"})));
  EXPECT_TRUE(lost(device->createTexture({4, 4, 1, Format::RGBA8, TextureUsage::Sampled, "x"})));
  EXPECT_TRUE(lost(device->createSampler({})));
  EXPECT_TRUE(lost(device->createShader({ShaderStage::Compute, "x", "void main() {}", {}, {}})));
  EXPECT_TRUE(lost(device->createGraphicsPipeline({})));
  EXPECT_TRUE(lost(device->createComputePipeline({})));
  EXPECT_TRUE(lost(device->createTimestampPool(1)));
  EXPECT_TRUE(lost(device->createCommandList()));
  EXPECT_TRUE(lost(device->writeBuffer(b, 0, out)));
  EXPECT_TRUE(lost(device->writeTexture(t, 0, std::vector<std::byte>(64))));
  EXPECT_TRUE(lost(device->readBuffer(b, 0, out)));
  EXPECT_TRUE(lost(device->readTimestamps(q, 0, 1)));
  EXPECT_TRUE(noFaults());
  EXPECT_EQ(logs.size(), 1u);  // logged once, when lost

  // Destroy still works, so a host can tear down after a loss.
  device->destroy(b);
  device->destroy(t);
  device->destroy(q);
  EXPECT_EQ(device->liveObjects(), LiveObjectCounts{});
  EXPECT_EQ(device->liveBytes(), 0u);

  EXPECT_EQ(toString(device->calls().back()), "destroyTimestampPool timestamps#0");
  EXPECT_EQ(toString(*device->callsOf<WaitIdleCall>().back()), "waitIdle -> error rhi.device.lost");
}

TEST_F(MockResources, LoseDeviceNow) {
  device->loseDevice();
  EXPECT_TRUE(device->isLost());
  Result<std::unique_ptr<CommandList>> list = device->createCommandList();
  ASSERT_FALSE(list.ok());
  EXPECT_EQ(list.error().code, ErrorCode::DeviceLost);
}

}  // namespace
}  // namespace dermis::rhi::mock::test
