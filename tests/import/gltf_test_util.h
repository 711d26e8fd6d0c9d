// Helpers for the glTF import tests: file bytes, base64, an editable copy of a glTF document (JSON plus
// decoded buffers, re-embedded as data: URIs), GLB assembly and error assertions.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dermis/import/gltf.h"
#include "test_assets.h"

namespace dermis::test {

inline std::vector<std::byte> readBytes(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  std::vector<std::byte> bytes(text.size());
  std::memcpy(bytes.data(), text.data(), text.size());
  return bytes;
}

inline std::vector<std::byte> toBytes(const std::string& text) {
  std::vector<std::byte> bytes(text.size());
  std::memcpy(bytes.data(), text.data(), text.size());
  return bytes;
}

inline void writeFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline const char* kBase64Alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

inline std::string base64Encode(const std::vector<uint8_t>& data) {
  std::string out;
  for (size_t i = 0; i < data.size(); i += 3) {
    const uint32_t n = (uint32_t(data[i]) << 16) | (i + 1 < data.size() ? uint32_t(data[i + 1]) << 8 : 0) |
                       (i + 2 < data.size() ? uint32_t(data[i + 2]) : 0);
    out += kBase64Alphabet[(n >> 18) & 63];
    out += kBase64Alphabet[(n >> 12) & 63];
    out += i + 1 < data.size() ? kBase64Alphabet[(n >> 6) & 63] : '=';
    out += i + 2 < data.size() ? kBase64Alphabet[n & 63] : '=';
  }
  return out;
}

inline std::vector<uint8_t> base64Decode(const std::string& text) {
  std::vector<uint8_t> out;
  uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    const char* p = std::strchr(kBase64Alphabet, c);
    if (c == '=' || !p) break;
    bits = (bits << 6) | uint32_t(p - kBase64Alphabet);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out.push_back(uint8_t((bits >> count) & 0xff));
    }
  }
  return out;
}

// A glTF document with its data: URI buffers decoded, for tests to edit and re-serialise.
struct GltfEdit {
  nlohmann::json json;
  std::vector<std::vector<uint8_t>> buffers;

  static GltfEdit load(const std::filesystem::path& path) {
    const std::vector<std::byte> bytes = readBytes(path);
    GltfEdit edit;
    edit.json = nlohmann::json::parse(reinterpret_cast<const char*>(bytes.data()),
                                      reinterpret_cast<const char*>(bytes.data()) + bytes.size());
    for (auto& buffer : edit.json["buffers"]) {
      const std::string uri = buffer["uri"];
      edit.buffers.push_back(base64Decode(uri.substr(uri.find(',') + 1)));
    }
    return edit;
  }

  template <class T>
  void put(size_t buffer, size_t byteOffset, const T& value) {
    std::memcpy(buffers[buffer].data() + byteOffset, &value, sizeof(T));
  }

  // Appends a buffer, a bufferView over all of it and an accessor; returns the accessor index.
  template <class T>
  int addAccessor(const std::vector<T>& values, int componentType, const char* type) {
    std::vector<uint8_t> bytes(values.size() * sizeof(T));
    std::memcpy(bytes.data(), values.data(), bytes.size());
    buffers.push_back(bytes);
    json["buffers"].push_back({{"byteLength", bytes.size()}});
    json["bufferViews"].push_back({{"buffer", buffers.size() - 1}, {"byteLength", bytes.size()}});
    json["accessors"].push_back({{"bufferView", json["bufferViews"].size() - 1},
                                 {"componentType", componentType},
                                 {"count", values.size()},
                                 {"type", type}});
    return int(json["accessors"].size()) - 1;
  }

  std::string text() const {
    nlohmann::json out = json;
    for (size_t b = 0; b < buffers.size(); ++b) {
      out["buffers"][b]["uri"] = "data:application/octet-stream;base64," + base64Encode(buffers[b]);
      out["buffers"][b]["byteLength"] = buffers[b].size();
    }
    return out.dump();
  }

  std::vector<std::byte> bytes() const { return toBytes(text()); }
};

// A GLB container around `json` and an optional BIN chunk (padded as the spec requires).
inline std::vector<std::byte> makeGlb(std::string json, std::vector<uint8_t> bin) {
  while (json.size() % 4) json += ' ';
  while (bin.size() % 4) bin.push_back(0);
  std::vector<uint8_t> out;
  auto u32 = [&out](uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
  };
  const uint32_t total = uint32_t(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size()));
  u32(0x46546C67);
  u32(2);
  u32(total);
  u32(uint32_t(json.size()));
  u32(0x4E4F534A);
  out.insert(out.end(), json.begin(), json.end());
  if (!bin.empty()) {
    u32(uint32_t(bin.size()));
    u32(0x004E4942);
    out.insert(out.end(), bin.begin(), bin.end());
  }
  std::vector<std::byte> bytes(out.size());
  std::memcpy(bytes.data(), out.data(), out.size());
  return bytes;
}

// The result is an error with `id` (the import library's, or the core's for skeleton and mesh faults) whose
// message contains every one of `fragments`.
template <class T, MessageIdEnum Id>
::testing::AssertionResult failsWith(const Result<T>& result, Id id,
                                     std::initializer_list<const char*> fragments) {
  if (result.ok())
    return ::testing::AssertionFailure() << "expected " << messageIdName(id) << ", but it succeeded";
  const Error& error = result.error();
  if (error.id != uint32_t(id))
    return ::testing::AssertionFailure() << "expected " << messageIdName(id) << ", got " << error.describe();
  for (const char* fragment : fragments)
    if (error.message.find(fragment) == std::string::npos)
      return ::testing::AssertionFailure() << "message lacks \"" << fragment << "\": " << error.describe();
  return ::testing::AssertionSuccess() << error.describe();
}

// A fresh, empty directory under the test output directory.
inline std::filesystem::path scratchDir(const std::string& name) {
  const std::filesystem::path dir = outputDir() / "import" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace dermis::test
