#include "exr_check.h"

#include <cstdint>
#include <cstring>
#include <string>

namespace dermis::image {
namespace {

constexpr uint8_t kMagic[4] = {0x76, 0x2f, 0x31, 0x01};
constexpr uint32_t kMultipartFlag =
    0x1000;  // version field bit 12: several headers, each ended by a null byte

Status damaged(std::string_view name, const std::string& problem) {
  return makeError(ErrorCode::InvalidData, MessageId::ImageRead,
                   "image '" + std::string(name) + "': damaged OpenEXR header (" + problem + ")");
}

// Reads a null-terminated string at `at`; false when no terminator lies before the end.
bool readString(std::span<const std::byte> data, size_t& at, size_t& length) {
  const void* end = std::memchr(data.data() + at, 0, data.size() - at);
  if (!end) return false;
  length = size_t(static_cast<const std::byte*>(end) - (data.data() + at));
  at += length + 1;
  return true;
}

}  // namespace

bool hasExrSignature(std::span<const std::byte> data) {
  return data.size() >= 4 && std::memcmp(data.data(), kMagic, 4) == 0;
}

Status checkExrHeader(std::span<const std::byte> data, std::string_view name) {
  if (data.size() < 8) return damaged(name, "shorter than its 8-byte preamble");
  uint32_t version = 0;
  std::memcpy(&version, data.data() + 4, 4);  // little endian, as every OpenEXR field
  const bool multipart = (version & kMultipartFlag) != 0;
  size_t at = 8;
  for (int header = 0;; ++header) {
    for (int attribute = 0;; ++attribute) {
      size_t nameLength = 0;
      if (at >= data.size() || !readString(data, at, nameLength))
        return damaged(name, "header " + std::to_string(header) + " ends before its terminator");
      if (nameLength == 0) {
        if (attribute == 0 && header > 0) return okStatus();  // an empty header ends a multipart list
        break;
      }
      size_t typeLength = 0;
      if (at >= data.size() || !readString(data, at, typeLength) || data.size() - at < 4)
        return damaged(name, "attribute " + std::to_string(attribute) + " is truncated");
      int32_t size = 0;
      std::memcpy(&size, data.data() + at, 4);
      at += 4;
      if (size < 0 || uint64_t(size) > data.size() - at)
        return damaged(name, "attribute " + std::to_string(attribute) + " declares " + std::to_string(size) +
                                 " bytes, " + std::to_string(data.size() - at) + " follow");
      at += size_t(size);
    }
    if (!multipart) return okStatus();
  }
}

}  // namespace dermis::image
