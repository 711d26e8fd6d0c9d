// Recording as plain data. The validation layer checked each command before it got here.
#include "dermis/rhi/common/command_recorder.h"

#include <algorithm>

namespace dermis::rhi::common {

void CommandRecorder::beginRenderPass(const RenderPassDesc& desc) {
  record(cmd::BeginRenderPass{uint32_t(recorded_.passes.size())});
  recorded_.passes.push_back(desc);
}

void CommandRecorder::bindBufferRange(BindingType type, uint32_t binding, BufferHandle buffer,
                                      uint64_t offset, uint64_t size) {
  if (size == 0) size = bufferSize(buffer) - offset;
  record(cmd::BindBufferRange{type, binding, buffer, offset, size});
}

void CommandRecorder::bindUniformBuffer(uint32_t binding, BufferHandle buffer, uint64_t offset,
                                        uint64_t size) {
  bindBufferRange(BindingType::UniformBuffer, binding, buffer, offset, size);
}

void CommandRecorder::bindStorageBuffer(uint32_t binding, BufferHandle buffer, uint64_t offset,
                                        uint64_t size) {
  bindBufferRange(BindingType::StorageBuffer, binding, buffer, offset, size);
}

void CommandRecorder::pushUniforms(uint32_t binding, std::span<const std::byte> data) {
  // Aligned here, so the executor can bind each block straight out of one upload.
  std::vector<std::byte>& bytes = recorded_.uniforms;
  const uint64_t alignment = limits_.uniformAlignment;
  const uint64_t offset = (bytes.size() + alignment - 1) / alignment * alignment;
  bytes.resize(offset);
  bytes.insert(bytes.end(), data.begin(), data.end());
  record(cmd::PushUniforms{binding, uint32_t(offset), uint32_t(data.size())});
}

void CommandRecorder::updateBuffer(BufferHandle dst, uint64_t offset, std::span<const std::byte> data) {
  std::vector<std::byte>& bytes = recorded_.updates;
  record(cmd::UpdateBuffer{dst, offset, uint32_t(bytes.size()), uint32_t(data.size())});
  bytes.insert(bytes.end(), data.begin(), data.end());
}

void CommandRecorder::beginDebugLabel(std::string_view label) {
  // Cut to what the API takes in one message.
  const size_t size = std::min<size_t>(label.size(), limits_.maxDebugMessageLength - 1);
  record(cmd::BeginDebugLabel{uint32_t(recorded_.labels.size()), uint32_t(size)});
  recorded_.labels.append(label.substr(0, size));
}

}  // namespace dermis::rhi::common
