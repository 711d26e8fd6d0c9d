// Device::submit and recordInto: translate a validated list into a Vulkan command buffer. Recording already
// checked every command, so translation only maps: transitions become barriers from the state the device
// tracks, bindings become one descriptor set per draw or dispatch, and pushUniforms and updateBuffer bytes
// come from one transient host-visible buffer per submission.
#include <algorithm>
#include <bit>
#include <cstring>
#include <string>
#include <unordered_map>
#include <variant>

#include "barriers.h"
#include "formats.h"
#include "vk_device_impl.h"
#include "vk_util.h"

namespace dermis::rhi::vulkan {
namespace {

uint64_t alignUp(uint64_t value, uint64_t alignment) {
  return (value + alignment - 1) / alignment * alignment;
}

class Executor {
 public:
  Executor(VulkanDevice& device, const RecordedList& list, VkCommandBuffer commandBuffer,
           Submission& submission)
      : device_(device), list_(list), cb_(commandBuffer), submission_(submission) {}

  Status run() {
    DERMIS_TRY(uploadTransient());
    resetQueries();
    for (const cmd::Command& command : list_.commands) {
      Status status = std::visit([this](const auto& c) { return execute(c); }, command);
      if (!status) return status;
    }
    // Host reads (readBuffer, after waitIdle) see every write of the list.
    VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    barrier.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    barrier.srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
    barrier.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    barrier.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.memoryBarrierCount = 1;
    dependency.pMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(cb_, &dependency);
    return okStatus();
  }

 private:
  // Uniform blocks first (their offsets are already aligned), then the update bytes.
  Status uploadTransient() {
    const uint64_t alignment = device_.limits().uniformAlignment;
    updatesBase_ = alignUp(list_.uniforms.size(), alignment);
    const uint64_t size = updatesBase_ + list_.updates.size();
    if (size == 0) return okStatus();
    if (submission_.transient.size < size) {
      // Grown to a power of two, so a reused submission settles on a buffer that fits every frame.
      device_.destroyHostBuffer(submission_.transient);
      DERMIS_ASSIGN_OR_RETURN(
          submission_.transient,
          device_.createHostBuffer(std::bit_ceil(size),
                                   VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                   "transient uniforms and updates"));
    }
    if (!list_.uniforms.empty())
      std::memcpy(submission_.transient.mapped, list_.uniforms.data(), list_.uniforms.size());
    if (!list_.updates.empty())
      std::memcpy(submission_.transient.mapped + updatesBase_, list_.updates.data(), list_.updates.size());
    return okStatus();
  }

  // Queries must be reset before they are written; resets cannot go inside a render pass, so the list's
  // queries are all reset up front.
  void resetQueries() {
    for (const cmd::Command& command : list_.commands) {
      const auto* write = std::get_if<cmd::WriteTimestamp>(&command);
      if (!write) continue;
      vkCmdResetQueryPool(cb_, device_.object(write->pool)->pool, write->index, 1);
    }
  }

  void barrier(VulkanTexture& texture, ResourceState to) {
    const bool depth = formatInfo(texture.desc.format).isDepth;
    if (to ==
        ResourceState::Undefined) {  // contents may be discarded: the next barrier starts from UNDEFINED
      texture.state = to;
      texture.hostLayout = VK_IMAGE_LAYOUT_UNDEFINED;
      return;
    }
    if (!needsBarrier(texture.state, to) && !texture.hostLayout) return;
    const StateUse from = stateUse(texture.state, depth);
    const StateUse next = stateUse(to, depth);
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    // A host image in a layout of its own: the host's commands before ours may have used it any way.
    b.srcStageMask = texture.hostLayout ? VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT : from.stages;
    b.srcAccessMask = texture.hostLayout ? VK_ACCESS_2_MEMORY_WRITE_BIT : from.access;
    b.dstStageMask = next.stages;
    b.dstAccessMask = next.access;
    b.oldLayout = texture.hostLayout ? texture.hostLayout : from.layout;
    b.newLayout = next.layout;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = texture.image;
    b.subresourceRange = {aspectOf(texture.desc.format), 0, texture.desc.mipLevels, 0, 1};
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = 1;
    dependency.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cb_, &dependency);
    texture.state = to;
    texture.hostLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  }

