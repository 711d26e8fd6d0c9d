// What dermis-view shows: the example hosts' scene (examples/common/scene_loader.h) with a line describing it
// and its animation played in a loop.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/animation.h"
#include "dermis/renderer.h"
#include "dermis/skeleton.h"
#include "options.h"
#include "orbit_camera.h"

namespace dermis::view {

struct Scene {
  CharacterDesc character;
  Skeleton skeleton;                   // empty for a static character
  std::optional<Animation> animation;  // the first one, played in a loop
  Bounds bounds;                       // world space, in the pose at time 0
  std::string description;             // one line for the UI
};

// Imports options.scene (with options.flipUv and options.material), or builds the default head when it is
// empty, as examples::loadScene does.
Result<Scene> loadScene(const Options& options);

// Joint matrices of a skinned scene at `seconds` of its animation (looped), or of the rest pose without one;
// none for a static scene.
std::vector<glm::mat4> poseAt(const Scene& scene, double seconds);

}  // namespace dermis::view
