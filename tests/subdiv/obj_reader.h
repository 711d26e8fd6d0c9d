// A tiny OBJ reader for the OpenSubdiv regression shapes, for tests only: `v`, `vt`, `f v[/vt[/vn]]`
// (1-based, any spacing) and `t crease 2/1/0 a b sharpness` tags (0-based). Everything else is ignored.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "dermis/mesh.h"

namespace dermis::test {

// The cage in `path`, or nullopt with `error` saying why. UVs are kept only when every face has them.
std::optional<ControlMesh> readObj(const std::filesystem::path& path, std::string& error);

}  // namespace dermis::test
