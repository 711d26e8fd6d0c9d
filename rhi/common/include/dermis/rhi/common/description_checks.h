// Create-time checks of descriptions that hold for every backend alike; each backend then checks only what
// its API adds (a format it cannot store, a format feature the device lacks). Where a check takes `name`, it
// starts every message ("createTexture texture 'a'").
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "dermis/rhi/common/object_lookup.h"
#include "dermis/rhi/descriptions.h"
#include "dermis/rhi/format.h"
#include "dermis/rhi/result.h"
#include "dermis/rhi/validation/device_limits.h"

namespace dermis::rhi::common {

// Size, usage and initial data of createBuffer.
Status checkBufferDesc(const BufferDesc& desc, std::span<const std::byte> initialData);
// Bytes [offset, offset + size) lie inside the buffer (writeBuffer, readBuffer).
Status checkBufferRange(const BufferDesc& desc, uint64_t offset, uint64_t size, const char* call);

// Usage the format cannot serve ("cannot be a storage image"), or null. GL would accept some of these and
// fail later (an sRGB image unit, a BC5 framebuffer); the RHI refuses them at creation for every backend.
const char* usageProblem(const FormatInfo& info, TextureUsage usage);

// Usage, size, mip count, usage the format can serve and block alignment. `storable`: the backend can store
// the format at all (checked first, as TextureUnsupportedFormat).
Status checkTextureDesc(const TextureDesc& desc, bool storable, const DeviceLimits& limits,
                        const LimitNames& names, const std::string& name);
// writeTexture: the level exists and `bytes` is exactly its size.
Status checkTextureUpload(const TextureDesc& desc, uint32_t mipLevel, uint64_t bytes,
                          const std::string& name);

// Binding numbers are the shaders' `layout(binding = N)`: unique across types, each within its type's limit.
Status checkPipelineBindings(const std::vector<BindingSlot>& bindings, const DeviceLimits& limits,
                             const LimitNames& names, const std::string& name);
Status checkVertexInput(const GraphicsPipelineDesc& desc, const DeviceLimits& limits, const LimitNames& names,
                        const std::string& name);
Status checkAttachmentFormats(const GraphicsPipelineDesc& desc, const DeviceLimits& limits,
                              const LimitNames& names, const std::string& name);

template <class ShaderT>
struct GraphicsShaders {
  ShaderT* vertex = nullptr;
  ShaderT* fragment = nullptr;  // null for a depth-only pipeline
};

// The shaders of a graphics pipeline description, once the whole description has passed the checks that
// need no API. DeviceT: as for DeviceCommandList, with object(ShaderHandle) for shaders that keep their
// stage and debugName.
template <class DeviceT>
auto checkGraphicsPipelineDesc(DeviceT& device, const GraphicsPipelineDesc& desc, const std::string& name)
    -> Result<GraphicsShaders<std::remove_pointer_t<decltype(device.object(ShaderHandle{}))>>> {
  GraphicsShaders<std::remove_pointer_t<decltype(device.object(ShaderHandle{}))>> shaders;
  DERMIS_ASSIGN_OR_RETURN(shaders.vertex,
                          stageShader(device, desc.vertexShader, ShaderStage::Vertex, "vertexShader", name));
  // A null fragment shader makes a depth-only pipeline (shadow maps).
  if (!desc.fragmentShader.isNull()) {
    DERMIS_ASSIGN_OR_RETURN(shaders.fragment, stageShader(device, desc.fragmentShader, ShaderStage::Fragment,
                                                          "fragmentShader", name));
  }
  DERMIS_TRY(checkPipelineBindings(desc.bindings, device.limits(), DeviceT::kLimitNames, name));
  DERMIS_TRY(checkVertexInput(desc, device.limits(), DeviceT::kLimitNames, name));
  DERMIS_TRY(checkAttachmentFormats(desc, device.limits(), DeviceT::kLimitNames, name));
  return shaders;
}

// The compute shader of a compute pipeline description, once its bindings have passed.
template <class DeviceT>
auto checkComputePipelineDesc(DeviceT& device, const ComputePipelineDesc& desc, const std::string& name)
    -> Result<decltype(device.object(ShaderHandle{}))> {
  DERMIS_ASSIGN_OR_RETURN(
      auto* shader, stageShader(device, desc.computeShader, ShaderStage::Compute, "computeShader", name));
  DERMIS_TRY(checkPipelineBindings(desc.bindings, device.limits(), DeviceT::kLimitNames, name));
  return shader;
}

}  // namespace dermis::rhi::common
