#include "mesh_import.h"

#include <cmath>
#include <string>

#include "accessors.h"
#include "weights.h"

namespace dermis::import::detail {
namespace {

const char* modeName(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS:
      return "POINTS";
    case TINYGLTF_MODE_LINE:
      return "LINES";
    case TINYGLTF_MODE_LINE_LOOP:
      return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP:
      return "LINE_STRIP";
    case TINYGLTF_MODE_TRIANGLES:
      return "TRIANGLES";
    case TINYGLTF_MODE_TRIANGLE_STRIP:
      return "TRIANGLE_STRIP";
    case TINYGLTF_MODE_TRIANGLE_FAN:
      return "TRIANGLE_FAN";
  }
  return "an unknown mode";
}

int attributeAccessor(const tinygltf::Primitive& primitive, const char* name) {
  const auto it = primitive.attributes.find(name);
  return it == primitive.attributes.end() ? -1 : it->second;
}

constexpr std::initializer_list<Storage> kWeightStorage = {Storage::Float, Storage::UByteNorm,
                                                           Storage::UShortNorm};

// One vertex attribute, with its count checked against the primitive's vertex count and its values for
// NaN/Inf.
template <class Vec>
Result<std::vector<Vec>> readAttribute(const tinygltf::Model& model, int accessor, const AccessorUse& use,
                                       size_t vertexCount, const std::string& where) {
  Result<std::vector<Vec>> values = readVectors<Vec>(model, accessor, use);
  if (!values.ok()) return withContext(values.error(), where);
  if (values->size() != vertexCount)
    return importError(MessageId::GltfAccessor,
                       where + ": accessor " + std::to_string(accessor) + " (" + std::string(use.what) +
                           ") has " + std::to_string(values->size()) + " elements, but POSITION has " +
                           std::to_string(vertexCount));
  for (size_t i = 0; i < values->size(); ++i)
    for (int c = 0; c < Vec::length(); ++c)
      if (!std::isfinite(float((*values)[i][c])))
        return importError(dermis::MessageId::MeshNonFinite,
                           where + ": " + std::string(use.what) + " " + std::to_string(i) + " (accessor " +
                               std::to_string(accessor) + ") is not finite (NaN or Inf)");
  return values;
}

struct Primitive {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::vector<glm::uvec4> joints;
  std::vector<glm::vec4> weights;
  std::vector<uint32_t> indices;
};

Status readSkinAttributes(const tinygltf::Model& model, const tinygltf::Primitive& gltf,
                          const MeshImportOptions& options, const std::string& where, Warnings& warnings,
                          Primitive& out) {
  const int jointsAccessor = attributeAccessor(gltf, "JOINTS_0");
  const int weightsAccessor = attributeAccessor(gltf, "WEIGHTS_0");
  if (jointsAccessor < 0 || weightsAccessor < 0)
    return importError(dermis::MessageId::GltfSkin,
                       where + " lacks JOINTS_0 or WEIGHTS_0, but its node has a skin");
  const size_t n = out.positions.size();
  DERMIS_ASSIGN_OR_RETURN(
      out.weights, readAttribute<glm::vec4>(model, weightsAccessor,
                                            {"WEIGHTS_0", TINYGLTF_TYPE_VEC4, kWeightStorage}, n, where));
  DERMIS_ASSIGN_OR_RETURN(out.joints,
                          readAttribute<glm::uvec4>(
                              model, jointsAccessor,
                              {"JOINTS_0", TINYGLTF_TYPE_VEC4, {Storage::UByte, Storage::UShort}}, n, where));
  // Only the four influences of set 0 are kept, so a second set may only be zero padding.
  if (const int extra = attributeAccessor(gltf, "WEIGHTS_1"); extra >= 0) {
    DERMIS_ASSIGN_OR_RETURN(
        const std::vector<glm::vec4> more,
        readAttribute<glm::vec4>(model, extra, {"WEIGHTS_1", TINYGLTF_TYPE_VEC4, kWeightStorage}, n, where));
    for (const glm::vec4& w : more)
      if (w != glm::vec4(0.0f))
        return importError(MessageId::GltfUnsupported,
                           where +
                               " has non-zero WEIGHTS_1: more than 4 joint influences per vertex are not "
                               "supported");
  }
  const std::string weightsWhere = where + " WEIGHTS_0 (accessor " + std::to_string(weightsAccessor) + ")";
  DERMIS_TRY(normaliseWeights(out.weights, weightsWhere, warnings));
  return checkJoints(out.joints, out.weights, options.jointCount,
                     where + " JOINTS_0 (accessor " + std::to_string(jointsAccessor) + ")");
}

Status readIndices(const tinygltf::Model& model, const tinygltf::Primitive& gltf, const std::string& where,
                   Primitive& out) {
  const size_t n = out.positions.size();
  if (gltf.indices < 0) {
    // Non-indexed: every three vertices are a triangle.
    if (n % 3 != 0)
      return importError(MessageId::GltfAccessor, where + " is not indexed and its " + std::to_string(n) +
                                                      " vertices are not a multiple of 3");
    out.indices.resize(n);
    for (size_t i = 0; i < n; ++i) out.indices[i] = uint32_t(i);
    return okStatus();
  }
  Result<std::vector<uint32_t>> indices =
      readUInts(model, gltf.indices,
                {"indices", TINYGLTF_TYPE_SCALAR, {Storage::UByte, Storage::UShort, Storage::UInt}});
  if (!indices.ok()) return withContext(indices.error(), where);
  const std::string accessor = "accessor " + std::to_string(gltf.indices) + " (indices)";
  if (indices->size() % 3 != 0)
    return importError(MessageId::GltfAccessor, where + ": " + accessor + " has " +
                                                    std::to_string(indices->size()) +
                                                    " indices, not a multiple of 3");
  for (size_t i = 0; i < indices->size(); ++i)
    if ((*indices)[i] >= n)
      return importError(MessageId::GltfAccessor, where + ": " + accessor + " element " + std::to_string(i) +
                                                      " is " + std::to_string((*indices)[i]) +
                                                      ", beyond the " + std::to_string(n) + " vertices");
  out.indices = std::move(*indices);
  return okStatus();
}

Result<Primitive> readPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& gltf,
                                const MeshImportOptions& options, const std::string& where,
                                Warnings& warnings) {
  if (gltf.mode != TINYGLTF_MODE_TRIANGLES)
    return importError(MessageId::GltfUnsupported, where + " uses mode " + modeName(gltf.mode) + " (" +
                                                       std::to_string(gltf.mode) +
                                                       "); only TRIANGLES (4) is supported");
  const int positionAccessor = attributeAccessor(gltf, "POSITION");
  if (positionAccessor < 0) return importError(MessageId::GltfAccessor, where + " has no POSITION attribute");

  Primitive out;
  Result<size_t> count = accessorCount(model, positionAccessor, "POSITION");
  if (!count.ok()) return withContext(count.error(), where);
  const size_t n = *count;
  DERMIS_ASSIGN_OR_RETURN(
      out.positions, readAttribute<glm::vec3>(model, positionAccessor,
                                              {"POSITION", TINYGLTF_TYPE_VEC3, {Storage::Float}}, n, where));
  if (const int a = attributeAccessor(gltf, "NORMAL"); a >= 0) {
    DERMIS_ASSIGN_OR_RETURN(
        out.normals,
        readAttribute<glm::vec3>(model, a, {"NORMAL", TINYGLTF_TYPE_VEC3, {Storage::Float}}, n, where));
  }
  if (const int a = attributeAccessor(gltf, "TEXCOORD_0"); a >= 0) {
    DERMIS_ASSIGN_OR_RETURN(
        out.uvs,
        readAttribute<glm::vec2>(
            model, a,
            {"TEXCOORD_0", TINYGLTF_TYPE_VEC2, {Storage::Float, Storage::UByteNorm, Storage::UShortNorm}}, n,
            where));
    if (options.flipUvOrigin)
      for (glm::vec2& uv : out.uvs) uv.y = 1.0f - uv.y;
  }
  // Tangents are validated so a corrupt accessor is reported, but not kept: the cage is subdivided, and
  // tangents are computed on the refined mesh (tangents.h).
  if (const int a = attributeAccessor(gltf, "TANGENT"); a >= 0)
    DERMIS_TRY(
        readAttribute<glm::vec4>(model, a, {"TANGENT", TINYGLTF_TYPE_VEC4, {Storage::Float}}, n, where));

  if (options.skinned) {
    DERMIS_TRY(readSkinAttributes(model, gltf, options, where, warnings, out));
  } else if (attributeAccessor(gltf, "JOINTS_0") >= 0) {
    warnings.push_back(
        {MessageId::GltfWarning,
         where + " has JOINTS_0, but no node gives the mesh a skin; imported as a static mesh"});
  }
  if (!gltf.targets.empty())
    warnings.push_back({MessageId::GltfWarning, where + " has morph targets, which are ignored"});
  DERMIS_TRY(readIndices(model, gltf, where, out));
  return out;
}

}  // namespace

