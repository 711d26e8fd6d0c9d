// Random corruption of real assets: every import either succeeds with a mesh that validates or returns an
// Error; none crashes, hangs or throws. (Run under ASan/UBSan to make "no crash" mean "no memory error".)
#include <random>

#include <gtest/gtest.h>

#include "gltf_test_util.h"

namespace dermis::import {
namespace {

void expectValidOrError(const Result<ImportedCharacter>& result, int iteration) {
  if (result.ok()) {
    EXPECT_TRUE(validate(result->cage).ok()) << "iteration " << iteration;
    EXPECT_TRUE(validate(result->skeleton).ok()) << "iteration " << iteration;
  } else {
    EXPECT_GE(result.error().id, 3000u) << result.error().describe();
    EXPECT_FALSE(result.error().message.empty());
  }
}

ImportOptions quiet() {
  ImportOptions options;
  options.log = [](const LogMessage&) {};
  return options;
}

// Every number in the JSON, for structured mutation.
void collectNumbers(nlohmann::json& node, std::vector<nlohmann::json*>& out) {
  if (node.is_number()) out.push_back(&node);
  if (node.is_structured())
    for (auto& child : node) collectNumbers(child, out);
}

void importCorrupted(const std::vector<std::byte>& original, std::span<const size_t> region, uint32_t seed,
                     int iterations) {
  std::mt19937 random(seed);
  int succeeded = 0;
  for (int i = 0; i < iterations; ++i) {
    std::vector<std::byte> data = original;
    const int edits = 1 + int(random() % 8);
    for (int e = 0; e < edits; ++e) {
      const size_t at = region[0] + random() % (region[1] - region[0]);
      data[at] = std::byte(random() & 0xff);
    }
    if (random() % 4 == 0) data.resize(random() % data.size());
    const Result<ImportedCharacter> result = importGltfFromMemory(data, "fuzz", quiet());
    succeeded += result.ok();
    expectValidOrError(result, i);
  }
  ::testing::Test::RecordProperty("succeeded_seed_" + std::to_string(seed), succeeded);
}

TEST(GltfFuzz, CorruptedSimpleSkinText) {
  DERMIS_REQUIRE_ASSET("gltf-simpleskin/SimpleSkin.gltf");
  const std::vector<std::byte> data = test::readBytes(test::assetPath("gltf-simpleskin/SimpleSkin.gltf"));
  const size_t whole[] = {0, data.size()};
  importCorrupted(data, whole, 1, 400);
}

TEST(GltfFuzz, CorruptedRiggedSimpleBinary) {
  DERMIS_REQUIRE_ASSET("gltf-riggedsimple/RiggedSimple.glb");
  const std::vector<std::byte> data = test::readBytes(test::assetPath("gltf-riggedsimple/RiggedSimple.glb"));
  uint32_t jsonLength = 0;
  std::memcpy(&jsonLength, data.data() + 12, 4);
  const size_t header[] = {0, 20};
  const size_t json[] = {20, 20 + jsonLength};
  const size_t bin[] = {20 + jsonLength, data.size()};
  importCorrupted(data, header, 2, 200);
  importCorrupted(data, json, 3, 400);
  importCorrupted(data, bin, 4, 400);
}

TEST(GltfFuzz, MutatedSimpleSkinFieldsAndBufferBytes) {
  DERMIS_REQUIRE_ASSET("gltf-simpleskin/SimpleSkin.gltf");
  const test::GltfEdit original = test::GltfEdit::load(test::assetPath("gltf-simpleskin/SimpleSkin.gltf"));
  // Indices, counts, offsets and types replaced by boundary values; buffer bytes replaced at random. The
  // document stays well-formed JSON, so these reach the accessor, hierarchy, skin, animation and weld checks.
  const double values[] = {
      -1,           0,    1,  2, 3, 4, 5, 6, 7, 9, 10, 16, 100, 5120, 5123, 5125, 5126, 2147483648.0,
      4294967295.0, 1e20, 0.5};
  std::mt19937 random(5);
  int succeeded = 0;
  for (int i = 0; i < 600; ++i) {
    test::GltfEdit edit = original;
    std::vector<nlohmann::json*> numbers;
    collectNumbers(edit.json, numbers);
    for (int e = 0, edits = 1 + int(random() % 3); e < edits; ++e)
      *numbers[random() % numbers.size()] = values[random() % std::size(values)];
    for (int e = 0, edits = int(random() % 4); e < edits; ++e) {
      std::vector<uint8_t>& buffer = edit.buffers[random() % edit.buffers.size()];
      buffer[random() % buffer.size()] = uint8_t(random());
    }
    const Result<ImportedCharacter> result = importGltfFromMemory(edit.bytes(), "fuzz.gltf", quiet());
    succeeded += result.ok();
    expectValidOrError(result, i);
    if (result.ok()) {
      // What imports must also pose and skin without trouble.
      for (const Animation& animation : result->animations) {
        const Pose pose = evaluatePose(result->skeleton, &animation, 0.7);
        const ImportedCharacter& c = result.value();
        if (c.cage.isSkinned()) {
          EXPECT_TRUE(skinVertices(c.cage.positions, c.cage.normals, c.cage.joints, c.cage.weights,
                                   jointMatrices(c.skeleton, pose))
                          .ok());
        }
      }
    }
  }
  ::testing::Test::RecordProperty("succeeded", succeeded);
}

}  // namespace
}  // namespace dermis::import
