// The Vulkan device behind dermis::rhi::vulkan::createDevice and adoptDevice. Private to the backend: command
// lists and the executor reach the device's objects and limits through the accessors at the bottom.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "debug_utils.h"
#include "dermis/rhi/common/command_recorder.h"
#include "dermis/rhi/common/object_lookup.h"
#include "dermis/rhi/detail/handle_pool.h"
#include "dermis/rhi/vulkan/vulkan_device.h"
#include "submissions.h"

namespace dermis::rhi::vulkan {

// What the device can do, queried once so recording validates without touching Vulkan: the limits both
// backends record with, and what only Vulkan needs.
struct Limits : DeviceLimits {
  float timestampPeriod = 1.0f;  // nanoseconds per tick
  uint64_t nonCoherentAtomSize = 1;
};

// Resources remember their description for validation and the state the executor last moved them to, which
// is the source of the next barrier.
struct VulkanBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;  // Readback buffers stay mapped
  bool coherent = true;
  BufferDesc desc;
  ResourceState state = ResourceState::Undefined;
};

struct VulkanTexture {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;  // null for host images (importImage)
  VkImageView view = VK_NULL_HANDLE;       // every mip level: sampling
  std::vector<VkImageView> mipViews;       // one level each: attachments and storage images
  TextureDesc desc;
  ResourceState state = ResourceState::Undefined;
  // A host image whose layout matches no RHI state (e.g. PRESENT_SRC_KHR): the next barrier starts there.
  VkImageLayout hostLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  bool imported = false;
};

struct VulkanSampler {
  VkSampler sampler = VK_NULL_HANDLE;
};

struct VulkanShader {
  VkShaderModule module = VK_NULL_HANDLE;
  ShaderStage stage = ShaderStage::Vertex;
  std::string debugName;
  // Vertex shaders: the input locations the SPIR-V declares. Pipelines pass only those attributes, so a
  // vertex layout shared by several pipelines does not feed a shader inputs it never reads.
  std::vector<uint32_t> inputLocations;
};

struct VulkanPipeline : common::PipelineInterface {
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
};

struct VulkanQueryPool {
  VkQueryPool pool = VK_NULL_HANDLE;
  uint32_t count = 0;
  std::vector<uint8_t> written;  // set when a submitted list wrote the query
  uint32_t size() const { return count; }
};

class VulkanDevice final : public Device {
 public:
  VulkanDevice(LogCallback log);
  ~VulkanDevice() override;

  // Own mode: creates the instance and device. Adopted mode: wraps the host's.
  Status createOwn(const VulkanDeviceDesc& desc);
  Status adopt(const VulkanHostDevice& host);

  const DeviceInfo& info() const override { return info_; }

  Result<BufferHandle> createBuffer(const BufferDesc& desc, std::span<const std::byte> initialData) override;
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

  void setLogCallback(LogCallback callback) override { log_ = std::move(callback); }

  // -- host recording (vulkan_device.h) --
  Result<uint64_t> recordInto(CommandList& list, VkCommandBuffer commandBuffer);
  void releaseRecorded(uint64_t serial);
  Result<TextureHandle> importImage(const HostImage& image);

  // -- backend internals --
  static constexpr LimitNames kLimitNames{"device",
                                          "maxImageDimension2D",
                                          "maxVertexInputAttributes",
                                          "maxVertexInputBindingStride",
                                          "maxComputeWorkGroupCount",
                                          "the device's label limit",
                                          "the device's label limit"};
  VkDevice vk() const { return device_; }
  const Limits& limits() const { return limits_; }
  const DebugUtils& debugUtils() const { return debug_; }
  uint32_t validationMessages() const { return debug_.messageCount(); }
  void log(LogLevel level, MessageId id, std::string_view text) const { emitLog(log_, level, id, text); }
  const VkAllocationCallbacks* allocator() const { return allocator_; }

