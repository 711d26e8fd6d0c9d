// The stability suite's own shaders (tests/stability/shaders), embedded with their SPIR-V at build time like
// the plugin's, so one ShaderDesc serves every backend (Vulkan takes no GLSL at run time).
#pragma once

#include <span>

#include "dermis/shaders/embedded.h"

namespace dermis::stability::embedded {

std::span<const shaders::EmbeddedShader> all();

}  // namespace dermis::stability::embedded
