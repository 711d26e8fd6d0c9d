// glMemoryBarrier bits for the use that follows a shader write. Image stores and SSBO writes are incoherent
// in GL: every later consumer (texture fetch, vertex pull, copy, framebuffer, ...) needs its own bit.
#pragma once

#include <glad/gl.h>

#include "dermis/rhi/descriptions.h"

namespace dermis::rhi::gl {

GLbitfield textureBarrierBits(ResourceState next);
GLbitfield bufferBarrierBits(ResourceState next);

// Per resource: whether shader writes may be unsynchronised, and which barrier bits were issued since the
// last of them. A barrier orders earlier writes only for the consumers its bits name, so a storage image
// read first by a sampler (texture-fetch bit) and later by a copy still needs the texture-update bit then.
class WriteTracker {
 public:
  // The bits to issue before the resource is used as `next`, whose consumers need `nextBits`.
  GLbitfield transition(ResourceState next, GLbitfield nextBits) {
    const GLbitfield needed = pending_ ? nextBits & ~issued_ : 0;
    issued_ |= needed;
    if (next == ResourceState::ShaderWrite) {  // new writes follow: nothing is covered for them yet
      pending_ = true;
      issued_ = 0;
    }
    return needed;
  }

 private:
  bool pending_ = false;
  GLbitfield issued_ = 0;
};

}  // namespace dermis::rhi::gl
