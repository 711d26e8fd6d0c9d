#include "dermis/animation.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>

#include <glm/gtc/quaternion.hpp>

namespace dermis {
namespace {

// There is no core message id for animations yet; gltf.animation is the closest stable one.
Error animationError(std::string message) {
  return makeError(ErrorCode::InvalidData, MessageId::GltfAnimation, std::move(message));
}

bool finite(const glm::vec4& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

glm::dvec4 toDouble(const glm::vec4& v) {
  return glm::dvec4(v);
}

// Quaternions as (x, y, z, w) vectors: the glTF storage order, so arithmetic stays component-wise.
glm::dvec4 normalisedOr(const glm::dvec4& q, const glm::dvec4& fallback) {
  const double length = glm::length(q);
  return (length > 0.0 && std::isfinite(length)) ? q / length : fallback;
}

constexpr glm::dvec4 kIdentityRotation{0.0, 0.0, 0.0, 1.0};

glm::dvec4 slerpShortest(glm::dvec4 a, glm::dvec4 b, double t) {
  a = normalisedOr(a, kIdentityRotation);
  b = normalisedOr(b, kIdentityRotation);
  double cosTheta = glm::dot(a, b);
  // q and -q are the same rotation; negating one takes the shorter of the two arcs between them.
  if (cosTheta < 0.0) {
    b = -b;
    cosTheta = -cosTheta;
  }
  // Nearly parallel: sin(theta) underflows, and linear interpolation is exact to double precision there.
  if (cosTheta > 1.0 - 1e-12) return normalisedOr(a + t * (b - a), a);
  const double theta = std::acos(std::min(cosTheta, 1.0));
  const double sinTheta = std::sin(theta);
  return normalisedOr((std::sin((1.0 - t) * theta) / sinTheta) * a + (std::sin(t * theta) / sinTheta) * b, a);
}

glm::dvec4 keyValue(const AnimationSampler& sampler, size_t key) {
  // CubicSpline keys are (in-tangent, value, out-tangent) triplets.
  return toDouble(sampler.values[sampler.interpolation == Interpolation::CubicSpline ? 3 * key + 1 : key]);
}

glm::vec4 finish(const glm::dvec4& value, AnimationPath path) {
  if (path != AnimationPath::Rotation) return glm::vec4(glm::dvec3(value), 0.0);
  return glm::vec4(normalisedOr(value, kIdentityRotation));
}

}  // namespace

const char* interpolationName(Interpolation interpolation) {
  switch (interpolation) {
    case Interpolation::Linear:
      return "LINEAR";
    case Interpolation::Step:
      return "STEP";
    case Interpolation::CubicSpline:
      return "CUBICSPLINE";
  }
  return "unknown";
}

const char* animationPathName(AnimationPath path) {
  switch (path) {
    case AnimationPath::Translation:
      return "translation";
    case AnimationPath::Rotation:
      return "rotation";
    case AnimationPath::Scale:
      return "scale";
  }
  return "unknown";
}

double Animation::duration() const {
  double last = 0.0;
  for (const AnimationChannel& channel : channels)
    if (!channel.sampler.times.empty()) last = std::max(last, double(channel.sampler.times.back()));
  return last;
}

Status validate(const AnimationSampler& sampler, AnimationPath path) {
  const std::vector<float>& times = sampler.times;
  if (times.empty()) return animationError("has no keys");
  for (size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k])) return animationError("key time " + std::to_string(k) + " is not finite");
    if (k > 0 && !(times[k] > times[k - 1]))
      return animationError("key times are not strictly increasing: key " + std::to_string(k) + " at " +
                            std::to_string(times[k]) + " s follows " + std::to_string(times[k - 1]) + " s");
  }
  const bool cubic = sampler.interpolation == Interpolation::CubicSpline;
  const size_t expected = times.size() * (cubic ? 3 : 1);
  if (sampler.values.size() != expected)
    return animationError("has " + std::to_string(times.size()) + " key times but " +
                          std::to_string(sampler.values.size()) + " output values (" +
                          interpolationName(sampler.interpolation) + " needs " + std::to_string(expected) +
                          ")");
  for (size_t i = 0; i < sampler.values.size(); ++i) {
    if (!finite(sampler.values[i]))
      return animationError("output value " + std::to_string(i) + " is not finite (NaN or Inf)");
    // Tangents may be zero; key values of a rotation must name a direction to be normalised.
    const bool isKeyValue = !cubic || i % 3 == 1;
    if (path == AnimationPath::Rotation && isKeyValue && glm::length(toDouble(sampler.values[i])) == 0.0)
      return animationError("rotation value " + std::to_string(i) + " is a zero quaternion");
  }
  return okStatus();
}

