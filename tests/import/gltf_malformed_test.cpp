// Malformed input: each case is built in memory (a mutated copy of SimpleSkin or RiggedSimple, or a small
// JSON string) and must fail with the right MessageId and a message naming the problem, without crashing.
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "gltf_test_util.h"

namespace dermis::import {
namespace {

using test::assetPath;
using test::failsWith;
using test::GltfEdit;
using test::toBytes;

constexpr const char* kSimpleSkin = "gltf-simpleskin/SimpleSkin.gltf";
constexpr const char* kRiggedSimple = "gltf-riggedsimple/RiggedSimple.glb";

// SimpleSkin's buffers: 0 = indices (u16, bytes 0-47) then positions (vec3, from 48); 1 = joints (u16 x4) at
// 16 * v and weights (vec4) at 160 + 16 * v; 2 = inverse bind matrices; 3 = key times (12 floats) then
// rotations.
constexpr size_t kPositions = 48;
constexpr size_t kWeights = 160;

class GltfMalformed : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(assetPath(kSimpleSkin)))
      GTEST_SKIP() << "shared asset not found: " << kSimpleSkin;
    edit = GltfEdit::load(assetPath(kSimpleSkin));
  }
  Result<ImportedCharacter> run() const { return importGltfFromMemory(edit.bytes(), "edited.gltf"); }
  static Result<ImportedCharacter> run(const std::string& text) {
    return importGltfFromMemory(toBytes(text), "inline.gltf");
  }

  GltfEdit edit;
};

TEST_F(GltfMalformed, UneditedCopyImports) {
  EXPECT_TRUE(run().ok()) << run().error().describe();
}

TEST_F(GltfMalformed, TruncatedGlbAtSeveralCutPoints) {
  DERMIS_REQUIRE_ASSET(kRiggedSimple);
  const std::vector<std::byte> glb = test::readBytes(assetPath(kRiggedSimple));
  uint32_t jsonLength = 0;
  std::memcpy(&jsonLength, glb.data() + 12, 4);
  const size_t binStart = 20 + jsonLength;
  for (size_t cut : {size_t(4), size_t(11), size_t(16), size_t(19), size_t(20) + jsonLength / 2, binStart + 4,
                     binStart + 100, glb.size() - 1}) {
    SCOPED_TRACE(cut);
    const std::span<const std::byte> truncated(glb.data(), cut);
    EXPECT_TRUE(failsWith(importGltfFromMemory(truncated, "cut.glb"), import::MessageId::GltfParse,
                          {"cut.glb", "truncated"}));
  }
}

TEST_F(GltfMalformed, BadMagicAndContainerFields) {
  DERMIS_REQUIRE_ASSET(kRiggedSimple);
  std::vector<std::byte> glb = test::readBytes(assetPath(kRiggedSimple));
  std::vector<std::byte> badMagic = glb;
  badMagic[3] = std::byte{'X'};
  EXPECT_TRUE(failsWith(importGltfFromMemory(badMagic, "m.glb"), import::MessageId::GltfParse,
                        {"m.glb", "\"glTF\" magic"}));
  std::vector<std::byte> version1 = glb;
  version1[4] = std::byte{1};
  EXPECT_TRUE(
      failsWith(importGltfFromMemory(version1, "v.glb"), import::MessageId::GltfUnsupported, {"version 1"}));
  std::vector<std::byte> notJson = glb;
  notJson[16] = std::byte{'X'};
  EXPECT_TRUE(
      failsWith(importGltfFromMemory(notJson, "j.glb"), import::MessageId::GltfParse, {"JSON chunk"}));
}

TEST_F(GltfMalformed, BadJson) {
  EXPECT_TRUE(failsWith(run("{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [ {] }"),
                        import::MessageId::GltfParse, {"inline.gltf", "malformed JSON"}));
  EXPECT_TRUE(failsWith(importGltfFromMemory({}, "empty.gltf"), import::MessageId::GltfParse, {"empty"}));
  EXPECT_TRUE(failsWith(run("   "), import::MessageId::GltfParse, {"neither a GLB"}));
}

TEST_F(GltfMalformed, JsonThatIsNotGltf) {
  EXPECT_TRUE(failsWith(run("{\"hello\": \"world\"}"), import::MessageId::GltfParse,
                        {"not a glTF document", "asset"}));
  EXPECT_TRUE(failsWith(run("[1, 2, 3]"), import::MessageId::GltfParse, {"not an object"}));
  EXPECT_TRUE(failsWith(run("{\"asset\": {\"version\": \"1.0\"}}"), import::MessageId::GltfUnsupported,
                        {"version 1.0"}));
  EXPECT_TRUE(
      failsWith(run("{\"asset\": {\"version\": \"2.0\"}}"), import::MessageId::GltfNoMesh, {"no meshes"}));
}

