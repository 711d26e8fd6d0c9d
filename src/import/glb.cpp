#include "glb.h"

#include <cstdint>
#include <cstring>
#include <string>

#include "errors.h"

namespace dermis::import::detail {
namespace {

constexpr uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr uint32_t kBinChunk = 0x004E4942;   // "BIN\0"
constexpr size_t kHeaderSize = 12;
constexpr size_t kChunkHeaderSize = 8;

uint32_t readU32(std::span<const std::byte> data, size_t offset) {
  uint32_t value = 0;
  std::memcpy(&value, data.data() + offset, sizeof(value));  // GLB is little-endian, as are Dermis's targets
  return value;
}

Error glbError(std::string message) {
  return importError(MessageId::GltfParse, "invalid GLB: " + std::move(message));
}

}  // namespace

bool hasGlbMagic(std::span<const std::byte> data) {
  return data.size() >= 4 && readU32(data, 0) == kMagic;
}

Result<GlbChunks> splitGlb(std::span<const std::byte> data) {
  if (data.size() < kHeaderSize)
    return glbError("truncated: " + std::to_string(data.size()) + " bytes, but the header alone is 12");
  if (readU32(data, 0) != kMagic) return glbError("bad magic (expected \"glTF\")");
  const uint32_t version = readU32(data, 4);
  if (version != 2)
    return importError(MessageId::GltfUnsupported,
                       "GLB container version " + std::to_string(version) + " is not supported (only 2)");
  const uint64_t length = readU32(data, 8);
  if (length > data.size())
    return glbError("truncated: the header declares " + std::to_string(length) + " bytes, but only " +
                    std::to_string(data.size()) + " are present");
  if (length < kHeaderSize + kChunkHeaderSize)
    return glbError("the declared length " + std::to_string(length) + " leaves no room for the JSON chunk");

  const uint64_t jsonLength = readU32(data, kHeaderSize);
  if (readU32(data, kHeaderSize + 4) != kJsonChunk) return glbError("the first chunk is not the JSON chunk");
  const uint64_t jsonStart = kHeaderSize + kChunkHeaderSize;
  if (jsonLength == 0) return glbError("the JSON chunk is empty");
  if (jsonStart + jsonLength > length)
    return glbError("the JSON chunk (" + std::to_string(jsonLength) +
                    " bytes) runs past the end of the file (" + std::to_string(length) +
                    " bytes): truncated");

  GlbChunks chunks;
  chunks.json = data.subspan(jsonStart, jsonLength);
  const uint64_t binHeader = jsonStart + jsonLength;
  if (binHeader == length) return chunks;
  if (binHeader + kChunkHeaderSize > length)
    return glbError("a chunk header after the JSON chunk is cut off: truncated");
  const uint64_t binLength = readU32(data, binHeader);
  if (readU32(data, binHeader + 4) != kBinChunk)
    return importError(MessageId::GltfUnsupported, "the GLB chunk after JSON is not a BIN chunk");
  const uint64_t binStart = binHeader + kChunkHeaderSize;
  if (binStart + binLength > length)
    return glbError("the BIN chunk (" + std::to_string(binLength) +
                    " bytes) runs past the end of the file (" + std::to_string(length) +
                    " bytes): truncated");
  // tinygltf rejects unpadded or empty BIN chunks; saying so here gives the clearer message.
  if (binLength == 0 || binLength % 4 != 0)
    return glbError("the BIN chunk length " + std::to_string(binLength) + " is not a positive multiple of 4");
  chunks.bin = data.subspan(binStart, binLength);
  return chunks;
}

}  // namespace dermis::import::detail
