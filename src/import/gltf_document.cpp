#include "gltf_document.h"

#include <cstdint>
#include <exception>
#include <limits>
#include <sstream>
#include <string_view>
#include <system_error>
#include <vector>

#include "file_read.h"
#include "glb.h"
#include "preflight.h"

namespace dermis::import::detail {
namespace {

// Images are decoded later through dermis::image, and only those the material uses; tinygltf just hands over
// the encoded bytes (as_is).
bool keepEncodedImage(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
  // tinygltf passes a bufferView's byteLength as int: views of 2 GiB and more arrive negative.
  if (size < 0) {
    if (err) *err += "image " + std::to_string(index) + " is larger than 2 GiB\n";
    return false;
  }
  image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

bool dropImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
               void*) {
  return true;
}

bool noFileExists(const std::string&, void*) {
  return false;
}
std::string keepPath(const std::string& path, void*) {
  return path;
}
bool noFileRead(std::vector<unsigned char>*, std::string* err, const std::string& path, void*) {
  if (err) *err += "'" + path + "' not read: in-memory imports read no files\n";
  return false;
}
// Existence only, so that a path that is not a regular file reaches boundedFileRead and gets its message.
bool anyFileExists(const std::string& path, void*) {
  std::error_code ec;
  return std::filesystem::exists(path, ec);
}
// tinygltf's own reads (external buffers and images) get the checks of the importer's other reads.
bool boundedFileRead(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
  Result<std::vector<std::byte>> bytes = readRegularFile(path, kMaxGltfFileBytes, "file");
  if (!bytes.ok()) {
    if (err) *err += bytes.error().message + "\n";
    return false;
  }
  const auto* data = reinterpret_cast<const unsigned char*>(bytes->data());
  out->assign(data, data + bytes->size());
  return true;
}
bool noFileWrite(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
  return false;
}

// glTF JSON starts with '{' (or '[' for a malformed root), after an optional UTF-8 byte-order mark and
// whitespace. Anything else (a corrupt GLB magic, an image, random bytes) gets a clearer message than a JSON
// syntax error.
bool looksLikeJson(std::span<const std::byte> data) {
  std::string_view text(reinterpret_cast<const char*>(data.data()), data.size());
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  const size_t first = text.find_first_not_of(" \t\r\n");
  return first != std::string_view::npos && (text[first] == '{' || text[first] == '[');
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

std::string joined(const std::string& text) {
  std::string out;
  for (const std::string& line : lines(text)) out += (out.empty() ? "" : "; ") + line;
  return out.empty() ? "unknown error" : out;
}

}  // namespace

Result<Document> loadDocument(const DocumentSource& source, Warnings& warnings) {
  if (source.data.size() > std::numeric_limits<uint32_t>::max())
    return importError(MessageId::GltfParse,
                       "the data is larger than 4 GiB, which glTF loaders do not accept");
  if (source.data.empty()) return importError(MessageId::GltfParse, "the data is empty");

  PreflightInput preflightInput;
  preflightInput.binary = hasGlbMagic(source.data);
  preflightInput.baseDir = source.baseDir;
  if (preflightInput.binary) {
    DERMIS_ASSIGN_OR_RETURN(const GlbChunks chunks, splitGlb(source.data));
    preflightInput.json = chunks.json;
    if (chunks.bin) preflightInput.binChunkSize = chunks.bin->size();
  } else {
    if (!looksLikeJson(source.data))
      return importError(MessageId::GltfParse,
                         "the data is neither a GLB (it lacks the \"glTF\" magic) nor glTF JSON text");
    preflightInput.json = source.data;
  }
  DERMIS_TRY(preflight(preflightInput));

  tinygltf::TinyGLTF loader;
  loader.SetStoreOriginalJSONForExtrasAndExtensions(true);
  loader.SetImageLoader(source.keepImageBytes ? &keepEncodedImage : &dropImage, nullptr);
  if (source.baseDir)
    loader.SetFsCallbacks({&anyFileExists, &keepPath, &boundedFileRead, &noFileWrite, nullptr});
  else
    loader.SetFsCallbacks({&noFileExists, &keepPath, &noFileRead, &noFileWrite, nullptr});

  Document document;
  document.baseDir = source.baseDir;
  const std::string baseDir = source.baseDir ? source.baseDir->string() : std::string();
  const auto size = static_cast<unsigned int>(source.data.size());
  std::string err, warn;
  bool loaded = false;
  try {
    if (preflightInput.binary)
      loaded = loader.LoadBinaryFromMemory(&document.model, &err, &warn,
                                           reinterpret_cast<const unsigned char*>(source.data.data()), size,
                                           baseDir);
    else
      loaded = loader.LoadASCIIFromString(&document.model, &err, &warn,
                                          reinterpret_cast<const char*>(source.data.data()), size, baseDir);
  } catch (const std::exception& e) {
    return importError(MessageId::GltfParse, std::string("tinygltf: ") + e.what());
  }
  if (!loaded) return importError(MessageId::GltfParse, "tinygltf: " + joined(err));
  // tinygltf also reports skipped elements in `err` while still succeeding; those are worth a warning.
  for (const std::string& line : lines(err))
    warnings.push_back({MessageId::GltfWarning, "tinygltf: " + line});
  for (const std::string& line : lines(warn))
    warnings.push_back({MessageId::GltfWarning, "tinygltf: " + line});
  return document;
}

}  // namespace dermis::import::detail
