// Small helpers shared by the backend's files: GL error names, allocation checks, object labels, pixel-store
// scopes, and how objects are named in messages.
#pragma once

#include <glad/gl.h>

#include <array>
#include <string>
#include <string_view>

#include "compatibility.h"
#include "dermis/rhi/common/object_lookup.h"
#include "dermis/rhi/descriptions.h"
#include "dermis/rhi/result.h"

namespace dermis::rhi::gl {

const char* glErrorName(GLenum error);

// Reads the GL error flags after an allocation: GL_OUT_OF_MEMORY becomes OutOfMemory/DeviceOutOfMemory, any
// other error DeviceBackendError. `what` names the call and the object ("glTextureStorage2D for texture
// 'a'").
Status checkAllocation(const GladGLContext& gl, std::string_view what);

// glObjectLabel, shortened to the context's label limit; no-op for an empty label.
void labelObject(const GladGLContext& gl, GLenum identifier, GLuint name, const std::string& label);

// Shared by sampler comparison and the depth test.
GLenum compareFunc(CompareOp op);

using common::describe;

// Sets tightly packed rows (alignment 1, no row length, image height or skips, native byte order, no
// compressed block sizes) and no pixel buffer for transfers in one direction, restoring the host's values on
// destruction. Hosts commonly leave GL_UNPACK_ALIGNMENT at 4 or a pixel-unpack buffer bound; either would
// corrupt our transfers. On compatibility contexts (`compatibility` not null) the pixel transfer scales,
// biases and colour map go to the identity as well: they apply to texture uploads and readbacks there.
class PixelStoreScope {
 public:
  enum class Direction { Pack, Unpack };
  PixelStoreScope(const GladGLContext& gl, const CompatibilityGl* compatibility, Direction direction);
  ~PixelStoreScope();
  PixelStoreScope(const PixelStoreScope&) = delete;
  PixelStoreScope& operator=(const PixelStoreScope&) = delete;

 private:
  static constexpr int kParameters = 12;
  const GladGLContext& gl_;
  const CompatibilityGl* compatibility_;
  std::array<GLfloat, kPixelTransferParameters.size()> transfer_{};
  std::array<GLenum, kParameters> names_{};
  std::array<GLint, kParameters> saved_{};
  GLenum bufferTarget_;
  GLint savedBuffer_ = 0;
};

}  // namespace dermis::rhi::gl
