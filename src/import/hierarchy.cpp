#include "hierarchy.h"

#include <cmath>
#include <functional>
#include <queue>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "errors.h"

namespace dermis::import::detail {
namespace {

Error hierarchyError(std::string message) {
  return importError(dermis::MessageId::GltfHierarchy, std::move(message));
}

std::string nodeName(const tinygltf::Model& model, size_t index) {
  const std::string& name = model.nodes[index].name;
  return "node " + std::to_string(index) + (name.empty() ? "" : " '" + name + "'");
}

bool allFinite(const std::vector<double>& values) {
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

Status checkSize(const tinygltf::Model& model, size_t index, const std::vector<double>& values,
                 size_t expected, const char* what) {
  if (!values.empty() && values.size() != expected)
    return hierarchyError(nodeName(model, index) + " " + what + " has " + std::to_string(values.size()) +
                          " numbers; expected " + std::to_string(expected));
  if (!allFinite(values))
    return hierarchyError(nodeName(model, index) + " " + what + " is not finite (NaN or Inf)");
  return okStatus();
}

Result<SkeletonNode> convertNode(const tinygltf::Model& model, size_t index) {
  const tinygltf::Node& node = model.nodes[index];
  DERMIS_TRY(checkSize(model, index, node.matrix, 16, "matrix"));
  DERMIS_TRY(checkSize(model, index, node.translation, 3, "translation"));
  DERMIS_TRY(checkSize(model, index, node.rotation, 4, "rotation"));
  DERMIS_TRY(checkSize(model, index, node.scale, 3, "scale"));

  SkeletonNode out;
  out.name = node.name;
  if (!node.matrix.empty()) {
    // glTF allows a matrix or TRS, not both; when a file gives both, the matrix is what viewers use.
    out.hasMatrix = true;
    for (int i = 0; i < 16; ++i) out.matrix[i / 4][i % 4] = float(node.matrix[size_t(i)]);
    return out;
  }
  if (!node.translation.empty())
    out.translation = glm::vec3(node.translation[0], node.translation[1], node.translation[2]);
  if (!node.scale.empty()) out.scale = glm::vec3(node.scale[0], node.scale[1], node.scale[2]);
  if (!node.rotation.empty()) {
    const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    const double length = glm::length(q);
    if (!(length > 0.0)) return hierarchyError(nodeName(model, index) + " rotation is a zero quaternion");
    out.rotation = glm::quat(q / length);
  }
  return out;
}

}  // namespace

Result<Hierarchy> importHierarchy(const tinygltf::Model& model) {
  const size_t count = model.nodes.size();
  std::vector<int64_t> parentOf(count, -1);
  for (size_t p = 0; p < count; ++p) {
    for (int child : model.nodes[p].children) {
      if (child < 0 || size_t(child) >= count)
        return hierarchyError(nodeName(model, p) + " lists child " + std::to_string(child) +
                              ", but there are " + std::to_string(count) + " nodes");
      if (size_t(child) == p)
        return hierarchyError(nodeName(model, p) + " lists itself as a child (a cycle)");
      if (parentOf[size_t(child)] == int64_t(p))
        return hierarchyError(nodeName(model, p) + " lists child " + std::to_string(child) + " twice");
      if (parentOf[size_t(child)] >= 0)
        return hierarchyError(nodeName(model, size_t(child)) + " has two parents (nodes " +
                              std::to_string(parentOf[size_t(child)]) + " and " + std::to_string(p) + ")");
      parentOf[size_t(child)] = int64_t(p);
    }
  }

  // Kahn's algorithm, always taking the smallest ready index: the result is glTF order whenever glTF order
  // already lists parents first, and nodes never reached lie on a cycle (every node has at most one parent by
  // this point).
  Hierarchy hierarchy;
  hierarchy.skeletonIndexOf.assign(count, UINT32_MAX);
  std::vector<std::vector<uint32_t>> childrenOf(count);
  std::priority_queue<uint32_t, std::vector<uint32_t>, std::greater<>> ready;
  for (size_t i = 0; i < count; ++i) {
    if (parentOf[i] < 0)
      ready.push(uint32_t(i));
    else
      childrenOf[size_t(parentOf[i])].push_back(uint32_t(i));
  }
  while (!ready.empty()) {
    const uint32_t gltfIndex = ready.top();
    ready.pop();
    DERMIS_ASSIGN_OR_RETURN(SkeletonNode node, convertNode(model, gltfIndex));
    node.parent =
        parentOf[gltfIndex] < 0 ? -1 : int32_t(hierarchy.skeletonIndexOf[size_t(parentOf[gltfIndex])]);
    hierarchy.skeletonIndexOf[gltfIndex] = uint32_t(hierarchy.nodes.size());
    hierarchy.nodes.push_back(std::move(node));
    for (uint32_t child : childrenOf[gltfIndex]) ready.push(child);
  }
  for (size_t i = 0; i < count; ++i)
    if (hierarchy.skeletonIndexOf[i] == UINT32_MAX)
      return hierarchyError(nodeName(model, i) +
                            " is part of a cycle in the node hierarchy (it has a parent but no "
                            "root above it)");
  return hierarchy;
}

}  // namespace dermis::import::detail
