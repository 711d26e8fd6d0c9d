// What the validation layer reads of the device it wraps: the limits and the names the backend gives them,
// and what each live object was created as. The backend answers from its own object tables, so objects a
// host imported (gl::importTexture, vulkan::importImage) are validated like those created through the layer,
// and the layer keeps no second table that could drift from the device's.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dermis/rhi/descriptions.h"
#include "dermis/rhi/validation/device_limits.h"

namespace dermis::rhi {

// What recording checks of a pipeline, from the description it was created with; each backend's pipeline
// object extends it with its API objects.
struct PipelineInterface {
  bool compute = false;
  std::vector<VertexBufferLayout> vertexBuffers;
  std::vector<Format> colorFormats;
  Format depthFormat = Format::Undefined;
  std::vector<BindingSlot> bindings;
  std::string debugName;
};
PipelineInterface interfaceOf(const GraphicsPipelineDesc& desc);
PipelineInterface interfaceOf(const ComputePipelineDesc& desc);

// How messages name an object: "texture 'albedo'", or "texture (unnamed)".
std::string describe(std::string_view kind, const std::string& debugName);

class DeviceFacts {
 public:
  virtual ~DeviceFacts() = default;

  virtual const DeviceLimits& deviceLimits() const = 0;
  virtual const LimitNames& limitNames() const = 0;
  // Each is null (or no count) for a null handle or one that is no longer live.
  virtual const BufferDesc* bufferDesc(BufferHandle handle) const = 0;
  virtual const TextureDesc* textureDesc(TextureHandle handle) const = 0;
  virtual bool samplerLive(SamplerHandle handle) const = 0;
  virtual const PipelineInterface* pipelineInterface(PipelineHandle handle) const = 0;
  virtual std::optional<uint32_t> timestampCount(QueryPoolHandle handle) const = 0;
};

}  // namespace dermis::rhi
