// The shared glTF assets import with the structure their READMEs describe, and SimpleSkin poses and skins to
// hand-computed results.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "dermis/import/character.h"
#include "dermis/skeleton.h"
#include "gltf_test_util.h"

namespace dermis::import {
namespace {

using test::assetPath;

void expectMatrixNear(const glm::mat4& actual, const glm::mat4& expected, float tolerance) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(actual[c][r], expected[c][r], tolerance) << "column " << c << " row " << r;
}

ImportedCharacter importOrFail(const std::string& relative, ImportOptions options = {}) {
  Result<ImportedCharacter> result = importGltf(assetPath(relative), options);
  EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().describe());
  return result.ok() ? std::move(result).value() : ImportedCharacter{};
}

size_t distinctPositions(const std::vector<glm::vec3>& positions) {
  std::set<std::tuple<float, float, float>> distinct;
  for (const glm::vec3& p : positions) distinct.emplace(p.x, p.y, p.z);
  return distinct.size();
}

// Edges used by other than exactly two faces: 0 for a closed, manifold, connected-by-welding surface.
size_t boundaryOrNonManifoldEdges(const ControlMesh& cage) {
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  size_t corner = 0;
  for (uint32_t count : cage.faceVertexCounts) {
    for (uint32_t i = 0; i < count; ++i) {
      const uint32_t a = cage.faceVertexIndices[corner + i],
                     b = cage.faceVertexIndices[corner + (i + 1) % count];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
    corner += count;
  }
  size_t bad = 0;
  for (const auto& [edge, n] : uses) bad += n != 2;
  return bad;
}

TEST(GltfAssets, SimpleSkinStructure) {
  DERMIS_REQUIRE_ASSET("gltf-simpleskin/SimpleSkin.gltf");
  const ImportedCharacter c = importOrFail("gltf-simpleskin/SimpleSkin.gltf");
  EXPECT_EQ(c.cage.positions.size(), 10u);
  EXPECT_EQ(c.cage.faceCount(), 8u);
  EXPECT_TRUE(c.cage.faceUvIndices.empty());  // no TEXCOORD_0
  ASSERT_EQ(c.cage.normals.size(), 10u);      // no NORMAL: computed; the strip lies in z = 0
  for (const glm::vec3& n : c.cage.normals) EXPECT_NEAR(std::abs(n.z), 1.0f, 1e-6f);
  ASSERT_TRUE(c.cage.isSkinned());
  for (size_t v = 0; v < 10; ++v) {
    EXPECT_EQ(c.cage.joints[v], glm::uvec4(0, 1, 0, 0));
    // Weights 1, .75, .5, .25, 0 on joint 0, two vertices per row up the strip.
    const float w = 1.0f - 0.25f * float(v / 2);
    EXPECT_FLOAT_EQ(c.cage.weights[v].x, w) << v;
    EXPECT_FLOAT_EQ(c.cage.weights[v].y, 1.0f - w) << v;
  }
  ASSERT_EQ(c.skeleton.nodes.size(), 3u);
  EXPECT_EQ(c.skeleton.meshNode, 0);
  EXPECT_EQ(c.skeleton.nodes[2].parent, 1);
  EXPECT_EQ(c.skeleton.skin.joints, (std::vector<uint32_t>{1, 2}));
  for (const glm::mat4& ibm : c.skeleton.skin.inverseBindMatrices)
    expectMatrixNear(ibm, glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0)), 0.0f);
  ASSERT_EQ(c.animations.size(), 1u);
  ASSERT_EQ(c.animations[0].channels.size(), 1u);
  const AnimationChannel& channel = c.animations[0].channels[0];
  EXPECT_EQ(channel.node, 2u);
  EXPECT_EQ(channel.path, AnimationPath::Rotation);
  EXPECT_EQ(channel.sampler.interpolation, Interpolation::Linear);
  EXPECT_EQ(channel.sampler.times.size(), 12u);
  EXPECT_DOUBLE_EQ(c.animations[0].duration(), 5.5);
  EXPECT_EQ(c.meshToWorld, glm::mat4(1.0f));
  EXPECT_TRUE(c.warnings.empty());
  EXPECT_EQ(c.material.baseColorFactor, glm::vec4(1.0f));  // no material: glTF's default
  EXPECT_FALSE(c.material.baseColor.present());
}

