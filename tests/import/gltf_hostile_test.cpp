// Hostile inputs from issue 18, each generated here: they must be refused with their own message id, quickly,
// without a crash, a hang or a large allocation.
#include <pthread.h>

#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "gltf_test_util.h"

namespace dermis::import {
namespace {

using test::failsWith;
using test::toBytes;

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

}  // namespace
}  // namespace dermis::import
