// Hostile inputs from issue 18, each generated here: they must be refused with their own message id, quickly,
// without a crash, a hang or a large allocation.
#include <pthread.h>
#include <sys/stat.h>

#include <chrono>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "gltf_test_util.h"

namespace dermis::import {
namespace {

using test::assetPath;
using test::failsWith;
using test::GltfEdit;
using test::toBytes;

constexpr const char* kSimpleSkin = "gltf-simpleskin/SimpleSkin.gltf";

// A document that passes every other preflight check, with `depth` nested arrays as its asset's extras.
std::string nestedExtras(size_t depth) {
  return "{\"asset\":{\"version\":\"2.0\",\"extras\":" + std::string(depth, '[') + std::string(depth, ']') +
         "}}";
}

// Runs `work` on a thread with a 256 KiB stack, as a host's worker thread may have.
void runOnSmallStack(const std::function<void()>& work) {
  pthread_attr_t attributes;
  ASSERT_EQ(pthread_attr_init(&attributes), 0);
  ASSERT_EQ(pthread_attr_setstacksize(&attributes, 256 * 1024), 0);
  pthread_t thread;
  auto* argument = const_cast<std::function<void()>*>(&work);
  const auto entry = [](void* data) -> void* {
    (*static_cast<std::function<void()>*>(data))();
    return nullptr;
  };
  ASSERT_EQ(pthread_create(&thread, &attributes, entry, argument), 0);
  pthread_attr_destroy(&attributes);
  ASSERT_EQ(pthread_join(thread, nullptr), 0);
}

TEST(GltfHostile, DeeplyNestedExtrasAreRefusedBeforeTinygltfParsesThem) {
  const std::string text = nestedExtras(16000);
  EXPECT_TRUE(failsWith(importGltfFromMemory(toBytes(text), "deep.gltf"), MessageId::GltfJsonDepth,
                        {"deep.gltf", "nest more than 64 levels"}));
}

TEST(GltfHostile, NestedObjectsInAnUnknownExtensionAreRefusedToo) {
  std::string objects = "{\"asset\":{\"version\":\"2.0\"},\"nodes\":[{\"extensions\":{\"X_unknown\":";
  for (int i = 0; i < 65; ++i) objects += "{\"k\":";
  objects += "0" + std::string(65, '}') + "}}]}";
  EXPECT_TRUE(failsWith(importGltfFromMemory(toBytes(objects), "ext.gltf"), MessageId::GltfJsonDepth,
                        {"ext.gltf", "64 levels"}));
}

TEST(GltfHostile, BracketsInsideStringsDoNotCountAsNesting) {
  const std::string text = "{\"asset\":{\"version\":\"2.0\",\"extras\":\"" + std::string(200, '[') + "\\\"" +
                           std::string(200, '{') + "\"}}";
  // It gets past the depth check and fails later, for having no mesh.
  EXPECT_TRUE(failsWith(importGltfFromMemory(toBytes(text), "strings.gltf"), MessageId::GltfNoMesh, {}));
}

TEST(GltfHostile, ImportAtTheDepthLimitAndBeyondIsSafeOnASmallStackThread) {
  Result<ImportedCharacter> atLimit = Error{};
  Result<ImportedCharacter> beyond = Error{};
  runOnSmallStack([&] {
    // The root object and "asset" take two levels.
    atLimit = importGltfFromMemory(toBytes(nestedExtras(62)), "limit.gltf");
    beyond = importGltfFromMemory(toBytes(nestedExtras(16000)), "deep.gltf");
  });
  EXPECT_TRUE(failsWith(atLimit, MessageId::GltfNoMesh, {"limit.gltf"}));
  EXPECT_TRUE(failsWith(beyond, MessageId::GltfJsonDepth, {"deep.gltf"}));
}

// A scratch directory holding a FIFO, a directory and a link to /dev/zero, each named `stem` + `extension`.
struct SpecialFiles {
  std::filesystem::path dir;
  std::vector<std::pair<std::filesystem::path, const char*>> files;  // path, what the message calls it

