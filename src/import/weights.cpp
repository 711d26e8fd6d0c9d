#include "weights.h"

#include <cmath>

namespace dermis::import::detail {
namespace {

constexpr double kSumTolerance = 1e-3;

Error weightError(const std::string& where, size_t vertex, const std::string& problem) {
  return importError(dermis::MessageId::MeshBadWeights,
                     where + ": vertex " + std::to_string(vertex) + " " + problem);
}

}  // namespace

Status normaliseWeights(std::vector<glm::vec4>& weights, const std::string& where, Warnings& warnings) {
  size_t renormalised = 0;
  size_t worstVertex = 0;
  double worstSum = 1.0;
  for (size_t v = 0; v < weights.size(); ++v) {
    glm::vec4& w = weights[v];
    double sum = 0.0;
    for (int i = 0; i < 4; ++i) {
      if (!std::isfinite(w[i])) return weightError(where, v, "has a non-finite weight (NaN or Inf)");
      if (w[i] < 0.0f) return weightError(where, v, "has a negative weight (" + std::to_string(w[i]) + ")");
      sum += double(w[i]);
    }
    if (sum == 0.0) return weightError(where, v, "has all-zero weights, so no joint moves it");
    if (std::abs(sum - 1.0) > kSumTolerance) {
      if (std::abs(sum - 1.0) > std::abs(worstSum - 1.0)) {
        worstSum = sum;
        worstVertex = v;
      }
      w = glm::vec4(glm::dvec4(w) / sum);
      ++renormalised;
    }
  }
  if (renormalised > 0)
    warnings.push_back({dermis::MessageId::MeshWeightsRenormalised,
                        where + ": the weights of " + std::to_string(renormalised) +
                            " vertices did not sum to 1 (worst: vertex " + std::to_string(worstVertex) +
                            ", sum " + std::to_string(worstSum) + "); renormalised"});
  return okStatus();
}

Status checkJoints(std::vector<glm::uvec4>& joints, const std::vector<glm::vec4>& weights, size_t jointCount,
                   const std::string& where) {
  for (size_t v = 0; v < joints.size(); ++v) {
    for (int i = 0; i < 4; ++i) {
      if (joints[v][i] < jointCount) continue;
      if (weights[v][i] != 0.0f)
        return importError(dermis::MessageId::GltfSkin, where + ": vertex " + std::to_string(v) +
                                                            " names joint " + std::to_string(joints[v][i]) +
                                                            " with weight " + std::to_string(weights[v][i]) +
                                                            ", but the skin has " +
                                                            std::to_string(jointCount) + " joints");
      joints[v][i] = 0;
    }
  }
  return okStatus();
}

}  // namespace dermis::import::detail