  void barrier(VulkanBuffer& buffer, ResourceState to) {
    if (to == ResourceState::Undefined || !needsBarrier(buffer.state, to)) {
      buffer.state = to;
      return;
    }
    const StateUse from = stateUse(buffer.state, false);
    const StateUse next = stateUse(to, false);
    VkBufferMemoryBarrier2 b{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    b.srcStageMask = from.stages;
    b.srcAccessMask = from.access;
    b.dstStageMask = next.stages;
    b.dstAccessMask = next.access;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.buffer = buffer.buffer;
    b.size = VK_WHOLE_SIZE;
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.bufferMemoryBarrierCount = 1;
    dependency.pBufferMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cb_, &dependency);
    buffer.state = to;
  }

  // ---- render passes ----

  Status execute(const cmd::BeginRenderPass& c) {
    const RenderPassDesc& pass = list_.passes[c.pass];
    passLabel_ = !pass.debugName.empty();
    if (passLabel_) device_.debugUtils().beginLabel(cb_, pass.debugName);
    auto loadOp = [](LoadOp op) {
      return op == LoadOp::Load    ? VK_ATTACHMENT_LOAD_OP_LOAD
             : op == LoadOp::Clear ? VK_ATTACHMENT_LOAD_OP_CLEAR
                                   : VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    };
    auto storeOp = [](StoreOp op) {
      return op == StoreOp::Store ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
    };
    std::vector<VkRenderingAttachmentInfo> colors;
    uint32_t width = 0, height = 0;
    for (const ColorAttachment& color : pass.colors) {
      const VulkanTexture& texture = *device_.object(color.texture);
      VkRenderingAttachmentInfo info{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
      info.imageView = texture.mipViews[color.mipLevel];
      info.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
      info.loadOp = loadOp(color.load);
      info.storeOp = storeOp(color.store);
      std::memcpy(info.clearValue.color.float32, color.clearColor, sizeof(color.clearColor));
      colors.push_back(info);
      width = mipExtent(texture.desc.width, color.mipLevel);
      height = mipExtent(texture.desc.height, color.mipLevel);
    }
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    if (!pass.depth.texture.isNull()) {
      const VulkanTexture& texture = *device_.object(pass.depth.texture);
      depth.imageView = texture.mipViews[0];
      depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
      depth.loadOp = loadOp(pass.depth.load);
      depth.storeOp = storeOp(pass.depth.store);
      depth.clearValue.depthStencil = {pass.depth.clearDepth, 0};
      width = texture.desc.width;
      height = texture.desc.height;
    }
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, {width, height}};
    info.layerCount = 1;
    info.colorAttachmentCount = uint32_t(colors.size());
    info.pColorAttachments = colors.data();
    if (!pass.depth.texture.isNull()) info.pDepthAttachment = &depth;
    vkCmdBeginRendering(cb_, &info);
    // The whole attachment until the list sets otherwise, as the GL backend does.
    passWidth_ = width;
    passHeight_ = height;
    const VkViewport viewport{0, 0, float(width), float(height), 0.0f, 1.0f};
    vkCmdSetViewport(cb_, 0, 1, &viewport);
    const VkRect2D scissor{{0, 0}, {width, height}};
    vkCmdSetScissor(cb_, 0, 1, &scissor);
    return okStatus();
  }

  Status execute(const cmd::EndRenderPass&) {
    vkCmdEndRendering(cb_);
    if (passLabel_) device_.debugUtils().endLabel(cb_);
    passLabel_ = false;
    return okStatus();
  }

  Status execute(const cmd::SetViewport& c) {
    const Viewport& v = c.viewport;
    const VkViewport viewport{v.x, v.y, v.width, v.height, v.minDepth, v.maxDepth};
    vkCmdSetViewport(cb_, 0, 1, &viewport);
    return okStatus();
  }

