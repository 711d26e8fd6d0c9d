// Transient memory for pushUniforms: one GL buffer used as a ring. Each submit uploads the list's constants
// in one call at the ring's head and binds sub-ranges of it. GL orders the upload after earlier draws that
// still read older ranges, so the ring only needs to be large enough to make that wait rare, not to be
// correct.
#pragma once

#include <glad/gl.h>

#include <cstddef>
#include <cstdint>
#include <span>

#include "dermis/rhi/result.h"

namespace dermis::rhi::gl {

class UniformRing {
 public:
  // Copies `data` into the ring and returns its offset, a multiple of `alignment` (a power of two, the
  // context's GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT). The ring grows when data is larger than it.
  Result<uint64_t> upload(const GladGLContext& gl, std::span<const std::byte> data, uint64_t alignment);
  GLuint buffer() const { return buffer_; }
  void release(const GladGLContext& gl);

 private:
  Status allocate(const GladGLContext& gl, uint64_t capacity);

  static constexpr uint64_t kInitialCapacity = 64 * 1024;
  GLuint buffer_ = 0;
  uint64_t capacity_ = 0;
  uint64_t head_ = 0;
};

}  // namespace dermis::rhi::gl
