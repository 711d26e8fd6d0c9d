// Human-readable names of RHI enumerations, for error messages and recorded streams.
#include "dermis/rhi/descriptions.h"
#include "dermis/rhi/device.h"

namespace dermis::rhi {

const char* shaderStageName(ShaderStage stage) {
  switch (stage) {
    case ShaderStage::Vertex:
      return "vertex";
    case ShaderStage::Fragment:
      return "fragment";
    case ShaderStage::Compute:
      return "compute";
  }
  return "unknown";
}

const char* bindingTypeName(BindingType type) {
  switch (type) {
    case BindingType::UniformBuffer:
      return "uniform buffer";
    case BindingType::StorageBuffer:
      return "storage buffer";
    case BindingType::SampledTexture:
      return "sampled texture";
    case BindingType::StorageTexture:
      return "storage texture";
  }
  return "unknown";
}

const char* resourceStateName(ResourceState state) {
  switch (state) {
    case ResourceState::Undefined:
      return "Undefined";
    case ResourceState::ShaderRead:
      return "ShaderRead";
    case ResourceState::ShaderWrite:
      return "ShaderWrite";
    case ResourceState::RenderTarget:
      return "RenderTarget";
    case ResourceState::DepthWrite:
      return "DepthWrite";
    case ResourceState::CopySrc:
      return "CopySrc";
    case ResourceState::CopyDst:
      return "CopyDst";
    case ResourceState::VertexBuffer:
      return "VertexBuffer";
    case ResourceState::IndexBuffer:
      return "IndexBuffer";
    case ResourceState::UniformBuffer:
      return "UniformBuffer";
  }
  return "unknown";
}

const char* backendName(Backend backend) {
  switch (backend) {
    case Backend::Mock:
      return "mock";
    case Backend::OpenGL:
      return "opengl";
    case Backend::Vulkan:
      return "vulkan";
  }
  return "unknown";
}

}  // namespace dermis::rhi