  // Null for null or stale handles.
  VulkanBuffer* object(BufferHandle h) { return buffers_.get(h); }
  VulkanTexture* object(TextureHandle h) { return textures_.get(h); }
  VulkanSampler* object(SamplerHandle h) { return samplers_.get(h); }
  VulkanShader* object(ShaderHandle h) { return shaders_.get(h); }
  VulkanPipeline* object(PipelineHandle h) { return pipelines_.get(h); }
  VulkanQueryPool* object(QueryPoolHandle h) { return queryPools_.get(h); }
  const VulkanTexture* object(TextureHandle h) const { return textures_.get(h); }

  // Device memory of a type with `required` properties (and `preferred` ones when some type has them).
  Result<VkDeviceMemory> allocate(const VkMemoryRequirements& requirements, VkMemoryPropertyFlags required,
                                  VkMemoryPropertyFlags preferred, const std::string& what,
                                  bool* coherent = nullptr);
  // A host-visible, coherent buffer of `size` bytes, mapped (staging uploads, transient uniform memory).
  Result<HostBuffer> createHostBuffer(uint64_t size, VkBufferUsageFlags usage, const std::string& what);
  void destroyHostBuffer(HostBuffer& buffer);

 private:
  Status initialiseCommon();
  Status checkLost() const;
  // Marks the device lost when `status` reports it; returns `status`.
  Status noteLoss(Status status);
  void reportStale(const char* kind, bool wasIssued) const;
  // Validates a submitted or host-recorded list: same device, sealed without error, every handle alive.
  Result<const common::RecordedList*> prepareList(CommandList& list, const char* call);
  // Runs `record` in a one-shot command buffer on the queue and waits for it (load-time transfers).
  Status runOneShot(const std::string& what, const std::function<void(VkCommandBuffer)>& record);
  Result<VkImageView> createView(VkImage image, Format format, uint32_t baseMip, uint32_t mipCount,
                                 const std::string& name);
  // Finished submissions are kept for reuse (recycle); destroyed objects they used are freed.
  Status retireFinished(bool wait);
  // Destroys what the submission holds.
  void retire(Submission& submission);
  // A finished submission's command buffer, fence, transient buffer and descriptor pools, reset and kept for
  // the next submission (at most kSpareSubmissions of them; the rest are retired).
  void recycle(Submission& submission);
  // A kept submission, or an empty one when none is kept.
  Submission takeSpare();
  // Vulkan objects a destroy() released, freed once every submission recorded before it has finished.
  void deferDestroy(std::function<void()> destroyer);
  void freeGarbage(uint64_t completedSerial);
  void destroyAll();

  LogCallback log_;
  DeviceInfo info_;
  Limits limits_;
  DebugUtils debug_;
  bool lost_ = false;
  bool ownsDevice_ = false;

  VkInstance instance_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queueFamily_ = 0;
  const VkAllocationCallbacks* allocator_ = nullptr;
  VkPhysicalDeviceMemoryProperties memory_{};
  VkPhysicalDeviceFeatures enabled_{};  // what the device was created with
  VkCommandPool commandPool_ = VK_NULL_HANDLE;

  detail::HandlePool<BufferHandle, VulkanBuffer> buffers_;
  detail::HandlePool<TextureHandle, VulkanTexture> textures_;
  detail::HandlePool<SamplerHandle, VulkanSampler> samplers_;
  detail::HandlePool<ShaderHandle, VulkanShader> shaders_;
  detail::HandlePool<PipelineHandle, VulkanPipeline> pipelines_;
  detail::HandlePool<QueryPoolHandle, VulkanQueryPool> queryPools_;

  uint64_t nextSerial_ = 1;         // serial of the next submit or recordInto
  std::deque<Submission> pending_;  // in serial order
  // Enough for the frames a host keeps in flight; more would only hold memory.
  static constexpr size_t kSpareSubmissions = 4;
  std::vector<Submission> spare_;
  struct Garbage {
    uint64_t serial;  // free once every submission up to this serial has finished
    std::function<void()> destroy;
  };
  std::vector<Garbage> garbage_;
};

using common::findObject;

// A command list is the shared recorder over the device's objects; execute.cpp translates what it recorded.
using VulkanCommandList = common::DeviceCommandList<VulkanDevice>;
using common::RecordedList;
namespace cmd = common::cmd;

}  // namespace dermis::rhi::vulkan