TEST_F(GltfMalformed, AccessorOutsideItsBufferView) {
  edit.json["accessors"][1]["byteOffset"] = 100;
  EXPECT_TRUE(failsWith(run(), import::MessageId::GltfAccessor, {"accessor 1 (POSITION)", "bufferView 1"}));
}

TEST_F(GltfMalformed, BufferViewOutsideItsBuffer) {
  edit.json["bufferViews"][1]["byteLength"] = 1000;
  EXPECT_TRUE(
      failsWith(run(), import::MessageId::GltfAccessor, {"bufferView 1", "outside buffer 0", "168 bytes"}));
}

TEST_F(GltfMalformed, StrideSmallerThanTheElement) {
  edit.json["bufferViews"][2]["byteStride"] = 4;
  EXPECT_TRUE(failsWith(run(), import::MessageId::GltfAccessor, {"byteStride"}));
}

TEST_F(GltfMalformed, IndexOutOfRange) {
  edit.put(0, 2 * 5, uint16_t(42));
  EXPECT_TRUE(failsWith(run(), import::MessageId::GltfAccessor,
                        {"accessor 0 (indices)", "element 5 is 42", "10 vertices"}));
}

TEST_F(GltfMalformed, IndexCountNotAMultipleOfThree) {
  edit.json["accessors"][0]["count"] = 23;
  EXPECT_TRUE(failsWith(run(), import::MessageId::GltfAccessor, {"multiple of 3"}));
}

TEST_F(GltfMalformed, JointIndexBeyondTheSkin) {
  edit.put(1, 16 * 3 + 2, uint16_t(5));  // vertex 3's second joint, weight 0.25
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::GltfSkin, {"JOINTS_0", "vertex 3", "joint 5", "2 joints"}));
}

TEST_F(GltfMalformed, JointIndexBeyondTheSkinWithZeroWeightIsCleared) {
  edit.put(1, 16 * 0 + 2, uint16_t(5));  // vertex 0's second joint, weight 0
  const Result<ImportedCharacter> result = run();
  ASSERT_TRUE(result.ok()) << result.error().describe();
  EXPECT_EQ(result->cage.joints[0], glm::uvec4(0, 0, 0, 0));
}

TEST_F(GltfMalformed, NanPosition) {
  edit.put(0, kPositions + 2 * 12, std::numeric_limits<float>::quiet_NaN());
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::MeshNonFinite, {"POSITION 2", "accessor 1", "NaN"}));
}

TEST_F(GltfMalformed, InfNormal) {
  std::vector<glm::vec3> normals(10, glm::vec3(0, 0, 1));
  normals[3].x = std::numeric_limits<float>::infinity();
  edit.json["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = edit.addAccessor(normals, 5126, "VEC3");
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::MeshNonFinite, {"NORMAL 3"}));
}

TEST_F(GltfMalformed, AllZeroWeights) {
  edit.put(1, kWeights, glm::vec4(0.0f));
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::MeshBadWeights, {"vertex 0", "all-zero", "WEIGHTS_0"}));
}

TEST_F(GltfMalformed, NegativeWeight) {
  edit.put(1, kWeights + 16 * 2, glm::vec4(1.25f, -0.25f, 0, 0));
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::MeshBadWeights, {"vertex 2", "negative"}));
}

TEST_F(GltfMalformed, WeightsOffByMoreThanATolerancesAreRenormalisedWithAWarning) {
  edit.put(1, kWeights + 16 * 2, glm::vec4(0.5f, 0.25f, 0, 0));
  std::vector<std::pair<uint32_t, std::string>> logged;
  ImportOptions options;
  options.log = [&](const LogMessage& m) { logged.emplace_back(m.id, std::string(m.text)); };
  const Result<ImportedCharacter> result = importGltfFromMemory(edit.bytes(), "weights.gltf", options);
  ASSERT_TRUE(result.ok()) << result.error().describe();
  EXPECT_FLOAT_EQ(result->cage.weights[2].x, 2.0f / 3.0f);
  EXPECT_FLOAT_EQ(result->cage.weights[2].y, 1.0f / 3.0f);
  ASSERT_EQ(result->warnings.size(), 1u);
  EXPECT_NE(result->warnings[0].find("renormalised"), std::string::npos) << result->warnings[0];
  ASSERT_EQ(logged.size(), 1u);
  EXPECT_EQ(logged[0].first, uint32_t(dermis::MessageId::MeshWeightsRenormalised));
  EXPECT_EQ(logged[0].second, result->warnings[0]);
}

TEST_F(GltfMalformed, AbsurdAccessorCount) {
  edit.json["accessors"][1]["count"] = 4294967295u;
  EXPECT_TRUE(
      failsWith(run(), import::MessageId::GltfAccessor, {"accessor 1 (POSITION)", "4294967295", "limit"}));
}

