// The character an example host shows: the embedded default head, or one imported from glTF with its skeleton
// and first animation, and its bounds. Every example host loads its scene here, so --scene, --flip-uv,
// --material and --level mean the same in each.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/animation.h"
#include "dermis/import/character.h"
#include "dermis/renderer.h"
#include "dermis/skeleton.h"

namespace dermis::examples {

struct SceneOptions {
  std::string scene;     // .gltf/.glb; empty: the embedded default head
  bool flipUv = false;   // v -> 1 - v, for bottom-left-origin assets (ImportOptions::flipUvOrigin)
  std::string material;  // a material sidecar (JSON); empty: "<scene stem>.dermis.json" if present
  uint32_t level = 2;    // subdivision level
};

struct Scene {
  CharacterDesc character;             // named "default-head" or after the file's stem
  Skeleton skeleton;                   // empty for a static character
  std::optional<Animation> animation;  // the first one
  import::CharacterBounds bounds;      // world space, in the pose at time 0
};

Result<Scene> loadScene(const SceneOptions& options);

// Joint matrices of a skinned scene at `seconds` of its animation (evaluatePose's rule outside its range), or
// of the rest pose without one.
std::vector<glm::mat4> poseAt(const Scene& scene, double seconds);

}  // namespace dermis::examples
