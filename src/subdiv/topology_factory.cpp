// ControlMesh -> Far::TopologyRefiner through Far::TopologyDescriptor.
#include <opensubdiv/far/topologyDescriptor.h>

#include "subdiv/subdiv_internal.h"

namespace dermis::subdiv {
namespace {

Sdc::Options::FVarLinearInterpolation toFar(UvInterpolation mode) {
  switch (mode) {
    case UvInterpolation::Smooth:
      return Sdc::Options::FVAR_LINEAR_NONE;
    case UvInterpolation::CornersOnly:
      return Sdc::Options::FVAR_LINEAR_CORNERS_ONLY;
    case UvInterpolation::CornersPlus1:
      return Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1;
    case UvInterpolation::CornersPlus2:
      return Sdc::Options::FVAR_LINEAR_CORNERS_PLUS2;
    case UvInterpolation::Boundaries:
      return Sdc::Options::FVAR_LINEAR_BOUNDARIES;
    case UvInterpolation::Linear:
      return Sdc::Options::FVAR_LINEAR_ALL;
  }
  return Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1;
}

// Far takes signed indices; validate() has bounded every index below 2^31.
std::vector<int> toInt(const std::vector<uint32_t>& values) {
  return {values.begin(), values.end()};
}

}  // namespace

Result<RefinerPtr> createRefiner(const ControlMesh& cage, SubdivScheme scheme,
                                 UvInterpolation uvInterpolation) {
  const std::vector<int> counts = toInt(cage.faceVertexCounts);
  const std::vector<int> indices = toInt(cage.faceVertexIndices);
  const std::vector<int> uvIndices = toInt(cage.faceUvIndices);
  std::vector<int> creasePairs;
  std::vector<float> creaseSharpness;
  creasePairs.reserve(cage.creases.size() * 2);
  creaseSharpness.reserve(cage.creases.size());
  for (const EdgeCrease& crease : cage.creases) {
    creasePairs.push_back(int(crease.v0));
    creasePairs.push_back(int(crease.v1));
    creaseSharpness.push_back(crease.sharpness);
  }

  Far::TopologyDescriptor descriptor;
  descriptor.numVertices = int(cage.positions.size());
  descriptor.numFaces = int(cage.faceVertexCounts.size());
  descriptor.numVertsPerFace = counts.data();
  descriptor.vertIndicesPerFace = indices.data();
  descriptor.numCreases = int(cage.creases.size());
  descriptor.creaseVertexIndexPairs = creasePairs.data();
  descriptor.creaseWeights = creaseSharpness.data();
  Far::TopologyDescriptor::FVarChannel uvChannel;
  if (!cage.faceUvIndices.empty()) {
    uvChannel.numValues = int(cage.uvs.size());
    uvChannel.valueIndices = uvIndices.data();
    descriptor.numFVarChannels = 1;
    descriptor.fvarChannels = &uvChannel;
  }

  Sdc::Options sdcOptions;
  // Open edges stay sharp and boundary corners stay put (USD's "edgeAndCorner" default); Sdc's own default,
  // VTX_BOUNDARY_NONE, gives boundary faces no limit surface at all.
  sdcOptions.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  sdcOptions.SetFVarLinearInterpolation(toFar(uvInterpolation));
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  const Factory::Options options(scheme == SubdivScheme::Loop ? Sdc::SCHEME_LOOP : Sdc::SCHEME_CATMARK,
                                 sdcOptions);
  RefinerPtr refiner(Factory::Create(descriptor, options));
  // checkTopology() has ruled out everything the factory is known to reject, so this is a backstop.
  if (!refiner)
    return makeError(
        ErrorCode::InvalidData, MessageId::SubdivTopology,
        "OpenSubdiv rejected the cage topology (its warning went to OpenSubdiv's warning callback)");
  return refiner;
}

}  // namespace dermis::subdiv
