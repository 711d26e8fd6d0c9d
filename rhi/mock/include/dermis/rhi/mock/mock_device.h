// A Device that renders nothing: it records every call as plain data, validates usage like a debug layer,
// keeps buffer bytes and fake timestamps, and accounts for memory, so plugin tests run without a GPU and
// assert on exactly what a frame recorded, allocated and freed.
//
// Single-threaded, like the interface it implements. Command lists share the device's state, so a list may
// outlive its device (its calls are still recorded; nothing is left dangling).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "dermis/rhi/device.h"
#include "dermis/rhi/mock/recorded_calls.h"

namespace dermis::rhi::mock {

class MockState;

// Conditions the mock produces on request, for tests of the plugin's error handling. Zero disables each.
struct FaultInjection {
  // The Nth allocation (createBuffer or createTexture that passes validation), counted from when this is set,
  // fails with ErrorCode::OutOfMemory and creates nothing.
  uint32_t failAllocation = 0;
  // Allocations that would take live buffer + texture bytes above this fail with ErrorCode::OutOfMemory.
  uint64_t memoryBudget = 0;
  // After this many executed submits (counted from when this is set) the device is lost: every call but
  // destroy then returns ErrorCode::DeviceLost.
  uint32_t loseDeviceAfterSubmits = 0;
};

struct MockDeviceDesc {
  DeviceInfo info;  // limits and features the mock reports and enforces; backend is forced to Mock
  LogCallback log;  // empty: warnings and errors go to stderr
  FaultInjection faults;
};

// A usage error found by validation. `callIndex` is the index in calls() of the call it concerns (for
// problems found at submit, the recorded call at fault, or the submit itself); `list` is the id of the
// command list involved, 0 for device calls.
struct ValidationFault {
  MessageId id = MessageId::None;
  std::string message;
  size_t callIndex = 0;
  ListId list = 0;
};

// "#12 list#1 [2009 rhi.cmd.missing_transition] draw: ..." ("#3 [1200 ...] ..." for device calls).
std::string toString(const ValidationFault& fault);

struct LiveObjectCounts {
  size_t buffers = 0;
  size_t textures = 0;
  size_t samplers = 0;
  size_t shaders = 0;
  size_t pipelines = 0;
  size_t timestampPools = 0;
  friend bool operator==(const LiveObjectCounts&, const LiveObjectCounts&) = default;
};

class MockDevice final : public Device {
 public:
  explicit MockDevice(const MockDeviceDesc& desc = {});
  ~MockDevice() override;

  // -- Device --
  const DeviceInfo& info() const override;
  Result<BufferHandle> createBuffer(const BufferDesc& desc,
                                    std::span<const std::byte> initialData = {}) override;
  Result<TextureHandle> createTexture(const TextureDesc& desc) override;
  Result<SamplerHandle> createSampler(const SamplerDesc& desc) override;
  Result<ShaderHandle> createShader(const ShaderDesc& desc) override;
  Result<PipelineHandle> createGraphicsPipeline(const GraphicsPipelineDesc& desc) override;
  Result<PipelineHandle> createComputePipeline(const ComputePipelineDesc& desc) override;
  Result<QueryPoolHandle> createTimestampPool(uint32_t count) override;
  void destroy(BufferHandle handle) override;
  void destroy(TextureHandle handle) override;
  void destroy(SamplerHandle handle) override;
  void destroy(ShaderHandle handle) override;
  void destroy(PipelineHandle handle) override;
  void destroy(QueryPoolHandle handle) override;
  Status writeBuffer(BufferHandle buffer, uint64_t offset, std::span<const std::byte> data) override;
  Status writeTexture(TextureHandle texture, uint32_t mipLevel, std::span<const std::byte> data) override;
  Result<std::unique_ptr<CommandList>> createCommandList() override;
  Status submit(CommandList& list) override;
  Status waitIdle() override;
  Status readBuffer(BufferHandle buffer, uint64_t offset, std::span<std::byte> out) override;
  Result<std::vector<uint64_t>> readTimestamps(QueryPoolHandle pool, uint32_t first, uint32_t count) override;
  void setLogCallback(LogCallback callback) override;

  // -- the recorded stream --
  const std::vector<RecordedCall>& calls() const;
  // Forgets the stream and the faults found so far (their indices point into it). Objects, resource states
  // and accounting are kept, so a test can set up, clear, then record just the part it checks.
  void clearCalls();
  template <class T>
  std::vector<const T*> callsOf() const {
    std::vector<const T*> out;
    for (const RecordedCall& call : calls())
      if (const T* typed = std::get_if<T>(&call)) out.push_back(typed);
    return out;
  }
  template <class T>
  size_t count() const {
    size_t n = 0;
    for (const RecordedCall& call : calls()) n += std::holds_alternative<T>(call) ? 1 : 0;
    return n;
  }
  // Every call as toString() gives it, one per line, each ending in '\n'.
  std::string dump() const;

  // -- validation --
  const std::vector<ValidationFault>& faults() const;
  size_t countFaults(MessageId id) const;
  // Every fault as toString() gives it, one per line.
  std::string dumpFaults() const;

  // -- fault injection --
  // Replaces the injected conditions and restarts their counters.
  void setFaultInjection(const FaultInjection& faults);
  // Marks the device lost now, as a driver reset would.
  void loseDevice();
  bool isLost() const;

  // -- resource accounting --
  LiveObjectCounts liveObjects() const;
  uint64_t liveTextureBytes() const;  // every mip level, as rhi::textureLevelBytes counts it
  uint64_t liveBufferBytes() const;
  uint64_t liveBytes() const { return liveTextureBytes() + liveBufferBytes(); }
  // The most live buffer + texture bytes seen at once since creation or resetPeakBytes().
  uint64_t peakBytes() const;
  void resetPeakBytes();  // peak := current
  // Descriptions of the live objects, in slot order.
  std::vector<TextureDesc> liveTextures() const;
  std::vector<BufferDesc> liveBuffers() const;

  // -- inspection --
  // The tracked state as of the last executed submit; Undefined for handles that are not live.
  ResourceState state(TextureHandle texture) const;
  ResourceState state(BufferHandle buffer) const;

 private:
  std::shared_ptr<MockState> state_;
};

std::unique_ptr<MockDevice> createMockDevice(const MockDeviceDesc& desc = {});

}  // namespace dermis::rhi::mock