  Status execute(const cmd::SetScissor& c) {
    // Vulkan wants a non-negative offset; the part left of or above the attachment draws nothing anyway.
    const int32_t x = std::max(c.rect.x, 0), y = std::max(c.rect.y, 0);
    const uint32_t width = uint32_t(std::max<int64_t>(int64_t(c.rect.width) - (x - c.rect.x), 0));
    const uint32_t height = uint32_t(std::max<int64_t>(int64_t(c.rect.height) - (y - c.rect.y), 0));
    const VkRect2D scissor{{x, y}, {width, height}};
    vkCmdSetScissor(cb_, 0, 1, &scissor);
    return okStatus();
  }

  // ---- state ----

  Status execute(const cmd::BindPipeline& c) {
    pipeline_ = device_.object(c.pipeline);
    vkCmdBindPipeline(cb_,
                      pipeline_->compute ? VK_PIPELINE_BIND_POINT_COMPUTE : VK_PIPELINE_BIND_POINT_GRAPHICS,
                      pipeline_->pipeline);
    dirty_ = true;
    return okStatus();
  }

  Status execute(const cmd::BindVertexBuffer& c) {
    const VkBuffer buffer = device_.object(c.buffer)->buffer;
    const VkDeviceSize offset = c.offset;
    vkCmdBindVertexBuffers(cb_, c.slot, 1, &buffer, &offset);
    return okStatus();
  }

  Status execute(const cmd::BindIndexBuffer& c) {
    vkCmdBindIndexBuffer(cb_, device_.object(c.buffer)->buffer, c.offset,
                         c.type == IndexType::UInt16 ? VK_INDEX_TYPE_UINT16 : VK_INDEX_TYPE_UINT32);
    return okStatus();
  }

  Status execute(const cmd::BindBufferRange& c) {
    bound_[c.binding] =
        Bound{c.type, device_.object(c.buffer)->buffer, c.offset, c.size, {}, VK_NULL_HANDLE, 0};
    dirty_ = true;
    return okStatus();
  }

  Status execute(const cmd::BindTexture& c) {
    bound_[c.binding] = Bound{
        BindingType::SampledTexture, VK_NULL_HANDLE, 0, 0, c.texture, device_.object(c.sampler)->sampler, 0};
    dirty_ = true;
    return okStatus();
  }

  Status execute(const cmd::BindStorageTexture& c) {
    bound_[c.binding] =
        Bound{BindingType::StorageTexture, VK_NULL_HANDLE, 0, 0, c.texture, VK_NULL_HANDLE, c.mipLevel};
    dirty_ = true;
    return okStatus();
  }

  Status execute(const cmd::PushUniforms& c) {
    bound_[c.binding] = Bound{
        BindingType::UniformBuffer, submission_.transient.buffer, c.offset, c.size, {}, VK_NULL_HANDLE, 0};
    dirty_ = true;
    return okStatus();
  }

  // ---- work ----

  // One descriptor set per draw or dispatch whose bindings changed: written from what is bound now.
  Status flushBindings() {
    if (!dirty_) return okStatus();
    dirty_ = false;
    if (pipeline_->bindings.empty()) return okStatus();
    DERMIS_ASSIGN_OR_RETURN(
        VkDescriptorSet set,
        submission_.descriptors.allocate(device_.vk(), device_.allocator(), pipeline_->setLayout));
    const size_t count = pipeline_->bindings.size();
    std::vector<VkWriteDescriptorSet> writes(count);
    std::vector<VkDescriptorBufferInfo> buffers(count);
    std::vector<VkDescriptorImageInfo> images(count);
    for (size_t i = 0; i < count; ++i) {
      const BindingSlot& slot = pipeline_->bindings[i];
      const Bound& bound = bound_.at(slot.binding);
      VkWriteDescriptorSet& write = writes[i];
      write = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
      write.dstSet = set;
      write.dstBinding = slot.binding;
      write.descriptorCount = 1;
      switch (slot.type) {
        case BindingType::UniformBuffer:
        case BindingType::StorageBuffer:
          buffers[i] = {bound.buffer, bound.offset, bound.size};
          write.descriptorType = slot.type == BindingType::UniformBuffer ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER
                                                                         : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
          write.pBufferInfo = &buffers[i];
          break;
        case BindingType::SampledTexture: {
          const VulkanTexture& texture = *device_.object(bound.texture);
          const VkImageLayout layout = texture.state == ResourceState::ShaderWrite
                                           ? VK_IMAGE_LAYOUT_GENERAL
                                           : VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
          images[i] = {bound.sampler, texture.view, layout};
          write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
          write.pImageInfo = &images[i];
          break;
        }
        case BindingType::StorageTexture: {
          const VulkanTexture& texture = *device_.object(bound.texture);
          images[i] = {VK_NULL_HANDLE, texture.mipViews[bound.mipLevel], VK_IMAGE_LAYOUT_GENERAL};
          write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
          write.pImageInfo = &images[i];
          break;
        }
      }
    }
    vkUpdateDescriptorSets(device_.vk(), uint32_t(writes.size()), writes.data(), 0, nullptr);
    vkCmdBindDescriptorSets(
        cb_, pipeline_->compute ? VK_PIPELINE_BIND_POINT_COMPUTE : VK_PIPELINE_BIND_POINT_GRAPHICS,
        pipeline_->layout, 0, 1, &set, 0, nullptr);
    return okStatus();
  }

