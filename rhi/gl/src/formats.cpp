#include "formats.h"

namespace dermis::rhi::gl {

GlFormat glFormat(Format format) {
  switch (format) {
    case Format::Undefined:
      return {};
    case Format::RGBA8:
      return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE};
    case Format::RGBA8_SRGB:
      return {GL_SRGB8_ALPHA8, GL_RGBA, GL_UNSIGNED_BYTE};
    case Format::RG8:
      return {GL_RG8, GL_RG, GL_UNSIGNED_BYTE};
    case Format::RGBA16F:
      return {GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT};
    case Format::R16F:
      return {GL_R16F, GL_RED, GL_HALF_FLOAT};
    case Format::R32F:
      return {GL_R32F, GL_RED, GL_FLOAT};
    case Format::RGBA32F:
      return {GL_RGBA32F, GL_RGBA, GL_FLOAT};
    case Format::D32F:
      return {GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT};
    case Format::BC5:
      return {GL_COMPRESSED_RG_RGTC2, 0, 0};
  }
  return {};
}

}  // namespace dermis::rhi::gl
