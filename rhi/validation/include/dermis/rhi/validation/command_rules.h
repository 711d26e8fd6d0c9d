// Record-time rules that every validator applies through these functions, so GL, Vulkan (rhi/common's
// CommandRecorder) and the mock refuse the same command with the same id, code and words. Each takes the
// facts it needs (the device's limits and their names, a buffer's description) and says nothing of how a
// validator finds them; each returns ok or the error to report.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "dermis/rhi/descriptions.h"
#include "dermis/rhi/result.h"
#include "dermis/rhi/validation/device_limits.h"

namespace dermis::rhi {

// pushUniforms blocks are small per-draw constants; more goes in a uniform buffer.
inline constexpr size_t kMaxPushUniformBytes = 4096;

// Copies and transfers go between render passes (as Vulkan requires).
Status checkOutsideRenderPass(bool passOpen, const char* call);
// Binding numbers are within the device's binding points of their type.
Status checkBindingNumber(BindingType type, uint32_t binding, const DeviceLimits& limits,
                          const LimitNames& names, const char* call);
// A uniform or storage buffer binding starts at a multiple of the device's offset alignment for its type.
Status checkBindingOffsetAlignment(BindingType type, uint64_t offset, const DeviceLimits& limits,
                                   const LimitNames& names, const char* call);
Status checkVertexSlot(uint32_t slot, const DeviceLimits& limits, const LimitNames& names);
// The offset is aligned for the index type and inside the buffer.
Status checkIndexBufferOffset(IndexType type, uint64_t offset, const BufferDesc& buffer);
// 1 to kMaxPushUniformBytes bytes.
Status checkPushUniformsSize(uint32_t binding, size_t bytes);
// A viewport has no negative extent.
Status checkViewport(const Viewport& viewport);
// A buffer copy moves at least one byte (Vulkan requires it of every region).
Status checkCopySize(uint64_t size);
// beginDebugLabel with `openLabels` open: two groups of the device's stack stay free, for a render pass's own
// label and for whatever the host pushed around submit.
Status checkLabelDepth(uint32_t openLabels, const DeviceLimits& limits, const LimitNames& names);
// endDebugLabel closes an open label; inside a render pass, one opened inside it (`labelsAtPassBegin` were
// open when the pass began; nullopt outside a pass).
Status checkEndDebugLabel(uint32_t openLabels, std::optional<uint32_t> labelsAtPassBegin);
// endRenderPass: every label opened inside the pass is closed.
Status checkPassLabelsClosed(uint32_t openLabels, uint32_t labelsAtPassBegin);
// A texture is never put in a buffer state (VertexBuffer, IndexBuffer, UniformBuffer), nor a buffer in a
// texture state (RenderTarget, DepthWrite). `what` names the resource ("texture 'albedo'").
Status checkTextureTransition(ResourceState state, const std::string& what);
Status checkBufferTransition(ResourceState state, const std::string& what);
Status checkDispatchGroups(uint32_t x, uint32_t y, uint32_t z, const DeviceLimits& limits,
                           const LimitNames& names);

}  // namespace dermis::rhi
