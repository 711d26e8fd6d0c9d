#include "uniform_ring.h"

#include <algorithm>
#include <bit>

#include "gl_util.h"

namespace dermis::rhi::gl {

Result<uint64_t> UniformRing::upload(const GladGLContext& gl, std::span<const std::byte> data,
                                     uint64_t alignment) {
  if (data.size() > capacity_)
    DERMIS_TRY(allocate(gl, std::bit_ceil(std::max<uint64_t>(data.size(), kInitialCapacity))));
  uint64_t offset = (head_ + alignment - 1) & ~(alignment - 1);
  if (offset + data.size() > capacity_) offset = 0;  // wrap
  gl.NamedBufferSubData(buffer_, GLintptr(offset), GLsizeiptr(data.size()), data.data());
  head_ = offset + data.size();
  return offset;
}

Status UniformRing::allocate(const GladGLContext& gl, uint64_t capacity) {
  // The old buffer may still be read by queued draws; GL keeps its storage alive until they finish.
  release(gl);
  gl.CreateBuffers(1, &buffer_);
  gl.NamedBufferStorage(buffer_, GLsizeiptr(capacity), nullptr, GL_DYNAMIC_STORAGE_BIT);
  if (Status status = checkAllocation(gl, "glNamedBufferStorage for the uniform ring"); !status) {
    release(gl);
    return status;
  }
  labelObject(gl, GL_BUFFER, buffer_, "dermis uniform ring");
  capacity_ = capacity;
  head_ = 0;
  return okStatus();
}

void UniformRing::release(const GladGLContext& gl) {
  if (buffer_) gl.DeleteBuffers(1, &buffer_);
  buffer_ = 0;
  capacity_ = 0;
  head_ = 0;
}

}  // namespace dermis::rhi::gl
