#include "compatibility.h"

#include <string>
#include <type_traits>

namespace dermis::rhi::gl {

bool isCompatibilityProfile(const GladGLContext& gl) {
  GLint mask = 0;
  gl.GetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  return (mask & GL_CONTEXT_COMPATIBILITY_PROFILE_BIT) != 0;
}

Status loadCompatibilityGl(const GladGLContext& gl, GetProcAddressFn getProcAddress, CompatibilityGl& out) {
  out = {};
  if (!isCompatibilityProfile(gl)) return okStatus();
  std::string missing;
  auto load = [&](auto& function, const char* name) {
    function = reinterpret_cast<std::remove_reference_t<decltype(function)>>(getProcAddress(name));
    if (!function) missing.append(missing.empty() ? "" : ", ").append(name);
  };
  load(out.TexEnvf, "glTexEnvf");
  load(out.GetTexEnvfv, "glGetTexEnvfv");
  load(out.PixelTransferf, "glPixelTransferf");
  if (missing.empty()) return okStatus();
  out = {};
  return makeError(ErrorCode::Unsupported, MessageId::DeviceLoaderFailed,
                   "createDevice: the OpenGL 4.5 compatibility-profile context lacks " + missing);
}

}  // namespace dermis::rhi::gl
