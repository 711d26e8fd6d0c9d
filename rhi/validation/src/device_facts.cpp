#include "dermis/rhi/validation/device_facts.h"

namespace dermis::rhi {

PipelineInterface interfaceOf(const GraphicsPipelineDesc& desc) {
  return {false, desc.vertexBuffers, desc.colorFormats, desc.depthFormat, desc.bindings, desc.debugName};
}

PipelineInterface interfaceOf(const ComputePipelineDesc& desc) {
  return {true, {}, {}, Format::Undefined, desc.bindings, desc.debugName};
}

std::string describe(std::string_view kind, const std::string& debugName) {
  std::string text(kind);
  if (debugName.empty()) return text + " (unnamed)";
  return text + " '" + debugName + "'";
}

}  // namespace dermis::rhi
