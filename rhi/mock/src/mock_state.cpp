#include "mock_state.h"

#include <algorithm>
#include <utility>

namespace dermis::rhi::mock {

namespace {

// The minimum maxima of the OpenGL 4.5 specification. Buffer offsets are checked against the base alignment
// of a std140 block (16 bytes) and of a std430 scalar (4), the least a device may ask; real devices may ask
// up to 256, which the interface does not report.
DeviceLimits limitsFor(const DeviceInfo& info) {
  DeviceLimits limits;
  limits.maxTextureSize = info.maxTextureSize;
  limits.maxDrawBuffers = 8;
  limits.maxVertexAttribs = 16;
  limits.maxVertexBindings = 16;
  limits.maxVertexStride = 2048;
  limits.maxVertexOffset = 2047;
  limits.maxTextureUnits = 80;
  limits.maxImageUnits = 8;
  limits.maxUniformBindings = 84;
  limits.maxStorageBindings = 8;
  limits.uniformAlignment = 16;
  limits.storageAlignment = 4;
  limits.maxComputeInvocations = info.maxComputeGroupSize;
  limits.maxComputeGroups = {65535, 65535, 65535};
  limits.maxAnisotropy = 16.0f;
  limits.maxDebugMessageLength = 1024;
  limits.maxDebugGroupDepth = 64;
  return limits;
}

}  // namespace

MockState::MockState(const MockDeviceDesc& desc) : info(desc.info), log(desc.log), injection(desc.faults) {
  info.backend = Backend::Mock;
  if (info.name.empty()) info.name = "Dermis mock device";
  if (info.version.empty()) info.version = "mock";
  limits = limitsFor(info);
}

uint64_t MockState::record(RecordedCall call) {
  calls.push_back(std::move(call));
  return clearedCalls + calls.size() - 1;
}

void MockState::setCallError(uint64_t seq, MessageId error) {
  if (seq < clearedCalls || seq - clearedCalls >= calls.size()) return;
  std::visit(
      [&](auto& call) {
        if constexpr (requires { call.error; }) call.error = error;
      },
      calls[seq - clearedCalls]);
}

void MockState::clearCalls() {
  clearedCalls += calls.size();
  calls.clear();
  faults.clear();
}

void MockState::report(MessageId id, std::string message, uint64_t seq, ListId list) {
  // A fault about a call recorded before clearCalls() points at the newest call (the submit finding it).
  const size_t index =
      seq >= clearedCalls ? size_t(seq - clearedCalls) : (calls.empty() ? 0 : calls.size() - 1);
  // Recorded before it is logged, so a log callback that looks at faults() sees it.
  faults.push_back({id, std::move(message), index, list});
  emitLog(log, LogLevel::Error, id, faults.back().message);
}

void MockState::logError(MessageId id, std::string_view message) const {
  emitLog(log, LogLevel::Error, id, message);
}

Error MockState::failCall(uint64_t seq, MessageId id, std::string message, ListId list) {
  if (id == MessageId::DeviceOutOfMemory)
    logError(id, message);
  else if (id != MessageId::DeviceLost)
    report(id, message, seq, list);
  setCallError(seq, id);
  return validationError(id, std::move(message));
}

Error MockState::failLost(uint64_t seq, const char* call) {
  return failCall(seq, MessageId::DeviceLost, std::string(call) + ": the device is lost");
}

MessageId MockState::allocationFailure(uint64_t bytes) {
  ++allocationsSinceArmed;
  if (injection.failAllocation != 0 && allocationsSinceArmed == injection.failAllocation)
    return MessageId::DeviceOutOfMemory;
  if (injection.memoryBudget != 0 && textureBytes + bufferBytes + bytes > injection.memoryBudget)
    return MessageId::DeviceOutOfMemory;
  return MessageId::None;
}

void MockState::loseDevice() {
  if (lost) return;
  lost = true;
  logError(MessageId::DeviceLost, "device lost (mock fault injection)");
}

void MockState::addBytes(uint64_t textureAdded, uint64_t bufferAdded) {
  textureBytes += textureAdded;
  bufferBytes += bufferAdded;
  peakBytes = std::max(peakBytes, textureBytes + bufferBytes);
}

void MockState::removeBytes(uint64_t textureRemoved, uint64_t bufferRemoved) {
  textureBytes -= textureRemoved;
  bufferBytes -= bufferRemoved;
}

}  // namespace dermis::rhi::mock
