// Render passes: attachment checks at begin (handles, usage, mip, sizes, states, loaded contents), the
// stores at end, and the "is this texture a target right now" question sampling checks ask.
#include <string>
#include <utility>

#include "mock_command_list.h"

namespace dermis::rhi::mock {
namespace {

std::string sizeText(uint32_t width, uint32_t height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

}  // namespace

std::optional<MockCommandList::CheckedAttachment> MockCommandList::checkAttachment(
    TextureHandle texture, uint32_t mipLevel, LoadOp load, StoreOp store, bool depth, const std::string& role,
    uint64_t seq) {
  const TextureRecord* t = resolve(texture, role, seq);
  if (!t) return std::nullopt;
  const std::string what = role + ": " + describe(state_->ref(texture));
  const TextureUsage needed = depth ? TextureUsage::DepthTarget : TextureUsage::RenderTarget;
  if (!hasFlag(t->desc.usage, needed))
    fault(MessageId::CmdWrongUsage,
          what + " lacks " + textureUsageString(needed) + " usage (has " + textureUsageString(t->desc.usage) +
              ")",
          seq);
  if (mipLevel >= t->desc.mipLevels)
    fault(MessageId::CmdBadArgument,
          what + ": mip " + std::to_string(mipLevel) + " of " + std::to_string(t->desc.mipLevels) + " levels",
          seq);
  // Clear and DontCare need no prior contents, but every attachment must be transitioned for writing.
  requireState(texture, StateNeed::of(depth ? ResourceState::DepthWrite : ResourceState::RenderTarget), seq,
               what);
  if (load == LoadOp::Load && !contents_.requireDefined(texture, seq, [&] { return what; }))
    fault(MessageId::CmdMissingTransition, undefinedLoadMessage(what), seq);
  return CheckedAttachment{Attachment{texture, t->desc.format, store}, mipExtent(t->desc.width, mipLevel),
                           mipExtent(t->desc.height, mipLevel)};
}

void MockCommandList::beginRenderPass(const RenderPassDesc& desc) {
  BeginRenderPassCall call{0, desc, {}, state_->ref(desc.depth.texture)};
  for (const ColorAttachment& color : desc.colors) call.colorTextures.push_back(state_->ref(color.texture));
  const uint64_t seq = record(std::move(call));
  const std::string subject =
      "beginRenderPass" + (desc.debugName.empty() ? std::string() : " '" + desc.debugName + "'");
  if (pass_) {
    fault(MessageId::CmdNestedRenderPass, subject + ": " + passLabel() + " is still open", seq);
    return;
  }
  if (desc.colors.empty() && desc.depth.texture.isNull())
    fault(MessageId::CmdBadArgument, subject + ": the render pass has no attachments", seq);

  ActivePass pass{desc.debugName, {}, std::nullopt, ++passCount_, labelDepth_};
  // All attachments must have one size; the first valid one sets it.
  std::optional<CheckedAttachment> first;
  std::string firstLabel;
  auto checkSize = [&](const CheckedAttachment& a, const std::string& label) {
    if (!first) {
      first = a;
      firstLabel = label;
    } else if (a.width != first->width || a.height != first->height) {
      fault(MessageId::CmdAttachmentSizeMismatch,
            subject + ": " + label + " is " + sizeText(a.width, a.height) + ", " + firstLabel + " is " +
                sizeText(first->width, first->height),
            seq);
    }
  };
  for (size_t i = 0; i < desc.colors.size(); ++i) {
    const ColorAttachment& color = desc.colors[i];
    const std::string label = "colour attachment " + std::to_string(i);
    std::optional<CheckedAttachment> a = checkAttachment(color.texture, color.mipLevel, color.load,
                                                         color.store, false, subject + ", " + label, seq);
    if (a) checkSize(*a, label + " (" + describe(state_->ref(color.texture)) + ")");
    pass.colors.push_back(a ? a->attachment : Attachment{});
  }
  if (!desc.depth.texture.isNull()) {
    const std::optional<CheckedAttachment> a = checkAttachment(
        desc.depth.texture, 0, desc.depth.load, desc.depth.store, true, subject + ", depth attachment", seq);
    if (a) checkSize(*a, "depth attachment (" + describe(state_->ref(desc.depth.texture)) + ")");
    pass.depth = a ? a->attachment : Attachment{};
  }
  pass_ = std::move(pass);
}

void MockCommandList::endRenderPass() {
  const uint64_t seq = record(EndRenderPassCall{});
  if (!pass_) {
    fault(MessageId::CmdEndWithoutBegin, "endRenderPass: no render pass is open", seq);
    return;
  }
  passes(checkPassLabelsClosed(labelDepth_, pass_->labelDepth), seq);
  auto stored = [&](const Attachment& a) {
    if (a.texture.isNull()) return;
    if (a.store == StoreOp::Store)
      contents_.written(a.texture);
    else
      contents_.discarded(a.texture);
  };
  for (const Attachment& a : pass_->colors) stored(a);
  if (pass_->depth) stored(*pass_->depth);
  pass_.reset();
}

void MockCommandList::setViewport(const Viewport& viewport) {
  passes(checkViewport(viewport), record(SetViewportCall{0, viewport}));
}

void MockCommandList::setScissor(const Rect& rect) {
  record(SetScissorCall{0, rect});
}

bool MockCommandList::isAttachment(TextureHandle texture) const {
  if (!pass_ || texture.isNull()) return false;
  for (const Attachment& a : pass_->colors)
    if (a.texture == texture) return true;
  return pass_->depth && pass_->depth->texture == texture;
}

void MockCommandList::checkNotAttachment(TextureHandle texture, const std::string& what, uint64_t seq) {
  if (isAttachment(texture))
    fault(MessageId::CmdSampledWhileTarget, what + " is an attachment of the open " + passLabel(), seq);
}

std::string MockCommandList::passLabel() const {
  if (!pass_ || pass_->name.empty()) return "render pass";
  return "render pass '" + pass_->name + "'";
}

std::string MockCommandList::undefinedLoadMessage(const std::string& what) {
  return what +
         " is loaded (LoadOp::Load) but its contents are undefined: clear it (LoadOp::Clear) or write it "
         "first";
}

}  // namespace dermis::rhi::mock
