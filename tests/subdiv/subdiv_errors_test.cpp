// Rejected input: every case returns an error value with the right message id, and nothing aborts.
#include "subdiv_test_util.h"

namespace dermis::test {
namespace {

// Two unit quads side by side, sharing edge (1, 4), wound consistently.
ControlMesh twoQuads() {
  ControlMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  mesh.faceVertexCounts = {4, 4};
  mesh.faceVertexIndices = {0, 1, 4, 3, 1, 2, 5, 4};
  return mesh;
}

void expectError(const Result<RefinedTopology>& result, MessageId id, const std::string& mentions) {
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().id, uint32_t(id)) << result.error().describe();
  EXPECT_NE(result.error().message.find(mentions), std::string::npos) << result.error().describe();
}

TEST(SubdivErrors, NonManifoldEdge) {
  ControlMesh mesh = twoQuads();
  // A fin: a third quad on edge (1, 4), standing up out of the plane.
  mesh.positions.push_back({1, 0, 1});
  mesh.positions.push_back({1, 1, 1});
  mesh.faceVertexCounts.push_back(4);
  mesh.faceVertexIndices.insert(mesh.faceVertexIndices.end(), {4, 1, 6, 7});
  for (uint32_t level : {0u, 2u}) {
    SubdivOptions options;
    options.level = level;
    expectError(refine(mesh, options), MessageId::SubdivTopology, "non-manifold edge (4, 1)");
  }
}

TEST(SubdivErrors, InconsistentWinding) {
  ControlMesh mesh = twoQuads();
  mesh.faceVertexIndices = {0, 1, 4, 3, 4, 5, 2, 1};  // second quad reversed
  expectError(refine(mesh), MessageId::SubdivTopology, "inconsistent orientation");
}

TEST(SubdivErrors, DegenerateFace) {
  ControlMesh mesh = twoQuads();
  mesh.faceVertexIndices = {0, 1, 1, 3, 1, 2, 5, 4};
  expectError(refine(mesh), MessageId::SubdivTopology, "more than once");
}

TEST(SubdivErrors, CreaseOnANonEdge) {
  ControlMesh mesh = twoQuads();
  mesh.creases.push_back({0, 5, 2.0f});
  expectError(refine(mesh), MessageId::SubdivTopology, "not an edge");
}

TEST(SubdivErrors, LevelAboveMaximum) {
  SubdivOptions options;
  options.level = kMaxSubdivLevel + 1;
  const Result<RefinedTopology> result = refine(twoQuads(), options);
  expectError(result, MessageId::SubdivLevel, "memory");
  EXPECT_EQ(result.error().code, ErrorCode::InvalidArgument);
}

TEST(SubdivErrors, LoopNeedsTriangles) {
  SubdivOptions options;
  options.scheme = SubdivScheme::Loop;
  expectError(refine(twoQuads(), options), MessageId::SubdivTopology, "Loop subdivision needs triangles");
}

TEST(SubdivErrors, NonFinitePosition) {
  ControlMesh mesh = twoQuads();
  mesh.positions[2].y = std::numeric_limits<float>::quiet_NaN();
  expectError(refine(mesh), MessageId::MeshNonFinite, "position 2");

  // evaluate() checks the per-frame positions too.
  Result<RefinedTopology> topology = refine(twoQuads());
  ASSERT_TRUE(topology.ok()) << topology.error().describe();
  Result<RenderMesh> result = evaluate(*topology, mesh.positions, {});
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().id, uint32_t(MessageId::MeshNonFinite));
}

TEST(SubdivErrors, EvaluateWithWrongCounts) {
  DERMIS_REQUIRE_ASSET("opensubdiv-shapes/catmark_cube.obj");
  const ControlMesh cage = loadShape("catmark_cube.obj");
  Result<RefinedTopology> topology = refine(cage);
  ASSERT_TRUE(topology.ok()) << topology.error().describe();
  const std::vector<glm::vec3> tooFew(cage.positions.begin(), cage.positions.end() - 1);
  Result<RenderMesh> a = evaluate(*topology, tooFew, cage.uvs);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().id, uint32_t(MessageId::MeshAttributeCount));
  Result<RenderMesh> b = evaluate(*topology, cage.positions, {});
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().id, uint32_t(MessageId::MeshAttributeCount));
}

TEST(SubdivErrors, EmptyCage) {
  expectError(refine(ControlMesh{}), MessageId::MeshEmpty, "no vertices");
}

// Accepted oddities: OpenSubdiv handles them, and the output stays finite.
TEST(SubdivErrors, NonManifoldVertexAndUnusedVertexAreAccepted) {
  ControlMesh mesh;
  // Two triangle fans touching only at vertex 0 (a bowtie), plus an unused vertex 7.
  mesh.positions = {{0, 0, 0},  {1, 0, 0},   {1, 1, 0},  {0, 1, 0},
                    {-1, 0, 0}, {-1, -1, 0}, {0, -1, 0}, {5, 5, 5}};
  mesh.faceVertexCounts = {4, 4};
  mesh.faceVertexIndices = {0, 1, 2, 3, 0, 4, 5, 6};
  for (bool adaptive : {false, true}) {
    SubdivOptions options;
    options.level = 2;
    options.adaptive = adaptive;
    Result<RefinedTopology> topology = refine(mesh, options);
    ASSERT_TRUE(topology.ok()) << topology.error().describe();
    Result<RenderMesh> rendered = evaluate(*topology, mesh.positions, {});
    ASSERT_TRUE(rendered.ok()) << rendered.error().describe();
    EXPECT_TRUE(validate(*rendered).ok());
    for (const glm::vec4& t : rendered->tangents) ASSERT_TRUE(std::isfinite(t.x + t.y + t.z + t.w));
  }
}

}  // namespace
}  // namespace dermis::test