TEST(GltfAssets, SimpleSkinPosesMatchHandComputedMatrices) {
  DERMIS_REQUIRE_ASSET("gltf-simpleskin/SimpleSkin.gltf");
  const ImportedCharacter c = importOrFail("gltf-simpleskin/SimpleSkin.gltf");
  ASSERT_EQ(c.animations.size(), 1u);
  // The bend angle at each time, from the stored keys, 0.5 s apart: (0, 0, 0, 1), (0, 0, 0.383, 0.924),
  // (0, 0, 0.707, 0.707), ... A key (0, 0, sin(a/2), cos(a/2)) turns by a = 2 atan2(z, w): about 45 degrees
  // at key 1, exactly 90 at key 2 (its z and w are equal), back to 0 at key 5, -90 at key 8. Slerp from
  // identity towards key 1 at half way turns by half key 1's angle.
  const float q1Angle = 2.0f * std::atan2(0.383f, 0.924f);
  const float deg90 = glm::radians(90.0f);
  const std::pair<double, float> cases[] = {{-1.0, 0.0f}, {0.0, 0.0f}, {0.25, q1Angle / 2}, {0.5, q1Angle},
                                            {1.0, deg90}, {2.5, 0.0f}, {4.0, -deg90},       {7.0, 0.0f}};
  const glm::mat4 up = glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0));
  const glm::mat4 down = glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0));
  for (const auto& [seconds, angle] : cases) {
    SCOPED_TRACE(seconds);
    const Pose pose = evaluatePose(c.skeleton, &c.animations[0], seconds);
    expectMatrixNear(pose.global[1], up, 1e-6f);
    expectMatrixNear(pose.global[2], up * glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0, 0, 1)), 1e-5f);
    const std::vector<glm::mat4> joints = jointMatrices(c.skeleton, pose);
    expectMatrixNear(joints[0], glm::mat4(1.0f), 1e-6f);
    expectMatrixNear(joints[1], up * glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0, 0, 1)) * down, 1e-5f);
  }
}

TEST(GltfAssets, SimpleSkinSkinsToHandComputedPositions) {
  DERMIS_REQUIRE_ASSET("gltf-simpleskin/SimpleSkin.gltf");
  const ImportedCharacter c = importOrFail("gltf-simpleskin/SimpleSkin.gltf");
  ASSERT_EQ(c.animations.size(), 1u);
  // At 1 s the top joint is bent 90 degrees about (0, 1, 0): joint 1 = T(0,1,0) R90 T(0,-1,0).
  const std::vector<glm::mat4> joints =
      jointMatrices(c.skeleton, evaluatePose(c.skeleton, &c.animations[0], 1.0));
  const Result<SkinnedVertices> skinned =
      skinVertices(c.cage.positions, c.cage.normals, c.cage.joints, c.cage.weights, joints);
  ASSERT_TRUE(skinned.ok()) << skinned.error().describe();
  const auto expectAt = [&](size_t v, float x, float y) {
    EXPECT_NEAR(skinned->positions[v].x, x, 1e-5f) << "vertex " << v;
    EXPECT_NEAR(skinned->positions[v].y, y, 1e-5f) << "vertex " << v;
  };
  expectAt(0, -0.5f, 0.0f);  // (-0.5, 0, 0), all joint 0 (identity)
  // (-0.5, 1, 0), 50/50: joint 1 takes it to (0, 1) + R90(-0.5, 0) = (0, 0.5); the blend averages that with
  // (-0.5, 1).
  expectAt(4, -0.25f, 0.75f);
  // (0.5, 1.5, 0), 25/75: joint 1 gives (0, 1) + R90(0.5, 0.5) = (-0.5, 1.5).
  expectAt(7, 0.25f * 0.5f + 0.75f * -0.5f, 1.5f);
  // (-0.5, 2, 0), all joint 1: (0, 1) + R90(-0.5, 1) = (-1, 0.5).
  expectAt(8, -1.0f, 0.5f);
  for (const glm::vec3& p : skinned->positions) EXPECT_EQ(p.z, 0.0f);
  for (const glm::vec3& n : skinned->normals) EXPECT_NEAR(std::abs(n.z), 1.0f, 1e-6f);  // rotation about Z
}

