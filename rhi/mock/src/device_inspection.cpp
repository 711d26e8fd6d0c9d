// What tests read back from the mock: the stream, the faults, accounting and tracked states; and the
// switches of fault injection.
#include <string>

#include "dermis/rhi/mock/mock_device.h"
#include "mock_state.h"

namespace dermis::rhi::mock {

std::string toString(const ValidationFault& fault) {
  // Built with append(): GCC 12 reports a false -Wrestrict on chained operator+ starting from a literal.
  std::string out = "#";
  out.append(std::to_string(fault.callIndex));
  if (fault.list != 0) out.append(" list#").append(std::to_string(fault.list));
  out.append(" [").append(std::to_string(uint32_t(fault.id))).append(" ").append(messageIdName(fault.id));
  return out.append("] ").append(fault.message);
}

const std::vector<RecordedCall>& MockDevice::calls() const {
  return state_->calls;
}

void MockDevice::clearCalls() {
  state_->clearCalls();
}

std::string MockDevice::dump() const {
  std::string out;
  for (const RecordedCall& call : state_->calls) out += toString(call) + "\n";
  return out;
}

const std::vector<ValidationFault>& MockDevice::faults() const {
  return state_->faults;
}

size_t MockDevice::countFaults(MessageId id) const {
  size_t n = 0;
  for (const ValidationFault& fault : state_->faults) n += fault.id == id ? 1 : 0;
  return n;
}

std::string MockDevice::dumpFaults() const {
  std::string out;
  for (const ValidationFault& fault : state_->faults) out += toString(fault) + "\n";
  return out;
}

void MockDevice::setFaultInjection(const FaultInjection& faults) {
  state_->injection = faults;
  state_->allocationsSinceArmed = 0;
  state_->submitsSinceArmed = 0;
}

void MockDevice::loseDevice() {
  state_->loseDevice();
}

bool MockDevice::isLost() const {
  return state_->lost;
}

LiveObjectCounts MockDevice::liveObjects() const {
  const MockState& s = *state_;
  return {s.buffers.liveCount(), s.textures.liveCount(),  s.samplers.liveCount(),
          s.shaders.liveCount(), s.pipelines.liveCount(), s.queryPools.liveCount()};
}

uint64_t MockDevice::liveTextureBytes() const {
  return state_->textureBytes;
}

uint64_t MockDevice::liveBufferBytes() const {
  return state_->bufferBytes;
}

uint64_t MockDevice::peakBytes() const {
  return state_->peakBytes;
}

void MockDevice::resetPeakBytes() {
  state_->peakBytes = state_->textureBytes + state_->bufferBytes;
}

std::vector<TextureDesc> MockDevice::liveTextures() const {
  std::vector<TextureDesc> out;
  state_->textures.forEach([&](TextureHandle, const TextureRecord& t) { out.push_back(t.desc); });
  return out;
}

std::vector<BufferDesc> MockDevice::liveBuffers() const {
  std::vector<BufferDesc> out;
  state_->buffers.forEach([&](BufferHandle, const BufferRecord& b) { out.push_back(b.desc); });
  return out;
}

ResourceState MockDevice::state(TextureHandle texture) const {
  const TextureRecord* t = state_->textures.get(texture);
  return t ? t->state : ResourceState::Undefined;
}

ResourceState MockDevice::state(BufferHandle buffer) const {
  const BufferRecord* b = state_->buffers.get(buffer);
  return b ? b->state : ResourceState::Undefined;
}

}  // namespace dermis::rhi::mock
