// Properties of the stencil tables and of evaluate(): partition of unity, evaluate() as the stencils applied
// by hand, the level-0 identity, and face-varying UVs across seams.
#include <map>

#include "subdiv_test_util.h"

namespace dermis::test {
namespace {

struct Case {
  std::string name;
  ControlMesh cage;
  SubdivOptions options;
};

std::vector<Case> stencilCases() {
  std::vector<Case> cases;
  auto add = [&](const std::string& name, const ControlMesh& cage, uint32_t level, bool adaptive,
                 bool limit) {
    SubdivOptions options;
    options.level = level;
    options.adaptive = adaptive;
    options.limitPositions = limit;
    cases.push_back({name +
                         (adaptive ? " adaptive"
                          : limit  ? " limit"
                                   : " points") +
                         " L" + std::to_string(level),
                     cage, options});
  };
  for (const char* shape : {"catmark_cube.obj", "catmark_cube_creases1.obj", "catmark_pawn.obj",
                            "catmark_righthanded.obj", "catmark_toroidal_tet.obj"}) {
    if (!std::filesystem::exists(assetPath(kShapes + std::string(shape)))) continue;
    const ControlMesh cage = loadShape(shape);
    add(shape, cage, 2, false, true);
    add(shape, cage, 2, false, false);
    add(shape, cage, 2, true, true);
  }
  add("pentagonal prism", prism(5), 3, false, true);
  add("pentagonal prism", prism(5), 3, true, true);
  return cases;
}

TEST(SubdivStencils, RowsArePartitionsOfUnity) {
  for (const Case& c : stencilCases()) {
    SCOPED_TRACE(c.name);
    Result<RefinedTopology> topology = refine(c.cage, c.options);
    ASSERT_TRUE(topology.ok()) << topology.error().describe();
    ASSERT_EQ(topology->duStencils.size(), topology->refinedVertexCount());
    ASSERT_EQ(topology->dvStencils.size(), topology->refinedVertexCount());
    double worstPosition = 0.0, worstDerivative = 0.0, worstUv = 0.0;
    for (size_t i = 0; i < topology->refinedVertexCount(); ++i) {
      worstPosition = std::max(worstPosition, std::abs(rowSum(topology->vertexStencils, i) - 1.0));
      // Derivatives of a translation vanish.
      worstDerivative = std::max(worstDerivative, std::abs(rowSum(topology->duStencils, i)));
      worstDerivative = std::max(worstDerivative, std::abs(rowSum(topology->dvStencils, i)));
    }
    for (size_t i = 0; i < topology->refinedUvCount(); ++i)
      worstUv = std::max(worstUv, std::abs(rowSum(topology->uvStencils, i) - 1.0));
    EXPECT_LT(worstPosition, 1e-5);
    EXPECT_LT(worstDerivative, 1e-4);
    EXPECT_LT(worstUv, 1e-5);
    for (uint32_t index : topology->vertexStencils.indices) ASSERT_LT(index, c.cage.positions.size());
    for (uint32_t index : topology->uvStencils.indices) ASSERT_LT(index, c.cage.uvs.size());
    for (float w : topology->vertexStencils.weights) ASSERT_TRUE(std::isfinite(w));
  }
}

// A deterministic, non-rigid "pose" of the cage: what the skinning pass would hand to the stencils.
std::vector<glm::vec3> posed(const ControlMesh& cage) {
  std::vector<glm::vec3> out;
  for (size_t i = 0; i < cage.positions.size(); ++i) {
    const glm::vec3 p = cage.positions[i];
    out.push_back(
        glm::vec3(p.x * 1.3f + 0.2f * p.y, p.y + 0.1f * std::sin(float(i)), p.z * 0.8f - 0.3f * p.x));
  }
  return out;
}

TEST(SubdivStencils, EvaluateEqualsStencilsAppliedByHand) {
  for (const Case& c : stencilCases()) {
    SCOPED_TRACE(c.name);
    Result<RefinedTopology> topology = refine(c.cage, c.options);
    ASSERT_TRUE(topology.ok()) << topology.error().describe();
    const std::vector<glm::vec3> control = posed(c.cage);
    Result<RenderMesh> mesh = evaluate(*topology, control, c.cage.uvs);
    ASSERT_TRUE(mesh.ok()) << mesh.error().describe();
    ASSERT_TRUE(validate(*mesh).ok());
    ASSERT_EQ(mesh->vertexCount(), topology->renderVertexCount());
    EXPECT_EQ(mesh->indices, topology->renderIndices);

    const std::vector<glm::vec3> positions = applyByHand<glm::vec3>(topology->vertexStencils, control);
    const std::vector<glm::vec3> du = applyByHand<glm::vec3>(topology->duStencils, control);
    const std::vector<glm::vec3> dv = applyByHand<glm::vec3>(topology->dvStencils, control);
    const std::vector<glm::vec2> uvs = applyByHand<glm::vec2>(topology->uvStencils, c.cage.uvs);
    for (size_t r = 0; r < mesh->vertexCount(); ++r) {
      const uint32_t v = topology->renderVertexToVertex[r];
      ASSERT_LT(glm::length(mesh->positions[r] - positions[v]), 1e-5f) << "render vertex " << r;
      const glm::vec3 n = glm::cross(du[v], dv[v]);
      if (glm::length(n) > 1e-6f) {
        ASSERT_GT(glm::dot(mesh->normals[r], glm::normalize(n)), 1.0f - 1e-4f);
      }
      if (!topology->renderVertexToUv.empty()) {
        ASSERT_LT(glm::length(mesh->uvs[r] - uvs[topology->renderVertexToUv[r]]), 1e-6f);
      }
      ASSERT_EQ(mesh->tangents.size(), mesh->vertexCount());
      ASSERT_NEAR(glm::length(glm::vec3(mesh->tangents[r])), 1.0f, 1e-4f);
    }
    // Triangles: the refined triangles, through the render-vertex maps.
    for (size_t k = 0; k < topology->renderIndices.size(); ++k) {
      ASSERT_EQ(topology->renderVertexToVertex[topology->renderIndices[k]], topology->triangleVertices[k]);
      if (!topology->triangleUvs.empty()) {
        ASSERT_EQ(topology->renderVertexToUv[topology->renderIndices[k]], topology->triangleUvs[k]);
      }
    }
  }
}

TEST(SubdivStencils, LevelZeroIsTheTriangulatedCage) {
  DERMIS_REQUIRE_ASSET("opensubdiv-shapes/catmark_cube.obj");
  DERMIS_REQUIRE_ASSET("opensubdiv-shapes/catmark_righthanded.obj");
  for (const char* shape : {"catmark_cube.obj", "catmark_righthanded.obj"}) {
    SCOPED_TRACE(shape);
    ControlMesh cage = loadShape(shape);
    cage.normals
        .clear();  // evaluate() takes no normals (they would not survive skinning): compare computed ones
    SubdivOptions options;
    options.level = 0;
    Result<RefinedTopology> topology = refine(cage, options);
    ASSERT_TRUE(topology.ok()) << topology.error().describe();
    ASSERT_EQ(topology->vertexStencils.size(), cage.positions.size());
    for (size_t i = 0; i < cage.positions.size(); ++i) {
      ASSERT_EQ(topology->vertexStencils.offsets[i + 1] - topology->vertexStencils.offsets[i], 1u);
      EXPECT_EQ(topology->vertexStencils.indices[i], i);
      EXPECT_EQ(topology->vertexStencils.weights[i], 1.0f);
    }
    EXPECT_EQ(topology->uvStencils.size(), cage.uvs.size());
    EXPECT_EQ(topology->duStencils.size(), 0u);

    Result<RenderMesh> mesh = evaluate(*topology, cage.positions, cage.uvs);
    Result<RenderMesh> reference = triangulate(cage);
    ASSERT_TRUE(mesh.ok() && reference.ok());
    EXPECT_EQ(mesh->positions, reference->positions);
    EXPECT_EQ(mesh->uvs, reference->uvs);
    EXPECT_EQ(mesh->normals, reference->normals);
    EXPECT_EQ(mesh->indices, reference->indices);
  }
}

TEST(SubdivStencils, UvSeamsKeepTwoValues) {
  DERMIS_REQUIRE_ASSET("opensubdiv-shapes/catmark_cube.obj");
  // catmark_cube's UV layout is a cross; control edge (0, 1) is a seam with v = 0 on face 0 and v = 1 on
  // face 3.
  const ControlMesh cage = loadShape("catmark_cube.obj");
  for (bool limit : {true, false}) {
    for (uint32_t level = 1; level <= 3; ++level) {
      SCOPED_TRACE(std::string(limit ? "limit" : "points") + " level " + std::to_string(level));
      SubdivOptions options;
      options.level = level;
      options.limitPositions = limit;
      Result<RefinedTopology> topology = refine(cage, options);
      ASSERT_TRUE(topology.ok()) << topology.error().describe();
      Result<RenderMesh> mesh = evaluate(*topology, cage.positions, cage.uvs);
      ASSERT_TRUE(mesh.ok());
      EXPECT_GT(topology->renderVertexCount(), topology->refinedVertexCount());

      std::map<uint32_t, std::vector<glm::vec2>> uvsOfVertex;
      for (size_t r = 0; r < mesh->vertexCount(); ++r)
        uvsOfVertex[topology->renderVertexToVertex[r]].push_back(mesh->uvs[r]);
      size_t seamVertices = 0;
      for (const auto& [vertex, uvs] : uvsOfVertex) {
        if (uvs.size() != 2) continue;
        const bool bottom0 = std::abs(uvs[0].y) < 1e-6f, bottom1 = std::abs(uvs[1].y) < 1e-6f;
        const bool top0 = std::abs(uvs[0].y - 1.0f) < 1e-6f, top1 = std::abs(uvs[1].y - 1.0f) < 1e-6f;
        if ((bottom0 && top1) || (top0 && bottom1)) {
          ++seamVertices;
          EXPECT_NEAR(uvs[0].x, uvs[1].x, 0.25f);  // the same stretch of u on both sides
        }
      }
      // The refined seam edge has 2^L + 1 vertices, each split into one render vertex per side.
      EXPECT_EQ(seamVertices, (1u << level) + 1);
    }
  }
}

TEST(SubdivStencils, UvInterpolationModesDiffer) {
  DERMIS_REQUIRE_ASSET("opensubdiv-shapes/catmark_cube.obj");
  const ControlMesh cage = loadShape("catmark_cube.obj");
  // Linear UVs at level 1 are exactly the bilinear subdivision of each face's UVs.
  std::vector<glm::vec2> bilinear;
  for (size_t f = 0; f < cage.faceCount(); ++f) {
    const uint32_t* uv = cage.faceUvIndices.data() + 4 * f;
    glm::vec2 centre(0.0f);
    for (int i = 0; i < 4; ++i) {
      bilinear.push_back(cage.uvs[uv[i]]);
      bilinear.push_back(0.5f * (cage.uvs[uv[i]] + cage.uvs[uv[(i + 1) % 4]]));
      centre += 0.25f * cage.uvs[uv[i]];
    }
    bilinear.push_back(centre);
  }
  SubdivOptions options;
  options.level = 1;
  options.uvInterpolation = UvInterpolation::Linear;
  Result<RefinedTopology> linear = refine(cage, options);
  options.uvInterpolation = UvInterpolation::CornersPlus1;
  Result<RefinedTopology> smooth = refine(cage, options);
  ASSERT_TRUE(linear.ok() && smooth.ok());
  const std::vector<glm::vec2> linearUvs = applyByHand<glm::vec2>(linear->uvStencils, cage.uvs);
  const std::vector<glm::vec2> smoothUvs = applyByHand<glm::vec2>(smooth->uvStencils, cage.uvs);
  EXPECT_LT(maxNearestDistance(linearUvs, bilinear), 1e-6);
  EXPECT_LT(maxNearestDistance(bilinear, linearUvs), 1e-6);
  EXPECT_GT(maxNearestDistance(smoothUvs, bilinear), 1e-3);
}

TEST(SubdivStencils, CageWithoutUvs) {
  const ControlMesh cage = prism(6);
  SubdivOptions options;
  options.level = 2;
  Result<RefinedTopology> topology = refine(cage, options);
  ASSERT_TRUE(topology.ok()) << topology.error().describe();
  EXPECT_EQ(topology->controlUvCount, 0u);
  EXPECT_EQ(topology->uvStencils.size(), 0u);
  EXPECT_TRUE(topology->renderVertexToUv.empty());
  EXPECT_EQ(topology->renderVertexCount(), topology->refinedVertexCount());
  Result<RenderMesh> mesh = evaluate(*topology, cage.positions, {});
  ASSERT_TRUE(mesh.ok()) << mesh.error().describe();
  for (const glm::vec4& t : mesh->tangents) ASSERT_TRUE(std::isfinite(t.x + t.y + t.z + t.w));
}

}  // namespace
}  // namespace dermis::test