TEST_F(GltfMalformed, WrongComponentTypeForPosition) {
  edit.json["accessors"][1]["componentType"] = 5123;
  EXPECT_TRUE(failsWith(run(), import::MessageId::GltfAccessor,
                        {"accessor 1 (POSITION)", "UNSIGNED_SHORT", "FLOAT"}));
}

TEST_F(GltfMalformed, WrongTypeForWeights) {
  edit.json["accessors"][3]["type"] = "VEC3";
  EXPECT_TRUE(failsWith(run(), import::MessageId::GltfAccessor, {"WEIGHTS_0", "VEC3", "VEC4"}));
}

TEST_F(GltfMalformed, SparseAccessor) {
  edit.json["accessors"][1]["sparse"] = {{"count", 1},
                                         {"indices", {{"bufferView", 0}, {"componentType", 5123}}},
                                         {"values", {{"bufferView", 1}}}};
  EXPECT_TRUE(failsWith(run(), import::MessageId::GltfUnsupported, {"accessor 1 (POSITION)", "sparse"}));
}

TEST_F(GltfMalformed, MissingPosition) {
  edit.json["meshes"][0]["primitives"][0]["attributes"].erase("POSITION");
  EXPECT_TRUE(failsWith(run(), import::MessageId::GltfAccessor, {"primitive 0", "POSITION"}));
}

TEST_F(GltfMalformed, NonTrianglePrimitiveMode) {
  edit.json["meshes"][0]["primitives"][0]["mode"] = 1;
  EXPECT_TRUE(failsWith(run(), import::MessageId::GltfUnsupported, {"mesh 0 primitive 0", "LINES"}));
  edit.json["meshes"][0]["primitives"][0]["mode"] = 5;
  EXPECT_TRUE(failsWith(run(), import::MessageId::GltfUnsupported, {"TRIANGLE_STRIP"}));
}

TEST_F(GltfMalformed, MoreThanFourInfluences) {
  const std::vector<glm::vec4> extra(10, glm::vec4(0.1f, 0, 0, 0));
  edit.json["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_1"] = edit.addAccessor(extra, 5126, "VEC4");
  EXPECT_TRUE(failsWith(run(), import::MessageId::GltfUnsupported, {"WEIGHTS_1"}));
}

TEST_F(GltfMalformed, CyclicNodeHierarchy) {
  edit.json["nodes"][2]["children"] = {1};
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::GltfHierarchy, {"node 1", "cycle"}));
  edit.json["nodes"][2]["children"] = {2};
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::GltfHierarchy, {"node 2", "itself"}));
}

TEST_F(GltfMalformed, NodeWithTwoParents) {
  edit.json["nodes"][0]["children"] = {2};
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::GltfHierarchy, {"node 2", "two parents", "nodes 0 and 1"}));
}

TEST_F(GltfMalformed, ChildOutOfRange) {
  edit.json["nodes"][1]["children"] = {2, 7};
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::GltfHierarchy, {"node 1", "child 7", "3 nodes"}));
}

TEST_F(GltfMalformed, NonFiniteNodeTransform) {
  edit.json["nodes"][1]["translation"] = {0.0, 1.0};
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::GltfHierarchy, {"node 1", "translation", "expected 3"}));
}

TEST_F(GltfMalformed, SkinProblems) {
  edit.json["accessors"][4]["count"] = 1;
  EXPECT_TRUE(
      failsWith(run(), dermis::MessageId::GltfSkin, {"skin 0", "2 joints but 1 inverse bind matrices"}));
  edit = GltfEdit::load(assetPath(kSimpleSkin));
  edit.json["skins"][0]["joints"] = {1, 9};
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::GltfSkin, {"skin 0 joint 1", "node 9"}));
  edit = GltfEdit::load(assetPath(kSimpleSkin));
  edit.json["nodes"][0]["skin"] = 4;
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::GltfSkin, {"skin 4"}));
}

TEST_F(GltfMalformed, AnimationTimesNotIncreasing) {
  edit.put(3, 3 * 4, 0.5f);  // key 3 at 0.5 s, after key 2 at 1.0 s
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::GltfAnimation,
                        {"animation 0 channel 0 sampler 0", "not strictly increasing", "key 3"}));
}

TEST_F(GltfMalformed, AnimationOutputCountMismatch) {
  edit.json["accessors"][6]["count"] = 11;
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::GltfAnimation, {"12 key times but 11 output values"}));
  edit.json["accessors"][6]["count"] = 12;
  edit.json["animations"][0]["samplers"][0]["interpolation"] = "CUBICSPLINE";
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::GltfAnimation, {"CUBICSPLINE needs 36"}));
}

