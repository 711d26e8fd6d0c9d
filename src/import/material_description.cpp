#include "material_description.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "errors.h"
#include "file_read.h"
#include "json_depth.h"

namespace dermis::import::detail {
namespace {

using Json = nlohmann::json;

Error descriptionError(const std::string& where, const std::string& message) {
  return importError(MessageId::MaterialDescription, where + ": " + message);
}

enum class Range : uint8_t { Any, NonNegative, Positive };

Result<float> number(const Json& value, const std::string& where, const std::string& key, Range range) {
  if (!value.is_number()) return descriptionError(where, "\"" + key + "\" is not a number");
  const double d = value.get<double>();
  if (!std::isfinite(d)) return descriptionError(where, "\"" + key + "\" is not finite");
  if (range == Range::NonNegative && d < 0.0)
    return descriptionError(where, "\"" + key + "\" is " + value.dump() + "; it must not be negative");
  if (range == Range::Positive && d <= 0.0)
    return descriptionError(where, "\"" + key + "\" is " + value.dump() + "; it must be positive");
  return float(d);
}

Result<std::filesystem::path> imagePath(const Json& value,
                                        const std::optional<std::filesystem::path>& baseDir,
                                        const std::string& where, const std::string& key) {
  if (!value.is_string() || value.get<std::string>().empty())
    return descriptionError(where, "\"" + key + "\" is not a file name");
  const std::filesystem::path path = value.get<std::string>();
  if (path.is_absolute()) return path;
  if (!baseDir)
    return descriptionError(where, "\"" + key + "\" is the relative path '" + path.string() +
                                       "', but an in-memory import has no directory to resolve it against");
  return *baseDir / path;
}

Result<MaterialDescription> parseObject(const Json& object,
                                        const std::optional<std::filesystem::path>& baseDir,
                                        const std::string& where) {
  if (!object.is_object())
    return descriptionError(where, "the Dermis material description is not a JSON object");
  MaterialDescription d;
  for (const auto& [key, value] : object.items()) {
    if (key == "baseColorMap") {
      DERMIS_ASSIGN_OR_RETURN(d.baseColorMap, imagePath(value, baseDir, where, key));
    } else if (key == "specularMap") {
      DERMIS_ASSIGN_OR_RETURN(d.specularMap, imagePath(value, baseDir, where, key));
    } else if (key == "normalMap") {
      DERMIS_ASSIGN_OR_RETURN(d.normalMap, imagePath(value, baseDir, where, key));
    } else if (key == "blurSizeMap") {
      DERMIS_ASSIGN_OR_RETURN(d.blurSizeMap, imagePath(value, baseDir, where, key));
    } else if (key == "specularIntensity") {
      DERMIS_ASSIGN_OR_RETURN(d.specularIntensity, number(value, where, key, Range::NonNegative));
    } else if (key == "specularExponent") {
      DERMIS_ASSIGN_OR_RETURN(d.specularExponent, number(value, where, key, Range::Positive));
    } else if (key == "normalScale") {
      DERMIS_ASSIGN_OR_RETURN(d.normalScale, number(value, where, key, Range::Any));
    } else if (key == "blurSizeScale") {
      DERMIS_ASSIGN_OR_RETURN(d.blurSizeScale, number(value, where, key, Range::NonNegative));
    } else if (key == "doubleSided") {
      if (!value.is_boolean()) return descriptionError(where, "\"doubleSided\" is not true or false");
      d.doubleSided = value.get<bool>();
    } else if (key == "baseColorFactor") {
      if (!value.is_array() || value.size() != 4)
        return descriptionError(where, "\"baseColorFactor\" is not an array of 4 numbers");
      glm::vec4 factor;
      for (int i = 0; i < 4; ++i) {
        DERMIS_ASSIGN_OR_RETURN(factor[i], number(value[size_t(i)], where, key, Range::NonNegative));
      }
      d.baseColorFactor = factor;
    } else {
      return descriptionError(where,
                              "unknown key \"" + key +
                                  "\" (known: baseColorMap, baseColorFactor, specularMap, specularIntensity, "
                                  "specularExponent, normalMap, normalScale, blurSizeMap, blurSizeScale, "
                                  "doubleSided)");
    }
  }
  return d;
}

Result<Json> parseJson(std::string_view text, const std::string& where) {
  DERMIS_TRY(checkJsonDepth(std::as_bytes(std::span(text)), where));
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const Json::exception& e) {
    return descriptionError(where, std::string("malformed JSON: ") + e.what());
  }
}

}  // namespace

Result<MaterialDescription> parseMaterialDescription(std::string_view json,
                                                     const std::optional<std::filesystem::path>& baseDir,
                                                     const std::string& where) {
  DERMIS_ASSIGN_OR_RETURN(const Json object, parseJson(json, where));
  return parseObject(object, baseDir, where);
}

Result<std::optional<MaterialDescription>> parseMaterialExtras(
    std::string_view extrasJson, const std::optional<std::filesystem::path>& baseDir,
    const std::string& where) {
  if (extrasJson.empty()) return std::optional<MaterialDescription>();
  DERMIS_ASSIGN_OR_RETURN(const Json extras, parseJson(extrasJson, where));
  const auto it = extras.find("dermis");  // end() for extras that are not an object
  if (it == extras.end()) return std::optional<MaterialDescription>();
  DERMIS_ASSIGN_OR_RETURN(MaterialDescription description,
                          parseObject(*it, baseDir, where + " extras.dermis"));
  return std::optional<MaterialDescription>(std::move(description));
}

Result<MaterialDescription> readMaterialSidecar(const std::filesystem::path& path) {
  const Result<std::vector<std::byte>> bytes =
      readRegularFile(path, kMaxSidecarBytes, "material description");
  // A description that cannot be read is a MaterialDescription fault, as one that does not parse.
  if (!bytes.ok()) return importError(MessageId::MaterialDescription, bytes.error().message, ErrorCode::Io);
  const std::string_view text(reinterpret_cast<const char*>(bytes->data()), bytes->size());
  return parseMaterialDescription(text, path.parent_path(), "material description '" + path.string() + "'");
}

}  // namespace dermis::import::detail
