// Hosts keep their own GLM configuration: Dermis's targets force no compile definition on their consumers, so
// code naming a vector's colour (.r/.g/.b/.a) or texture-coordinate (.s/.t) members builds with Dermis's
// headers in the same translation unit.
#include "host_swizzles.h"

#include <glm/glm.hpp>

#include "dermis/frame.h"
#include "dermis/lights.h"

#if defined(GLM_FORCE_XYZW_ONLY) || defined(GLM_ENABLE_EXPERIMENTAL)
#error "a Dermis target forced a GLM configuration macro onto its consumer"
#endif

namespace consumer {

bool hostSwizzlesWork() {
  dermis::Light light;
  light.color = glm::vec3(0.25f, 0.5f, 0.75f);
  dermis::FrameTarget target;
  target.clearColor.a = 0.5f;
  const glm::vec2 uv(0.125f, 0.875f);
  return light.color.r == 0.25f && light.color.g == 0.5f && light.color.b == 0.75f &&
         target.clearColor.w == 0.5f && uv.s == 0.125f && uv.t == 0.875f;
}

}  // namespace consumer
