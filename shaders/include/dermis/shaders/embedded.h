// The GLSL 450 shaders of Dermis, embedded at build time (no run-time file lookup).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dermis/rhi/descriptions.h"
#include "dermis/rhi/result.h"

namespace dermis::shaders {

struct EmbeddedShader {
  const char* name;  // path under shaders/, e.g. "texture_light.frag"
  rhi::ShaderStage stage;
  const char* text;  // includes expanded, with #line directives naming `files` by index
  const char* const* files;
  size_t fileCount;
};

std::span<const EmbeddedShader> all();

// The embedded shader called `name`, or null.
const EmbeddedShader* find(std::string_view name);

// A ShaderDesc for `shader` with `defines` (e.g. "DERMIS_SHADOWS 1") inserted after its #version line.
rhi::ShaderDesc makeShaderDesc(const EmbeddedShader& shader, const std::vector<std::string>& defines = {});

// Looks `name` up and builds its ShaderDesc; an unknown name is an error naming it.
rhi::Result<rhi::ShaderDesc> shaderDesc(std::string_view name, const std::vector<std::string>& defines = {});

}  // namespace dermis::shaders
