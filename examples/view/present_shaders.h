// The presenter's shaders (examples/view/shaders), embedded at build time: GLSL text for the GL presenter
// and, with the Vulkan backend built, SPIR-V for the Vulkan one.
#pragma once

#include <span>
#include <string_view>

#include "dermis/shaders/embedded.h"

namespace dermis::view::shaders {

// Defined by the generated embedded_shaders.cpp.
std::span<const dermis::shaders::EmbeddedShader> all();

// "present.vert" or "present.frag"; null for other names.
inline const dermis::shaders::EmbeddedShader* find(std::string_view name) {
  for (const dermis::shaders::EmbeddedShader& shader : all())
    if (name == shader.name) return &shader;
  return nullptr;
}

}  // namespace dermis::view::shaders
