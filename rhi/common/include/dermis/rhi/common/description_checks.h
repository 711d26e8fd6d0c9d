// Create-time checks of descriptions that hold for every backend alike; each backend then checks only what
// its API adds (a format it cannot store, a format feature the device lacks). `name` starts every message
// ("createTexture texture 'a'").
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "dermis/rhi/common/device_limits.h"
#include "dermis/rhi/descriptions.h"
#include "dermis/rhi/format.h"
#include "dermis/rhi/result.h"

namespace dermis::rhi::common {

// Size, usage and initial data of createBuffer.
Status checkBufferDesc(const BufferDesc& desc, std::span<const std::byte> initialData);
// Bytes [offset, offset + size) lie inside the buffer (writeBuffer, readBuffer).
Status checkBufferRange(const BufferDesc& desc, uint64_t offset, uint64_t size, const char* call);

// Usage the format cannot serve ("cannot be a storage image"), or null. GL would accept some of these and
// fail later (an sRGB image unit, a BC5 framebuffer); the RHI rejects them at creation for every backend.
const char* usageProblem(const FormatInfo& info, TextureUsage usage);

// Usage, size, mip count, usage the format can serve and block alignment. `storable`: the backend can store
// the format at all (checked first, as TextureUnsupportedFormat).
Status checkTextureDesc(const TextureDesc& desc, bool storable, const DeviceLimits& limits,
                        const LimitNames& names, const std::string& name);

// Binding numbers are the shaders' `layout(binding = N)`: unique across types, each within its type's limit.
Status checkPipelineBindings(const std::vector<BindingSlot>& bindings, const DeviceLimits& limits,
                             const LimitNames& names, const std::string& name);
Status checkVertexInput(const GraphicsPipelineDesc& desc, const DeviceLimits& limits, const LimitNames& names,
                        const std::string& name);
Status checkAttachmentFormats(const GraphicsPipelineDesc& desc, const DeviceLimits& limits,
                              const LimitNames& names, const std::string& name);

}  // namespace dermis::rhi::common