TEST_F(GltfMalformed, AnimationBadTargets) {
  edit.json["animations"][0]["channels"][0]["target"]["node"] = 99;
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::GltfAnimation, {"channel 0", "node 99"}));
  edit.json["animations"][0]["channels"][0]["target"]["node"] = 2;
  edit.json["animations"][0]["channels"][0]["target"]["path"] = "colour";
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::GltfAnimation, {"unknown path 'colour'"}));
  edit.json["animations"][0]["channels"][0]["target"]["path"] = "rotation";
  edit.json["animations"][0]["samplers"][0]["interpolation"] = "CUBIC";
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::GltfAnimation, {"unknown interpolation 'CUBIC'"}));
  edit.json["animations"][0]["samplers"][0]["interpolation"] = "LINEAR";
  edit.json["animations"][0]["channels"][0]["sampler"] = 3;
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::GltfAnimation, {"sampler 3"}));
  edit.json["animations"][0]["channels"][0]["sampler"] = 0;
  edit.json["nodes"][2].erase("rotation");
  edit.json["nodes"][2]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::GltfAnimation, {"node 2", "matrix"}));
}

TEST_F(GltfMalformed, AnimationOutputOfTheWrongType) {
  edit.json["accessors"][6]["type"] = "VEC3";
  EXPECT_TRUE(failsWith(run(), import::MessageId::GltfAccessor, {"sampler 0 output", "VEC3"}));
}

TEST_F(GltfMalformed, MissingBufferFile) {
  const std::filesystem::path dir = test::scratchDir("missing-buffer");
  nlohmann::json json = nlohmann::json::parse(edit.text());
  json["buffers"][0]["uri"] = "missing.bin";
  test::writeFile(dir / "skin.gltf", json.dump());
  const Result<ImportedCharacter> result = importGltf(dir / "skin.gltf");
  EXPECT_TRUE(failsWith(result, import::MessageId::GltfParse, {"buffer 0", "missing.bin", "not found"}));
  if (!result.ok()) {
    EXPECT_EQ(result.error().code, ErrorCode::Io);
  }
  // In memory, nothing is read from disk at all.
  EXPECT_TRUE(failsWith(importGltfFromMemory(test::toBytes(json.dump()), "m.gltf"),
                        import::MessageId::GltfParse, {"missing.bin", "in-memory"}));
}

TEST_F(GltfMalformed, DataUriWithBadBase64) {
  nlohmann::json json = nlohmann::json::parse(edit.text());
  std::string uri = json["buffers"][0]["uri"];
  uri[uri.find(',') + 10] = '!';
  json["buffers"][0]["uri"] = uri;
  EXPECT_TRUE(
      failsWith(run(json.dump()), import::MessageId::GltfParse, {"buffer 0", "base64", "'!'", "offset 9"}));
  json = nlohmann::json::parse(edit.text());
  json["buffers"][0]["byteLength"] = 100;
  EXPECT_TRUE(
      failsWith(run(json.dump()), import::MessageId::GltfParse, {"buffer 0", "decodes to 168 bytes", "100"}));
  json = nlohmann::json::parse(edit.text());
  json["buffers"][0]["uri"] = "data:text/html;base64,AAAA";
  EXPECT_TRUE(failsWith(run(json.dump()), import::MessageId::GltfUnsupported, {"text/html"}));
}

TEST_F(GltfMalformed, RequiredExtensions) {
  edit.json["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  EXPECT_TRUE(failsWith(run(), import::MessageId::GltfUnsupported, {"KHR_draco_mesh_compression"}));
}

TEST_F(GltfMalformed, MeshSelection) {
  ImportOptions options;
  options.meshIndex = 3;
  EXPECT_TRUE(failsWith(importGltfFromMemory(edit.bytes(), "s.gltf", options), import::MessageId::GltfNoMesh,
                        {"mesh 3"}));
  edit.json["nodes"][0]["mesh"] = 2;
  EXPECT_TRUE(failsWith(run(), dermis::MessageId::GltfHierarchy, {"node 0 names mesh 2"}));
}

TEST_F(GltfMalformed, GlbWithoutBinChunkForItsBuffer) {
  nlohmann::json json = nlohmann::json::parse(edit.text());
  json["buffers"][0].erase("uri");
  EXPECT_TRUE(failsWith(importGltfFromMemory(test::makeGlb(json.dump(), {}), "nobin.glb"),
                        import::MessageId::GltfParse, {"buffer 0", "BIN chunk"}));
  // The same document with its data: URIs intact imports from a GLB container.
  const Result<ImportedCharacter> glb = importGltfFromMemory(test::makeGlb(edit.text(), {}), "uris.glb");
  EXPECT_TRUE(glb.ok()) << glb.error().describe();
}

}  // namespace
}  // namespace dermis::import
