#include "gpu/shader_cache.h"

#include "dermis/shaders/embedded.h"

namespace dermis {

Result<rhi::ShaderHandle> ShaderCache::get(std::string_view name, const std::vector<std::string>& defines) {
  std::string key(name);
  for (const std::string& define : defines) key.append("|").append(define);
  if (auto it = shaders_.find(key); it != shaders_.end()) return it->second.get();

  DERMIS_ASSIGN_OR_RETURN(rhi::ShaderDesc desc, shaders::shaderDesc(name, defines));
  Result<rhi::ShaderHandle> shader = device_->createShader(desc);
  if (!shader.ok()) {
    // A lost device or exhausted memory is the device's fault, not the shader's: it keeps its RHI id, so a
    // host recognises it whichever call met it.
    const rhi::ErrorCode code = shader.error().code;
    if (code == rhi::ErrorCode::DeviceLost || code == rhi::ErrorCode::OutOfMemory) return shader.error();
    return makeError(code, MessageId::RendererShader,
                     "shader '" + key + "' failed: " + shader.error().describe());
  }
  shaders_.emplace(std::move(key), rhi::OwnedShader(*device_, shader.value()));
  return shader.value();
}

}  // namespace dermis
