// A character's geometry on the GPU and the work that keeps it posed: the render vertex buffer the raster
// passes draw, and for skinned characters the skinning (and, when refined, stencil) passes that rewrite it
// every frame.
//
//   static, any level:   refined once on the CPU at load; nothing runs per frame
//   skinned, level 0:    skinning pass on the render vertices
//   skinned, level >= 1: skinning pass on the control cage, then the stencil pass to the render vertices
#pragma once

#include <span>
#include <string>
#include <vector>

#include "dermis/subdiv.h"
#include "gpu/gpu_mesh.h"
#include "passes/refine_pass.h"
#include "passes/skinning_pass.h"

namespace dermis {

class CharacterGeometry {
 public:
  // `jointCount` is the size of the skin's joint list (0 for a static mesh); every joint index must be below
  // it.
  static Result<CharacterGeometry> create(rhi::Device& device, const ControlMesh& cage,
                                          const SubdivOptions& subdiv, uint32_t jointCount,
                                          const std::string& name);

  bool isSkinned() const { return jointCount_ > 0; }
  bool isRefinedPerFrame() const { return isSkinned() && topology_.level > 0; }
  uint32_t jointCount() const { return jointCount_; }
  const GpuMesh& mesh() const { return mesh_; }
  const RefinedTopology& topology() const { return topology_; }
  // The refined mesh in its rest pose (CPU copy), e.g. for bounds.
  const RenderMesh& restMesh() const { return restMesh_; }

  // Records the joint-matrix upload and the skinning (and stencil) passes; leaves the vertex buffer ready to
  // draw. `jointMatrices` must have jointCount() finite entries.
  Status record(rhi::CommandList& list, const SkinningPass& skinning, const RefinePass& refine,
                std::span<const glm::mat4> jointMatrices) const;
  // The two halves of record(), for the frame's skinning and refine passes: the upload and skinning (into
  // the cage when refined per frame), then the stencil refinement of the skinned cage (none at level 0).
  Status recordSkinning(rhi::CommandList& list, const SkinningPass& skinning,
                        std::span<const glm::mat4> jointMatrices) const;
  void recordRefinement(rhi::CommandList& list, const RefinePass& refine) const;

 private:
  // The skinned cage and the stencil tables that refine it per frame (level > 0).
  Status uploadRefinement(rhi::Device& device, const ControlMesh& cage, const std::string& name);

  GpuMesh mesh_;
  RenderMesh restMesh_;
  RefinedTopology topology_;
  uint32_t jointCount_ = 0;
  uint32_t controlCount_ = 0;
  uint32_t skinnedCount_ = 0;  // vertices the skinning pass processes (cage or render vertices)
  rhi::OwnedBuffer restVertices_;
  rhi::OwnedBuffer influences_;
  rhi::OwnedBuffer jointMatrices_;
  rhi::OwnedBuffer skinnedCage_;
  rhi::OwnedBuffer rowOffsets_;
  rhi::OwnedBuffer stencilIndices_;
  rhi::OwnedBuffer stencilWeights_;
  rhi::OwnedBuffer renderVertexInfo_;
  uint32_t duTableRow_ = 0, dvTableRow_ = 0;
};

}  // namespace dermis
