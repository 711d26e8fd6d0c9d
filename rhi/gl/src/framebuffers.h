// Framebuffer objects for render passes, one per distinct attachment set, created on first use. A texture's
// framebuffers are deleted with it: GL only detaches a deleted texture from the *bound* framebuffer, and a
// recycled texture name would otherwise alias a cached framebuffer.
#pragma once

#include <glad/gl.h>

#include <array>
#include <compare>
#include <cstdint>
#include <map>

#include "dermis/rhi/result.h"

namespace dermis::rhi::gl {

inline constexpr uint32_t kMaxColorAttachments = 8;

struct FramebufferKey {
  std::array<GLuint, kMaxColorAttachments> colors{};
  std::array<uint32_t, kMaxColorAttachments> mipLevels{};
  uint32_t colorCount = 0;
  GLuint depth = 0;
  auto operator<=>(const FramebufferKey&) const = default;
};

class FramebufferCache {
 public:
  Result<GLuint> get(const GladGLContext& gl, const FramebufferKey& key);
  // Deletes every framebuffer with `texture` attached.
  void forget(const GladGLContext& gl, GLuint texture);
  void clear(const GladGLContext& gl);

 private:
  std::map<FramebufferKey, GLuint> framebuffers_;
};

}  // namespace dermis::rhi::gl
