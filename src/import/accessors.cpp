#include "accessors.h"

#include <algorithm>
#include <cstring>
#include <optional>
#include <string>

#include "errors.h"

namespace dermis::import::detail {
namespace {

Error accessorError(int accessor, std::string_view what, const std::string& message,
                    MessageId id = MessageId::GltfAccessor) {
  return importError(id, "accessor " + std::to_string(accessor) + " (" + std::string(what) + ") " + message);
}

const char* typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
  }
  return "an unknown type";
}

const char* storageName(Storage storage) {
  switch (storage) {
    case Storage::Float:
      return "FLOAT";
    case Storage::UByteNorm:
      return "normalized UNSIGNED_BYTE";
    case Storage::UShortNorm:
      return "normalized UNSIGNED_SHORT";
    case Storage::ByteNorm:
      return "normalized BYTE";
    case Storage::ShortNorm:
      return "normalized SHORT";
    case Storage::UByte:
      return "UNSIGNED_BYTE";
    case Storage::UShort:
      return "UNSIGNED_SHORT";
    case Storage::UInt:
      return "UNSIGNED_INT";
  }
  return "unknown";
}

const char* componentTypeName(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_INT:
      return "INT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return "FLOAT";
    case TINYGLTF_COMPONENT_TYPE_DOUBLE:
      return "DOUBLE";
  }
  return "unknown";
}

// The Storage an accessor uses, or none for combinations glTF does not define (normalised floats, normalised
// 32-bit integers, signed non-normalised data) and which no Dermis use accepts.
std::optional<Storage> storageOf(const tinygltf::Accessor& accessor) {
  const bool n = accessor.normalized;
  switch (accessor.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return n ? std::nullopt : std::optional(Storage::Float);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return n ? Storage::UByteNorm : Storage::UByte;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return n ? Storage::UShortNorm : Storage::UShort;
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return n ? std::optional(Storage::ByteNorm) : std::nullopt;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return n ? std::optional(Storage::ShortNorm) : std::nullopt;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return n ? std::nullopt : std::optional(Storage::UInt);
  }
  return std::nullopt;
}

size_t componentSize(Storage storage) {
  switch (storage) {
    case Storage::Float:
    case Storage::UInt:
      return 4;
    case Storage::UShortNorm:
    case Storage::ShortNorm:
    case Storage::UShort:
      return 2;
    case Storage::UByteNorm:
    case Storage::ByteNorm:
    case Storage::UByte:
      return 1;
  }
  return 4;
}

template <class T>
T load(const unsigned char* p) {
  T value;
  std::memcpy(&value, p, sizeof(T));  // accessors need not be aligned in a hostile file
  return value;
}

// glTF 2.0, "Animations" / "Meshes": normalised integer to float conversions.
double decode(Storage storage, const unsigned char* p) {
  switch (storage) {
    case Storage::Float:
      return load<float>(p);
    case Storage::UByteNorm:
      return load<uint8_t>(p) / 255.0;
    case Storage::UShortNorm:
      return load<uint16_t>(p) / 65535.0;
    case Storage::ByteNorm:
      return std::max(load<int8_t>(p) / 127.0, -1.0);
    case Storage::ShortNorm:
      return std::max(load<int16_t>(p) / 32767.0, -1.0);
    case Storage::UByte:
      return load<uint8_t>(p);
    case Storage::UShort:
      return load<uint16_t>(p);
    case Storage::UInt:
      return load<uint32_t>(p);
  }
  return 0.0;
}

std::string expectedStorage(const AccessorUse& use) {
  std::string text;
  for (Storage s : use.storage) text += (text.empty() ? "" : " or ") + std::string(storageName(s));
  return text;
}

}  // namespace

Result<size_t> accessorCount(const tinygltf::Model& model, int accessor, std::string_view what) {
  if (accessor < 0 || size_t(accessor) >= model.accessors.size())
    return importError(MessageId::GltfAccessor, std::string(what) + " names accessor " +
                                                    std::to_string(accessor) + ", but there are " +
                                                    std::to_string(model.accessors.size()) + " accessors");
  return model.accessors[size_t(accessor)].count;
}

