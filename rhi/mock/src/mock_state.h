// Everything a mock device knows, shared by the device and its command lists: objects, the recorded
// stream, faults, fault injection and memory accounting.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "dermis/rhi/mock/mock_device.h"
#include "dermis/rhi/validation/device_limits.h"
#include "dermis/rhi/validation/error_codes.h"
#include "registry.h"

namespace dermis::rhi::mock {

struct BufferRecord {
  BufferDesc desc;
  std::vector<std::byte> bytes;
  ResourceState state = ResourceState::Undefined;
  uint64_t lastGpuWrite = 0;  // number of the executed submit that last wrote it; 0: none
};

struct TextureRecord {
  TextureDesc desc;
  uint64_t bytes = 0;
  ResourceState state = ResourceState::Undefined;
  bool defined = false;  // contents were uploaded or written by GPU work (and not discarded since)
};

struct SamplerRecord {
  SamplerDesc desc;
};

struct ShaderRecord {
  ShaderStage stage = ShaderStage::Vertex;
};

enum class PipelineKind : uint8_t { Graphics, Compute };

struct PipelineRecord {
  PipelineKind kind = PipelineKind::Graphics;
  std::vector<BindingSlot> bindings;
  std::vector<Format> colorFormats;
  Format depthFormat = Format::Undefined;
  size_t vertexBufferCount = 0;
};

struct QueryPoolRecord {
  std::vector<uint64_t> values;  // nanoseconds; 0: not written
  uint64_t lastGpuWrite = 0;
};

// A fault found by a check, before it is reported.
struct Problem {
  MessageId id = MessageId::None;
  std::string message;
};

// Buffers get their bytes on first write, so accounting tests can create large buffers cheaply; until then
// their contents read as zeros.
inline std::vector<std::byte>& materialize(BufferRecord& buffer) {
  if (buffer.bytes.empty()) buffer.bytes.resize(size_t(buffer.desc.size));
  return buffer.bytes;
}

template <class H>
constexpr const char* handleKindName() {
  if constexpr (std::is_same_v<H, BufferHandle>) return "buffer";
  if constexpr (std::is_same_v<H, TextureHandle>) return "texture";
  if constexpr (std::is_same_v<H, SamplerHandle>) return "sampler";
  if constexpr (std::is_same_v<H, ShaderHandle>) return "shader";
  if constexpr (std::is_same_v<H, PipelineHandle>) return "pipeline";
  if constexpr (std::is_same_v<H, QueryPoolHandle>) return "timestamp pool";
}

// "texture 'light'", or "texture#3" for an unnamed object, or "null texture": how messages name objects.
template <class H>
std::string describe(const Ref<H>& ref) {
  if (!ref.name.empty()) return std::string(handleKindName<H>()) + " '" + ref.name + "'";
  if (ref.handle.isNull()) return std::string("null ") + handleKindName<H>();
  return std::string(handleKindName<H>()) + "#" + std::to_string(ref.handle.index);
}

class MockState {
 public:
  explicit MockState(const MockDeviceDesc& desc);

  // -- objects --
  Registry<BufferHandle, BufferRecord> buffers;
  Registry<TextureHandle, TextureRecord> textures;
  Registry<SamplerHandle, SamplerRecord> samplers;
  Registry<ShaderHandle, ShaderRecord> shaders;
  Registry<PipelineHandle, PipelineRecord> pipelines;
  Registry<QueryPoolHandle, QueryPoolRecord> queryPools;

  template <class H>
  auto& registry() {
    if constexpr (std::is_same_v<H, BufferHandle>) return (buffers);
    if constexpr (std::is_same_v<H, TextureHandle>) return (textures);
    if constexpr (std::is_same_v<H, SamplerHandle>) return (samplers);
    if constexpr (std::is_same_v<H, ShaderHandle>) return (shaders);
    if constexpr (std::is_same_v<H, PipelineHandle>) return (pipelines);
    if constexpr (std::is_same_v<H, QueryPoolHandle>) return (queryPools);
  }
  template <class H>
  const auto& registry() const {
    return const_cast<MockState*>(this)->registry<H>();
  }
  template <class H>
  Ref<H> ref(H handle) const {
    return Ref<H>{handle, registry<H>().name(handle)};
  }

