#include "gl_util.h"

#include <algorithm>
#include <array>

namespace dermis::rhi::gl {

const char* glErrorName(GLenum error) {
  switch (error) {
    case GL_NO_ERROR:
      return "GL_NO_ERROR";
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    case GL_STACK_OVERFLOW:
      return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW:
      return "GL_STACK_UNDERFLOW";
    case GL_CONTEXT_LOST:
      return "GL_CONTEXT_LOST";
    default:
      return "unknown GL error";
  }
}

Status checkAllocation(const GladGLContext& gl, std::string_view what) {
  // GL keeps one flag per error kind; a few reads drain them all. The bound protects against a context that
  // keeps reporting GL_CONTEXT_LOST.
  GLenum first = GL_NO_ERROR;
  bool outOfMemory = false;
  for (int i = 0; i < 8; ++i) {
    const GLenum error = gl.GetError();
    if (error == GL_NO_ERROR) break;
    if (first == GL_NO_ERROR) first = error;
    outOfMemory = outOfMemory || error == GL_OUT_OF_MEMORY;
  }
  if (outOfMemory)
    return makeError(ErrorCode::OutOfMemory, MessageId::DeviceOutOfMemory,
                     std::string(what) + ": the GL implementation is out of memory (GL_OUT_OF_MEMORY)");
  if (first != GL_NO_ERROR)
    return makeError(ErrorCode::Backend, MessageId::DeviceBackendError,
                     std::string(what) + " failed with " + glErrorName(first));
  return okStatus();
}

void labelObject(const GladGLContext& gl, GLenum identifier, GLuint name, const std::string& label) {
  if (label.empty()) return;
  GLint maxLength = 0;
  gl.GetIntegerv(GL_MAX_LABEL_LENGTH, &maxLength);
  const auto length = std::min<GLsizei>(GLsizei(label.size()), std::max(0, maxLength - 1));
  gl.ObjectLabel(identifier, name, length, label.data());
}

PixelStoreScope::PixelStoreScope(const GladGLContext& gl, const CompatibilityGl* compatibility,
                                 Direction direction)
    : gl_(gl), compatibility_(compatibility) {
  const bool pack = direction == Direction::Pack;
  // Alignment first: it is the one parameter set to 1; every other one goes to 0 (GL_FALSE for the two
  // byte-order flags). Compressed block sizes of 0 make compressed transfers ignore the row parameters.
  const std::array<GLenum, kParameters> packNames = {GL_PACK_ALIGNMENT,
                                                     GL_PACK_ROW_LENGTH,
                                                     GL_PACK_IMAGE_HEIGHT,
                                                     GL_PACK_SKIP_PIXELS,
                                                     GL_PACK_SKIP_ROWS,
                                                     GL_PACK_SKIP_IMAGES,
                                                     GL_PACK_SWAP_BYTES,
                                                     GL_PACK_LSB_FIRST,
                                                     GL_PACK_COMPRESSED_BLOCK_WIDTH,
                                                     GL_PACK_COMPRESSED_BLOCK_HEIGHT,
                                                     GL_PACK_COMPRESSED_BLOCK_DEPTH,
                                                     GL_PACK_COMPRESSED_BLOCK_SIZE};
  const std::array<GLenum, kParameters> unpackNames = {GL_UNPACK_ALIGNMENT,
                                                       GL_UNPACK_ROW_LENGTH,
                                                       GL_UNPACK_IMAGE_HEIGHT,
                                                       GL_UNPACK_SKIP_PIXELS,
                                                       GL_UNPACK_SKIP_ROWS,
                                                       GL_UNPACK_SKIP_IMAGES,
                                                       GL_UNPACK_SWAP_BYTES,
                                                       GL_UNPACK_LSB_FIRST,
                                                       GL_UNPACK_COMPRESSED_BLOCK_WIDTH,
                                                       GL_UNPACK_COMPRESSED_BLOCK_HEIGHT,
                                                       GL_UNPACK_COMPRESSED_BLOCK_DEPTH,
                                                       GL_UNPACK_COMPRESSED_BLOCK_SIZE};
  names_ = pack ? packNames : unpackNames;
  bufferTarget_ = pack ? GL_PIXEL_PACK_BUFFER : GL_PIXEL_UNPACK_BUFFER;
  for (int i = 0; i < kParameters; ++i) {
    gl_.GetIntegerv(names_[size_t(i)], &saved_[size_t(i)]);
    if (saved_[size_t(i)] != (i == 0 ? 1 : 0)) gl_.PixelStorei(names_[size_t(i)], i == 0 ? 1 : 0);
  }
  gl_.GetIntegerv(pack ? GL_PIXEL_PACK_BUFFER_BINDING : GL_PIXEL_UNPACK_BUFFER_BINDING, &savedBuffer_);
  gl_.BindBuffer(bufferTarget_, 0);
  if (!compatibility_) return;
  for (size_t i = 0; i < kPixelTransferParameters.size(); ++i) {
    gl_.GetFloatv(kPixelTransferParameters[i].name, &transfer_[i]);
    if (transfer_[i] != kPixelTransferParameters[i].identity)
      compatibility_->PixelTransferf(kPixelTransferParameters[i].name, kPixelTransferParameters[i].identity);
  }
}

PixelStoreScope::~PixelStoreScope() {
  for (int i = 0; i < kParameters; ++i)
    if (saved_[size_t(i)] != (i == 0 ? 1 : 0)) gl_.PixelStorei(names_[size_t(i)], saved_[size_t(i)]);
  gl_.BindBuffer(bufferTarget_, GLuint(savedBuffer_));
  if (!compatibility_) return;
  for (size_t i = 0; i < kPixelTransferParameters.size(); ++i)
    if (transfer_[i] != kPixelTransferParameters[i].identity)
      compatibility_->PixelTransferf(kPixelTransferParameters[i].name, transfer_[i]);
}

}  // namespace dermis::rhi::gl
