#include "material_import.h"

#include <span>
#include <string_view>

#include "material_description.h"
#include "texture_load.h"
#include "uri.h"

namespace dermis::import::detail {
namespace {

// Where a map comes from before it is loaded: a file, an image of the glTF document, or nowhere.
struct TextureRef {
  std::filesystem::path file;
  int image = -1;
};

struct PendingMaterial {
  MaterialDesc desc;
  TextureRef baseColor, specular, normal, blurSize;
};

Error referenceError(const std::string& where, const std::string& message) {
  return importError(MessageId::MaterialDescription, where + ": " + message);
}

// The glTF image behind a texture index, with the checks tinygltf leaves to us.
Result<TextureRef> gltfTexture(const tinygltf::Model& model, int textureIndex, int texCoord,
                               const std::string& where, Warnings& warnings) {
  if (textureIndex < 0) return TextureRef();
  if (size_t(textureIndex) >= model.textures.size())
    return referenceError(where, "names texture " + std::to_string(textureIndex) + ", but there are " +
                                     std::to_string(model.textures.size()) + " textures");
  if (texCoord != 0)
    warnings.push_back({MessageId::GltfWarning, where + " uses TEXCOORD_" + std::to_string(texCoord) +
                                                    "; Dermis imports TEXCOORD_0 only"});
  const int source = model.textures[size_t(textureIndex)].source;
  if (source < 0) {
    warnings.push_back(
        {MessageId::GltfWarning, where + ": texture " + std::to_string(textureIndex) +
                                     " has no core glTF image source (an extension's?); ignored"});
    return TextureRef();
  }
  if (size_t(source) >= model.images.size())
    return referenceError(where, "texture " + std::to_string(textureIndex) + " names image " +
                                     std::to_string(source) + ", but there are " +
                                     std::to_string(model.images.size()) + " images");
  return TextureRef{{}, source};
}

Status applyGltfMaterial(const tinygltf::Model& model, int index, const std::string& where,
                         const std::optional<std::filesystem::path>& baseDir, PendingMaterial& pending,
                         Warnings& warnings) {
  if (size_t(index) >= model.materials.size())
    return referenceError(
        where, "does not exist (there are " + std::to_string(model.materials.size()) + " materials)");
  const tinygltf::Material& material = model.materials[size_t(index)];
  MaterialDesc& desc = pending.desc;
  desc.name = material.name;
  desc.doubleSided = material.doubleSided;
  const std::vector<double>& factor = material.pbrMetallicRoughness.baseColorFactor;
  if (factor.size() == 4) desc.baseColorFactor = glm::vec4(factor[0], factor[1], factor[2], factor[3]);
  const tinygltf::TextureInfo& base = material.pbrMetallicRoughness.baseColorTexture;
  DERMIS_ASSIGN_OR_RETURN(pending.baseColor, gltfTexture(model, base.index, base.texCoord,
                                                         where + " baseColorTexture", warnings));
  const tinygltf::NormalTextureInfo& normal = material.normalTexture;
  DERMIS_ASSIGN_OR_RETURN(
      pending.normal, gltfTexture(model, normal.index, normal.texCoord, where + " normalTexture", warnings));
  if (normal.index >= 0) desc.normalScale = float(normal.scale);

  DERMIS_ASSIGN_OR_RETURN(const std::optional<MaterialDescription> extras,
                          parseMaterialExtras(material.extras_json_string, baseDir, where));
  if (!extras) return okStatus();
  if (extras->baseColorMap) pending.baseColor = {*extras->baseColorMap};
  if (extras->specularMap) pending.specular = {*extras->specularMap};
  if (extras->normalMap) pending.normal = {*extras->normalMap};
  if (extras->blurSizeMap) pending.blurSize = {*extras->blurSizeMap};
  desc.baseColorFactor = extras->baseColorFactor.value_or(desc.baseColorFactor);
  desc.specularIntensity = extras->specularIntensity.value_or(desc.specularIntensity);
  desc.specularExponent = extras->specularExponent.value_or(desc.specularExponent);
  desc.normalScale = extras->normalScale.value_or(desc.normalScale);
  desc.blurSizeScale = extras->blurSizeScale.value_or(desc.blurSizeScale);
  desc.doubleSided = extras->doubleSided.value_or(desc.doubleSided);
  return okStatus();
}

void applySidecar(const MaterialDescription& sidecar, const std::filesystem::path& path,
                  PendingMaterial& pending) {
  MaterialDesc& desc = pending.desc;
  // "LeePerrySmith.dermis.json" names the material "LeePerrySmith".
  const std::string file = path.filename().string();
  constexpr std::string_view kSuffix = ".dermis.json";
  const bool dermisSuffix = file.size() > kSuffix.size() && file.ends_with(kSuffix);
  desc.name = dermisSuffix ? file.substr(0, file.size() - kSuffix.size()) : path.stem().string();
  if (sidecar.baseColorMap) pending.baseColor = {*sidecar.baseColorMap};
  if (sidecar.specularMap) pending.specular = {*sidecar.specularMap};
  if (sidecar.normalMap) pending.normal = {*sidecar.normalMap};
  if (sidecar.blurSizeMap) pending.blurSize = {*sidecar.blurSizeMap};
  desc.baseColorFactor = sidecar.baseColorFactor.value_or(desc.baseColorFactor);
  desc.specularIntensity = sidecar.specularIntensity.value_or(desc.specularIntensity);
  desc.specularExponent = sidecar.specularExponent.value_or(desc.specularExponent);
  desc.normalScale = sidecar.normalScale.value_or(desc.normalScale);
  desc.blurSizeScale = sidecar.blurSizeScale.value_or(desc.blurSizeScale);
  desc.doubleSided = sidecar.doubleSided.value_or(desc.doubleSided);
}

std::string embeddedName(const tinygltf::Image& image, int index) {
  if (image.mimeType == "image/jpeg") return "images[" + std::to_string(index) + "].jpg";
  if (image.mimeType == "image/png") return "images[" + std::to_string(index) + "].png";
  return "images[" + std::to_string(index) + "]";
}

Result<MaterialTexture> resolve(const Document& document, const TextureRef& ref, TextureRole role,
                                const MaterialSource& source) {
  MaterialTexture texture;
  if (!ref.file.empty()) {
    texture.source = ref.file.string();
    if (source.loadTextures) {
      DERMIS_ASSIGN_OR_RETURN(texture.image, loadTextureFile(ref.file, role));
    }
    return texture;
  }
  if (ref.image < 0) return texture;
  const tinygltf::Image& image = document.model.images[size_t(ref.image)];
  const bool external = !image.uri.empty() && !isDataUri(image.uri);
  if (external && !document.baseDir)
    return importError(dermis::image::MessageId::ImageRead,
                       "image " + std::to_string(ref.image) + " is the external file '" + image.uri +
                           "', but in-memory imports read no files",
                       ErrorCode::Io);
  const std::filesystem::path file =
      external ? *document.baseDir / percentDecode(image.uri) : std::filesystem::path();
  texture.source = external ? file.string() : source.assetName + "#images[" + std::to_string(ref.image) + "]";
  if (!source.loadTextures) return texture;
  if (image.image.empty()) {
    if (!external)
      return importError(dermis::image::MessageId::ImageRead,
                         "image " + std::to_string(ref.image) + " has no data");
    // tinygltf only warns about an external image it cannot read; loading the file reports it properly.
    DERMIS_ASSIGN_OR_RETURN(texture.image, loadTextureFile(file, role));
    return texture;
  }
  const auto bytes = std::as_bytes(std::span(image.image));
  DERMIS_ASSIGN_OR_RETURN(
      texture.image,
      loadTextureBytes(bytes, external ? file.string() : embeddedName(image, ref.image), role));
  return texture;
}

}  // namespace

Result<MaterialDesc> importMaterial(const Document& document, const MaterialSource& source,
                                    Warnings& warnings) {
  PendingMaterial pending;
  const std::string where = "material " + std::to_string(source.materialIndex);
  if (source.sidecar) {
    DERMIS_ASSIGN_OR_RETURN(const MaterialDescription sidecar, readMaterialSidecar(*source.sidecar));
    applySidecar(sidecar, *source.sidecar, pending);
  } else if (source.materialIndex >= 0) {
    DERMIS_TRY(
        applyGltfMaterial(document.model, source.materialIndex, where, document.baseDir, pending, warnings));
  }
  const std::string named = source.sidecar
                                ? "material description '" + source.sidecar->string() + "'"
                                : where + (pending.desc.name.empty() ? "" : " '" + pending.desc.name + "'");
  const struct {
    const TextureRef& ref;
    TextureRole role;
    MaterialTexture& out;
    const char* what;
  } maps[] = {{pending.baseColor, TextureRole::BaseColor, pending.desc.baseColor, "base colour map"},
              {pending.specular, TextureRole::Specular, pending.desc.specular, "specular map"},
              {pending.normal, TextureRole::Normal, pending.desc.normal, "normal map"},
              {pending.blurSize, TextureRole::BlurSize, pending.desc.blurSize, "blur-size map"}};
  for (const auto& map : maps) {
    Result<MaterialTexture> texture = resolve(document, map.ref, map.role, source);
    if (!texture.ok()) return withContext(texture.error(), named + " " + map.what);
    map.out = std::move(*texture);
  }
  return std::move(pending.desc);
}

}  // namespace dermis::import::detail
