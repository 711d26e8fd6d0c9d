// Checks of the descriptions passed to the Device's create calls: the errors the real backends also return,
// found before anything is created.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "dermis/rhi/descriptions.h"
#include "dermis/rhi/device.h"
#include "dermis/rhi/message_id.h"
#include "mock_state.h"

namespace dermis::rhi::mock {

using Check = std::optional<Problem>;

Check checkBufferDesc(const BufferDesc& desc, uint64_t initialDataSize);
Check checkTextureDesc(const TextureDesc& desc, const DeviceInfo& info);
Check checkSamplerDesc(const SamplerDesc& desc);
Check checkShaderDesc(const ShaderDesc& desc);
Check checkGraphicsPipelineDesc(const GraphicsPipelineDesc& desc, const MockState& state);
Check checkComputePipelineDesc(const ComputePipelineDesc& desc, const MockState& state);
Check checkTimestampPoolCount(uint32_t count);

// "createTexture 'light'", or "createTexture (unnamed)": how creation errors name their object.
std::string creationSubject(const char* call, const std::string& name);

}  // namespace dermis::rhi::mock
