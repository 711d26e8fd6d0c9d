// Keyframe animation of skeleton nodes, with glTF 2.0 semantics: per-channel samplers with LINEAR, STEP or
// CUBICSPLINE interpolation of translation, rotation or scale. Plain data, no GPU types.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/result.h"
#include "dermis/skeleton.h"

namespace dermis {

enum class Interpolation : uint8_t { Linear, Step, CubicSpline };
enum class AnimationPath : uint8_t { Translation, Rotation, Scale };

const char* interpolationName(Interpolation interpolation);  // "LINEAR", "STEP", "CUBICSPLINE"
const char* animationPathName(AnimationPath path);           // "translation", "rotation", "scale"

// Keys of one animated property. Translation and scale use xyz of each value (w = 0); rotations are
// quaternions stored (x, y, z, w) as in glTF, and need not be exactly unit: they are normalised after
// interpolation. CubicSpline stores three values per key, in-tangent, value, out-tangent; the tangents are
// per second, so they are scaled by the key interval when evaluated.
struct AnimationSampler {
  Interpolation interpolation = Interpolation::Linear;
  std::vector<float> times;       // seconds, strictly increasing
  std::vector<glm::vec4> values;  // times.size() values, or 3 * times.size() for CubicSpline
};

struct AnimationChannel {
  uint32_t node = 0;  // index into Skeleton::nodes; the node must use TRS, not a matrix
  AnimationPath path = AnimationPath::Translation;
  AnimationSampler sampler;
};

struct Animation {
  std::string name;
  std::vector<AnimationChannel> channels;  // at most one per (node, path)

  double duration() const;  // the last key time over all channels; 0 without channels
};

// Checks that there are keys, that times are finite and strictly increasing, that the value count matches the
// interpolation, that values are finite and that rotation values have a direction. The message starts with
// what is wrong ("key times are not strictly increasing ..."), for callers to prefix with where.
Status validate(const AnimationSampler& sampler, AnimationPath path);

// Every sampler, plus channel targets: in range, TRS nodes only, no (node, path) twice.
Status validate(const Animation& animation, const Skeleton& skeleton);

// The sampler's value at `seconds` (clamped to the first/last key). Rotations: spherical linear interpolation
// along the shorter arc (Linear), the glTF cubic Hermite spline (CubicSpline) or the key (Step), then
// normalised. The sampler must pass validate().
glm::vec4 sample(const AnimationSampler& sampler, AnimationPath path, double seconds);

}  // namespace dermis
