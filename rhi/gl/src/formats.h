// rhi::Format to GL: the sized internal format for storage, and the client format/type pair used for
// uploads and readback (none for the compressed BC5, which moves as raw blocks).
#pragma once

#include <glad/gl.h>

#include "dermis/rhi/format.h"

namespace dermis::rhi::gl {

struct GlFormat {
  GLenum internalFormat = 0;  // 0: not a format GL can store (Undefined)
  GLenum pixelFormat = 0;     // 0 for compressed formats
  GLenum pixelType = 0;
};

GlFormat glFormat(Format format);

}  // namespace dermis::rhi::gl