  Status execute(const cmd::Draw& c) {
    DERMIS_TRY(flushBindings());
    vkCmdDraw(cb_, c.vertexCount, c.instanceCount, c.firstVertex, c.firstInstance);
    return okStatus();
  }

  Status execute(const cmd::DrawIndexed& c) {
    DERMIS_TRY(flushBindings());
    vkCmdDrawIndexed(cb_, c.indexCount, c.instanceCount, c.firstIndex, c.vertexOffset, c.firstInstance);
    return okStatus();
  }

  Status execute(const cmd::Dispatch& c) {
    DERMIS_TRY(flushBindings());
    vkCmdDispatch(cb_, c.x, c.y, c.z);
    return okStatus();
  }

  // ---- copies ----

  Status execute(const cmd::UpdateBuffer& c) {
    const VkBufferCopy region{updatesBase_ + c.dataOffset, c.offset, c.size};
    vkCmdCopyBuffer(cb_, submission_.transient.buffer, device_.object(c.dst)->buffer, 1, &region);
    return okStatus();
  }

  Status execute(const cmd::CopyBuffer& c) {
    const VkBufferCopy region{c.srcOffset, c.dstOffset, c.size};
    vkCmdCopyBuffer(cb_, device_.object(c.src)->buffer, device_.object(c.dst)->buffer, 1, &region);
    return okStatus();
  }

  static VkImageLayout copyLayout(const VulkanTexture& texture, VkImageLayout wanted) {
    // The state the list transitioned to decides the layout; GENERAL also serves copies.
    const VkImageLayout layout = stateUse(texture.state, formatInfo(texture.desc.format).isDepth).layout;
    return layout == VK_IMAGE_LAYOUT_GENERAL ? layout : wanted;
  }

  Status execute(const cmd::CopyTextureToBuffer& c) {
    const VulkanTexture& texture = *device_.object(c.src);
    VkBufferImageCopy region{};
    region.bufferOffset = c.dstOffset;
    region.imageSubresource = {aspectOf(texture.desc.format), c.mipLevel, 0, 1};
    region.imageExtent = {mipExtent(texture.desc.width, c.mipLevel),
                          mipExtent(texture.desc.height, c.mipLevel), 1};
    vkCmdCopyImageToBuffer(cb_, texture.image, copyLayout(texture, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL),
                           device_.object(c.dst)->buffer, 1, &region);
    return okStatus();
  }

  Status execute(const cmd::CopyTexture& c) {
    const VulkanTexture& src = *device_.object(c.src);
    const VulkanTexture& dst = *device_.object(c.dst);
    std::vector<VkImageCopy> regions;
    for (uint32_t level = 0; level < src.desc.mipLevels; ++level) {
      VkImageCopy region{};
      region.srcSubresource = region.dstSubresource = {aspectOf(src.desc.format), level, 0, 1};
      region.extent = {mipExtent(src.desc.width, level), mipExtent(src.desc.height, level), 1};
      regions.push_back(region);
    }
    vkCmdCopyImage(cb_, src.image, copyLayout(src, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL), dst.image,
                   copyLayout(dst, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL), uint32_t(regions.size()),
                   regions.data());
    return okStatus();
  }

