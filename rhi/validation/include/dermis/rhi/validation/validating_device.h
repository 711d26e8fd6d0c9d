// The RHI's validation layer: a Device that wraps any backend's device, checks every command a list records
// against the rules every backend shares (command_rules.h), and hands the backend only what passed, so GL,
// Vulkan and the mock refuse the same misuse with the same message id and error code. The backend answers
// the layer's questions about its objects (DeviceFacts) and keeps no checks of its own beyond what its API
// adds. A host that vouches for its calls can create the backend's device without the layer (each factory
// has an option); misuse is then undefined, as with the API itself.
#pragma once

#include <memory>

#include "dermis/rhi/device.h"
#include "dermis/rhi/validation/device_facts.h"

namespace dermis::rhi {

class ValidatingDevice final : public Device {
 public:
  // `facts` answers for `inner`'s objects and lives as long as it.
  ValidatingDevice(std::unique_ptr<Device> inner, std::unique_ptr<DeviceFacts> facts);

  const DeviceInfo& info() const override { return inner_->info(); }

  // Creation is checked by the backend against the shared description checks (rhi/common) before it
  // touches its API; the layer adds nothing there yet.
  Result<BufferHandle> createBuffer(const BufferDesc& desc, std::span<const std::byte> initialData) override {
    return inner_->createBuffer(desc, initialData);
  }
  Result<TextureHandle> createTexture(const TextureDesc& desc) override {
    return inner_->createTexture(desc);
  }
  Result<SamplerHandle> createSampler(const SamplerDesc& desc) override {
    return inner_->createSampler(desc);
  }
  Result<ShaderHandle> createShader(const ShaderDesc& desc) override { return inner_->createShader(desc); }
  Result<PipelineHandle> createGraphicsPipeline(const GraphicsPipelineDesc& desc) override {
    return inner_->createGraphicsPipeline(desc);
  }
  Result<PipelineHandle> createComputePipeline(const ComputePipelineDesc& desc) override {
    return inner_->createComputePipeline(desc);
  }
  Result<QueryPoolHandle> createTimestampPool(uint32_t count) override {
    return inner_->createTimestampPool(count);
  }

  void destroy(BufferHandle handle) override { inner_->destroy(handle); }
  void destroy(TextureHandle handle) override { inner_->destroy(handle); }
  void destroy(SamplerHandle handle) override { inner_->destroy(handle); }
  void destroy(ShaderHandle handle) override { inner_->destroy(handle); }
  void destroy(PipelineHandle handle) override { inner_->destroy(handle); }
  void destroy(QueryPoolHandle handle) override { inner_->destroy(handle); }

  Status writeBuffer(BufferHandle buffer, uint64_t offset, std::span<const std::byte> data) override {
    return inner_->writeBuffer(buffer, offset, data);
  }
  Status writeTexture(TextureHandle texture, uint32_t mipLevel, std::span<const std::byte> data) override {
    return inner_->writeTexture(texture, mipLevel, data);
  }

  Result<std::unique_ptr<CommandList>> createCommandList() override;
  Status submit(CommandList& list) override;
  Status waitIdle() override { return inner_->waitIdle(); }

  Status readBuffer(BufferHandle buffer, uint64_t offset, std::span<std::byte> out) override {
    return inner_->readBuffer(buffer, offset, out);
  }
  Result<std::vector<uint64_t>> readTimestamps(QueryPoolHandle pool, uint32_t first,
                                               uint32_t count) override {
    return inner_->readTimestamps(pool, first, count);
  }

  void setLogCallback(LogCallback callback) override { inner_->setLogCallback(std::move(callback)); }

  Device& inner() const { return *inner_; }
  // Seals one of this device's lists (ValidatingCommandList::seal) and returns the backend's list inside
  // it, for submit and for a backend's own ways of running a list (vulkan::recordInto).
  Result<CommandList*> sealForBackend(CommandList& list, const char* call);

 private:
  std::unique_ptr<Device> inner_;
  std::unique_ptr<DeviceFacts> facts_;
};

// The backend's device behind the layer (`device` itself when it is not wrapped), for the backend functions
// that reach past the Device interface (gl::nativeTexture, vulkan::importImage, ...).
Device& unwrapDevice(Device& device);
const Device& unwrapDevice(const Device& device);

// `inner` wrapped in the layer when `validate` is set (the factories' default), else `inner` itself.
std::unique_ptr<Device> validated(std::unique_ptr<Device> inner, std::unique_ptr<DeviceFacts> facts,
                                  bool validate);

}  // namespace dermis::rhi