  // Why `handle` cannot be used by `subject` ("writeTexture"), or nothing when it is live. Destroyed handles
  // get `destroyedId`: HandleStale for device calls, CmdUseAfterDestroy for commands.
  template <class H>
  std::optional<Problem> handleProblem(H handle, const std::string& subject, MessageId destroyedId) const {
    switch (registry<H>().status(handle)) {
      case HandleStatus::Live:
        return std::nullopt;
      case HandleStatus::Null:
        return Problem{MessageId::HandleNull, subject + ": " + describe(ref(handle))};
      case HandleStatus::Destroyed:
        return Problem{destroyedId, subject + ": " + describe(ref(handle)) + " was destroyed"};
      case HandleStatus::Foreign:
        return Problem{MessageId::HandleStale,
                       subject + ": " + describe(ref(handle)) + " was not created by this device"};
    }
    return std::nullopt;
  }

  // -- the stream: calls are numbered by a sequence that survives clearCalls() --
  uint64_t record(RecordedCall call);
  // The call recorded as `seq`, if it is still in the stream and of type T.
  template <class T>
  T* callAt(uint64_t seq) {
    if (seq < clearedCalls || seq - clearedCalls >= calls.size()) return nullptr;
    return std::get_if<T>(&calls[size_t(seq - clearedCalls)]);
  }
  // Sets the `error` of a device call recorded as `seq` (if still in the stream).
  void setCallError(uint64_t seq, MessageId error);
  void clearCalls();

  // Records a usage fault about call `seq` and logs it at Error.
  void report(MessageId id, std::string message, uint64_t seq, ListId list);
  // Logs a condition that is not a usage fault (out of memory, device lost).
  void logError(MessageId id, std::string_view message) const;
  // Ends the device call recorded as `seq` with error `id`: reports it as a fault (logs it, for out of
  // memory; device-lost errors were logged once when the device was lost), marks the recorded call, and
  // returns the Error for the caller.
  Error failCall(uint64_t seq, MessageId id, std::string message, ListId list = 0);
  Error failLost(uint64_t seq, const char* call);

  // -- fault injection --
  // The error an allocation of `bytes` fails with under the injected conditions, or None.
  MessageId allocationFailure(uint64_t bytes);
  void loseDevice();

  // -- accounting --
  void addBytes(uint64_t textureBytes, uint64_t bufferBytes);
  void removeBytes(uint64_t textureBytes, uint64_t bufferBytes);

  DeviceInfo info;
  // What the shared rules (validation/command_rules.h) check against: info's texture size and compute group
  // size, and for the rest the least every OpenGL 4.5 context offers, so what passes here passes on any.
  DeviceLimits limits;
  static constexpr LimitNames kLimitNames{"device",          "maxTextureSize",           "maxVertexAttribs",
                                          "maxVertexStride", "maxComputeWorkGroupCount", "the label stack",
                                          "the label stack"};
  LogCallback log;
  FaultInjection injection;
  uint32_t allocationsSinceArmed = 0;
  uint32_t submitsSinceArmed = 0;
  bool lost = false;

  std::vector<RecordedCall> calls;
  uint64_t clearedCalls = 0;
  std::vector<ValidationFault> faults;

  uint64_t textureBytes = 0;
  uint64_t bufferBytes = 0;
  uint64_t peakBytes = 0;

  ListId nextListId = 1;
  uint64_t executedSubmits = 0;  // numbers GPU writes, for the readback-before-waitIdle check
  uint64_t waitedSubmits = 0;    // executedSubmits at the last waitIdle
  uint64_t clockNs = 0;          // fake GPU clock behind timestamps
};

}  // namespace dermis::rhi::mock
