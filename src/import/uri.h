// glTF URIs: percent-decoding of relative file references and the base64 data: URIs tinygltf decodes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "dermis/result.h"

namespace dermis::import::detail {

bool isDataUri(std::string_view uri);

// "a%20b.png" -> "a b.png", as tinygltf resolves it.
std::string percentDecode(std::string_view uri);

// The base64 payload of a data: URI of a media type tinygltf decodes; an error naming the type otherwise.
Result<std::string_view> dataUriPayload(std::string_view uri);

// The decoded length of strict base64 text (RFC 4648 alphabet, '=' padding only at the end); an error naming
// the first offending character. tinygltf stops quietly at the first bad character, which hides corrupt data.
Result<uint64_t> base64DecodedSize(std::string_view text);

}  // namespace dermis::import::detail
