// A command list records GPU work. Recording never fails loudly: the first problem is kept and returned by
// status() and by Device::submit(), so a host can record a whole frame and check once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <type_traits>

#include "dermis/rhi/descriptions.h"
#include "dermis/rhi/result.h"

namespace dermis::rhi {

class CommandList {
 public:
  virtual ~CommandList() = default;
  CommandList(const CommandList&) = delete;
  CommandList& operator=(const CommandList&) = delete;

  // The first recording error, or ok.
  virtual Status status() const = 0;

  // -- render passes (explicit load/store) --
  virtual void beginRenderPass(const RenderPassDesc& desc) = 0;
  virtual void endRenderPass() = 0;
  virtual void setViewport(const Viewport& viewport) = 0;
  virtual void setScissor(const Rect& rect) = 0;

  // -- state --
  virtual void bindPipeline(PipelineHandle pipeline) = 0;
  virtual void bindVertexBuffer(uint32_t slot, BufferHandle buffer, uint64_t offset = 0) = 0;
  virtual void bindIndexBuffer(BufferHandle buffer, IndexType type, uint64_t offset = 0) = 0;
  virtual void bindUniformBuffer(uint32_t binding, BufferHandle buffer, uint64_t offset = 0,
                                 uint64_t size = 0) = 0;
  virtual void bindStorageBuffer(uint32_t binding, BufferHandle buffer, uint64_t offset = 0,
                                 uint64_t size = 0) = 0;
  virtual void bindTexture(uint32_t binding, TextureHandle texture, SamplerHandle sampler) = 0;
  virtual void bindStorageTexture(uint32_t binding, TextureHandle texture, uint32_t mipLevel = 0) = 0;
  // Small per-draw constants (<= 4 KiB), copied at record time into transient uniform memory and bound
  // to `binding` as a std140 uniform block.
  virtual void pushUniforms(uint32_t binding, std::span<const std::byte> data) = 0;
  template <class T>
  requires std::is_trivially_copyable_v<T> &&
      (!std::is_convertible_v<const T&, std::span<const std::byte>>)void pushUniforms(uint32_t binding,
                                                                                      const T& value) {
    // Dynamic extent, so this resolves to the virtual overload rather than back to the template.
    pushUniforms(binding, std::span<const std::byte>(reinterpret_cast<const std::byte*>(&value), sizeof(T)));
  }

  // -- work --
  virtual void draw(uint32_t vertexCount, uint32_t instanceCount = 1, uint32_t firstVertex = 0,
                    uint32_t firstInstance = 0) = 0;
  virtual void drawIndexed(uint32_t indexCount, uint32_t instanceCount = 1, uint32_t firstIndex = 0,
                           int32_t vertexOffset = 0, uint32_t firstInstance = 0) = 0;
  virtual void dispatch(uint32_t groupsX, uint32_t groupsY = 1, uint32_t groupsZ = 1) = 0;

  // -- copies and readback --
  // Writes `data` (1 .. kMaxUpdateBufferBytes) into `dst` at `offset`, in command order: per-frame data such
  // as joint matrices. The bytes are copied when recorded. `dst` needs CopyDst usage and the CopyDst state.
  static constexpr uint64_t kMaxUpdateBufferBytes = 65536;
  virtual void updateBuffer(BufferHandle dst, uint64_t offset, std::span<const std::byte> data) = 0;
  virtual void copyBuffer(BufferHandle src, uint64_t srcOffset, BufferHandle dst, uint64_t dstOffset,
                          uint64_t size) = 0;
  // Copies a whole mip level, tightly packed rows, into a buffer (Readback usage to read it on the host).
  virtual void copyTextureToBuffer(TextureHandle src, uint32_t mipLevel, BufferHandle dst,
                                   uint64_t dstOffset) = 0;
  virtual void copyTexture(TextureHandle src, TextureHandle dst) = 0;

  // -- synchronisation --
  virtual void transition(TextureHandle texture, ResourceState state) = 0;
  virtual void transition(BufferHandle buffer, ResourceState state) = 0;

  // -- instrumentation --
  virtual void writeTimestamp(QueryPoolHandle pool, uint32_t index) = 0;
  virtual void beginDebugLabel(std::string_view label) = 0;
  virtual void endDebugLabel() = 0;

 protected:
  CommandList() = default;
};

// Opens a debug label for a scope.
class ScopedDebugLabel {
 public:
  ScopedDebugLabel(CommandList& list, std::string_view label) : list_(list) { list_.beginDebugLabel(label); }
  ~ScopedDebugLabel() { list_.endDebugLabel(); }
  ScopedDebugLabel(const ScopedDebugLabel&) = delete;
  ScopedDebugLabel& operator=(const ScopedDebugLabel&) = delete;

 private:
  CommandList& list_;
};

}  // namespace dermis::rhi
