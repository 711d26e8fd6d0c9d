// glTF 2.0 import (.gltf with external or data: buffers, .glb) of one character: the control cage, the
// skeleton with its skin, the animations and the skin material. Part of dermis::import (tinygltf,
// dermis::image).
//
// Input is untrusted: every accessor, node, skin and animation is checked before use, and any problem returns
// an Error naming the file and what was wrong (accessor / node / skin / animation index, attribute); nothing
// is ever half-imported, and no exception crosses the API.
//
// Dermis material description. glTF has no slot for a skin shader's specular exponent or blur-size map, so
// these come from a JSON object with the keys below, all optional:
//   baseColorMap, specularMap, normalMap, blurSizeMap   image file paths, relative to the file holding them
//   baseColorFactor [r, g, b, a]   specularIntensity   specularExponent   normalScale   blurSizeScale
//   doubleSided
// It is read from either
//   - the material's extras: {"extras": {"dermis": {...}}}. It completes the glTF material: its keys override
//   the
//     glTF values (e.g. normalMap replaces normalTexture), paths are relative to the asset; or
//   - a sidecar file, ImportOptions::materialSidecar or else "<asset stem>.dermis.json" next to the asset
//   (e.g.
//     LeePerrySmith.dermis.json): the object itself, {"specularMap": ...}. It replaces the glTF material
//     entirely, since it exists for assets whose exported material is unusable; paths are relative to the
//     sidecar.
// Unknown keys and wrong types are MaterialDescription errors. Missing image files are ImageRead errors
// naming the file; files that are not a readable image are ImageFormat errors. Defaults: see material.h.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/animation.h"
#include "dermis/foundation/log.h"
#include "dermis/foundation/result.h"
#include "dermis/import/material.h"
#include "dermis/import/message_id.h"
#include "dermis/mesh.h"
#include "dermis/skeleton.h"

namespace dermis::import {

struct ImportOptions {
  bool flipUvOrigin =
      false;  // v -> 1 - v, for assets stored with a bottom-left UV origin (the Lee Perry-Smith head)
  int meshIndex = -1;                     // -1: the first mesh a skinned node uses, else the first mesh
  bool loadTextures = true;               // false: MaterialTexture::source is filled, images are not decoded
  LogCallback log;                        // receives every warning (empty: stderr)
  std::filesystem::path materialSidecar;  // empty: "<asset stem>.dermis.json" next to the asset, if it exists
};

struct ImportedCharacter {
  // All triangle primitives of the mesh, welded (see below), with face-varying UVs and per-vertex normals,
  // joints and weights (normalised). Vertices weld when position, joints and weights are exactly equal.
  ControlMesh cage;
  Skeleton skeleton;  // every glTF node (parents first), the mesh's skin and node
  std::vector<Animation> animations;
  MaterialDesc material;  // primitive 0's material
  // Static meshes: the mesh node's global transform. Skinned meshes: identity, since skinning with
  // jointMatrices() already yields world space (glTF ignores the skinned mesh node's own transform).
  glm::mat4 meshToWorld{1.0f};
  // Also sent to ImportOptions::log as GltfWarning or MeshWeightsRenormalised: renormalised weights, dropped
  // degenerate triangles, ignored morph targets, and tinygltf's own warnings.
  std::vector<std::string> warnings;
};

// Reads the file; external buffers and images resolve against its directory.
Result<ImportedCharacter> importGltf(const std::filesystem::path& path, const ImportOptions& options = {});

// For fuzzing and hosts with their own file system: .glb or .gltf by magic. Reads no files, except an
// explicit ImportOptions::materialSidecar and the images it names; external buffers and images are errors.
// `nameHint` names the data in messages.
Result<ImportedCharacter> importGltfFromMemory(std::span<const std::byte> data, std::string_view nameHint,
                                               const ImportOptions& options = {});

}  // namespace dermis::import