  SpecialFiles(const std::string& name, const std::string& extension) : dir(test::scratchDir(name)) {
    const std::filesystem::path fifo = dir / ("fifo" + extension);
    EXPECT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const std::filesystem::path directory = dir / ("directory" + extension);
    std::filesystem::create_directory(directory);
    const std::filesystem::path zero = dir / ("zero" + extension);
    std::filesystem::create_symlink("/dev/zero", zero);
    files = {{fifo, "a FIFO"}, {directory, "a directory"}, {zero, "a character device"}};
  }
};

// Runs `import` and checks that it returned within a second (a FIFO blocks, /dev/zero never ends).
template <class Import>
Result<ImportedCharacter> quickly(Import import) {
  const auto start = std::chrono::steady_clock::now();
  Result<ImportedCharacter> result = import();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
  return result;
}

TEST(GltfHostile, TheAssetFileMustBeARegularFile) {
  const SpecialFiles special("hostile_asset", ".gltf");
  for (const auto& [path, kind] : special.files) {
    SCOPED_TRACE(path.string());
    EXPECT_TRUE(failsWith(quickly([&] { return importGltf(path); }), MessageId::GltfFile,
                          {path.filename().c_str(), kind, "not a regular file"}));
  }
}

TEST(GltfHostile, TheMaterialSidecarMustBeARegularFile) {
  DERMIS_REQUIRE_ASSET(kSimpleSkin);
  const SpecialFiles special("hostile_sidecar", ".json");
  for (const auto& [path, kind] : special.files) {
    SCOPED_TRACE(path.string());
    ImportOptions options;
    options.materialSidecar = path;
    EXPECT_TRUE(failsWith(quickly([&] { return importGltf(assetPath(kSimpleSkin), options); }),
                          MessageId::MaterialDescription,
                          {"material description", path.filename().c_str(), kind}));
  }
}

TEST(GltfHostile, AnOversizedSidecarIsRefusedBeforeItIsRead) {
  DERMIS_REQUIRE_ASSET(kSimpleSkin);
  const std::filesystem::path path = test::scratchDir("hostile_big_sidecar") / "big.dermis.json";
  test::writeFile(path, "{}");
  std::filesystem::resize_file(path, (uint64_t(1) << 20) + 1);
  ImportOptions options;
  options.materialSidecar = path;
  EXPECT_TRUE(failsWith(importGltf(assetPath(kSimpleSkin), options), MessageId::MaterialDescription,
                        {"big.dermis.json", "1048577 bytes", "limit of 1048576"}));
}

TEST(GltfHostile, AnExternalImageOrBufferMustBeARegularFile) {
  DERMIS_REQUIRE_ASSET(kSimpleSkin);
  const SpecialFiles special("hostile_external", ".png");
  for (const auto& [path, kind] : special.files) {
    SCOPED_TRACE(path.string());
    GltfEdit image = GltfEdit::load(assetPath(kSimpleSkin));
    image.json["materials"] = nlohmann::json::array({{{"normalTexture", {{"index", 0}}}}});
    image.json["meshes"][0]["primitives"][0]["material"] = 0;
    image.json["textures"] = nlohmann::json::array({{{"source", 0}}});
    image.json["images"] = nlohmann::json::array({{{"uri", path.filename().string()}}});
    const std::filesystem::path imageAsset = special.dir / "image.gltf";
    test::writeFile(imageAsset, image.text());
    EXPECT_TRUE(failsWith(quickly([&] { return importGltf(imageAsset); }),
                          dermis::image::MessageId::ImageRead,
                          {path.filename().c_str(), kind, "not a regular file"}));

    nlohmann::json buffer = nlohmann::json::parse(image.text());
    buffer["buffers"][0]["uri"] = path.filename().string();
    const std::filesystem::path bufferAsset = special.dir / "buffer.gltf";
    test::writeFile(bufferAsset, buffer.dump());
    EXPECT_TRUE(failsWith(quickly([&] { return importGltf(bufferAsset); }), MessageId::GltfFile,
                          {"buffer 0", path.filename().c_str(), kind}));
  }
}

}  // namespace
}  // namespace dermis::import
