// Validated, typed reading of glTF accessors. Every read checks the accessor against what its use expects
// (type, component type, normalisation), its element count against a limit, and its byte range against the
// bufferView and buffer, before a single element is read.
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string_view>
#include <vector>

#include <tiny_gltf.h>
#include <glm/glm.hpp>

#include "dermis/result.h"

namespace dermis::import::detail {

// Accessors larger than this are rejected before anything is allocated (64 Mi elements: far beyond any skin
// cage, far below what a hostile count could make us allocate).
inline constexpr size_t kMaxAccessorCount = size_t(1) << 26;

// How an accessor's components may be stored for a given use.
enum class Storage : uint8_t { Float, UByteNorm, UShortNorm, ByteNorm, ShortNorm, UByte, UShort, UInt };

// `what` names the use in messages: "POSITION", "indices", "skin 0 inverseBindMatrices", ...
struct AccessorUse {
  std::string_view what;
  int type = TINYGLTF_TYPE_SCALAR;
  std::initializer_list<Storage> storage;
};

// Components as doubles (exact for every glTF component type), `components` per element; normalised integers
// are already mapped to [0, 1] / [-1, 1] as the glTF spec defines.
struct AccessorData {
  size_t count = 0;
  int components = 0;
  std::vector<double> values;
};

// Errors are GltfAccessor (GltfUnsupported for sparse accessors or ones without a bufferView) and name the
// accessor index and `use.what`.
Result<AccessorData> readAccessor(const tinygltf::Model& model, int accessor, const AccessorUse& use);

Result<std::vector<float>> readFloats(const tinygltf::Model& model, int accessor, const AccessorUse& use);
Result<std::vector<uint32_t>> readUInts(const tinygltf::Model& model, int accessor, const AccessorUse& use);
Result<std::vector<glm::mat4>> readMat4(const tinygltf::Model& model, int accessor, const AccessorUse& use);

// glm vectors (vec2/3/4, uvec4) of an accessor whose `use.type` has Vec's length.
template <class Vec>
Result<std::vector<Vec>> readVectors(const tinygltf::Model& model, int accessor, const AccessorUse& use) {
  DERMIS_ASSIGN_OR_RETURN(const AccessorData data, readAccessor(model, accessor, use));
  std::vector<Vec> out(data.count);
  for (size_t i = 0; i < data.count; ++i)
    for (int c = 0; c < Vec::length() && c < data.components; ++c)
      out[i][c] = static_cast<typename Vec::value_type>(data.values[i * size_t(data.components) + size_t(c)]);
  return out;
}

// The element count an accessor declares, after checking that the accessor exists (for cross-checks such as
// "NORMAL has as many elements as POSITION" before reading).
Result<size_t> accessorCount(const tinygltf::Model& model, int accessor, std::string_view what);

}  // namespace dermis::import::detail
