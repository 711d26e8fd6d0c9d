// Compiler logs name locations by source-string number, which the shader embedder sets with `#line N M`
// directives. This rewrites each location to the file it stands for.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace dermis::rhi::gl {

// Each log line with a location becomes "<file>:<line>: <message>", where <file> is sourceFiles[M] for source
// string M, or `fallback` when M has no entry. Recognised forms: Mesa "M:N(C): error: ...", NVIDIA
// "M(N) : error C0000: ..." and AMD/Intel "ERROR: M:N: ...". Other lines are kept as they are.
std::string translateShaderLog(std::string_view log, std::span<const std::string> sourceFiles,
                               std::string_view fallback);

}  // namespace dermis::rhi::gl
