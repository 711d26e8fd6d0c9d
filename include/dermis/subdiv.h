// Subdivision surfaces for the core plugin. OpenSubdiv refines the cage's topology once, when a mesh is
// loaded, into sparse linear stencils; every frame the refined mesh is then just those stencils applied to
// the current control positions (by the GPU stencil pass, or by evaluate() on the CPU).
//
// Skinning: every stencil is a fixed linear combination of control vertices, so applying the stencils to the
// skinned cage gives exactly the subdivision surface of the skinned cage. That is the standard definition of
// a deforming subdivision surface (OpenSubdiv, USD, RenderMan): skin the cage, then refine. It is not the
// same as skinning refined vertices with refined joint weights; linear blend skinning is not linear in
// weights and positions together, so that would be a different (and seam-prone) surface.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/mesh.h"
#include "dermis/result.h"

namespace dermis {

enum class SubdivScheme : uint8_t {
  Auto,          // Loop when every face is a triangle, else Catmull-Clark
  CatmullClark,  // any polygons; quads stay quads, other faces become quads after one level
  Loop,          // triangles only: refine() rejects a cage with any other face
};

// How face-varying UVs are interpolated (OpenSubdiv's FVarLinearInterpolation), i.e. how far the UV layout is
// smoothed along with the surface. UV seams stay seams in every mode: the values on the two sides of a seam
// are refined separately.
enum class UvInterpolation : uint8_t {
  Smooth,        // FVAR_LINEAR_NONE: UVs smooth everywhere, UV island boundaries shrink
  CornersOnly,   // FVAR_LINEAR_CORNERS_ONLY: island corners pinned, boundaries smooth
  CornersPlus1,  // FVAR_LINEAR_CORNERS_PLUS1: corners plus the junctions where 3+ islands meet stay pinned
  CornersPlus2,  // FVAR_LINEAR_CORNERS_PLUS2: as CornersPlus1, and concave corners pinned too
  Boundaries,    // FVAR_LINEAR_BOUNDARIES: island boundaries piecewise linear, interiors smooth
  Linear,        // FVAR_LINEAR_ALL: UVs bilinear everywhere, exactly the cage's layout
};

// Above this level refine() fails (MessageId::SubdivLevel), for memory: each level multiplies the vertex
// count by about 4 and the stencils take about 0.4 KB per refined vertex (positions, du, dv; ~16 weights a
// row). Level 6 of the 434-quad catmark_righthanded panel is already 1.8M vertices and 0.7 GB; level 7 of a
// 10k-face head would be 164M vertices and some 65 GB. OpenSubdiv itself would try up to level 15.
inline constexpr uint32_t kMaxSubdivLevel = 6;

struct SubdivOptions {
  SubdivScheme scheme = SubdivScheme::Auto;
  uint32_t level = 2;  // uniform refinement steps, 0..kMaxSubdivLevel; 0 renders the cage itself
  // true: vertexStencils give the limit-surface positions of the level-L vertices, consistent with the limit
  // normals and what a baked normal map expects. false: the level-L points of uniform refinement (what Hbr's
  // regression baselines and Maya's smooth-mesh preview show); they shrink towards the limit as L grows.
  bool limitPositions = true;
  // false: limit positions and derivatives come from OpenSubdiv's limit masks applied to the level-L points
  // (PrimvarRefiner::Limit). true: from the patch table of an adaptively refined copy of the cage
  // (Far::PatchTable and PatchMap, Gregory end caps), evaluated at each level-L vertex's ptex location. Both
  // give the same vertices and, on smooth surfaces and at extraordinary vertices, the same positions (to
  // float rounding). They differ on semi-sharp creases whose sharpness outlasts the level: limit masks treat
  // the remaining sharpness as infinite (on catmark_cube_creases1 at level 2, positions off by 0.027 and
  // normals by up to about 30 degrees), while the adaptive copy isolates such creases until their sharpness
  // runs out and is exact. Use it for cages with semi-sharp creases. Its derivatives are d/ds and d/dt of the
  // ptex face each vertex was evaluated in.
  bool adaptive = false;
  // CornersPlus1 is the USD and RenderMan default, so UV layouts previewed in those tools line up with the
  // textures painted on them: smooth interior UVs, with the corners and junctions of UV islands pinned.
  UvInterpolation uvInterpolation = UvInterpolation::CornersPlus1;
};

// Sparse linear stencils in CSR form, ready to upload to the GPU:
//   refined[i] = sum over k in [offsets[i], offsets[i+1]) of weights[k] * control[indices[k]].
// offsets always has size() + 1 entries (a table with no rows is {0}).
struct StencilTable {
  std::vector<uint32_t> offsets{0};
  std::vector<uint32_t> indices;
  std::vector<float> weights;

