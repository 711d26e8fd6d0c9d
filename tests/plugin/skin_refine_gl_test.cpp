// GPU skinning + stencil refinement against the CPU reference (dermis::skinVertices, then dermis::evaluate)
// on the Khronos skinned samples, at several animation times and refinement levels.
#include <algorithm>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "checked_gl_device.h"
#include "dermis/animation.h"
#include "dermis/import/gltf.h"
#include "dermis/integrations/egl_context.h"
#include "gpu/gpu_types.h"
#include "passes/character_geometry.h"
#include "test_assets.h"
#include "vertex_readback.h"

namespace dermis {
namespace {

struct SkinRefineCase {
  const char* asset;
  uint32_t level;
};

std::string caseName(const ::testing::TestParamInfo<SkinRefineCase>& info) {
  std::string name = std::filesystem::path(info.param.asset).stem().string();
  return name + "_level" + std::to_string(info.param.level);
}

class SkinRefine : public ::testing::TestWithParam<SkinRefineCase> {};

using test::readVertices;

TEST_P(SkinRefine, GpuMatchesCpuReferenceAtSeveralTimes) {
  const SkinRefineCase param = GetParam();
  DERMIS_REQUIRE_ASSET(param.asset);
  import::ImportOptions options;
  options.loadTextures = false;
  auto imported = import::importGltf(test::assetPath(param.asset), options);
  ASSERT_TRUE(imported.ok()) << imported.error().describe();
  const import::ImportedCharacter& character = imported.value();
  ASSERT_FALSE(character.animations.empty());
  const uint32_t jointCount = uint32_t(character.skeleton.skin.joints.size());

  auto gl = test::createCheckedGlDevice();
  ASSERT_TRUE(gl.ok()) << gl.error().describe();
  rhi::Device& device = *gl->device;
  ShaderCache shaders(device);
  auto skinning = SkinningPass::create(device, shaders);
  ASSERT_TRUE(skinning.ok()) << skinning.error().describe();
  auto refinePass = RefinePass::create(device, shaders);
  ASSERT_TRUE(refinePass.ok()) << refinePass.error().describe();
  SubdivOptions subdiv;
  subdiv.level = param.level;
  auto geometry = CharacterGeometry::create(device, character.cage, subdiv, jointCount, "character");
  ASSERT_TRUE(geometry.ok()) << geometry.error().describe();
  const RefinedTopology& topology = geometry->topology();

  const Animation& animation = character.animations[0];
  const double duration = animation.duration();
  for (double t : {0.0, 0.31 * duration, 0.77 * duration}) {
    SCOPED_TRACE("t = " + std::to_string(t));
    const Pose pose = evaluatePose(character.skeleton, &animation, t);
    const std::vector<glm::mat4> joints = jointMatrices(character.skeleton, pose);

    // CPU reference.
    std::vector<glm::vec3> expectedPositions, expectedNormals;
    if (param.level == 0) {
      const RenderMesh& rest = geometry->restMesh();
      std::vector<glm::uvec4> vertexJoints;
      std::vector<glm::vec4> vertexWeights;
      for (uint32_t control : topology.renderVertexToVertex) {
        vertexJoints.push_back(character.cage.joints[control]);
        vertexWeights.push_back(character.cage.weights[control]);
      }
      auto skinned = skinVertices(rest.positions, rest.normals, vertexJoints, vertexWeights, joints);
      ASSERT_TRUE(skinned.ok()) << skinned.error().describe();
      expectedPositions = skinned->positions;
      expectedNormals = skinned->normals;
    } else {
      auto skinnedCage =
          skinVertices(character.cage.positions, {}, character.cage.joints, character.cage.weights, joints);
      ASSERT_TRUE(skinnedCage.ok()) << skinnedCage.error().describe();
      auto refined = evaluate(topology, skinnedCage->positions, character.cage.uvs);
      ASSERT_TRUE(refined.ok()) << refined.error().describe();
      expectedPositions = refined->positions;
      expectedNormals = refined->normals;
    }

    auto list = device.createCommandList();
    ASSERT_TRUE(list.ok());
    auto recorded = geometry->record(*list.value(), skinning.value(), refinePass.value(), joints);
    ASSERT_TRUE(recorded.ok()) << recorded.error().describe();
    const std::vector<gpu::Vertex> gpu = readVertices(device, geometry->mesh(), *list.value());
    ASSERT_EQ(gpu.size(), expectedPositions.size());

    double positionError = 0.0, normalError = 0.0;
    for (size_t v = 0; v < gpu.size(); ++v) {
      for (int c = 0; c < 3; ++c) {
        positionError =
            std::max(positionError, std::abs(double(gpu[v].position[c]) - expectedPositions[v][c]));
        normalError = std::max(normalError, std::abs(double(gpu[v].normal[c]) - expectedNormals[v][c]));
      }
    }
    EXPECT_LE(positionError, 1e-4) << gpu.size() << " vertices";
    EXPECT_LE(normalError, 1e-4) << gpu.size() << " vertices";
  }
}

INSTANTIATE_TEST_SUITE_P(KhronosSamples, SkinRefine,
                         ::testing::Values(SkinRefineCase{"gltf-simpleskin/SimpleSkin.gltf", 0},
                                           SkinRefineCase{"gltf-simpleskin/SimpleSkin.gltf", 2},
                                           SkinRefineCase{"gltf-riggedsimple/RiggedSimple.glb", 0},
                                           SkinRefineCase{"gltf-riggedsimple/RiggedSimple.glb", 2},
                                           SkinRefineCase{"gltf-cesiumman/CesiumMan.glb", 0},
                                           SkinRefineCase{"gltf-cesiumman/CesiumMan.glb", 1}),
                         caseName);

}  // namespace
}  // namespace dermis