TEST(GltfAssets, SimpleSkinBecomesACharacterDescWithItsBounds) {
  DERMIS_REQUIRE_ASSET("gltf-simpleskin/SimpleSkin.gltf");
  const ImportedCharacter c = importOrFail("gltf-simpleskin/SimpleSkin.gltf");
  Result<CharacterDesc> desc = toCharacterDesc(c, "strip");
  ASSERT_TRUE(desc.ok()) << desc.error().describe();
  EXPECT_EQ(desc->name, "strip");
  EXPECT_EQ(desc->cage.positions, c.cage.positions);
  EXPECT_EQ(desc->cage.joints, c.cage.joints);
  EXPECT_EQ(desc->jointCount, 2u);
  EXPECT_EQ(desc->modelToWorld, c.meshToWorld);
  EXPECT_EQ(desc->material.baseColorFactor, glm::vec4(1.0f));
  EXPECT_FALSE(desc->material.doubleSided);

  // At rest the strip spans x in [-0.5, 0.5], y in [0, 2] in the z = 0 plane.
  const Result<CharacterBounds> rest = characterBounds(*desc);
  ASSERT_TRUE(rest.ok()) << rest.error().describe();
  EXPECT_EQ(rest->min, glm::vec3(-0.5f, 0.0f, 0.0f));
  EXPECT_EQ(rest->max, glm::vec3(0.5f, 2.0f, 0.0f));
  // Bent at 1 s: the box of the skinned positions (whose values SimpleSkinSkinsToHandComputedPositions
  // checks).
  const std::vector<glm::mat4> joints =
      jointMatrices(c.skeleton, evaluatePose(c.skeleton, &c.animations[0], 1.0));
  const Result<CharacterBounds> bent = characterBounds(*desc, joints);
  ASSERT_TRUE(bent.ok()) << bent.error().describe();
  const Result<SkinnedVertices> skinned =
      skinVertices(c.cage.positions, {}, c.cage.joints, c.cage.weights, joints);
  ASSERT_TRUE(skinned.ok());
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& p : skinned->positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  EXPECT_EQ(bent->min, lo);
  EXPECT_EQ(bent->max, hi);
  EXPECT_NEAR(bent->min.x, -1.0f, 1e-5f);  // vertex 8, all joint 1, lands at (-1, 0.5)
  EXPECT_FALSE(characterBounds(*desc, std::vector<glm::mat4>(1)).ok()) << "too few joint matrices";
}