Status validate(const Animation& animation, const Skeleton& skeleton) {
  std::set<std::pair<uint32_t, AnimationPath>> targets;
  for (size_t c = 0; c < animation.channels.size(); ++c) {
    const AnimationChannel& channel = animation.channels[c];
    const std::string where = "animation '" + animation.name + "' channel " + std::to_string(c) + ": ";
    if (channel.node >= skeleton.nodes.size())
      return animationError(where + "targets node " + std::to_string(channel.node) +
                            ", but the skeleton has " + std::to_string(skeleton.nodes.size()) + " nodes");
    if (skeleton.nodes[channel.node].hasMatrix)
      return animationError(where + "targets node " + std::to_string(channel.node) +
                            ", which has a matrix; only TRS nodes can be animated");
    if (!targets.emplace(channel.node, channel.path).second)
      return animationError(where + "animates the " + animationPathName(channel.path) + " of node " +
                            std::to_string(channel.node) + " a second time");
    Status status = validate(channel.sampler, channel.path);
    if (!status.ok()) return animationError(where + "sampler " + status.error().message);
  }
  return okStatus();
}

glm::vec4 sample(const AnimationSampler& sampler, AnimationPath path, double seconds) {
  const std::vector<float>& times = sampler.times;
  const size_t last = times.size() - 1;
  if (!(seconds > times.front())) return finish(keyValue(sampler, 0), path);  // also catches NaN
  if (seconds >= times.back()) return finish(keyValue(sampler, last), path);

  // times[k] <= seconds < times[k + 1]
  const size_t k = size_t(std::upper_bound(times.begin(), times.end(), seconds,
                                           [](double s, float t) { return s < double(t); }) -
                          times.begin()) -
                   1;
  const double t0 = times[k], t1 = times[k + 1];
  const double interval = t1 - t0;
  const double t = (seconds - t0) / interval;

  switch (sampler.interpolation) {
    case Interpolation::Step:
      return finish(keyValue(sampler, k), path);
    case Interpolation::Linear: {
      const glm::dvec4 a = keyValue(sampler, k), b = keyValue(sampler, k + 1);
      if (path == AnimationPath::Rotation) return finish(slerpShortest(a, b, t), path);
      return finish(a + t * (b - a), path);
    }
    case Interpolation::CubicSpline: {
      // glTF 2.0 Appendix C: p(t) = (2t^3 - 3t^2 + 1) v_k + td (t^3 - 2t^2 + t) b_k + (-2t^3 + 3t^2) v_k+1
      //                            + td (t^3 - t^2) a_k+1, with td the key interval.
      const glm::dvec4 vk = toDouble(sampler.values[3 * k + 1]);
      const glm::dvec4 bk = toDouble(sampler.values[3 * k + 2]);
      const glm::dvec4 ak1 = toDouble(sampler.values[3 * (k + 1)]);
      const glm::dvec4 vk1 = toDouble(sampler.values[3 * (k + 1) + 1]);
      const double t2 = t * t, t3 = t2 * t;
      const glm::dvec4 p = (2 * t3 - 3 * t2 + 1) * vk + interval * (t3 - 2 * t2 + t) * bk +
                           (-2 * t3 + 3 * t2) * vk1 + interval * (t3 - t2) * ak1;
      return finish(p, path);
    }
  }
  return finish(keyValue(sampler, k), path);
}

}  // namespace dermis
