#include "animation_import.h"

#include <optional>
#include <set>
#include <string>
#include <utility>

#include "accessors.h"

namespace dermis::import::detail {
namespace {

Error animationError(std::string message) {
  return importError(dermis::MessageId::GltfAnimation, std::move(message));
}

std::optional<AnimationPath> pathOf(const std::string& path) {
  if (path == "translation") return AnimationPath::Translation;
  if (path == "rotation") return AnimationPath::Rotation;
  if (path == "scale") return AnimationPath::Scale;
  return std::nullopt;
}

std::optional<Interpolation> interpolationOf(const std::string& name) {
  if (name == "LINEAR") return Interpolation::Linear;
  if (name == "STEP") return Interpolation::Step;
  if (name == "CUBICSPLINE") return Interpolation::CubicSpline;
  return std::nullopt;
}

Result<AnimationSampler> importSampler(const tinygltf::Model& model, const tinygltf::Animation& animation,
                                       int samplerIndex, AnimationPath path, const std::string& where) {
  if (samplerIndex < 0 || size_t(samplerIndex) >= animation.samplers.size())
    return animationError(where + " names sampler " + std::to_string(samplerIndex) +
                          ", but the animation has " + std::to_string(animation.samplers.size()));
  const tinygltf::AnimationSampler& gltfSampler = animation.samplers[size_t(samplerIndex)];
  const std::string samplerWhere = where + " sampler " + std::to_string(samplerIndex);
  const std::optional<Interpolation> interpolation = interpolationOf(gltfSampler.interpolation);
  if (!interpolation)
    return animationError(samplerWhere + " has unknown interpolation '" + gltfSampler.interpolation + "'");

  AnimationSampler sampler;
  sampler.interpolation = *interpolation;
  const std::string inputWhat = samplerWhere + " input";
  DERMIS_ASSIGN_OR_RETURN(sampler.times, readFloats(model, gltfSampler.input,
                                                    {inputWhat, TINYGLTF_TYPE_SCALAR, {Storage::Float}}));
  const std::string outputWhat = samplerWhere + " output";
  if (path == AnimationPath::Rotation) {
    DERMIS_ASSIGN_OR_RETURN(sampler.values,
                            readVectors<glm::vec4>(model, gltfSampler.output,
                                                   {outputWhat,
                                                    TINYGLTF_TYPE_VEC4,
                                                    {Storage::Float, Storage::ByteNorm, Storage::UByteNorm,
                                                     Storage::ShortNorm, Storage::UShortNorm}}));
  } else {
    DERMIS_ASSIGN_OR_RETURN(const std::vector<glm::vec3> values,
                            readVectors<glm::vec3>(model, gltfSampler.output,
                                                   {outputWhat, TINYGLTF_TYPE_VEC3, {Storage::Float}}));
    sampler.values.reserve(values.size());
    for (const glm::vec3& v : values) sampler.values.emplace_back(v, 0.0f);
  }
  Status status = validate(sampler, path);
  if (!status.ok()) return withContext(status.error(), samplerWhere);
  return sampler;
}

}  // namespace

Result<std::vector<Animation>> importAnimations(const tinygltf::Model& model, const Hierarchy& hierarchy,
                                                Warnings& warnings) {
  std::vector<Animation> animations;
  for (size_t a = 0; a < model.animations.size(); ++a) {
    const tinygltf::Animation& gltfAnimation = model.animations[a];
    const std::string animationWhere = "animation " + std::to_string(a) +
                                       (gltfAnimation.name.empty() ? "" : " '" + gltfAnimation.name + "'");
    Animation animation;
    animation.name = gltfAnimation.name;
    bool skippedWeights = false;
    std::set<std::pair<int, AnimationPath>> targets;
    for (size_t c = 0; c < gltfAnimation.channels.size(); ++c) {
      const tinygltf::AnimationChannel& channel = gltfAnimation.channels[c];
      const std::string where = animationWhere + " channel " + std::to_string(c);
      if (channel.target_path == "weights") {
        skippedWeights = true;
        continue;
      }
      const std::optional<AnimationPath> path = pathOf(channel.target_path);
      if (!path) return animationError(where + " targets unknown path '" + channel.target_path + "'");
      if (channel.target_node < 0 || size_t(channel.target_node) >= model.nodes.size())
        return animationError(where + " targets node " + std::to_string(channel.target_node) +
                              ", but there are " + std::to_string(model.nodes.size()) + " nodes");
      const uint32_t node = hierarchy.skeletonIndexOf[size_t(channel.target_node)];
      if (hierarchy.nodes[node].hasMatrix)
        return animationError(where + " targets node " + std::to_string(channel.target_node) +
                              ", which has a matrix; glTF animates only TRS nodes");
      if (!targets.emplace(channel.target_node, *path).second)
        return animationError(where + " animates the " + channel.target_path + " of node " +
                              std::to_string(channel.target_node) + " a second time");
      DERMIS_ASSIGN_OR_RETURN(AnimationSampler sampler,
                              importSampler(model, gltfAnimation, channel.sampler, *path, where));
      animation.channels.push_back({node, *path, std::move(sampler)});
    }
    if (skippedWeights)
      warnings.push_back(
          {MessageId::GltfWarning, animationWhere + ": morph-target weight channels are ignored"});
    animations.push_back(std::move(animation));
  }
  return animations;
}

}  // namespace dermis::import::detail