TEST(GltfAssets, RiggedSimpleWeldsTheCylinder) {
  DERMIS_REQUIRE_ASSET("gltf-riggedsimple/RiggedSimple.glb");
  const ImportedCharacter c = importOrFail("gltf-riggedsimple/RiggedSimple.glb");
  EXPECT_EQ(c.cage.faceCount(), 188u);
  // Its 96 glTF vertices already have distinct positions (no seams, no UVs), so the cage keeps all 96, and
  // they form a closed surface: 96 - 282 + 188 = 2.
  EXPECT_EQ(c.cage.positions.size(), 96u);
  EXPECT_EQ(distinctPositions(c.cage.positions), 96u);
  EXPECT_EQ(boundaryOrNonManifoldEdges(c.cage), 0u);
  EXPECT_TRUE(c.cage.faceUvIndices.empty());
  EXPECT_EQ(c.skeleton.skin.joints.size(), 2u);
  ASSERT_EQ(c.animations.size(), 1u);
  EXPECT_EQ(c.animations[0].channels.size(), 6u);
  EXPECT_NEAR(c.animations[0].duration(), 2.083, 1e-3);
  EXPECT_NEAR(c.material.baseColorFactor.y, 0.64f, 0.01f);
  EXPECT_EQ(c.meshToWorld, glm::mat4(1.0f));  // skinned: the joints carry the hierarchy

  // The root's matrix turns Z-up into Y-up.
  ASSERT_TRUE(c.skeleton.nodes[0].hasMatrix);
  const glm::vec4 up = c.skeleton.nodes[0].matrix * glm::vec4(0, 0, 1, 0);
  EXPECT_NEAR(up.y, 1.0f, 1e-6f);
  // Skinned at rest, the cylinder (bounds z = +-4.575 in mesh space) stands along world Y.
  const Result<SkinnedVertices> rest =
      skinVertices(c.cage.positions, c.cage.normals, c.cage.joints, c.cage.weights,
                   jointMatrices(c.skeleton, evaluatePose(c.skeleton, nullptr, 0)));
  ASSERT_TRUE(rest.ok()) << rest.error().describe();
  glm::vec3 lo(1e9f), hi(-1e9f);
  for (const glm::vec3& p : rest->positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  EXPECT_NEAR(hi.y - lo.y, 2 * 4.575f, 0.01f);
  EXPECT_NEAR(hi.x - lo.x, 2.0f, 0.01f);
  EXPECT_NEAR(hi.z - lo.z, 2.0f, 0.01f);
}

TEST(GltfAssets, CesiumManSkeletonAndWeights) {
  DERMIS_REQUIRE_ASSET("gltf-cesiumman/CesiumMan.glb");
  ImportOptions options;
  options.loadTextures = false;
  const ImportedCharacter c = importOrFail("gltf-cesiumman/CesiumMan.glb", options);
  EXPECT_EQ(c.cage.faceCount(), 4672u);
  // 3,273 glTF vertices on 2,338 distinct positions (one joint/weight set each); 2,612 distinct (position,
  // UV).
  EXPECT_EQ(c.cage.positions.size(), 2338u);
  EXPECT_EQ(c.cage.uvs.size(), 2612u);
  EXPECT_EQ(c.cage.faceUvIndices.size(), 3 * c.cage.faceCount());
  EXPECT_EQ(c.skeleton.nodes.size(), 22u);
  EXPECT_EQ(c.skeleton.skin.joints.size(), 19u);
  ASSERT_EQ(c.animations.size(), 1u);
  EXPECT_EQ(c.animations[0].channels.size(), 57u);
  EXPECT_NEAR(c.animations[0].duration(), 2.0, 0.05);
  for (size_t v = 0; v < c.cage.weights.size(); ++v) {
    const glm::vec4 w = c.cage.weights[v];
    EXPECT_NEAR(w.x + w.y + w.z + w.w, 1.0f, 1e-6f) << v;
  }
  for (const std::string& warning : c.warnings) ADD_FAILURE() << warning;
  EXPECT_TRUE(c.material.baseColor.present());
  EXPECT_FALSE(c.material.baseColor.loaded());
  EXPECT_NE(c.material.baseColor.source.find("#images[0]"), std::string::npos) << c.material.baseColor.source;

  const Pose pose = evaluatePose(c.skeleton, &c.animations[0], 1.0);
  const Result<SkinnedVertices> skinned = skinVertices(c.cage.positions, c.cage.normals, c.cage.joints,
                                                       c.cage.weights, jointMatrices(c.skeleton, pose));
  ASSERT_TRUE(skinned.ok()) << skinned.error().describe();
  glm::vec3 lo(1e9f), hi(-1e9f);
  for (const glm::vec3& p : skinned->positions) {
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  // Mid-stride, the 1.5 m figure still stands up along world Y (the Z_UP root turns it).
  EXPECT_NEAR(hi.y - lo.y, 1.5f, 0.15f);
}

TEST(GltfAssets, LeePerrySmithHeadGeometry) {
  DERMIS_REQUIRE_ASSET("lee-perry-smith-head/LeePerrySmith.glb");
  ImportOptions options;
  options.loadTextures = false;
  const ImportedCharacter c = importOrFail("lee-perry-smith-head/LeePerrySmith.glb", options);
  EXPECT_EQ(c.cage.faceCount(), 17684u);
  // 9,279 glTF vertices split at UV seams; 8,844 distinct positions, and a static mesh welds by position
  // alone.
  EXPECT_EQ(c.cage.positions.size(), 8844u);
  EXPECT_FALSE(c.cage.isSkinned());
  EXPECT_TRUE(c.skeleton.skin.joints.empty());
  EXPECT_TRUE(c.animations.empty());
  EXPECT_EQ(c.cage.faceUvIndices.size(), 3 * 17684u);
  // 9,223 distinct (position, UV) pairs: the other 56 glTF vertices repeat one, differing in the normal only.
  EXPECT_EQ(c.cage.uvs.size(), 9223u);
  // README: welded by position, the bust is watertight.
  EXPECT_EQ(boundaryOrNonManifoldEdges(c.cage), 0u);
  for (const glm::vec3& n : c.cage.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
  ASSERT_GE(c.skeleton.meshNode, 0);
  EXPECT_EQ(c.meshToWorld, evaluatePose(c.skeleton, nullptr, 0).global[size_t(c.skeleton.meshNode)]);
  EXPECT_EQ(c.material.name, "Material.002");
}

TEST(GltfAssets, FlipUvOriginMirrorsV) {
  DERMIS_REQUIRE_ASSET("lee-perry-smith-head/LeePerrySmith.glb");
  ImportOptions options;
  options.loadTextures = false;
  const ImportedCharacter stored = importOrFail("lee-perry-smith-head/LeePerrySmith.glb", options);
  options.flipUvOrigin = true;
  const ImportedCharacter flipped = importOrFail("lee-perry-smith-head/LeePerrySmith.glb", options);
  ASSERT_EQ(stored.cage.uvs.size(), flipped.cage.uvs.size());
  EXPECT_EQ(stored.cage.faceUvIndices, flipped.cage.faceUvIndices);
  for (size_t i = 0; i < stored.cage.uvs.size(); ++i) {
    EXPECT_EQ(flipped.cage.uvs[i].x, stored.cage.uvs[i].x);
    EXPECT_FLOAT_EQ(flipped.cage.uvs[i].y, 1.0f - stored.cage.uvs[i].y);
  }
}

TEST(GltfAssets, WeldedCageTriangulatesBackToTheGltfVertices) {
  DERMIS_REQUIRE_ASSET("lee-perry-smith-head/LeePerrySmith.glb");
  ImportOptions options;
  options.loadTextures = false;
  const ImportedCharacter c = importOrFail("lee-perry-smith-head/LeePerrySmith.glb", options);
  // Face-varying UVs keep the seams: splitting the cage again where UVs differ gives one render vertex per
  // distinct glTF (position, UV), 9,223 of the 9,279.
  const Result<RenderMesh> mesh = triangulate(c.cage);
  ASSERT_TRUE(mesh.ok()) << mesh.error().describe();
  EXPECT_EQ(mesh->triangleCount(), 17684u);
  EXPECT_EQ(mesh->vertexCount(), 9223u);
}

TEST(GltfFiles, ExternalBuffersResolveAgainstTheAssetDirectory) {
  DERMIS_REQUIRE_ASSET("gltf-simpleskin/SimpleSkin.gltf");
  // SimpleSkin with its four buffers written out as .bin files, one of them with a percent-encoded name.
  const test::GltfEdit edit = test::GltfEdit::load(assetPath("gltf-simpleskin/SimpleSkin.gltf"));
  const std::filesystem::path dir = test::scratchDir("external-buffers");
  nlohmann::json json = nlohmann::json::parse(edit.text());
  for (size_t b = 0; b < edit.buffers.size(); ++b) {
    const std::string name = b == 0 ? "buffer zero.bin" : "buffer" + std::to_string(b) + ".bin";
    test::writeFile(dir / name, std::string(edit.buffers[b].begin(), edit.buffers[b].end()));
    json["buffers"][b]["uri"] = b == 0 ? "buffer%20zero.bin" : name;
  }
  test::writeFile(dir / "skin.gltf", json.dump());
  const Result<ImportedCharacter> result = importGltf(dir / "skin.gltf");
  ASSERT_TRUE(result.ok()) << result.error().describe();
  EXPECT_EQ(result->cage.positions.size(), 10u);
  EXPECT_EQ(result->animations.size(), 1u);
}

}  // namespace
}  // namespace dermis::import
