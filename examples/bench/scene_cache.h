// A scene's geometry stored next to the reference cache, so dermis-bench sweep on the GPU machine (built
// without dermis::import, whose image library is not there) measures the same glTF characters: the cage, its
// transform and pose, as dermis-bench-import read them here.
#pragma once

#include <filesystem>
#include <vector>

#include "dermis/renderer.h"

namespace dermis::bench {

struct CachedScene {
  ControlMesh cage;
  glm::mat4 modelToWorld{1.0f};
  uint32_t jointCount = 0;
  std::vector<glm::mat4> jointMatrices;
};

Status writeSceneCache(const std::filesystem::path& path, const CachedScene& scene);
// ReferenceCache error when missing or malformed; the cage is validated.
Result<CachedScene> readSceneCache(const std::filesystem::path& path);

}  // namespace dermis::bench
