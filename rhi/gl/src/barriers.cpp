#include "barriers.h"

namespace dermis::rhi::gl {

GLbitfield textureBarrierBits(ResourceState next) {
  switch (next) {
    case ResourceState::Undefined:
      return 0;
    // Sampled, or read with imageLoad by a later pass: cover both paths.
    case ResourceState::ShaderRead:
      return GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT;
    // Write after write (another dispatch on the same image) must still be ordered.
    case ResourceState::ShaderWrite:
      return GL_SHADER_IMAGE_ACCESS_BARRIER_BIT;
    case ResourceState::RenderTarget:
    case ResourceState::DepthWrite:
      return GL_FRAMEBUFFER_BARRIER_BIT;
    // glGetTextureImage (readback into a pixel-pack buffer) and glCopyImageSubData.
    case ResourceState::CopySrc:
    case ResourceState::CopyDst:
      return GL_TEXTURE_UPDATE_BARRIER_BIT | GL_PIXEL_BUFFER_BARRIER_BIT;
    // Not texture states; a texture in them is never read through those paths.
    case ResourceState::VertexBuffer:
    case ResourceState::IndexBuffer:
    case ResourceState::UniformBuffer:
      return 0;
  }
  return 0;
}

GLbitfield bufferBarrierBits(ResourceState next) {
  switch (next) {
    case ResourceState::Undefined:
      return 0;
    case ResourceState::ShaderRead:
    case ResourceState::ShaderWrite:
      return GL_SHADER_STORAGE_BARRIER_BIT;
    case ResourceState::VertexBuffer:
      return GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT;
    case ResourceState::IndexBuffer:
      return GL_ELEMENT_ARRAY_BARRIER_BIT;
    case ResourceState::UniformBuffer:
      return GL_UNIFORM_BARRIER_BIT;
    // glCopyNamedBufferSubData, glGetNamedBufferSubData (readBuffer), and the buffer as a pixel-pack target.
    case ResourceState::CopySrc:
    case ResourceState::CopyDst:
      return GL_BUFFER_UPDATE_BARRIER_BIT | GL_PIXEL_BUFFER_BARRIER_BIT;
    case ResourceState::RenderTarget:
    case ResourceState::DepthWrite:
      return 0;
  }
  return 0;
}

}  // namespace dermis::rhi::gl
