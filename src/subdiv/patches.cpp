// The adaptive path: limit positions and parametric derivatives from a Far::PatchTable, evaluated at the ptex
// location of every level-L vertex, so the adaptive result has the same vertices as the uniform one.
//
// A patch's basis weights apply to its patch points: control vertices, vertices of the adaptive refinement
// and the patch table's local (end-cap) points. Replacing each patch point by its own stencil over the
// control vertices turns the weights into a stencil, as Far::LimitStencilTableFactory does internally.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTable.h>
#include <opensubdiv/far/patchTableFactory.h>

#include "subdiv/subdiv_internal.h"

namespace dermis::subdiv {
namespace {

// Gregory basis end caps have the most patch points of any patch type (20).
constexpr int kMaxPatchPoints = 20;
// Far's isolation level is capped at 10, where semi-sharpness has run out for every sharpness short of
// infinitely sharp.
constexpr int kMaxIsolation = 10;

// Stencils over the control vertices for every patch point index a patch can name.
class PatchPoints {
 public:
  PatchPoints(const Far::TopologyRefiner& adaptive, const Far::PatchTable& patches)
      : controlCount_(uint32_t(adaptive.GetLevel(0).GetNumVertices())),
        refinerCount_(uint32_t(adaptive.GetNumVerticesTotal())) {
    if (adaptive.GetMaxLevel() > 0) {
      Far::StencilTableFactoryReal<double>::Options options;
      options.generateIntermediateLevels = true;  // patches use vertices of every level
      options.factorizeIntermediateLevels = true;
      options.generateOffsets = true;
      std::unique_ptr<const Far::StencilTableReal<double>> table(
          Far::StencilTableFactoryReal<double>::Create(adaptive, options));
      refined_ = rowsOf(*table);
    }
    if (const Far::StencilTableReal<double>* local = patches.GetLocalPointStencilTable<double>())
      local_ = rowsOf(*local);
    localFactorized_.resize(local_.size());
  }

  // Adds weight * (stencil of patch point `point`) to `row`.
  void addTo(StencilRow& row, Far::Index point, double weight) {
    const uint32_t p = uint32_t(point);
    if (p < controlCount_) {
      row.add(p, weight);
    } else if (p < refinerCount_) {
      row.AddWithWeight(refined_[p - controlCount_], weight);
    } else {
      row.AddWithWeight(localRow(p - refinerCount_), weight);
    }
  }

 private:
  // Local points are stencils over all refiner vertices; factorize them over control vertices once, on use.
  const StencilRow& localRow(uint32_t i) {
    std::optional<StencilRow>& factorized = localFactorized_[i];
    if (!factorized) {
      factorized.emplace();
      for (const StencilRow::Entry& entry : local_[i].entries) {
        if (entry.index < controlCount_)
          factorized->add(entry.index, entry.weight);
        else
          factorized->AddWithWeight(refined_[entry.index - controlCount_], entry.weight);
      }
    }
    return *factorized;
  }

  uint32_t controlCount_;
  uint32_t refinerCount_;
  StencilRows refined_;  // vertices of levels 1.., in refiner order
  StencilRows local_;
  std::vector<std::optional<StencilRow>> localFactorized_;
};

// Semi-sharp creases need isolating until their sharpness has decayed (one unit per level) for the patches to
// be exact there; extraordinary vertices need no more than the level itself (see patchLimitRows).
int isolationLevel(const ControlMesh& cage, uint32_t level) {
  float semiSharp = 0.0f;
  for (const EdgeCrease& crease : cage.creases)
    if (crease.sharpness < 10.0f) semiSharp = std::max(semiSharp, crease.sharpness);
  return std::clamp(std::max(int(level), int(std::ceil(semiSharp))), 1, kMaxIsolation);
}

}  // namespace

Result<LimitRows> patchLimitRows(const ControlMesh& cage, SubdivScheme scheme,
                                 const Far::TopologyRefiner& uniform, const StencilRows& levelPoints) {
  const uint32_t level = uint32_t(uniform.GetMaxLevel());
  const std::vector<SurfaceLocation> locations = vertexLocations(uniform);

  // Positions only: the adaptive copy has no face-varying channel, so UVs do not force extra isolation.
  ControlMesh shape;
  shape.positions = cage.positions;
  shape.faceVertexCounts = cage.faceVertexCounts;
  shape.faceVertexIndices = cage.faceVertexIndices;
  shape.creases = cage.creases;
  DERMIS_ASSIGN_OR_RETURN(RefinerPtr adaptive, createRefiner(shape, scheme, UvInterpolation::Linear));

  Far::PatchTableFactory::Options patchOptions(unsigned(isolationLevel(cage, level)));
  // Gregory end caps interpolate the exact limit position and tangent plane at their corners, and every
  // level-L vertex next to an extraordinary vertex is such a corner once isolation reaches level L.
  patchOptions.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
  patchOptions.useInfSharpPatch = true;  // infinitely sharp creases as regular patches, no isolation needed
  patchOptions.generateVaryingTables = false;
  patchOptions.SetPatchPrecision<double>();
  Far::TopologyRefiner::AdaptiveOptions adaptiveOptions = patchOptions.GetRefineAdaptiveOptions();
  // Deeper isolation is for semi-sharp creases only; smooth extraordinary vertices stop at level L.
  adaptiveOptions.SetSecondaryLevel(int(level));
  adaptive->RefineAdaptive(adaptiveOptions);
  std::unique_ptr<Far::PatchTable> patches(Far::PatchTableFactory::Create(*adaptive, patchOptions));
  const Far::PatchMap patchMap(*patches);
  PatchPoints points(*adaptive, *patches);

  LimitRows limit{StencilRows(locations.size()), StencilRows(locations.size()),
                  StencilRows(locations.size())};
  std::array<double, kMaxPatchPoints> wP{}, wDs{}, wDt{};
  for (size_t v = 0; v < locations.size(); ++v) {
    const SurfaceLocation& at = locations[v];
    if (at.ptexFace < 0) {
      // A vertex no face uses is on no patch; like PrimvarRefiner::Limit, keep its refined point.
      limit.positions[v] = levelPoints[v];
      continue;
    }
    const Far::PatchTable::PatchHandle* handle = patchMap.FindPatch(at.ptexFace, at.st.x, at.st.y);
    if (!handle)
      return makeError(ErrorCode::Backend, MessageId::SubdivTopology,
                       "adaptive refinement: no patch covers refined vertex " + std::to_string(v));
    const Far::ConstIndexArray patchPoints = patches->GetPatchVertices(*handle);
    if (patchPoints.size() > kMaxPatchPoints)
      return makeError(ErrorCode::Backend, MessageId::SubdivTopology,
                       "adaptive refinement: a patch has " + std::to_string(patchPoints.size()) + " points");
    patches->EvaluateBasis(*handle, at.st.x, at.st.y, wP.data(), wDs.data(), wDt.data());
    for (int k = 0; k < patchPoints.size(); ++k) {
      points.addTo(limit.positions[v], patchPoints[k], wP[size_t(k)]);
      points.addTo(limit.du[v], patchPoints[k], wDs[size_t(k)]);
      points.addTo(limit.dv[v], patchPoints[k], wDt[size_t(k)]);
    }
  }
  return limit;
}

}  // namespace dermis::subdiv
