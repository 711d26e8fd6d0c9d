#include "passes/compute_pass.h"

namespace dermis {

Result<rhi::OwnedPipeline> createComputePipeline(rhi::Device& device, ShaderCache& shaders,
                                                 const char* shaderName,
                                                 std::vector<rhi::BindingSlot> bindings,
                                                 const std::vector<std::string>& defines) {
  DERMIS_ASSIGN_OR_RETURN(rhi::ShaderHandle shader, shaders.get(shaderName, defines));
  rhi::ComputePipelineDesc desc;
  desc.computeShader = shader;
  desc.bindings = std::move(bindings);
  desc.debugName = std::string("dermis.") + shaderName;
  return rhi::own(device, device.createComputePipeline(desc));
}

}  // namespace dermis
