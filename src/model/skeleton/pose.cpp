#include <cmath>
#include <string>
#include <unordered_set>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "dermis/animation.h"
#include "dermis/skeleton.h"

namespace dermis {
namespace {

Error skeletonError(MessageId id, std::string message) {
  return makeError(ErrorCode::InvalidData, id, std::move(message));
}

template <int N>
bool finite(const glm::vec<N, float>& v) {
  for (int i = 0; i < N; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

bool finite(const glm::mat4& m) {
  return finite(m[0]) && finite(m[1]) && finite(m[2]) && finite(m[3]);
}

struct LocalTrs {
  glm::dvec3 translation;
  glm::dvec4 rotation;  // (x, y, z, w)
  glm::dvec3 scale;
};

// In double, so a deep hierarchy does not accumulate float rounding before the final conversion.
glm::dmat4 trsMatrix(const LocalTrs& trs) {
  const glm::dquat q(trs.rotation.w, trs.rotation.x, trs.rotation.y, trs.rotation.z);
  glm::dmat4 m = glm::mat4_cast(glm::normalize(q));
  m[0] *= trs.scale.x;
  m[1] *= trs.scale.y;
  m[2] *= trs.scale.z;
  m[3] = glm::dvec4(trs.translation, 1.0);
  return m;
}

LocalTrs restTrs(const SkeletonNode& node) {
  return {glm::dvec3(node.translation),
          glm::dvec4(node.rotation.x, node.rotation.y, node.rotation.z, node.rotation.w),
          glm::dvec3(node.scale)};
}

// The checks of validate(const AnimationSampler&) that protect memory; evaluatePose skips channels failing
// them.
bool sampleable(const AnimationSampler& sampler) {
  const size_t perKey = sampler.interpolation == Interpolation::CubicSpline ? 3 : 1;
  return !sampler.times.empty() && sampler.values.size() == sampler.times.size() * perKey;
}

}  // namespace

Status validate(const Skeleton& skeleton) {
  const size_t count = skeleton.nodes.size();
  for (size_t i = 0; i < count; ++i) {
    const SkeletonNode& node = skeleton.nodes[i];
    const std::string where = "skeleton node " + std::to_string(i) + " '" + node.name + "'";
    if (node.parent >= int64_t(i) || node.parent < -1)
      return skeletonError(MessageId::GltfHierarchy, where + " has parent " + std::to_string(node.parent) +
                                                         "; parents must come before their children");
    if (node.hasMatrix
            ? !finite(node.matrix)
            : !(finite(node.translation) &&
                finite(glm::vec4(node.rotation.x, node.rotation.y, node.rotation.z, node.rotation.w)) &&
                finite(node.scale)))
      return skeletonError(MessageId::GltfHierarchy, where + " has a non-finite transform");
    if (!node.hasMatrix && std::abs(glm::length(glm::dquat(node.rotation)) - 1.0) > 1e-3)
      return skeletonError(MessageId::GltfHierarchy, where + " has a rotation that is not a unit quaternion");
  }
  if (skeleton.meshNode < -1 || skeleton.meshNode >= int64_t(count))
    return skeletonError(MessageId::GltfHierarchy, "meshNode " + std::to_string(skeleton.meshNode) +
                                                       " is out of range (" + std::to_string(count) +
                                                       " nodes)");
  const Skin& skin = skeleton.skin;
  if (skin.inverseBindMatrices.size() != skin.joints.size())
    return skeletonError(MessageId::GltfSkin,
                         "the skin has " + std::to_string(skin.joints.size()) + " joints but " +
                             std::to_string(skin.inverseBindMatrices.size()) + " inverse bind matrices");
  std::unordered_set<uint32_t> seen;
  for (size_t j = 0; j < skin.joints.size(); ++j) {
    if (skin.joints[j] >= count)
      return skeletonError(MessageId::GltfSkin, "skin joint " + std::to_string(j) + " names node " +
                                                    std::to_string(skin.joints[j]) + ", beyond the " +
                                                    std::to_string(count) + " nodes");
    if (!seen.insert(skin.joints[j]).second)
      return skeletonError(MessageId::GltfSkin, "skin joint " + std::to_string(j) + " repeats node " +
                                                    std::to_string(skin.joints[j]));
    if (!finite(skin.inverseBindMatrices[j]))
      return skeletonError(MessageId::GltfSkin,
                           "inverse bind matrix " + std::to_string(j) + " is not finite (NaN or Inf)");
  }
  return okStatus();
}

glm::mat4 localMatrix(const SkeletonNode& node) {
  return node.hasMatrix ? node.matrix : glm::mat4(trsMatrix(restTrs(node)));
}

Pose evaluatePose(const Skeleton& skeleton, const Animation* animation, double seconds) {
  const size_t count = skeleton.nodes.size();
  std::vector<LocalTrs> trs;
  trs.reserve(count);
  for (const SkeletonNode& node : skeleton.nodes) trs.push_back(restTrs(node));

  if (animation) {
    for (const AnimationChannel& channel : animation->channels) {
      if (channel.node >= count || skeleton.nodes[channel.node].hasMatrix || !sampleable(channel.sampler))
        continue;
      const glm::dvec4 value(sample(channel.sampler, channel.path, seconds));
      LocalTrs& target = trs[channel.node];
      switch (channel.path) {
        case AnimationPath::Translation:
          target.translation = glm::dvec3(value);
          break;
        case AnimationPath::Rotation:
          target.rotation = value;
          break;
        case AnimationPath::Scale:
          target.scale = glm::dvec3(value);
          break;
      }
    }
  }

  std::vector<glm::dmat4> global(count);
  Pose pose;
  pose.global.reserve(count);
  for (size_t i = 0; i < count; ++i) {
    const SkeletonNode& node = skeleton.nodes[i];
    const glm::dmat4 local = node.hasMatrix ? glm::dmat4(node.matrix) : trsMatrix(trs[i]);
    // A parent that does not come first (an invalid skeleton) is treated as absent rather than read early.
    const bool hasParent = node.parent >= 0 && size_t(node.parent) < i;
    global[i] = hasParent ? global[size_t(node.parent)] * local : local;
    pose.global.push_back(glm::mat4(global[i]));
  }
  return pose;
}

std::vector<glm::mat4> jointMatrices(const Skeleton& skeleton, const Pose& pose) {
  const Skin& skin = skeleton.skin;
  std::vector<glm::mat4> matrices;
  matrices.reserve(skin.joints.size());
  for (size_t j = 0; j < skin.joints.size(); ++j) {
    // Out-of-range entries (a skeleton that fails validate()) read as identity rather than out of bounds.
    const glm::dmat4 global =
        skin.joints[j] < pose.global.size() ? glm::dmat4(pose.global[skin.joints[j]]) : glm::dmat4(1.0);
    const glm::dmat4 inverseBind =
        j < skin.inverseBindMatrices.size() ? glm::dmat4(skin.inverseBindMatrices[j]) : glm::dmat4(1.0);
    matrices.push_back(glm::mat4(global * inverseBind));
  }
  return matrices;
}

}  // namespace dermis
