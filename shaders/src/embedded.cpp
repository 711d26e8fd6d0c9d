#include "dermis/shaders/embedded.h"

#include <algorithm>
#include <sstream>

namespace dermis::shaders {

const EmbeddedShader* find(std::string_view name) {
  for (const EmbeddedShader& shader : all())
    if (name == shader.name) return &shader;
  return nullptr;
}

std::string variantKey(const std::vector<std::string>& defines) {
  std::vector<std::string> normalised;
  for (const std::string& define : defines) {
    std::istringstream words(define);
    std::string word, text;
    while (words >> word) text.append(text.empty() ? "" : " ").append(word);
    normalised.push_back(std::move(text));
  }
  std::sort(normalised.begin(), normalised.end());
  std::string key;
  for (const std::string& define : normalised) key.append(key.empty() ? "" : "|").append(define);
  return key;
}

const SpirvVariant* findVariant(const EmbeddedShader& shader, const std::vector<std::string>& defines) {
  const std::string key = variantKey(defines);
  for (size_t i = 0; i < shader.variantCount; ++i)
    if (key == shader.variants[i].defines) return &shader.variants[i];
  return nullptr;
}

rhi::ShaderDesc makeShaderDesc(const EmbeddedShader& shader, const std::vector<std::string>& defines) {
  rhi::ShaderDesc desc;
  desc.stage = shader.stage;
  desc.name = shader.name;
  if (const SpirvVariant* variant = findVariant(shader, defines))
    desc.spirv.assign(variant->words, variant->words + variant->wordCount);
  desc.sourceFiles.assign(shader.files, shader.files + shader.fileCount);

  // The first line is "#version 450" and the second "#line 2 0" (see embed_shaders.py); defines go between,
  // and the following #line directive keeps the entry file's line numbers intact.
  const std::string_view text = shader.text;
  const size_t firstNewline = text.find('\n');
  desc.glsl.assign(text.substr(0, firstNewline + 1));
  for (const std::string& define : defines) desc.glsl += "#define " + define + "\n";
  desc.glsl.append(text.substr(firstNewline + 1));
  return desc;
}

rhi::Result<rhi::ShaderDesc> shaderDesc(std::string_view name, const std::vector<std::string>& defines) {
  const EmbeddedShader* shader = find(name);
  if (!shader)
    return rhi::makeError(rhi::ErrorCode::InvalidArgument, rhi::MessageId::ShaderEmpty,
                          "no embedded shader named '" + std::string(name) + "'");
  return makeShaderDesc(*shader, defines);
}

}  // namespace dermis::shaders
