// Ptex locations of the refined vertices, for evaluating patches at exactly the points uniform refinement
// made.
//
// Uniform refinement splits every face parametrically in halves, so the parameters of a child vertex follow
// from its parent face's corners: a vertex's child keeps its parameters, an edge's child sits at the
// midpoint, a face's child at the centroid. Tracking each face's corner parameters level by level, through
// OpenSubdiv's parent-child relations and without assuming any ordering of child components, locates every
// vertex.
#include <array>

#include <opensubdiv/far/ptexIndices.h>

#include "subdiv/subdiv_internal.h"

namespace dermis::subdiv {
namespace {

// A face of some level and the ptex parameters of its corners, in the face's own corner order.
struct FaceFrame {
  int ptexFace = -1;  // -1: not yet parameterised (an irregular base face, before its first split)
  std::array<glm::dvec2, 4> corners{};
};

// Ptex's canonical parameters of a regular face's corners: the unit square for quads, the unit right triangle
// for Loop's triangles.
FaceFrame unitFrame(int ptexFace, bool triangle) {
  FaceFrame frame;
  frame.ptexFace = ptexFace;
  frame.corners = triangle ? std::array<glm::dvec2, 4>{glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(0, 1)}
                           : std::array<glm::dvec2, 4>{glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(1, 1),
                                                       glm::dvec2(0, 1)};
  return frame;
}

// The parameters of the child vertices of one parameterised face.
struct ChildParameters {
  std::array<Far::Index, 9> vertices{};
  std::array<glm::dvec2, 9> st{};
  int count = 0;

  void add(Far::Index vertex, glm::dvec2 value) {
    vertices[size_t(count)] = vertex;
    st[size_t(count++)] = value;
  }
  glm::dvec2 of(Far::Index vertex) const {
    for (int i = 0; i < count; ++i)
      if (vertices[size_t(i)] == vertex) return st[size_t(i)];
    return glm::dvec2(0.0);
  }
};

ChildParameters childParameters(const Far::TopologyLevel& level, Far::Index face, const FaceFrame& frame,
                                bool triangles) {
  const Far::ConstIndexArray vertices = level.GetFaceVertices(face);
  const Far::ConstIndexArray edges = level.GetFaceEdges(face);
  auto cornerOf = [&](Far::Index vertex) {
    for (int i = 0; i < vertices.size(); ++i)
      if (vertices[i] == vertex) return frame.corners[size_t(i)];
    return glm::dvec2(0.0);
  };
  ChildParameters children;
  glm::dvec2 centroid(0.0);
  for (int i = 0; i < vertices.size(); ++i) {
    children.add(level.GetVertexChildVertex(vertices[i]), frame.corners[size_t(i)]);
    centroid += frame.corners[size_t(i)];
  }
  for (int i = 0; i < edges.size(); ++i) {
    const Far::ConstIndexArray ends = level.GetEdgeVertices(edges[i]);
    children.add(level.GetEdgeChildVertex(edges[i]), 0.5 * (cornerOf(ends[0]) + cornerOf(ends[1])));
  }
  if (!triangles) children.add(level.GetFaceChildVertex(face), centroid / double(vertices.size()));
  return children;
}

}  // namespace

std::vector<SurfaceLocation> vertexLocations(const Far::TopologyRefiner& uniform) {
  const bool triangles = uniform.GetSchemeType() == Sdc::SCHEME_LOOP;
  const int regularSize = triangles ? 3 : 4;
  const Far::PtexIndices ptex(uniform);

  const Far::TopologyLevel& base = uniform.GetLevel(0);
  std::vector<FaceFrame> frames(size_t(base.GetNumFaces()));
  for (Far::Index f = 0; f < base.GetNumFaces(); ++f)
    if (base.GetFaceVertices(f).size() == regularSize)
      frames[size_t(f)] = unitFrame(ptex.GetFaceId(f), triangles);

  for (int l = 0; l < uniform.GetMaxLevel(); ++l) {
    const Far::TopologyLevel& parent = uniform.GetLevel(l);
    const Far::TopologyLevel& child = uniform.GetLevel(l + 1);
    std::vector<FaceFrame> childFrames(size_t(child.GetNumFaces()));
    for (Far::Index f = 0; f < parent.GetNumFaces(); ++f) {
      const Far::ConstIndexArray childFaces = parent.GetFaceChildFaces(f);
      const FaceFrame& frame = frames[size_t(f)];
      if (frame.ptexFace < 0) {
        // An N-sided Catmull-Clark face is N ptex faces, one per corner, numbered from its ptex id and each
        // the unit square of the quad its first split makes there (corner order as Vtr builds it: the
        // parent corner, the next edge's midpoint, the centroid, the previous edge's midpoint).
        for (int i = 0; i < childFaces.size(); ++i)
          childFrames[size_t(childFaces[i])] = unitFrame(ptex.GetFaceId(f) + i, false);
        continue;
      }
      const ChildParameters children = childParameters(parent, f, frame, triangles);
      for (const Far::Index c : childFaces) {
        FaceFrame& childFrame = childFrames[size_t(c)];
        childFrame.ptexFace = frame.ptexFace;
        const Far::ConstIndexArray corners = child.GetFaceVertices(c);
        for (int i = 0; i < corners.size(); ++i) childFrame.corners[size_t(i)] = children.of(corners[i]);
      }
    }
    frames = std::move(childFrames);
  }

  const Far::TopologyLevel& last = uniform.GetLevel(uniform.GetMaxLevel());
  std::vector<SurfaceLocation> locations(size_t(last.GetNumVertices()));
  for (Far::Index f = 0; f < last.GetNumFaces(); ++f) {
    const Far::ConstIndexArray corners = last.GetFaceVertices(f);
    for (int i = 0; i < corners.size(); ++i) {
      SurfaceLocation& location = locations[size_t(corners[i])];
      // A vertex shared by several faces is the same surface point in each; the first one found will do.
      if (location.ptexFace < 0)
        location = {frames[size_t(f)].ptexFace, frames[size_t(f)].corners[size_t(i)]};
    }
  }
  return locations;
}

}  // namespace dermis::subdiv