Result<AccessorData> readAccessor(const tinygltf::Model& model, int index, const AccessorUse& use) {
  DERMIS_ASSIGN_OR_RETURN(const size_t count, accessorCount(model, index, use.what));
  const tinygltf::Accessor& accessor = model.accessors[size_t(index)];

  if (accessor.type != use.type)
    return accessorError(
        index, use.what,
        std::string("has type ") + typeName(accessor.type) + "; expected " + typeName(use.type));
  const std::optional<Storage> storage = storageOf(accessor);
  if (!storage || std::find(use.storage.begin(), use.storage.end(), *storage) == use.storage.end())
    return accessorError(index, use.what,
                         std::string("has component type ") + componentTypeName(accessor.componentType) +
                             (accessor.normalized ? " (normalized)" : "") + "; expected " +
                             expectedStorage(use));
  if (count == 0) return accessorError(index, use.what, "has no elements (count 0)");
  if (count > kMaxAccessorCount)
    return accessorError(index, use.what,
                         "declares " + std::to_string(count) + " elements, more than the limit of " +
                             std::to_string(kMaxAccessorCount));
  if (accessor.sparse.isSparse)
    return accessorError(index, use.what, "is sparse; sparse accessors are not supported",
                         MessageId::GltfUnsupported);
  if (accessor.bufferView < 0)
    return accessorError(index, use.what, "has no bufferView; zero-filled accessors are not supported",
                         MessageId::GltfUnsupported);
  if (size_t(accessor.bufferView) >= model.bufferViews.size())
    return accessorError(index, use.what,
                         "names bufferView " + std::to_string(accessor.bufferView) + ", but there are " +
                             std::to_string(model.bufferViews.size()));
  const tinygltf::BufferView& view = model.bufferViews[size_t(accessor.bufferView)];
  if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
    return accessorError(index, use.what,
                         "uses bufferView " + std::to_string(accessor.bufferView) +
                             ", which names a missing buffer " + std::to_string(view.buffer));
  const tinygltf::Buffer& buffer = model.buffers[size_t(view.buffer)];
  // Sizes are at most 2^32 (the 4 GiB input limit) and counts 2^26, so none of the products below can wrap.
  const uint64_t viewEnd = uint64_t(view.byteOffset) + uint64_t(view.byteLength);
  if (viewEnd > buffer.data.size())
    return accessorError(index, use.what,
                         "uses bufferView " + std::to_string(accessor.bufferView) + " (bytes " +
                             std::to_string(view.byteOffset) + " to " + std::to_string(viewEnd) +
                             "), which lies outside buffer " + std::to_string(view.buffer) + " (" +
                             std::to_string(buffer.data.size()) + " bytes)");

  const int components = tinygltf::GetNumComponentsInType(uint32_t(accessor.type));
  const uint64_t elementSize = uint64_t(components) * componentSize(*storage);
  const uint64_t stride = view.byteStride == 0 ? elementSize : uint64_t(view.byteStride);
  if (stride < elementSize)
    return accessorError(index, use.what,
                         "has elements of " + std::to_string(elementSize) + " bytes, but bufferView " +
                             std::to_string(accessor.bufferView) + " has a byteStride of only " +
                             std::to_string(stride));
  const uint64_t accessorEnd = uint64_t(accessor.byteOffset) + stride * (count - 1) + elementSize;
  if (accessor.byteOffset > view.byteLength || accessorEnd > view.byteLength)
    return accessorError(index, use.what,
                         "needs bytes " + std::to_string(accessor.byteOffset) + " to " +
                             std::to_string(accessorEnd) + " of bufferView " +
                             std::to_string(accessor.bufferView) + ", which has only " +
                             std::to_string(view.byteLength));

  AccessorData data;
  data.count = count;
  data.components = components;
  data.values.resize(count * size_t(components));
  const unsigned char* base = buffer.data.data() + view.byteOffset + accessor.byteOffset;
  const size_t size = componentSize(*storage);
  for (size_t i = 0; i < count; ++i)
    for (int c = 0; c < components; ++c)
      data.values[i * size_t(components) + size_t(c)] =
          decode(*storage, base + i * stride + size_t(c) * size);
  return data;
}

Result<std::vector<float>> readFloats(const tinygltf::Model& model, int accessor, const AccessorUse& use) {
  DERMIS_ASSIGN_OR_RETURN(const AccessorData data, readAccessor(model, accessor, use));
  return std::vector<float>(data.values.begin(), data.values.end());
}

Result<std::vector<uint32_t>> readUInts(const tinygltf::Model& model, int accessor, const AccessorUse& use) {
  DERMIS_ASSIGN_OR_RETURN(const AccessorData data, readAccessor(model, accessor, use));
  std::vector<uint32_t> out(data.values.size());
  std::transform(data.values.begin(), data.values.end(), out.begin(), [](double v) { return uint32_t(v); });
  return out;
}

Result<std::vector<glm::mat4>> readMat4(const tinygltf::Model& model, int accessor, const AccessorUse& use) {
  DERMIS_ASSIGN_OR_RETURN(const AccessorData data, readAccessor(model, accessor, use));
  std::vector<glm::mat4> out(data.count);
  // glTF matrices are column-major, as glm's are.
  for (size_t i = 0; i < data.count; ++i)
    for (int c = 0; c < 16; ++c) out[i][c / 4][c % 4] = float(data.values[i * 16 + size_t(c)]);
  return out;
}

}  // namespace dermis::import::detail
