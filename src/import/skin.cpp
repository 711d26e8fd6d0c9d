#include "skin.h"

#include <cmath>
#include <string>
#include <unordered_set>

#include "accessors.h"
#include "errors.h"

namespace dermis::import::detail {
namespace {

Error skinError(std::string message) {
  return importError(dermis::MessageId::GltfSkin, std::move(message));
}

bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

}  // namespace

Result<Skin> importSkin(const tinygltf::Model& model, int skinIndex,
                        const std::vector<uint32_t>& skeletonIndexOf) {
  if (skinIndex < 0 || size_t(skinIndex) >= model.skins.size())
    return skinError("skin " + std::to_string(skinIndex) + " does not exist (there are " +
                     std::to_string(model.skins.size()) + " skins)");
  const tinygltf::Skin& gltfSkin = model.skins[size_t(skinIndex)];
  const std::string where = "skin " + std::to_string(skinIndex);
  if (gltfSkin.joints.empty()) return skinError(where + " has no joints");

  Skin skin;
  std::unordered_set<int> seen;
  for (size_t j = 0; j < gltfSkin.joints.size(); ++j) {
    const int node = gltfSkin.joints[j];
    if (node < 0 || size_t(node) >= skeletonIndexOf.size())
      return skinError(where + " joint " + std::to_string(j) + " names node " + std::to_string(node) +
                       ", but there are " + std::to_string(skeletonIndexOf.size()) + " nodes");
    if (!seen.insert(node).second)
      return skinError(where + " joint " + std::to_string(j) + " repeats node " + std::to_string(node));
    skin.joints.push_back(skeletonIndexOf[size_t(node)]);
  }

  if (gltfSkin.inverseBindMatrices < 0) {
    // glTF: without the accessor, each inverse bind matrix is the identity.
    skin.inverseBindMatrices.assign(skin.joints.size(), glm::mat4(1.0f));
    return skin;
  }
  const std::string what = where + " inverseBindMatrices";
  DERMIS_ASSIGN_OR_RETURN(skin.inverseBindMatrices, readMat4(model, gltfSkin.inverseBindMatrices,
                                                             {what, TINYGLTF_TYPE_MAT4, {Storage::Float}}));
  if (skin.inverseBindMatrices.size() != skin.joints.size())
    return skinError(where + " has " + std::to_string(skin.joints.size()) + " joints but " +
                     std::to_string(skin.inverseBindMatrices.size()) + " inverse bind matrices (accessor " +
                     std::to_string(gltfSkin.inverseBindMatrices) + ")");
  for (size_t j = 0; j < skin.inverseBindMatrices.size(); ++j)
    if (!finite(skin.inverseBindMatrices[j]))
      return skinError(where + " inverse bind matrix " + std::to_string(j) + " is not finite (NaN or Inf)");
  return skin;
}

}  // namespace dermis::import::detail
