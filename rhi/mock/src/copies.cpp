// Copy commands: usage, ranges, formats and states, and the data operations they leave for submit.
#include <string>

#include "mock_command_list.h"

namespace dermis::rhi::mock {
namespace {

std::string rangeText(uint64_t offset, uint64_t size) {
  // Built with append(): GCC 12 reports a false -Wrestrict on chained operator+ starting from a literal.
  std::string text = "[";
  text.append(std::to_string(offset)).append(", ").append(std::to_string(offset)).append(" + ");
  return text.append(std::to_string(size)).append(")");
}

// Overflow-safe: offset + size <= total.
bool fits(uint64_t offset, uint64_t size, uint64_t total) {
  return offset <= total && size <= total - offset;
}

}  // namespace

void MockCommandList::copyBuffer(BufferHandle src, uint64_t srcOffset, BufferHandle dst, uint64_t dstOffset,
                                 uint64_t size) {
  const Ref<BufferHandle> srcRef = state_->ref(src);
  const Ref<BufferHandle> dstRef = state_->ref(dst);
  const uint64_t seq = record(CopyBufferCall{0, srcRef, srcOffset, dstRef, dstOffset, size});
  if (!passes(checkOutsideRenderPass(pass_.has_value(), "copyBuffer"), seq)) return;
  const BufferRecord* s = resolve(src, "copyBuffer source", seq);
  const BufferRecord* d = resolve(dst, "copyBuffer destination", seq);
  if (!s || !d) return;
  bool valid = true;
  auto check = [&](bool ok, MessageId id, const std::string& message) {
    if (!ok) fault(id, message, seq);
    valid = valid && ok;
  };
  check(hasFlag(s->desc.usage, BufferUsage::CopySrc), MessageId::CmdWrongUsage,
        "copyBuffer: source " + describe(srcRef) + " lacks CopySrc usage (has " +
            bufferUsageString(s->desc.usage) + ")");
  check(hasFlag(d->desc.usage, BufferUsage::CopyDst), MessageId::CmdWrongUsage,
        "copyBuffer: destination " + describe(dstRef) + " lacks CopyDst usage (has " +
            bufferUsageString(d->desc.usage) + ")");
  valid = passes(checkCopySize(size), seq) && valid;
  check(fits(srcOffset, size, s->desc.size), MessageId::CmdCopyOutOfRange,
        "copyBuffer: source range " + rangeText(srcOffset, size) + " exceeds " + describe(srcRef) + " of " +
            std::to_string(s->desc.size) + " bytes");
  check(fits(dstOffset, size, d->desc.size), MessageId::CmdCopyOutOfRange,
        "copyBuffer: destination range " + rangeText(dstOffset, size) + " exceeds " + describe(dstRef) +
            " of " + std::to_string(d->desc.size) + " bytes");
  if (src == dst) {
    check(srcOffset + size <= dstOffset || dstOffset + size <= srcOffset, MessageId::CmdBadArgument,
          "copyBuffer: source and destination ranges of " + describe(srcRef) + " overlap");
    // One buffer has one state; copying within it can only be checked as being in either copy state.
    requireState(src, {ResourceState::CopySrc, ResourceState::CopyDst}, seq,
                 "copyBuffer: " + describe(srcRef));
  } else {
    requireState(src, StateNeed::of(ResourceState::CopySrc), seq, "copyBuffer: source " + describe(srcRef));
    requireState(dst, StateNeed::of(ResourceState::CopyDst), seq,
                 "copyBuffer: destination " + describe(dstRef));
  }
  if (valid) ops_.push_back(CopyBufferOp{src, srcOffset, dst, dstOffset, size});
}

void MockCommandList::updateBuffer(BufferHandle dst, uint64_t offset, std::span<const std::byte> data) {
  const Ref<BufferHandle> dstRef = state_->ref(dst);
  const uint64_t seq =
      record(UpdateBufferCall{0, dstRef, offset, std::vector<std::byte>(data.begin(), data.end())});
  if (!passes(checkOutsideRenderPass(pass_.has_value(), "updateBuffer"), seq)) return;
  const BufferRecord* d = resolve(dst, "updateBuffer destination", seq);
  if (!d) return;
  bool valid = true;
  auto check = [&](bool ok, MessageId id, const std::string& message) {
    if (!ok) fault(id, message, seq);
    valid = valid && ok;
  };
  check(hasFlag(d->desc.usage, BufferUsage::CopyDst), MessageId::CmdWrongUsage,
        "updateBuffer: destination " + describe(dstRef) + " lacks CopyDst usage (has " +
            bufferUsageString(d->desc.usage) + ")");
  check(!data.empty() && data.size() <= CommandList::kMaxUpdateBufferBytes, MessageId::CmdBadArgument,
        "updateBuffer: " + std::to_string(data.size()) + " bytes is outside 1.." +
            std::to_string(CommandList::kMaxUpdateBufferBytes));
  check(fits(offset, data.size(), d->desc.size), MessageId::CmdCopyOutOfRange,
        "updateBuffer: range " + rangeText(offset, data.size()) + " exceeds " + describe(dstRef) + " of " +
            std::to_string(d->desc.size) + " bytes");
  requireState(dst, StateNeed::of(ResourceState::CopyDst), seq,
               "updateBuffer: destination " + describe(dstRef));
  if (valid) ops_.push_back(UpdateBufferOp{dst, offset, std::vector<std::byte>(data.begin(), data.end())});
}

void MockCommandList::copyTextureToBuffer(TextureHandle src, uint32_t mipLevel, BufferHandle dst,
                                          uint64_t dstOffset) {
  const Ref<TextureHandle> srcRef = state_->ref(src);
  const Ref<BufferHandle> dstRef = state_->ref(dst);
  const uint64_t seq = record(CopyTextureToBufferCall{0, srcRef, mipLevel, dstRef, dstOffset});
  if (!passes(checkOutsideRenderPass(pass_.has_value(), "copyTextureToBuffer"), seq)) return;
  const TextureRecord* s = resolve(src, "copyTextureToBuffer source", seq);
  const BufferRecord* d = resolve(dst, "copyTextureToBuffer destination", seq);
  if (!s || !d) return;
  if (!hasFlag(s->desc.usage, TextureUsage::CopySrc))
    fault(MessageId::CmdWrongUsage,
          "copyTextureToBuffer: source " + describe(srcRef) + " lacks CopySrc usage (has " +
              textureUsageString(s->desc.usage) + ")",
          seq);
  if (!hasFlag(d->desc.usage, BufferUsage::CopyDst))
    fault(MessageId::CmdWrongUsage,
          "copyTextureToBuffer: destination " + describe(dstRef) + " lacks CopyDst usage (has " +
              bufferUsageString(d->desc.usage) + ")",
          seq);
  requireState(src, StateNeed::of(ResourceState::CopySrc), seq,
               "copyTextureToBuffer: source " + describe(srcRef));
  requireState(dst, StateNeed::of(ResourceState::CopyDst), seq,
               "copyTextureToBuffer: destination " + describe(dstRef));
  if (mipLevel >= s->desc.mipLevels) {
    fault(MessageId::CmdBadArgument,
          "copyTextureToBuffer: mip " + std::to_string(mipLevel) + " of " + describe(srcRef) +
              ", which has " + std::to_string(s->desc.mipLevels) + " levels",
          seq);
    return;
  }
  const uint64_t bytes = textureLevelBytes(s->desc.format, mipExtent(s->desc.width, mipLevel),
                                           mipExtent(s->desc.height, mipLevel));
  if (!fits(dstOffset, bytes, d->desc.size)) {
    fault(MessageId::CmdCopyOutOfRange,
          "copyTextureToBuffer: mip " + std::to_string(mipLevel) + " of " + describe(srcRef) + " is " +
              std::to_string(bytes) + " bytes; destination range " + rangeText(dstOffset, bytes) +
              " exceeds " + describe(dstRef) + " of " + std::to_string(d->desc.size) + " bytes",
          seq);
    return;
  }
  // Texture contents are not modelled, so the copied bytes read back as zeros.
  ops_.push_back(ZeroFillOp{dst, dstOffset, bytes, false});
}

void MockCommandList::copyTexture(TextureHandle src, TextureHandle dst) {
  const Ref<TextureHandle> srcRef = state_->ref(src);
  const Ref<TextureHandle> dstRef = state_->ref(dst);
  const uint64_t seq = record(CopyTextureCall{0, srcRef, dstRef});
  if (!passes(checkOutsideRenderPass(pass_.has_value(), "copyTexture"), seq)) return;
  const TextureRecord* s = resolve(src, "copyTexture source", seq);
  const TextureRecord* d = resolve(dst, "copyTexture destination", seq);
  if (!s || !d) return;
  if (src == dst) {
    fault(MessageId::CmdBadArgument, "copyTexture: source and destination are both " + describe(srcRef), seq);
    return;
  }
  if (!hasFlag(s->desc.usage, TextureUsage::CopySrc))
    fault(MessageId::CmdWrongUsage,
          "copyTexture: source " + describe(srcRef) + " lacks CopySrc usage (has " +
              textureUsageString(s->desc.usage) + ")",
          seq);
  if (!hasFlag(d->desc.usage, TextureUsage::CopyDst))
    fault(MessageId::CmdWrongUsage,
          "copyTexture: destination " + describe(dstRef) + " lacks CopyDst usage (has " +
              textureUsageString(d->desc.usage) + ")",
          seq);
  if (s->desc.format != d->desc.format)
    fault(MessageId::CmdFormatMismatch,
          "copyTexture: source " + describe(srcRef) + " is " + formatName(s->desc.format) + ", destination " +
              describe(dstRef) + " is " + formatName(d->desc.format),
          seq);
  // Whole textures are copied: every level of one size.
  auto extent = [](const TextureDesc& t) {
    return std::to_string(t.width) + "x" + std::to_string(t.height) + " with " + std::to_string(t.mipLevels) +
           " mip levels";
  };
  if (s->desc.width != d->desc.width || s->desc.height != d->desc.height ||
      s->desc.mipLevels != d->desc.mipLevels)
    fault(MessageId::CmdCopyOutOfRange,
          "copyTexture: source " + describe(srcRef) + " is " + extent(s->desc) + ", destination " +
              describe(dstRef) + " is " + extent(d->desc),
          seq);
  requireState(src, StateNeed::of(ResourceState::CopySrc), seq, "copyTexture: source " + describe(srcRef));
  requireState(dst, StateNeed::of(ResourceState::CopyDst), seq,
               "copyTexture: destination " + describe(dstRef));
  contents_.written(dst);
}

}  // namespace dermis::rhi::mock
