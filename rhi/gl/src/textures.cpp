// Textures: immutable 2D storage (glTextureStorage2D) with whole-level uploads, and host textures adopted
// by importTexture (used like the device's own, never deleted).
#include <array>
#include <cstdio>
#include <string>
#include <utility>

#include "dermis/rhi/common/description_checks.h"
#include "formats.h"
#include "gl_device_impl.h"
#include "gl_util.h"

namespace dermis::rhi::gl {
namespace {

std::string hex(GLint value) {
  char text[16];
  std::snprintf(text, sizeof text, "%X", unsigned(value));
  return text;
}

// Every texture target with a binding query, for telling which one a texture was created with.
constexpr std::array<std::pair<GLenum, GLenum>, 11> kTargetBindings = {{
    {GL_TEXTURE_1D, GL_TEXTURE_BINDING_1D},
    {GL_TEXTURE_2D, GL_TEXTURE_BINDING_2D},
    {GL_TEXTURE_3D, GL_TEXTURE_BINDING_3D},
    {GL_TEXTURE_1D_ARRAY, GL_TEXTURE_BINDING_1D_ARRAY},
    {GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BINDING_2D_ARRAY},
    {GL_TEXTURE_RECTANGLE, GL_TEXTURE_BINDING_RECTANGLE},
    {GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BINDING_CUBE_MAP},
    {GL_TEXTURE_CUBE_MAP_ARRAY, GL_TEXTURE_BINDING_CUBE_MAP_ARRAY},
    {GL_TEXTURE_BUFFER, GL_TEXTURE_BINDING_BUFFER},
    {GL_TEXTURE_2D_MULTISAMPLE, GL_TEXTURE_BINDING_2D_MULTISAMPLE},
    {GL_TEXTURE_2D_MULTISAMPLE_ARRAY, GL_TEXTURE_BINDING_2D_MULTISAMPLE_ARRAY},
}};

std::string targetName(GLenum target) {
  switch (target) {
    case GL_TEXTURE_1D:
      return "GL_TEXTURE_1D";
    case GL_TEXTURE_3D:
      return "GL_TEXTURE_3D";
    case GL_TEXTURE_1D_ARRAY:
      return "GL_TEXTURE_1D_ARRAY";
    case GL_TEXTURE_2D_ARRAY:
      return "GL_TEXTURE_2D_ARRAY";
    case GL_TEXTURE_RECTANGLE:
      return "GL_TEXTURE_RECTANGLE";
    case GL_TEXTURE_CUBE_MAP:
      return "GL_TEXTURE_CUBE_MAP";
    case GL_TEXTURE_CUBE_MAP_ARRAY:
      return "GL_TEXTURE_CUBE_MAP_ARRAY";
    case GL_TEXTURE_BUFFER:
      return "GL_TEXTURE_BUFFER";
    case GL_TEXTURE_2D_MULTISAMPLE:
      return "GL_TEXTURE_2D_MULTISAMPLE";
    case GL_TEXTURE_2D_MULTISAMPLE_ARRAY:
      return "GL_TEXTURE_2D_MULTISAMPLE_ARRAY";
    default:
      return "0x" + hex(GLint(target));
  }
}

}  // namespace

GLenum GlDevice::textureTarget(GLuint name) const {
  if (!compatibility()) {
    GLint target = 0;
    gl_.GetTextureParameteriv(name, GL_TEXTURE_TARGET, &target);
    return GLenum(target);
  }
  // Mesa answers GL_TEXTURE_TARGET on core contexts only (GL_INVALID_ENUM on compatibility ones).
  // glBindTextures binds a texture to the target it was created with, raising no error: bound on the active
  // unit, the one binding that changes (or, if it was bound there already, the one that names it) is its
  // target, and the host's binding goes back.
  GLint unit = 0;
  gl_.GetIntegerv(GL_ACTIVE_TEXTURE, &unit);
  std::array<GLint, kTargetBindings.size()> before{};
  for (size_t i = 0; i < kTargetBindings.size(); ++i) gl_.GetIntegerv(kTargetBindings[i].second, &before[i]);
  gl_.BindTextures(GLuint(unit - GL_TEXTURE0), 1, &name);
  GLenum target = 0;
  for (size_t i = 0; i < kTargetBindings.size(); ++i) {
    GLint now = 0;
    gl_.GetIntegerv(kTargetBindings[i].second, &now);
    if (now != before[i]) {
      target = kTargetBindings[i].first;
      gl_.BindTexture(target, GLuint(before[i]));
    } else if (now == GLint(name)) {
      target = kTargetBindings[i].first;
    }
  }
  return target;
}

// The checks createTexture and importTexture share; `name` starts every message ("createTexture texture
// 'a'").
Status GlDevice::checkTextureDesc(const TextureDesc& desc, const std::string& name) const {
  return common::checkTextureDesc(desc, glFormat(desc.format).internalFormat != 0, limits_, kLimitNames,
                                  name);
}

Result<TextureHandle> GlDevice::createTexture(const TextureDesc& desc) {
  DERMIS_TRY(checkLost());
  DERMIS_TRY(checkTextureDesc(desc, "createTexture " + describe("texture", desc.debugName)));
  takeHostErrors("createTexture");
  const GlFormat format = glFormat(desc.format);
  GlTexture texture{0, desc, {}, false};
  gl_.CreateTextures(GL_TEXTURE_2D, 1, &texture.name);
  gl_.TextureStorage2D(texture.name, GLsizei(desc.mipLevels), format.internalFormat, GLsizei(desc.width),
                       GLsizei(desc.height));
  if (Status status = checkAllocation(gl_, "glTextureStorage2D for " + describe("texture", desc.debugName));
      !status) {
    gl_.DeleteTextures(1, &texture.name);
    return status.error();
  }
  labelObject(gl_, GL_TEXTURE, texture.name, desc.debugName);
  return textures_.insert(std::move(texture));
}

void GlDevice::destroy(TextureHandle handle) {
  if (handle.isNull() || lost_) return;
  GlTexture texture;
  if (!textures_.erase(handle, &texture)) return reportStale("texture", textures_.wasIssued(handle));
  framebuffers_.forget(gl_, texture.name);
  if (!texture.imported) gl_.DeleteTextures(1, &texture.name);
}

std::string GlDevice::importProblem(GLuint name, const TextureDesc& desc) const {
  if (const GLenum target = textureTarget(name); target != GL_TEXTURE_2D)
    return "is a " + targetName(target) + " texture, not GL_TEXTURE_2D";
  auto level = [&](GLint mip, GLenum parameter) {
    GLint value = 0;
    gl_.GetTextureLevelParameteriv(name, mip, parameter, &value);
    return value;
  };
  const auto expected = GLint(glFormat(desc.format).internalFormat);
  if (const GLint found = level(0, GL_TEXTURE_INTERNAL_FORMAT); found != expected)
    return "has internal format 0x" + hex(found) + ", " + formatName(desc.format) + " is 0x" + hex(expected);
  for (uint32_t mip = 0; mip < desc.mipLevels; ++mip) {
    const GLint width = level(GLint(mip), GL_TEXTURE_WIDTH), height = level(GLint(mip), GL_TEXTURE_HEIGHT);
    if (width != GLint(mipExtent(desc.width, mip)) || height != GLint(mipExtent(desc.height, mip)))
      return "mip " + std::to_string(mip) + " is " + std::to_string(width) + "x" + std::to_string(height) +
             ", the description says " + std::to_string(mipExtent(desc.width, mip)) + "x" +
             std::to_string(mipExtent(desc.height, mip));
  }
  // Texture-object state that Dermis's sampler objects do not override would change what its shaders read.
  GLint baseLevel = 0;
  gl_.GetTextureParameteriv(name, GL_TEXTURE_BASE_LEVEL, &baseLevel);
  if (baseLevel != 0) return "has GL_TEXTURE_BASE_LEVEL " + std::to_string(baseLevel) + " (Dermis needs 0)";
  std::array<GLint, 4> swizzle{};
  gl_.GetTextureParameteriv(name, GL_TEXTURE_SWIZZLE_RGBA, swizzle.data());
  if (swizzle != std::array<GLint, 4>{GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA})
    return "has a non-identity GL_TEXTURE_SWIZZLE_RGBA";
  return {};
}

Result<TextureHandle> GlDevice::importTexture(GLuint name, const TextureDesc& desc) {
  DERMIS_TRY(checkLost());
  const std::string what =
      "importTexture " + describe("texture", desc.debugName) + " (GL name " + std::to_string(name) + ")";
  DERMIS_TRY(checkTextureDesc(desc, what));
  // glIsTexture first: the parameter queries below raise GL_INVALID_OPERATION for names that are not
  // textures.
  if (name == 0 || !gl_.IsTexture(name))
    return makeError(ErrorCode::InvalidArgument, MessageId::GlImportNotTexture,
                     what + ": not a texture of the device's context (or of one sharing with it)");
  if (const std::string problem = importProblem(name, desc); !problem.empty())
    return makeError(ErrorCode::InvalidArgument, MessageId::GlImportMismatch, what + " " + problem);
  // Not labelled: the object label is the host's.
  return textures_.insert(GlTexture{name, desc, {}, true});
}

Status GlDevice::resetStateCache() {
  DERMIS_TRY(checkLost());
  framebuffers_.clear(gl_);
  Status status;
  textures_.forEach([&](TextureHandle, GlTexture& t) {
    if (!t.imported || !status) return;
    const std::string what = "resetStateCache: imported " + describe("texture", t.desc.debugName) +
                             " (GL name " + std::to_string(t.name) + ")";
    if (!gl_.IsTexture(t.name))
      status = makeError(ErrorCode::InvalidUsage, MessageId::GlImportChanged,
                         what + " was deleted by the host; destroy its handle");
    else if (const std::string problem = importProblem(t.name, t.desc); !problem.empty())
      status = makeError(ErrorCode::InvalidUsage, MessageId::GlImportChanged,
                         what + " was respecified and now " + problem + "; destroy and import it again");
  });
  return status;
}

Status GlDevice::writeTexture(TextureHandle handle, uint32_t mipLevel, std::span<const std::byte> data) {
  DERMIS_TRY(checkLost());
  DERMIS_ASSIGN_OR_RETURN(GlTexture * texture, findObject(*this, handle, "texture", "writeTexture"));
  const TextureDesc& desc = texture->desc;
  const std::string name = "writeTexture " + describe("texture", desc.debugName);
  DERMIS_TRY(common::checkTextureUpload(desc, mipLevel, data.size(), name));
  const uint32_t width = mipExtent(desc.width, mipLevel);
  const uint32_t height = mipExtent(desc.height, mipLevel);

  const GlFormat format = glFormat(desc.format);
  PixelStoreScope unpack(gl_, compatibility(), PixelStoreScope::Direction::Unpack);
  if (formatInfo(desc.format).isCompressed)
    gl_.CompressedTextureSubImage2D(texture->name, GLint(mipLevel), 0, 0, GLsizei(width), GLsizei(height),
                                    format.internalFormat, GLsizei(data.size()), data.data());
  else
    gl_.TextureSubImage2D(texture->name, GLint(mipLevel), 0, 0, GLsizei(width), GLsizei(height),
                          format.pixelFormat, format.pixelType, data.data());
  return okStatus();
}

}  // namespace dermis::rhi::gl
