// Data transfer, execution and readback: host writes, submit (device-side checks, then the list's own),
// waitIdle, and reads that must wait for the GPU work that wrote them.
#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

#include "dermis/rhi/mock/mock_device.h"
#include "mock_command_list.h"
#include "mock_state.h"

namespace dermis::rhi::mock {
namespace {

bool fits(uint64_t offset, uint64_t size, uint64_t total) {
  return offset <= total && size <= total - offset;
}

std::string rangeText(uint64_t offset, uint64_t size) {
  return "range at offset " + std::to_string(offset) + " of " + std::to_string(size) + " bytes";
}

}  // namespace

Status MockDevice::writeBuffer(BufferHandle buffer, uint64_t offset, std::span<const std::byte> data) {
  MockState& s = *state_;
  const uint64_t seq = s.record(WriteBufferCall{s.ref(buffer), offset, data.size()});
  if (s.lost) return s.failLost(seq, "writeBuffer");
  if (std::optional<Problem> problem = s.handleProblem(buffer, "writeBuffer", MessageId::HandleStale))
    return s.failCall(seq, problem->id, std::move(problem->message));
  BufferRecord& b = *s.buffers.get(buffer);
  if (!fits(offset, data.size(), b.desc.size))
    return s.failCall(seq, MessageId::BufferOutOfRange,
                      "writeBuffer: " + rangeText(offset, data.size()) + " exceeds " +
                          describe(s.ref(buffer)) + " of " + std::to_string(b.desc.size) + " bytes");
  if (!data.empty()) std::memcpy(materialize(b).data() + offset, data.data(), data.size());
  return okStatus();
}

Status MockDevice::writeTexture(TextureHandle texture, uint32_t mipLevel, std::span<const std::byte> data) {
  MockState& s = *state_;
  const uint64_t seq = s.record(WriteTextureCall{s.ref(texture), mipLevel, data.size()});
  if (s.lost) return s.failLost(seq, "writeTexture");
  if (std::optional<Problem> problem = s.handleProblem(texture, "writeTexture", MessageId::HandleStale))
    return s.failCall(seq, problem->id, std::move(problem->message));
  TextureRecord& t = *s.textures.get(texture);
  const std::string name = describe(s.ref(texture));
  if (mipLevel >= t.desc.mipLevels)
    return s.failCall(seq, MessageId::TextureBadMip,
                      "writeTexture: mip " + std::to_string(mipLevel) + " of " + name + ", which has " +
                          std::to_string(t.desc.mipLevels) + " levels");
  const uint32_t width = mipExtent(t.desc.width, mipLevel);
  const uint32_t height = mipExtent(t.desc.height, mipLevel);
  const uint64_t expected = textureLevelBytes(t.desc.format, width, height);
  if (data.size() != expected)
    return s.failCall(seq, MessageId::TextureUploadSize,
                      "writeTexture: " + std::to_string(data.size()) + " bytes for mip " +
                          std::to_string(mipLevel) + " of " + name + ", which is " +
                          std::to_string(expected) + " (" + std::to_string(width) + "x" +
                          std::to_string(height) + " " + formatName(t.desc.format) + ")");
  t.defined = true;
  return okStatus();
}

Status MockDevice::submit(CommandList& list) {
  MockState& s = *state_;
  auto* mock = dynamic_cast<MockCommandList*>(&list);
  const ListId id = mock && mock->owner() == &s ? mock->id() : 0;
  const uint64_t seq = s.record(SubmitCall{id});
  if (s.lost) return s.failLost(seq, "submit");
  if (id == 0)
    return s.failCall(seq, MessageId::HandleStale, "submit: the command list was not created by this device");
  const std::string subject = "submit list#" + std::to_string(id);
  if (mock->submitted())
    return s.failCall(seq, MessageId::CmdListReused,
                      subject + ": the list was submitted before; record a new one", id);
  Status status = mock->execute(seq);
  if (!status.ok()) {
    s.setCallError(seq, MessageId(status.error().id));
    return status;
  }
  ++s.submitsSinceArmed;
  if (s.injection.loseDeviceAfterSubmits != 0 && s.submitsSinceArmed >= s.injection.loseDeviceAfterSubmits)
    s.loseDevice();
  return okStatus();
}

Status MockDevice::waitIdle() {
  MockState& s = *state_;
  const uint64_t seq = s.record(WaitIdleCall{});
  if (s.lost) return s.failLost(seq, "waitIdle");
  s.waitedSubmits = s.executedSubmits;
  return okStatus();
}

Status MockDevice::readBuffer(BufferHandle buffer, uint64_t offset, std::span<std::byte> out) {
  MockState& s = *state_;
  const uint64_t seq = s.record(ReadBufferCall{s.ref(buffer), offset, out.size()});
  if (s.lost) return s.failLost(seq, "readBuffer");
  if (std::optional<Problem> problem = s.handleProblem(buffer, "readBuffer", MessageId::HandleStale))
    return s.failCall(seq, problem->id, std::move(problem->message));
  const BufferRecord& b = *s.buffers.get(buffer);
  const std::string name = describe(s.ref(buffer));
  if (!hasFlag(b.desc.usage, BufferUsage::Readback))
    return s.failCall(
        seq, MessageId::BufferNotReadable,
        "readBuffer: " + name + " lacks Readback usage (has " + bufferUsageString(b.desc.usage) + ")");
  if (!fits(offset, out.size(), b.desc.size))
    return s.failCall(seq, MessageId::BufferOutOfRange,
                      "readBuffer: " + rangeText(offset, out.size()) + " exceeds " + name + " of " +
                          std::to_string(b.desc.size) + " bytes");
  if (b.lastGpuWrite > s.waitedSubmits)
    return s.failCall(
        seq, MessageId::BufferNotReadable,
        "readBuffer: " + name + " was written by GPU work not yet waited for; call waitIdle first");
  if (b.bytes.empty())
    std::fill(out.begin(), out.end(), std::byte{0});
  else if (!out.empty())
    std::memcpy(out.data(), b.bytes.data() + offset, out.size());
  return okStatus();
}

Result<std::vector<uint64_t>> MockDevice::readTimestamps(QueryPoolHandle pool, uint32_t first,
                                                         uint32_t count) {
  MockState& s = *state_;
  const uint64_t seq = s.record(ReadTimestampsCall{s.ref(pool), first, count});
  if (s.lost) return s.failLost(seq, "readTimestamps");
  if (std::optional<Problem> problem = s.handleProblem(pool, "readTimestamps", MessageId::HandleStale))
    return s.failCall(seq, problem->id, std::move(problem->message));
  const QueryPoolRecord& p = *s.queryPools.get(pool);
  const std::string name = describe(s.ref(pool));
  if (!fits(first, count, p.values.size()))
    return s.failCall(seq, MessageId::QueryPoolInvalid,
                      "readTimestamps: queries " + std::to_string(first) + " to " +
                          std::to_string(uint64_t(first) + count) + " exceed " + name + " of " +
                          std::to_string(p.values.size()));
  if (p.lastGpuWrite > s.waitedSubmits)
    return s.failCall(
        seq, MessageId::QueryNotReady,
        "readTimestamps: " + name + " was written by GPU work not yet waited for; call waitIdle first");
  std::vector<uint64_t> values(p.values.begin() + first, p.values.begin() + first + count);
  for (uint32_t i = 0; i < count; ++i)
    if (values[i] == 0)
      return s.failCall(
          seq, MessageId::QueryNotReady,
          "readTimestamps: query " + std::to_string(first + i) + " of " + name + " was never written");
  return values;
}

}  // namespace dermis::rhi::mock
