#include "framebuffers.h"

#include <algorithm>
#include <string>

namespace dermis::rhi::gl {

Result<GLuint> FramebufferCache::get(const GladGLContext& gl, const FramebufferKey& key) {
  if (auto it = framebuffers_.find(key); it != framebuffers_.end()) return it->second;
  GLuint fbo = 0;
  gl.CreateFramebuffers(1, &fbo);
  std::array<GLenum, kMaxColorAttachments> drawBuffers{};
  for (uint32_t i = 0; i < key.colorCount; ++i) {
    gl.NamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0 + i, key.colors[i], GLint(key.mipLevels[i]));
    drawBuffers[i] = GL_COLOR_ATTACHMENT0 + i;
  }
  if (key.depth) gl.NamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, key.depth, 0);
  // A depth-only pass draws to no colour buffer.
  if (key.colorCount)
    gl.NamedFramebufferDrawBuffers(fbo, GLsizei(key.colorCount), drawBuffers.data());
  else
    gl.NamedFramebufferDrawBuffer(fbo, GL_NONE);
  const GLenum status = gl.CheckNamedFramebufferStatus(fbo, GL_DRAW_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    gl.DeleteFramebuffers(1, &fbo);
    return makeError(ErrorCode::Backend, MessageId::DeviceBackendError,
                     "render pass framebuffer is incomplete (status " + std::to_string(status) + ")");
  }
  framebuffers_.emplace(key, fbo);
  return fbo;
}

void FramebufferCache::forget(const GladGLContext& gl, GLuint texture) {
  for (auto it = framebuffers_.begin(); it != framebuffers_.end();) {
    const FramebufferKey& key = it->first;
    const auto colorsEnd = key.colors.begin() + key.colorCount;
    if (key.depth == texture || std::find(key.colors.begin(), colorsEnd, texture) != colorsEnd) {
      gl.DeleteFramebuffers(1, &it->second);
      it = framebuffers_.erase(it);
    } else {
      ++it;
    }
  }
}

void FramebufferCache::clear(const GladGLContext& gl) {
  for (auto& [key, fbo] : framebuffers_) gl.DeleteFramebuffers(1, &fbo);
  framebuffers_.clear();
}

}  // namespace dermis::rhi::gl
