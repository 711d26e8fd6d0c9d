// The CPU skeleton: a node hierarchy with a skin, pose evaluation and linear-blend skinning. Plain data
// (glm), no GPU types. skinVertices() is the reference the GPU skinning is tested against, so it favours
// exactness (double accumulation) over speed.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "dermis/result.h"

namespace dermis {

struct Animation;

// One node of the hierarchy. Its local transform is `matrix` when hasMatrix is set, else T * R * S; glTF
// gives a node one or the other, and only TRS nodes may be animated.
struct SkeletonNode {
  std::string name;
  int32_t parent =
      -1;  // index into Skeleton::nodes, always smaller than this node's own index; -1 for a root
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // unit quaternion; glm's constructor takes w first
  glm::vec3 scale{1.0f};
  bool hasMatrix = false;
  glm::mat4 matrix{1.0f};
};

// The joints that deform a mesh. ControlMesh::joints index into `joints`, not into the node list.
struct Skin {
  std::vector<uint32_t> joints;                // node indices
  std::vector<glm::mat4> inverseBindMatrices;  // one per joint: mesh space to the joint's bind space
};

struct Skeleton {
  std::vector<SkeletonNode> nodes;  // parents before children
  Skin skin;                        // empty for a static mesh
  int32_t meshNode = -1;            // the node carrying the mesh, -1 if no node does
};

// Global (model-to-world) matrix of every node, parallel to Skeleton::nodes.
struct Pose {
  std::vector<glm::mat4> global;
};

// Checks parent order, finiteness, unit rotations, joint indices, the inverse bind matrix count and meshNode.
// evaluatePose() and jointMatrices() assume a skeleton that passes.
Status validate(const Skeleton& skeleton);

// `matrix`, or translate(T) * rotate(R) * scale(S).
glm::mat4 localMatrix(const SkeletonNode& node);

// Global node matrices with `animation` (nullptr: the rest pose) sampled at `seconds`; times outside the keys
// clamp to the first/last key. Channels that validate(animation, skeleton) would reject are ignored.
Pose evaluatePose(const Skeleton& skeleton, const Animation* animation, double seconds);

// global(joint) * inverseBind per skin joint. Per glTF, the transform of the skinned mesh's own node plays no
// part: skinned vertices come out in world space.
std::vector<glm::mat4> jointMatrices(const Skeleton& skeleton, const Pose& pose);

struct SkinnedVertices {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // empty when no normals were given
};

// Linear-blend skinning: M = sum_i weights[i] * jointMatrices[joints[i]] (in double), position = M * (p, 1),
// normal = the inverse-transpose of M's upper 3x3 times n, renormalised. Where that normal has no direction
// (a zero or non-finite input normal, or a degenerate M) the result is +Z, as computeVertexNormals() falls
// back. Weights are used as given (the importer normalises them). Errors: attribute counts differ (normals
// may be empty) or a joint index is beyond jointMatrices, whatever its weight, since a GPU would read that
// matrix too.
Result<SkinnedVertices> skinVertices(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                                     std::span<const glm::uvec4> joints, std::span<const glm::vec4> weights,
                                     std::span<const glm::mat4> jointMatrices);

}  // namespace dermis
