// Samplers: filtering, addressing, border colour, depth comparison (hardware PCF) and anisotropy.
#include <algorithm>
#include <cmath>
#include <string>

#include "gl_device_impl.h"
#include "gl_util.h"

namespace dermis::rhi::gl {
namespace {

GLenum minFilter(Filter min, Filter mip) {
  if (min == Filter::Nearest)
    return mip == Filter::Nearest ? GL_NEAREST_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_LINEAR;
  return mip == Filter::Nearest ? GL_LINEAR_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_LINEAR;
}

GLenum wrap(AddressMode mode) {
  switch (mode) {
    case AddressMode::Repeat:
      return GL_REPEAT;
    case AddressMode::ClampToEdge:
      return GL_CLAMP_TO_EDGE;
    case AddressMode::ClampToBorder:
      return GL_CLAMP_TO_BORDER;
    case AddressMode::MirroredRepeat:
      return GL_MIRRORED_REPEAT;
  }
  return GL_CLAMP_TO_EDGE;
}

}  // namespace

GLenum compareFunc(CompareOp op) {
  switch (op) {
    case CompareOp::Never:
      return GL_NEVER;
    case CompareOp::Less:
      return GL_LESS;
    case CompareOp::LessEqual:
      return GL_LEQUAL;
    case CompareOp::Greater:
      return GL_GREATER;
    case CompareOp::GreaterEqual:
      return GL_GEQUAL;
    case CompareOp::Equal:
      return GL_EQUAL;
    case CompareOp::NotEqual:
      return GL_NOTEQUAL;
    case CompareOp::Always:
      return GL_ALWAYS;
  }
  return GL_ALWAYS;
}

Result<SamplerHandle> GlDevice::createSampler(const SamplerDesc& desc) {
  DERMIS_TRY(checkLost());
  if (!(desc.maxAnisotropy >= 1.0f) || !std::isfinite(desc.maxAnisotropy))
    return makeError(ErrorCode::InvalidArgument, MessageId::SamplerInvalid,
                     "createSampler " + describe("sampler", desc.debugName) +
                         ": maxAnisotropy must be >= 1 (got " + std::to_string(desc.maxAnisotropy) + ")");

  GlSampler sampler;
  gl_.CreateSamplers(1, &sampler.name);
  const GLuint s = sampler.name;
  gl_.SamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GLint(minFilter(desc.minFilter, desc.mipFilter)));
  gl_.SamplerParameteri(s, GL_TEXTURE_MAG_FILTER, desc.magFilter == Filter::Nearest ? GL_NEAREST : GL_LINEAR);
  gl_.SamplerParameteri(s, GL_TEXTURE_WRAP_S, GLint(wrap(desc.addressU)));
  gl_.SamplerParameteri(s, GL_TEXTURE_WRAP_T, GLint(wrap(desc.addressV)));
  const float alpha = desc.border == BorderColor::TransparentBlack ? 0.0f : 1.0f;
  const float rgb = desc.border == BorderColor::OpaqueWhite ? 1.0f : 0.0f;
  const float border[4] = {rgb, rgb, rgb, alpha};
  gl_.SamplerParameterfv(s, GL_TEXTURE_BORDER_COLOR, border);
  if (desc.compareEnable) {
    gl_.SamplerParameteri(s, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    gl_.SamplerParameteri(s, GL_TEXTURE_COMPARE_FUNC, GLint(compareFunc(desc.compare)));
  }
  // Without the extension anisotropy is silently 1, as on hardware that lacks it.
  if (limits_.maxAnisotropy >= 1.0f)
    gl_.SamplerParameterf(s, GL_TEXTURE_MAX_ANISOTROPY, std::min(desc.maxAnisotropy, limits_.maxAnisotropy));
  labelObject(gl_, GL_SAMPLER, s, desc.debugName);
  return samplers_.insert(sampler);
}

void GlDevice::destroy(SamplerHandle handle) {
  if (handle.isNull() || lost_) return;
  GlSampler sampler;
  if (!samplers_.erase(handle, &sampler)) return reportStale("sampler", samplers_.wasIssued(handle));
  gl_.DeleteSamplers(1, &sampler.name);
}

}  // namespace dermis::rhi::gl
