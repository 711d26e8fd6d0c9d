// Recorded commands: plain data, validated at record time (CommandRecorder) and translated by each backend's
// executor at submit. Large or variable-sized payloads (render pass descriptions, uniform bytes, label text)
// live in side tables of the list, so each command stays a few words.
#pragma once

#include <cstdint>
#include <variant>

#include "dermis/rhi/descriptions.h"

namespace dermis::rhi::common::cmd {

struct BeginRenderPass {
  uint32_t pass;  // index into RecordedList::passes
};
struct EndRenderPass {};
struct SetViewport {
  Viewport viewport;
};
struct SetScissor {
  Rect rect;
};
struct BindPipeline {
  PipelineHandle pipeline;
};
struct BindVertexBuffer {
  uint32_t slot;
  BufferHandle buffer;
  uint64_t offset;
};
struct BindIndexBuffer {
  BufferHandle buffer;
  IndexType type;
  uint64_t offset;
};
struct BindBufferRange {
  BindingType type;  // UniformBuffer or StorageBuffer
  uint32_t binding;
  BufferHandle buffer;
  uint64_t offset;
  uint64_t size;  // resolved at record time: never 0
};
struct BindTexture {
  uint32_t binding;
  TextureHandle texture;
  SamplerHandle sampler;
};
struct BindStorageTexture {
  uint32_t binding;
  TextureHandle texture;
  uint32_t mipLevel;
};
struct PushUniforms {
  uint32_t binding;
  uint32_t offset;  // into RecordedList::uniforms, aligned for the device's uniform offset alignment
  uint32_t size;
};
struct Draw {
  uint32_t vertexCount, instanceCount, firstVertex, firstInstance;
};
struct DrawIndexed {
  uint32_t indexCount, instanceCount, firstIndex;
  int32_t vertexOffset;
  uint32_t firstInstance;
};
struct Dispatch {
  uint32_t x, y, z;
};
struct UpdateBuffer {
  BufferHandle dst;
  uint64_t offset;
  uint32_t dataOffset, size;  // into RecordedList::updates
};
struct CopyBuffer {
  BufferHandle src;
  uint64_t srcOffset;
  BufferHandle dst;
  uint64_t dstOffset;
  uint64_t size;
};
struct CopyTextureToBuffer {
  TextureHandle src;
  uint32_t mipLevel;
  BufferHandle dst;
  uint64_t dstOffset;
};
struct CopyTexture {
  TextureHandle src, dst;
};
struct TransitionTexture {
  TextureHandle texture;
  ResourceState state;
};
struct TransitionBuffer {
  BufferHandle buffer;
  ResourceState state;
};
struct WriteTimestamp {
  QueryPoolHandle pool;
  uint32_t index;
};
struct BeginDebugLabel {
  uint32_t offset, size;  // into RecordedList::labels
};
struct EndDebugLabel {};

using Command =
    std::variant<BeginRenderPass, EndRenderPass, SetViewport, SetScissor, BindPipeline, BindVertexBuffer,
                 BindIndexBuffer, BindBufferRange, BindTexture, BindStorageTexture, PushUniforms, Draw,
                 DrawIndexed, Dispatch, UpdateBuffer, CopyBuffer, CopyTextureToBuffer, CopyTexture,
                 TransitionTexture, TransitionBuffer, WriteTimestamp, BeginDebugLabel, EndDebugLabel>;

}  // namespace dermis::rhi::common::cmd
