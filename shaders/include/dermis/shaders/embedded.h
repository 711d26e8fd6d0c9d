// The GLSL 450 shaders of Dermis, embedded at build time (no run-time file lookup).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dermis/rhi/descriptions.h"
#include "dermis/rhi/result.h"

namespace dermis::shaders {

// One define combination of a shader compiled to SPIR-V at build time (shaders/variants.json).
struct SpirvVariant {
  const char* defines;  // sorted, '|'-separated: "DERMIS_PCF_TAPS 4|DERMIS_SHADOWS 1"; "" for none
  const uint32_t* words;
  size_t wordCount;
};

struct EmbeddedShader {
  const char* name;  // path under shaders/, e.g. "texture_light.frag"
  rhi::ShaderStage stage;
  const char* text;  // includes expanded, with #line directives naming `files` by index
  const char* const* files;
  size_t fileCount;
  const SpirvVariant* variants;  // none when the build has no Vulkan backend
  size_t variantCount;
};

std::span<const EmbeddedShader> all();

// The embedded shader called `name`, or null.
const EmbeddedShader* find(std::string_view name);

// The order-independent key of a define list, as SpirvVariant::defines spells it.
std::string variantKey(const std::vector<std::string>& defines);

// The SPIR-V variant of `shader` built for `defines`, or null when none was built.
const SpirvVariant* findVariant(const EmbeddedShader& shader, const std::vector<std::string>& defines);

// A ShaderDesc for `shader` with `defines` (e.g. "DERMIS_SHADOWS 1") inserted after its #version line, and
// the SPIR-V of that variant when it was built (desc.spirv stays empty otherwise, which the Vulkan backend
// reports as rhi.shader.no_spirv; ShaderCache's error names the shader and its defines).
rhi::ShaderDesc makeShaderDesc(const EmbeddedShader& shader, const std::vector<std::string>& defines = {});

// Looks `name` up and builds its ShaderDesc; an unknown name is an error naming it.
rhi::Result<rhi::ShaderDesc> shaderDesc(std::string_view name, const std::vector<std::string>& defines = {});

}  // namespace dermis::shaders
