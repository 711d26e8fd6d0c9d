#include "uri.h"

#include <array>

#include "errors.h"

namespace dermis::import::detail {
namespace {

// The prefixes tinygltf 2.7 recognises (IsDataURI); other data: URIs it would try to open as files.
constexpr std::array<std::string_view, 7> kDataUriPrefixes = {"data:application/octet-stream;base64,",
                                                              "data:application/gltf-buffer;base64,",
                                                              "data:image/jpeg;base64,",
                                                              "data:image/png;base64,",
                                                              "data:image/bmp;base64,",
                                                              "data:image/gif;base64,",
                                                              "data:text/plain;base64,"};

bool isBase64Char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' || c == '/';
}

std::string describeByte(char c) {
  static constexpr char kHex[] = "0123456789abcdef";
  const auto byte = static_cast<unsigned char>(c);
  std::string text = "0x";
  text += kHex[byte >> 4];
  text += kHex[byte & 15];
  if (byte >= 0x20 && byte < 0x7f) text += std::string(" '") + c + "'";
  return text;
}

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

bool isDataUri(std::string_view uri) {
  return uri.substr(0, 5) == "data:";
}

std::string percentDecode(std::string_view uri) {
  std::string out;
  out.reserve(uri.size());
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size()) {
      const int hi = hexValue(uri[i + 1]), lo = hexValue(uri[i + 2]);
      if (hi >= 0 && lo >= 0) {
        out.push_back(char(hi * 16 + lo));
        i += 2;
        continue;
      }
    }
    out.push_back(uri[i]);
  }
  return out;
}

Result<std::string_view> dataUriPayload(std::string_view uri) {
  for (std::string_view prefix : kDataUriPrefixes)
    if (uri.substr(0, prefix.size()) == prefix) return uri.substr(prefix.size());
  const size_t end = uri.find_first_of(";,");
  return importError(MessageId::GltfUnsupported,
                     "data URI of type '" +
                         std::string(uri.substr(5, end == std::string_view::npos ? 32 : end - 5)) +
                         "' is not supported (only base64 with an application/octet-stream, "
                         "application/gltf-buffer or image type)");
}

Result<uint64_t> base64DecodedSize(std::string_view text) {
  size_t padding = 0;
  while (padding < 2 && padding < text.size() && text[text.size() - 1 - padding] == '=') ++padding;
  const size_t body = text.size() - padding;
  for (size_t i = 0; i < body; ++i)
    if (!isBase64Char(text[i]))
      return importError(MessageId::GltfParse, "data URI is not valid base64: byte " + describeByte(text[i]) +
                                                   " at offset " + std::to_string(i) + " of the payload");
  if (body % 4 == 1 || (padding > 0 && text.size() % 4 != 0))
    return importError(MessageId::GltfParse, "data URI is not valid base64: " + std::to_string(text.size()) +
                                                 " characters is not a whole "
                                                 "number of 4-character groups");
  return uint64_t(body) * 3 / 4;
}

}  // namespace dermis::import::detail
