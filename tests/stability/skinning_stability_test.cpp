// GPU skinning and stencil refinement under extreme joint matrices, against the CPU reference (double
// precision): uniform scale 1e6 and 1e-6 (with a rotation), a near-singular matrix flattening z by 1e-7, and
// a singular one flattening z to nothing. Normals go through cofactor matrices, which stay finite where the
// inverse transpose would not; they must come out finite and unit everywhere, and, where the reference has a
// direction, point the same way within 1e-3 rad (float arithmetic on vectors whose length scales with the
// matrix: 1e-12 for the cofactors of a 1e-6 scale, 1e-15 for refined tangents' cross products). Near-singular
// cases state their own bound below.
#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "dermis/default_scene.h"
#include "dermis/skeleton.h"
#include "gpu/gpu_types.h"
#include "passes/character_geometry.h"
#include "stability_fixture.h"
#include "vertex_readback.h"

namespace dermis::stability {
namespace {

using Skinning = OnDevice;

constexpr float kAngleTolerance = 1e-3f;

// The default head, skinned to two joints blended by height, so every vertex mixes two matrices.
ControlMesh skinnedHead() {
  ControlMesh cage = makeDefaultHeadCage();
  float lo = 1e30f, hi = -1e30f;
  for (const glm::vec3& p : cage.positions) lo = std::min(lo, p.y), hi = std::max(hi, p.y);
  for (const glm::vec3& p : cage.positions) {
    const float w = (p.y - lo) / (hi - lo);
    cage.joints.push_back({0, 1, 0, 0});
    cage.weights.push_back({w, 1.0f - w, 0.0f, 0.0f});
  }
  return cage;
}

using test::readVertices;

struct MatrixCase {
  std::string name;
  glm::vec3 scale;
  // Largest angle to the reference normal; negative: not compared (the surface collapses, and the CPU and GPU
  // fallbacks for a vanishing normal differ by design).
  float angleTolerance;
};

TEST_P(Skinning, ExtremeAndNearSingularMatricesGiveFiniteUnitNormalsMatchingTheReference) {
  ShaderCache shaders(device());
  STABILITY_ASSERT_OK_AND_ASSIGN(SkinningPass skinning, SkinningPass::create(device(), shaders));
  STABILITY_ASSERT_OK_AND_ASSIGN(RefinePass refinePass, RefinePass::create(device(), shaders));
  const ControlMesh cage = skinnedHead();
  // Flattening z by f makes a normal whose direction hangs on the flattened coordinate ill-conditioned: float
  // rounding of the unflattened ones (2^-24 relative) competes with f, so directions can differ from the
  // reference (which refines in float too, in another order) by a few times 2^-24 / f rad, both sides
  // rounding and each refined tangent summing a stencil row of up to some 30 terms: bound 1e-2 rad at f =
  // 1e-4 (4.1e-3 measured at level 2). At f = 1e-7 such a bound exceeds pi, i.e. there is none (2.8 rad
  // measured: some normals flip), so only finite unit normals are required there, and for f = 0.
  const std::vector<MatrixCase> cases = {{"scale 1e6", glm::vec3(1e6f), kAngleTolerance},
                                         {"scale 1e-6", glm::vec3(1e-6f), kAngleTolerance},
                                         {"z flattened by 1e-4", {1.0f, 1.0f, 1e-4f}, 1e-2f},
                                         {"z flattened by 1e-7", {1.0f, 1.0f, 1e-7f}, -1.0f},
                                         {"z flattened to 0", {1.0f, 1.0f, 0.0f}, -1.0f}};
  for (uint32_t level : {0u, 2u}) {
    SCOPED_TRACE("level " + std::to_string(level));
    SubdivOptions subdiv;
    subdiv.level = level;
    STABILITY_ASSERT_OK_AND_ASSIGN(CharacterGeometry geometry,
                                   CharacterGeometry::create(device(), cage, subdiv, 2, "head"));
    const RefinedTopology& topology = geometry.topology();
    for (const MatrixCase& c : cases) {
      SCOPED_TRACE(c.name);
      const std::vector<glm::mat4> joints = {
          glm::scale(glm::rotate(glm::mat4(1.0f), 0.4f, glm::vec3(0, 1, 0)), c.scale),
          glm::scale(glm::rotate(glm::mat4(1.0f), -0.3f, glm::vec3(1, 0, 0)), c.scale)};
      std::vector<glm::vec3> expectedNormals;
      if (level == 0) {
        std::vector<glm::uvec4> vertexJoints;
        std::vector<glm::vec4> vertexWeights;
        for (uint32_t control : topology.renderVertexToVertex) {
          vertexJoints.push_back(cage.joints[control]);
          vertexWeights.push_back(cage.weights[control]);
        }
        const RenderMesh& rest = geometry.restMesh();
        STABILITY_ASSERT_OK_AND_ASSIGN(
            SkinnedVertices skinned,
            skinVertices(rest.positions, rest.normals, vertexJoints, vertexWeights, joints));
        expectedNormals = skinned.normals;
      } else {
        STABILITY_ASSERT_OK_AND_ASSIGN(SkinnedVertices skinned,
                                       skinVertices(cage.positions, {}, cage.joints, cage.weights, joints));
        STABILITY_ASSERT_OK_AND_ASSIGN(RenderMesh refined, evaluate(topology, skinned.positions, cage.uvs));
        expectedNormals = refined.normals;
      }
      STABILITY_ASSERT_OK_AND_ASSIGN(auto list, device().createCommandList());
      STABILITY_ASSERT_OK(geometry.record(*list, skinning, refinePass, joints));
      const std::vector<gpu::Vertex> gpu = readVertices(device(), geometry.mesh(), *list);
      ASSERT_EQ(gpu.size(), expectedNormals.size());
      size_t wrong = 0;
      std::string first;
      for (size_t v = 0; v < gpu.size(); ++v) {
        const glm::vec3 n(gpu[v].normal[0], gpu[v].normal[1], gpu[v].normal[2]);
        const glm::vec3 p(gpu[v].position[0], gpu[v].position[1], gpu[v].position[2]);
        const glm::vec3 t(gpu[v].tangent[0], gpu[v].tangent[1], gpu[v].tangent[2]);
        const bool finiteUnit = std::isfinite(p.x + p.y + p.z) && std::isfinite(n.x + n.y + n.z) &&
                                std::abs(glm::length(n) - 1.0f) < 1e-5f && std::isfinite(t.x + t.y + t.z) &&
                                std::abs(glm::length(t) - 1.0f) < 1e-5f;
        // atan2 of |cross| and dot, in double: acos of a float dot cannot resolve angles below 5e-4 rad.
        const glm::dvec3 a(n), b(expectedNormals[v]);
        const double angle = std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
        if (!finiteUnit || (c.angleTolerance >= 0.0f && !(angle <= c.angleTolerance))) {
          if (wrong++ == 0)
            first = "vertex " + std::to_string(v) + ": normal (" + std::to_string(n.x) + ", " +
                    std::to_string(n.y) + ", " + std::to_string(n.z) + "), " + std::to_string(angle) +
                    " rad from the reference";
        }
      }
      EXPECT_EQ(wrong, 0u) << wrong << " of " << gpu.size() << " vertices not finite, not unit, or more than "
                           << c.angleTolerance << " rad off the reference; first " << first;
    }
  }
}

}  // namespace

STABILITY_ON_EVERY_BACKEND(Skinning);

}  // namespace dermis::stability