  // ---- synchronisation and instrumentation ----

  Status execute(const cmd::TransitionTexture& c) {
    barrier(*device_.object(c.texture), c.state);
    return okStatus();
  }

  Status execute(const cmd::TransitionBuffer& c) {
    barrier(*device_.object(c.buffer), c.state);
    return okStatus();
  }

  Status execute(const cmd::WriteTimestamp& c) {
    VulkanQueryPool& pool = *device_.object(c.pool);
    vkCmdWriteTimestamp2(cb_, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool.pool, c.index);
    pool.written[c.index] = 1;
    return okStatus();
  }

  Status execute(const cmd::BeginDebugLabel& c) {
    device_.debugUtils().beginLabel(cb_, std::string_view(list_.labels).substr(c.offset, c.size));
    return okStatus();
  }

  Status execute(const cmd::EndDebugLabel&) {
    device_.debugUtils().endLabel(cb_);
    return okStatus();
  }

  struct Bound {
    BindingType type = BindingType::UniformBuffer;
    VkBuffer buffer = VK_NULL_HANDLE;
    uint64_t offset = 0, size = 0;
    TextureHandle texture;
    VkSampler sampler = VK_NULL_HANDLE;
    uint32_t mipLevel = 0;
  };

  VulkanDevice& device_;
  const RecordedList& list_;
  VkCommandBuffer cb_;
  Submission& submission_;
  uint64_t updatesBase_ = 0;
  const VulkanPipeline* pipeline_ = nullptr;
  std::unordered_map<uint32_t, Bound> bound_;
  bool dirty_ = true;
  bool passLabel_ = false;
  uint32_t passWidth_ = 0, passHeight_ = 0;
};

}  // namespace

Result<const RecordedList*> VulkanDevice::prepareList(CommandList& list, const char* call) {
  DERMIS_TRY(checkLost());
  auto* vkList = dynamic_cast<VulkanCommandList*>(&list);
  if (!vkList || &vkList->device() != this)
    return makeError(ErrorCode::InvalidArgument, MessageId::CmdBadArgument,
                     std::string(call) + ": the command list was created by another device");
  return &vkList->recorded();
}