  size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }
};

// The topology-only result of refine(), independent of where the control vertices are.
struct RefinedTopology {
  // Control vertex -> refined vertex positions: limit positions of the level-L vertices, or the level-L
  // points themselves (see SubdivOptions::limitPositions). At level 0, the identity.
  StencilTable vertexStencils;
  // Control vertex -> limit tangents at the same refined vertices, rows parallel to vertexStencils. Only
  // cross(du, dv) is meaningful: the surface normal, pointing outward for counter-clockwise faces. With
  // adaptive = false their length and in-plane direction follow OpenSubdiv's limit masks (aligned with each
  // vertex's first edge); with adaptive = true they are ptex-face parametric derivatives. Where a sharp
  // feature gives the surface two tangent planes (a vertex on an interior sharp crease, a sharp corner) any
  // limit normal would be one side's; there the rows are OpenSubdiv's smooth tangent masks over the same
  // refined points, whose normal averages the sides. cross(du, dv) can still vanish on degenerate geometry
  // (and for a vertex no face uses): evaluate() then takes the area-weighted normal of the refined triangles
  // around the vertex. At level 0 both tables have no rows and normals are the cage's face normals, as
  // triangulate() computes them.
  StencilTable duStencils;
  StencilTable dvStencils;
  // Control UV values (ControlMesh::uvs) -> refined face-varying UV values, pushed to the limit like the
  // positions. Empty when the cage has no UVs.
  StencilTable uvStencils;

  // Refined triangles, corner by corner: quads of the refined mesh are split into (0,1,2) and (0,2,3),
  // polygons of the level-0 cage are fanned from their first corner, exactly as triangulate() does.
  std::vector<uint32_t> triangleVertices;  // rows of vertexStencils
  std::vector<uint32_t> triangleUvs;       // rows of uvStencils, parallel to triangleVertices (empty: no UVs)

  // The render mesh: one render vertex per distinct (refined vertex, refined UV) pair, numbered in order of
  // first use by the triangles, so a UV seam splits a vertex and nothing else does.
  std::vector<uint32_t> renderVertexToVertex;
  std::vector<uint32_t> renderVertexToUv;  // empty when the cage has no UVs
  std::vector<uint32_t> renderIndices;     // triangles over render vertices, parallel to triangleVertices

  uint32_t level = 0;
  SubdivScheme scheme = SubdivScheme::CatmullClark;  // as resolved, never Auto
  bool limitPositions = true;
  bool adaptive = false;
  size_t controlVertexCount = 0;
  size_t controlUvCount = 0;  // ControlMesh::uvs.size() when the cage has faceUvIndices, else 0

  size_t refinedVertexCount() const { return vertexStencils.size(); }
  size_t refinedUvCount() const { return uvStencils.size(); }
  size_t renderVertexCount() const { return renderVertexToVertex.size(); }
  size_t triangleCount() const { return renderIndices.size() / 3; }
};

// Refines the cage's topology. Fails with the cage's validate() error, MessageId::SubdivLevel for a level
// above kMaxSubdivLevel (or ErrorCode::OutOfMemory when the stencils do not fit), or
// MessageId::SubdivTopology for topology OpenSubdiv cannot subdivide: an edge shared by more than two faces,
// two faces wound against each other across an edge, a face using a vertex twice, a crease on a pair of
// vertices that is not an edge, or a non-triangle under Loop. Every check is done here before OpenSubdiv sees
// the cage: its factory reports problems by printing warnings and OpenSubdiv's error callback is
// process-wide, so Dermis leaves it to the host. Non-manifold vertices (two fans of faces meeting at one
// vertex) are accepted; OpenSubdiv makes them sharp. Level 0 builds no OpenSubdiv object at all: identity
// stencils over the triangulated cage. Boundaries use VTX_BOUNDARY_EDGE_AND_CORNER (open edges and corners
// stay sharp, the USD default); crease sharpness is OpenSubdiv's, >= 10 is infinitely sharp.
Result<RefinedTopology> refine(const ControlMesh& cage, const SubdivOptions& options = {});

// CPU evaluation, the reference for the GPU stencil pass: applies the stencils to controlPositions (the
// cage's positions, e.g. after skinning; controlVertexCount of them) and controlUvs (controlUvCount of them),
// and returns the render mesh with limit normals (per refined vertex, so UV seams do not show in the shading)
// and tangents from computeTangents(). Fails with MessageId::MeshAttributeCount for a wrong count and
// MessageId::MeshNonFinite for a NaN or infinite input.
Result<RenderMesh> evaluate(const RefinedTopology& topology, std::span<const glm::vec3> controlPositions,
                            std::span<const glm::vec2> controlUvs);

}  // namespace dermis
