#include "dermis/reference/surface_samples.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace dermis::reference {
namespace {

Error settingsError(std::string message) {
  return makeError(ErrorCode::InvalidArgument, MessageId::ReferenceSettings, std::move(message));
}

glm::dvec3 unitOrZ(const glm::dvec3& v) {
  const double length = glm::length(v);
  return (length > 1e-12 && std::isfinite(length)) ? v / length : glm::dvec3(0, 0, 1);
}

}  // namespace

Result<SurfaceSamples> sampleSurface(const RenderMesh& mesh, const glm::dmat4& modelToWorld,
                                     double millimetresPerUnit, double spacingMm) {
  if (!(millimetresPerUnit > 0.0 && std::isfinite(millimetresPerUnit)))
    return settingsError("millimetres per unit must be finite and > 0");
  if (!(spacingMm > 0.0 && std::isfinite(spacingMm)))
    return settingsError("sample spacing must be finite and > 0 mm");
  DERMIS_TRY(validate(mesh));
  const glm::dmat4 toMm = glm::dmat4(glm::dmat3(millimetresPerUnit)) * modelToWorld;
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(modelToWorld)));
  std::vector<glm::dvec3> positions(mesh.positions.size());
  for (size_t i = 0; i < positions.size(); ++i)
    positions[i] = glm::dvec3(toMm * glm::dvec4(glm::dvec3(mesh.positions[i]), 1.0));

  // First pass: subdivisions per triangle, so the arrays are allocated once.
  const size_t triangles = mesh.triangleCount();
  std::vector<uint32_t> splits(triangles);
  size_t total = 0;
  for (size_t t = 0; t < triangles; ++t) {
    const glm::dvec3& a = positions[mesh.indices[3 * t]];
    const glm::dvec3& b = positions[mesh.indices[3 * t + 1]];
    const glm::dvec3& c = positions[mesh.indices[3 * t + 2]];
    const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
    const double k = std::max(1.0, std::ceil(longest / spacingMm));
    if (k * k > double(kMaxSurfaceSamples) || total + size_t(k * k) > kMaxSurfaceSamples)
      return settingsError("a sample spacing of " + std::to_string(spacingMm) + " mm needs more than " +
                           std::to_string(kMaxSurfaceSamples) + " surface samples; use a coarser spacing");
    splits[t] = uint32_t(k);
    total += size_t(k * k);
  }

  SurfaceSamples samples;
  samples.positionsMm.reserve(total);
  samples.normals.reserve(total);
  samples.areasMm2.reserve(total);
  for (size_t t = 0; t < triangles; ++t) {
    const uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1], i2 = mesh.indices[3 * t + 2];
    const glm::dvec3 a = positions[i0], e1 = positions[i1] - a, e2 = positions[i2] - a;
    const glm::dvec3 na = glm::dvec3(mesh.normals[i0]), n1 = glm::dvec3(mesh.normals[i1]) - na,
                     n2 = glm::dvec3(mesh.normals[i2]) - na;
    const double area = 0.5 * glm::length(glm::cross(e1, e2));
    if (!(area > 0.0)) continue;  // a degenerate triangle holds no surface
    const uint32_t k = splits[t];
    const double subArea = area / (double(k) * k);
    auto emit = [&](double u, double v) {
      samples.positionsMm.push_back(a + u * e1 + v * e2);
      samples.normals.push_back(unitOrZ(normalMatrix * (na + u * n1 + v * n2)));
      samples.areasMm2.push_back(subArea);
    };
    // Upward sub-triangles (i, j), (i+1, j), (i, j+1) and downward ones (i+1, j), (i, j+1), (i+1, j+1) in
    // units of 1/k along the two edges: their centroids.
    for (uint32_t j = 0; j < k; ++j)
      for (uint32_t i = 0; i + j < k; ++i) {
        emit((i + 1.0 / 3.0) / k, (j + 1.0 / 3.0) / k);
        if (i + j + 1 < k) emit((i + 2.0 / 3.0) / k, (j + 2.0 / 3.0) / k);
      }
  }
  return samples;
}

}  // namespace dermis::reference