Status VulkanDevice::submit(CommandList& list) {
  DERMIS_ASSIGN_OR_RETURN(const RecordedList* recorded, prepareList(list, "submit"));
  DERMIS_TRY(retireFinished(false));
  Submission submission = takeSpare();
  submission.serial = nextSerial_;
  Status status = okStatus();
  if (!submission.commandBuffer) {
    VkCommandBufferAllocateInfo allocateInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    allocateInfo.commandPool = commandPool_;
    allocateInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    allocateInfo.commandBufferCount = 1;
    status = check(vkAllocateCommandBuffers(device_, &allocateInfo, &submission.commandBuffer),
                   "vkAllocateCommandBuffers");
  }
  // The pool's buffers reset when they begin again (VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT).
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  if (status) status = check(vkBeginCommandBuffer(submission.commandBuffer, &begin), "vkBeginCommandBuffer");
  if (status) status = Executor(*this, *recorded, submission.commandBuffer, submission).run();
  if (status) status = check(vkEndCommandBuffer(submission.commandBuffer), "vkEndCommandBuffer");
  if (status && !submission.fence) {
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    status = check(vkCreateFence(device_, &fenceInfo, allocator_, &submission.fence), "vkCreateFence");
  }
  if (status) {
    VkCommandBufferSubmitInfo buffer{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    buffer.commandBuffer = submission.commandBuffer;
    VkSubmitInfo2 info{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    info.commandBufferInfoCount = 1;
    info.pCommandBufferInfos = &buffer;
    status = check(vkQueueSubmit2(queue_, 1, &info, submission.fence), "vkQueueSubmit2");
  }
  if (!status) {
    retire(submission);
    return noteLoss(status);
  }
  ++nextSerial_;
  pending_.push_back(std::move(submission));
  return okStatus();
}

Result<uint64_t> VulkanDevice::recordInto(CommandList& list, VkCommandBuffer commandBuffer) {
  if (!commandBuffer)
    return makeError(ErrorCode::InvalidArgument, MessageId::CmdBadArgument, "recordInto: no command buffer");
  DERMIS_ASSIGN_OR_RETURN(const RecordedList* recorded, prepareList(list, "recordInto"));
  DERMIS_TRY(retireFinished(false));
  Submission submission = takeSpare();
  // Host-recorded lists run in the host's command buffer and finish by its report, not by a fence.
  if (submission.fence) vkDestroyFence(device_, submission.fence, allocator_);
  if (submission.commandBuffer) vkFreeCommandBuffers(device_, commandPool_, 1, &submission.commandBuffer);
  submission.fence = VK_NULL_HANDLE;
  submission.commandBuffer = VK_NULL_HANDLE;
  submission.serial = nextSerial_;
  if (Status status = Executor(*this, *recorded, commandBuffer, submission).run(); !status) {
    // Commands already in the host's buffer cannot be taken back; the host must not submit it.
    retire(submission);
    return noteLoss(status).error();
  }
  ++nextSerial_;
  pending_.push_back(std::move(submission));
  return pending_.back().serial;
}

void VulkanDevice::releaseRecorded(uint64_t serial) {
  for (Submission& submission : pending_)
    if (!submission.commandBuffer && submission.serial <= serial) submission.released = true;
  (void)retireFinished(false);
}

Status VulkanDevice::retireFinished(bool wait) {
  Status status;
  for (auto it = pending_.begin(); it != pending_.end();) {
    bool finished = it->released;
    if (it->fence) {
      VkResult result = wait ? vkWaitForFences(device_, 1, &it->fence, VK_TRUE, UINT64_MAX)
                             : vkGetFenceStatus(device_, it->fence);
      if (result == VK_ERROR_DEVICE_LOST) {
        status = noteLoss(check(result, "waiting for a submission"));
        result = VK_SUCCESS;  // its resources are freed: nothing will finish on a lost device
      }
      finished = result == VK_SUCCESS;
      if (result != VK_SUCCESS && result != VK_NOT_READY && status)
        status = check(result, "vkGetFenceStatus");
    }
    if (!finished) {
      ++it;
      continue;
    }
    recycle(*it);
    it = pending_.erase(it);
  }
  uint64_t oldestPending = nextSerial_;
  for (const Submission& submission : pending_) oldestPending = std::min(oldestPending, submission.serial);
  freeGarbage(oldestPending - 1);
  return status;
}

void VulkanDevice::retire(Submission& submission) {
  if (submission.fence) vkDestroyFence(device_, submission.fence, allocator_);
  if (submission.commandBuffer) vkFreeCommandBuffers(device_, commandPool_, 1, &submission.commandBuffer);
  destroyHostBuffer(submission.transient);
  submission.descriptors.release(device_, allocator_);
  submission.fence = VK_NULL_HANDLE;
  submission.commandBuffer = VK_NULL_HANDLE;
}

void VulkanDevice::recycle(Submission& submission) {
  if (lost_ || spare_.size() >= kSpareSubmissions) return retire(submission);
  Status reset = submission.descriptors.reset(device_);
  if (reset && submission.fence) reset = check(vkResetFences(device_, 1, &submission.fence), "vkResetFences");
  if (!reset) return retire(submission);
  submission.released = false;
  spare_.push_back(std::move(submission));
  submission = Submission{};
}

Submission VulkanDevice::takeSpare() {
  if (spare_.empty()) return Submission{};
  Submission submission = std::move(spare_.back());
  spare_.pop_back();
  return submission;
}

void VulkanDevice::deferDestroy(std::function<void()> destroyer) {
  if (pending_.empty()) return destroyer();
  garbage_.push_back({nextSerial_ - 1, std::move(destroyer)});
}

void VulkanDevice::freeGarbage(uint64_t completedSerial) {
  auto done = [&](const Garbage& g) { return g.serial <= completedSerial; };
  for (Garbage& g : garbage_)
    if (done(g)) g.destroy();
  garbage_.erase(std::remove_if(garbage_.begin(), garbage_.end(), done), garbage_.end());
}

}  // namespace dermis::rhi::vulkan