Result<MeshSoup> importMesh(const tinygltf::Model& model, int meshIndex, const MeshImportOptions& options,
                            Warnings& warnings) {
  if (meshIndex < 0 || size_t(meshIndex) >= model.meshes.size())
    return importError(MessageId::GltfNoMesh, "mesh " + std::to_string(meshIndex) +
                                                  " does not exist (there are " +
                                                  std::to_string(model.meshes.size()) + " meshes)");
  const tinygltf::Mesh& mesh = model.meshes[size_t(meshIndex)];
  if (mesh.primitives.empty())
    return importError(MessageId::GltfNoMesh, "mesh " + std::to_string(meshIndex) + " has no primitives");

  std::vector<Primitive> primitives;
  bool allHaveNormals = true, anyHasUvs = false;
  for (size_t p = 0; p < mesh.primitives.size(); ++p) {
    const std::string where = "mesh " + std::to_string(meshIndex) + " primitive " + std::to_string(p);
    DERMIS_ASSIGN_OR_RETURN(Primitive primitive,
                            readPrimitive(model, mesh.primitives[p], options, where, warnings));
    allHaveNormals = allHaveNormals && !primitive.normals.empty();
    anyHasUvs = anyHasUvs || !primitive.uvs.empty();
    if (mesh.primitives[p].material != mesh.primitives[0].material)
      warnings.push_back(
          {MessageId::GltfWarning, where + " uses material " + std::to_string(mesh.primitives[p].material) +
                                       "; the mesh is imported with primitive 0's material only"});
    primitives.push_back(std::move(primitive));
  }

  MeshSoup soup;
  soup.material = mesh.primitives[0].material;
  size_t vertexTotal = 0;
  for (const Primitive& p : primitives) vertexTotal += p.positions.size();
  if (vertexTotal >= (size_t(1) << 31))
    return importError(dermis::MessageId::MeshTooLarge, "mesh " + std::to_string(meshIndex) + " has " +
                                                            std::to_string(vertexTotal) +
                                                            " vertices, more than 2^31");
  for (size_t p = 0; p < primitives.size(); ++p) {
    Primitive& primitive = primitives[p];
    const auto offset = uint32_t(soup.positions.size());
    const size_t n = primitive.positions.size();
    soup.positions.insert(soup.positions.end(), primitive.positions.begin(), primitive.positions.end());
    if (allHaveNormals)
      soup.normals.insert(soup.normals.end(), primitive.normals.begin(), primitive.normals.end());
    if (anyHasUvs) {
      if (primitive.uvs.empty())
        warnings.push_back({MessageId::GltfWarning, "mesh " + std::to_string(meshIndex) + " primitive " +
                                                        std::to_string(p) +
                                                        " has no TEXCOORD_0; its UVs are (0, 0)"});
      primitive.uvs.resize(n, glm::vec2(0.0f));
      soup.uvs.insert(soup.uvs.end(), primitive.uvs.begin(), primitive.uvs.end());
    }
    soup.joints.insert(soup.joints.end(), primitive.joints.begin(), primitive.joints.end());
    soup.weights.insert(soup.weights.end(), primitive.weights.begin(), primitive.weights.end());
    for (uint32_t i : primitive.indices) soup.indices.push_back(offset + i);
  }
  return soup;
}

}  // namespace dermis::import::detail
