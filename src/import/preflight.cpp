#include "preflight.h"

#include <cmath>
#include <string>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "errors.h"
#include "file_read.h"
#include "json_depth.h"
#include "uri.h"

namespace dermis::import::detail {
namespace {

using Json = nlohmann::json;

Error parseError(std::string message) {
  return importError(MessageId::GltfParse, std::move(message));
}

constexpr uint64_t kMaxIndex = uint64_t(1) << 62;  // sums of two stay below 2^63, so range checks cannot wrap

// A non-negative integer below kMaxIndex, also when written as an integral float (1.0), which some exporters
// emit.
std::optional<uint64_t> asIndex(const Json& value) {
  if (value.is_number_unsigned() && value.get<uint64_t>() < kMaxIndex) return value.get<uint64_t>();
  if (value.is_number_float()) {
    const double d = value.get<double>();
    if (std::isfinite(d) && d >= 0.0 && d < double(kMaxIndex) && std::floor(d) == d) return uint64_t(d);
  }
  return std::nullopt;
}

// The named unsigned property of `object`; `fallback` when absent and optional.
Result<uint64_t> indexProperty(const Json& object, const char* key, const std::string& where,
                               std::optional<uint64_t> fallback = std::nullopt) {
  const auto it = object.find(key);
  if (it == object.end()) {
    if (fallback) return *fallback;
    return parseError(where + " has no \"" + key + "\"");
  }
  const std::optional<uint64_t> value = asIndex(*it);
  if (!value) return parseError(where + " \"" + key + "\" is not an integer in [0, 2^62)");
  return *value;
}

Result<const Json*> arrayOfObjects(const Json& root, const char* key) {
  const auto it = root.find(key);
  if (it == root.end()) return static_cast<const Json*>(nullptr);
  if (!it->is_array()) return parseError(std::string("\"") + key + "\" is not an array");
  for (size_t i = 0; i < it->size(); ++i)
    if (!(*it)[i].is_object())
      return parseError(std::string(key) + "[" + std::to_string(i) + "] is not an object");
  return &*it;
}

Status checkAsset(const Json& root) {
  if (!root.is_object()) return parseError("not a glTF document: the top-level JSON value is not an object");
  const auto asset = root.find("asset");
  if (asset == root.end() || !asset->is_object())
    return parseError("not a glTF document: no \"asset\" object");
  const auto version = asset->find("version");
  if (version == asset->end() || !version->is_string())
    return parseError("not a glTF document: \"asset\" has no \"version\" string");
  const std::string text = version->get<std::string>();
  if (text.substr(0, 2) != "2.")
    return importError(MessageId::GltfUnsupported, "glTF version " + text + " is not supported (only 2.x)");
  const auto required = root.find("extensionsRequired");
  if (required != root.end() && required->is_array() && !required->empty()) {
    std::string names;
    for (const Json& name : *required)
      names += (names.empty() ? "" : ", ") + (name.is_string() ? name.get<std::string>() : name.dump());
    return importError(MessageId::GltfUnsupported,
                       "the asset requires extensions Dermis does not support: " + names);
  }
  return okStatus();
}

Status checkBufferData(const Json& buffer, size_t index, uint64_t byteLength, const PreflightInput& input) {
  const std::string where = "buffer " + std::to_string(index);
  const auto uriIt = buffer.find("uri");
  if (uriIt == buffer.end()) {
    if (!input.binary) return parseError(where + " has no \"uri\" (only a GLB's first buffer may omit it)");
    if (index != 0)
      return parseError(where + " has no \"uri\"; only the first buffer of a GLB uses the BIN chunk");
    if (!input.binChunkSize) return parseError(where + " uses the GLB BIN chunk, but the file has none");
    if (byteLength > *input.binChunkSize)
      return parseError(where + " byteLength " + std::to_string(byteLength) + " exceeds the GLB BIN chunk (" +
                        std::to_string(*input.binChunkSize) + " bytes)");
    return okStatus();
  }
  if (!uriIt->is_string()) return parseError(where + " \"uri\" is not a string");
  const std::string uri = uriIt->get<std::string>();
  if (isDataUri(uri)) {
    Result<std::string_view> payload = dataUriPayload(uri);
    if (!payload.ok()) return withContext(payload.error(), where);
    Result<uint64_t> decoded = base64DecodedSize(*payload);
    if (!decoded.ok()) return withContext(decoded.error(), where);
    if (*decoded != byteLength)
      return parseError(where + " data URI decodes to " + std::to_string(*decoded) +
                        " bytes, but byteLength is " + std::to_string(byteLength));
    return okStatus();
  }
  if (!input.baseDir)
    return parseError(where + " refers to the external file '" + uri +
                      "', but in-memory imports read no files");
  const std::filesystem::path path = *input.baseDir / percentDecode(uri);
  std::error_code ec;
  if (const std::string kind = nonRegularFileKind(path); !kind.empty())
    return importError(MessageId::GltfFile,
                       where + " file '" + path.string() + "' is " + kind + ", not a regular file",
                       ErrorCode::Io);
  if (!std::filesystem::is_regular_file(path, ec))
    return importError(MessageId::GltfParse, where + " file '" + uri + "' not found (" + path.string() + ")",
                       ErrorCode::Io);
  const uint64_t size = std::filesystem::file_size(path, ec);
  if (ec)
    return importError(MessageId::GltfParse,
                       where + " file '" + path.string() + "' cannot be read: " + ec.message(),
                       ErrorCode::Io);
  if (size != byteLength)
    return parseError(where + " file '" + uri + "' has " + std::to_string(size) +
                      " bytes, but byteLength is " + std::to_string(byteLength));
  return okStatus();
}

Status checkBuffersAndViews(const Json& root, const PreflightInput& input) {
  DERMIS_ASSIGN_OR_RETURN(const Json* buffers, arrayOfObjects(root, "buffers"));
  std::vector<uint64_t> bufferLengths;
  if (buffers) {
    for (size_t b = 0; b < buffers->size(); ++b) {
      const std::string where = "buffer " + std::to_string(b);
      DERMIS_ASSIGN_OR_RETURN(const uint64_t byteLength, indexProperty((*buffers)[b], "byteLength", where));
      if (byteLength == 0) return parseError(where + " has byteLength 0");
      DERMIS_TRY(checkBufferData((*buffers)[b], b, byteLength, input));
      bufferLengths.push_back(byteLength);
    }
  }
  DERMIS_ASSIGN_OR_RETURN(const Json* views, arrayOfObjects(root, "bufferViews"));
  if (!views) return okStatus();
  for (size_t v = 0; v < views->size(); ++v) {
    const Json& view = (*views)[v];
    const std::string where = "bufferView " + std::to_string(v);
    DERMIS_ASSIGN_OR_RETURN(const uint64_t buffer, indexProperty(view, "buffer", where));
    DERMIS_ASSIGN_OR_RETURN(const uint64_t offset, indexProperty(view, "byteOffset", where, 0));
    DERMIS_ASSIGN_OR_RETURN(const uint64_t length, indexProperty(view, "byteLength", where));
    if (buffer >= bufferLengths.size())
      return importError(MessageId::GltfAccessor, where + " names buffer " + std::to_string(buffer) +
                                                      ", but there are " +
                                                      std::to_string(bufferLengths.size()) + " buffers");
    if (offset + length > bufferLengths[buffer])
      return importError(MessageId::GltfAccessor, where + " (bytes " + std::to_string(offset) + " to " +
                                                      std::to_string(offset + length) +
                                                      ") lies outside buffer " + std::to_string(buffer) +
                                                      " (" + std::to_string(bufferLengths[buffer]) +
                                                      " bytes)");
  }
  return okStatus();
}

}  // namespace

Status preflight(const PreflightInput& input) {
  DERMIS_TRY(checkJsonDepth(input.json, "the glTF JSON"));
  Json root;
  try {
    const auto* begin = reinterpret_cast<const char*>(input.json.data());
    root = Json::parse(begin, begin + input.json.size());
  } catch (const Json::exception& e) {
    return parseError(std::string("malformed JSON: ") + e.what());
  }
  DERMIS_TRY(checkAsset(root));
  return checkBuffersAndViews(root, input);
}

}  // namespace dermis::import::detail
