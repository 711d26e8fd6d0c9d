// Fills a device's GL function table through the host's getProcAddress and checks that the current context
// is OpenGL 4.5 with every function the backend calls.
#pragma once

#include <glad/gl.h>

#include "dermis/rhi/gl/gl_device.h"

namespace dermis::rhi::gl {

Status loadGl(GladGLContext& gl, GetProcAddressFn getProcAddress);

}  // namespace dermis::rhi::gl
