// The public entry points: read the bytes, then run the import steps in order (each validates its own input)
// and assemble the character only once every step has succeeded.
#include <exception>
#include <new>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "animation_import.h"
#include "dermis/import/gltf.h"
#include "file_read.h"
#include "gltf_document.h"
#include "hierarchy.h"
#include "material_import.h"
#include "mesh_import.h"
#include "skin.h"
#include "weld.h"

namespace dermis::import {
namespace {

using namespace detail;

struct Selection {
  int mesh = -1;
  int node = -1;  // the node carrying the mesh (a skinned one when there is one); -1: none does
};

Result<Selection> selectMesh(const tinygltf::Model& model, int requested) {
  if (model.meshes.empty()) return importError(MessageId::GltfNoMesh, "the asset has no meshes");
  for (size_t n = 0; n < model.nodes.size(); ++n)
    if (model.nodes[n].mesh >= int64_t(model.meshes.size()))
      return importError(dermis::MessageId::GltfHierarchy,
                         "node " + std::to_string(n) + " names mesh " + std::to_string(model.nodes[n].mesh) +
                             ", but there are " + std::to_string(model.meshes.size()) + " meshes");
  Selection selection;
  if (requested >= 0) {
    if (size_t(requested) >= model.meshes.size())
      return importError(MessageId::GltfNoMesh, "mesh " + std::to_string(requested) +
                                                    " was requested, but there are " +
                                                    std::to_string(model.meshes.size()) + " meshes");
    selection.mesh = requested;
  } else {
    for (const tinygltf::Node& node : model.nodes)
      if (node.mesh >= 0 && node.skin >= 0) {
        selection.mesh = node.mesh;
        break;
      }
    if (selection.mesh < 0) selection.mesh = 0;
  }
  for (size_t pass = 0; pass < 2 && selection.node < 0; ++pass)
    for (size_t n = 0; n < model.nodes.size(); ++n)
      if (model.nodes[n].mesh == selection.mesh && (pass == 1 || model.nodes[n].skin >= 0)) {
        selection.node = int(n);
        break;
      }
  return selection;
}

Result<ImportedCharacter> importDocument(const Document& document, const std::string& name,
                                         const std::optional<std::filesystem::path>& sidecar,
                                         const ImportOptions& options, Warnings& warnings) {
  const tinygltf::Model& model = document.model;
  DERMIS_ASSIGN_OR_RETURN(const Selection selection, selectMesh(model, options.meshIndex));
  DERMIS_ASSIGN_OR_RETURN(Hierarchy hierarchy, importHierarchy(model));

  ImportedCharacter character;
  Skeleton& skeleton = character.skeleton;
  const int skinIndex = selection.node >= 0 ? model.nodes[size_t(selection.node)].skin : -1;
  if (skinIndex >= 0) {
    DERMIS_ASSIGN_OR_RETURN(skeleton.skin, importSkin(model, skinIndex, hierarchy.skeletonIndexOf));
  }
  skeleton.meshNode = selection.node >= 0 ? int32_t(hierarchy.skeletonIndexOf[size_t(selection.node)]) : -1;

  MeshImportOptions meshOptions;
  meshOptions.skinned = skinIndex >= 0;
  meshOptions.jointCount = skeleton.skin.joints.size();
  meshOptions.flipUvOrigin = options.flipUvOrigin;
  DERMIS_ASSIGN_OR_RETURN(const MeshSoup soup, importMesh(model, selection.mesh, meshOptions, warnings));
  DERMIS_ASSIGN_OR_RETURN(character.cage, weld(soup, warnings));
  DERMIS_ASSIGN_OR_RETURN(character.animations, importAnimations(model, hierarchy, warnings));
  skeleton.nodes = std::move(hierarchy.nodes);
  DERMIS_TRY(validate(skeleton));

  if (skinIndex < 0 && skeleton.meshNode >= 0)
    character.meshToWorld = evaluatePose(skeleton, nullptr, 0.0).global[size_t(skeleton.meshNode)];

  MaterialSource material;
  material.materialIndex = soup.material;
  material.sidecar = sidecar;
  material.assetName = name;
  material.loadTextures = options.loadTextures;
  DERMIS_ASSIGN_OR_RETURN(character.material, importMaterial(document, material, warnings));
  return character;
}

void report(const Warnings& warnings, const std::string& name, const ImportOptions& options,
            ImportedCharacter& character) {
  for (const Warning& warning : warnings) {
    character.warnings.push_back(name + ": " + warning.text);
    const LogMessage message{LogLevel::Warning, warning.id, warning.idName, character.warnings.back()};
    if (options.log)
      options.log(message);
    else
      logToStderr(message);
  }
}

Result<ImportedCharacter> run(std::span<const std::byte> data, const std::string& name,
                              const std::optional<std::filesystem::path>& baseDir,
                              const std::optional<std::filesystem::path>& sidecar,
                              const ImportOptions& options) {
  // Nothing below throws by design, but tinygltf, nlohmann::json and allocation can: no exception crosses the
  // API.
  try {
    Warnings warnings;
    DocumentSource source{data, baseDir, options.loadTextures};
    Result<Document> document = loadDocument(source, warnings);
    if (!document.ok()) return withContext(document.error(), name);
    Result<ImportedCharacter> character = importDocument(*document, name, sidecar, options, warnings);
    if (!character.ok()) return withContext(character.error(), name);
    report(warnings, name, options, *character);
    return character;
  } catch (const std::bad_alloc&) {
    return importError(dermis::MessageId::MeshTooLarge, name + ": out of memory while importing",
                       ErrorCode::OutOfMemory);
  } catch (const std::exception& e) {
    return importError(MessageId::GltfParse, name + ": unexpected error: " + e.what());
  }
}

std::optional<std::filesystem::path> explicitSidecar(const ImportOptions& options) {
  if (options.materialSidecar.empty()) return std::nullopt;
  return options.materialSidecar;
}

}  // namespace

Result<ImportedCharacter> importGltf(const std::filesystem::path& path, const ImportOptions& options) {
  const std::string name = path.string();
  Result<std::vector<std::byte>> bytes = readRegularFile(path, kMaxGltfFileBytes, "the glTF file");
  if (!bytes.ok()) return bytes.error();

  const std::filesystem::path baseDir =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::optional<std::filesystem::path> sidecar = explicitSidecar(options);
  if (!sidecar) {
    const std::filesystem::path candidate = baseDir / (path.stem().string() + ".dermis.json");
    // Anything there by that name is meant as the description; reading it refuses what is not a file.
    std::error_code ec;
    if (std::filesystem::exists(candidate, ec)) sidecar = candidate;
  }
  return run(*bytes, name, baseDir, sidecar, options);
}

Result<ImportedCharacter> importGltfFromMemory(std::span<const std::byte> data, std::string_view nameHint,
                                               const ImportOptions& options) {
  return run(data, std::string(nameHint), std::nullopt, explicitSidecar(options), options);
}

}  // namespace dermis::import
