// Shaders: SPIR-V modules. Vulkan compiles no GLSL at run time; the shaders of Dermis carry SPIR-V built with
// glslangValidator (shaders/variants.json lists the define combinations built).
#include <string>
#include <unordered_map>
#include <vector>

#include "vk_device_impl.h"
#include "vk_util.h"

namespace dermis::rhi::vulkan {
namespace {

// The Location of every Input variable of a SPIR-V module (built-ins carry no Location).
std::vector<uint32_t> inputLocations(const std::vector<uint32_t>& words) {
  constexpr uint32_t kOpDecorate = 71, kOpVariable = 59, kDecorationLocation = 30, kStorageInput = 1;
  std::unordered_map<uint32_t, uint32_t> locations;  // id -> location
  std::vector<uint32_t> inputs;                      // ids of Input variables
  for (size_t i = 5; i < words.size();) {
    const uint32_t count = words[i] >> 16, opcode = words[i] & 0xFFFF;
    if (count == 0 || i + count > words.size()) break;
    if (opcode == kOpDecorate && count >= 4 && words[i + 2] == kDecorationLocation)
      locations[words[i + 1]] = words[i + 3];
    if (opcode == kOpVariable && count >= 4 && words[i + 3] == kStorageInput) inputs.push_back(words[i + 2]);
    i += count;
  }
  std::vector<uint32_t> result;
  for (uint32_t id : inputs)
    if (auto it = locations.find(id); it != locations.end()) result.push_back(it->second);
  return result;
}

}  // namespace

Result<ShaderHandle> VulkanDevice::createShader(const ShaderDesc& desc) {
  DERMIS_TRY(checkLost());
  const std::string name = desc.name.empty() ? std::string("(unnamed)") : desc.name;
  const std::string what = std::string(shaderStageName(desc.stage)) + " shader " + name;
  if (desc.spirv.empty())
    return makeError(ErrorCode::InvalidArgument,
                     desc.glsl.empty() ? MessageId::ShaderEmpty : MessageId::ShaderNoSpirv,
                     "createShader: " + what +
                         " has no SPIR-V (the Vulkan backend cannot compile GLSL; a shader "
                         "variant that was not built at build time has none)");
  constexpr uint32_t kSpirvMagic = 0x07230203;
  if (desc.spirv.size() < 5 || desc.spirv[0] != kSpirvMagic)
    return makeError(ErrorCode::ShaderCompile, MessageId::ShaderCompileFailed,
                     "createShader: " + what + ": the SPIR-V lacks the magic number or a header");
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = desc.spirv.size() * sizeof(uint32_t);
  info.pCode = desc.spirv.data();
  VulkanShader shader{VK_NULL_HANDLE, desc.stage, name, {}};
  if (desc.stage == ShaderStage::Vertex) shader.inputLocations = inputLocations(desc.spirv);
  DERMIS_TRY(noteLoss(check(vkCreateShaderModule(device_, &info, allocator_, &shader.module),
                            "vkCreateShaderModule for " + what)));
  debug_.name(device_, VK_OBJECT_TYPE_SHADER_MODULE, uint64_t(shader.module), name);
  return shaders_.insert(std::move(shader));
}

void VulkanDevice::destroy(ShaderHandle handle) {
  if (handle.isNull()) return;
  VulkanShader shader;
  if (!shaders_.erase(handle, &shader)) return reportStale("shader", shaders_.wasIssued(handle));
  // Pipelines keep what they need of a module; nothing in flight refers to it.
  vkDestroyShaderModule(device_, shader.module, allocator_);
}

}  // namespace dermis::rhi::vulkan
