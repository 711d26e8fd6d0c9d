// Dense, area-uniform samples of a triangle mesh's surface in millimetres: the quadrature points of the CPU
// reference of light transport (issue 6). Every triangle is split into k x k congruent sub-triangles (k from
// its longest edge and the spacing), each sample is a sub-triangle's centroid carrying that sub-triangle's
// area, so the samples partition the surface area exactly and a regular mesh gives a regular lattice (on
// which sums of smooth kernels converge spectrally, see surface_convolution.h).
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/mesh.h"
#include "dermis/reference/message_id.h"
#include "dermis/result.h"

namespace dermis::reference {

struct SurfaceSamples {
  std::vector<glm::dvec3> positionsMm;
  std::vector<glm::dvec3> normals;  // unit, the mesh's interpolated shading normals (+Z where degenerate)
  std::vector<double> areasMm2;

  size_t size() const { return positionsMm.size(); }
};

// Upper bound on the number of samples, for memory (each takes about 56 bytes here and 48 in the index).
inline constexpr size_t kMaxSurfaceSamples = size_t(64) << 20;

// `mesh` in model space, placed by `modelToWorld`, world units times `millimetresPerUnit` give millimetres.
// Fails with reference::MessageId::ReferenceSettings for a non-positive or non-finite scale or spacing, or
// when the surface would need more than kMaxSurfaceSamples samples, and with the mesh's validate() error.
Result<SurfaceSamples> sampleSurface(const RenderMesh& mesh, const glm::dmat4& modelToWorld,
                                     double millimetresPerUnit, double spacingMm);

}  // namespace dermis::reference
