// Compiled shader variants, created on first use and kept for the renderer's lifetime. A variant is an
// embedded shader plus a list of defines, so a scene only ever compiles the feature combinations it uses.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "dermis/result.h"
#include "dermis/rhi/owned.h"

namespace dermis {

class ShaderCache {
 public:
  explicit ShaderCache(rhi::Device& device) : device_(&device) {}

  // The variant of embedded shader `name` with `defines` (e.g. {"DERMIS_SHADOWS 1"}), compiled once.
  Result<rhi::ShaderHandle> get(std::string_view name, const std::vector<std::string>& defines = {});

  size_t variantCount() const { return shaders_.size(); }

 private:
  rhi::Device* device_;
  std::map<std::string, rhi::OwnedShader, std::less<>> shaders_;
};

}  // namespace dermis
