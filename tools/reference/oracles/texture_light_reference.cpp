#include "texture_light_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dermis::test {
namespace {

// Barycentric margin below which a texel centre counts as lying on an edge, where the rasterizer's
// tie-breaking rules (not the reference) decide coverage.
constexpr double kEdgeMargin = 1e-4;

glm::dvec3 safeNormalize(const glm::dvec3& v) {
  const double length = glm::length(v);
  return length > 1e-10 ? v / length : glm::dvec3(0, 0, 1);
}

}  // namespace

glm::dvec3 referenceIrradiance(std::span<const Light> lights, const glm::dvec3& position,
                               const glm::dvec3& normal) {
  glm::dvec3 total(0.0);
  for (const Light& light : lights) {
    glm::dvec3 toLight;
    glm::dvec3 incident = glm::dvec3(light.color) * double(light.intensity);
    if (light.type == LightType::Point) {
      const glm::dvec3 d = glm::dvec3(light.position) - position;
      const double distanceSquared = std::max(glm::dot(d, d), 1e-8);
      toLight = d / std::sqrt(distanceSquared);
      incident /= distanceSquared;
    } else {
      toLight = glm::normalize(glm::dvec3(light.direction));
    }
    total += incident * std::max(glm::dot(normal, toLight), 0.0);
  }
  return total;
}

std::vector<ReferenceTexel> referenceTextureLight(const RenderMesh& mesh, const glm::mat4& modelToWorld,
                                                  std::span<const Light> lights, uint32_t width,
                                                  uint32_t height) {
  const std::vector<ReferenceSurface> surfaces = referenceSurfaces(mesh, modelToWorld, width, height);
  std::vector<ReferenceTexel> texels(surfaces.size());
  for (size_t i = 0; i < texels.size(); ++i) {
    texels[i].coverage = surfaces[i].coverage;
    if (surfaces[i].coverage == TexelCoverage::Covered)
      texels[i].irradiance = referenceIrradiance(lights, surfaces[i].position, surfaces[i].normal);
  }
  return texels;
}

std::vector<ReferenceSurface> referenceSurfaces(const RenderMesh& mesh, const glm::mat4& modelToWorld,
                                                uint32_t width, uint32_t height) {
  // Each texel takes the triangle whose barycentric margin at its centre is largest (the one covering it).
  const glm::dmat4 model(modelToWorld);
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(model)));
  std::vector<ReferenceSurface> surfaces(size_t(width) * height);
  std::vector<double> bestMargin(surfaces.size(), -std::numeric_limits<double>::infinity());
  std::vector<glm::dvec3> bestPosition(surfaces.size()), bestNormal(surfaces.size());
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    const glm::dvec2 a = glm::dvec2(mesh.uvs[i0]) * glm::dvec2(width, height);
    const glm::dvec2 b = glm::dvec2(mesh.uvs[i1]) * glm::dvec2(width, height);
    const glm::dvec2 c = glm::dvec2(mesh.uvs[i2]) * glm::dvec2(width, height);
    const double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (std::abs(area) < 1e-12) continue;
    // Only texels within one texel of the triangle's bounds can have a useful margin.
    const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x}))) - 1);
    const int x1 = std::min(int(width) - 1, int(std::ceil(std::max({a.x, b.x, c.x}))) + 1);
    const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y}))) - 1);
    const int y1 = std::min(int(height) - 1, int(std::ceil(std::max({a.y, b.y, c.y}))) + 1);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const glm::dvec2 p(x + 0.5, y + 0.5);
        const double l1 = ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y)) / area;
        const double l2 = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / area;
        const double l0 = 1.0 - l1 - l2;
        const double margin = std::min({l0, l1, l2});
        const size_t index = size_t(y) * width + x;
        if (margin <= bestMargin[index]) continue;
        bestMargin[index] = margin;
        bestPosition[index] = l0 * glm::dvec3(mesh.positions[i0]) + l1 * glm::dvec3(mesh.positions[i1]) +
                              l2 * glm::dvec3(mesh.positions[i2]);
        bestNormal[index] = l0 * glm::dvec3(mesh.normals[i0]) + l1 * glm::dvec3(mesh.normals[i1]) +
                            l2 * glm::dvec3(mesh.normals[i2]);
      }
    }
  }
  for (size_t i = 0; i < surfaces.size(); ++i) {
    ReferenceSurface& surface = surfaces[i];
    surface.uv = glm::dvec2((double(i % width) + 0.5) / width, (double(i / width) + 0.5) / height);
    if (bestMargin[i] > kEdgeMargin) {
      surface.coverage = TexelCoverage::Covered;
      surface.position = glm::dvec3(model * glm::dvec4(bestPosition[i], 1.0));
      const glm::dvec3 n = normalMatrix * bestNormal[i];
      surface.normal = std::isfinite(glm::dot(n, n)) ? safeNormalize(n) : glm::dvec3(0, 0, 1);
    } else if (bestMargin[i] > -kEdgeMargin) {
      surface.coverage = TexelCoverage::Ambiguous;
    }
  }
  return surfaces;
}

double referenceFresnelSchlick(double cosTheta, double f0) {
  const double m = 1.0 - std::clamp(cosTheta, 0.0, 1.0);
  return f0 + (1.0 - f0) * std::pow(m, 5.0);
}

glm::dvec3 referenceIrradiance(std::span<const Light> lights, const glm::dvec3& position,
                               const glm::dvec3& normal, const ReferenceFeatures& features) {
  int key = -1;
  for (size_t i = 0; i < lights.size() && key < 0; ++i)
    if (lights[i].castsShadows) key = int(i);
  const glm::dvec3 view = features.cameraPosition - position;
  const double viewLength = glm::length(view);
  const glm::dvec3 toView = viewLength > 1e-10 ? view / viewLength : normal;
  glm::dvec3 total(0.0);
  for (size_t i = 0; i < lights.size(); ++i) {
    const Light& light = lights[i];
    glm::dvec3 toLight;
    glm::dvec3 incident = glm::dvec3(light.color) * double(light.intensity);
    if (light.type == LightType::Point) {
      const glm::dvec3 d = glm::dvec3(light.position) - position;
      const double distanceSquared = std::max(glm::dot(d, d), 1e-8);
      toLight = d / std::sqrt(distanceSquared);
      incident /= distanceSquared;
    } else {
      toLight = glm::normalize(glm::dvec3(light.direction));
    }
    const double nDotL = glm::dot(normal, toLight);
    double diffuse = std::max(nDotL, 0.0);
    if (int(i) == key && nDotL > 0.0 && features.keyLightFactor)
      diffuse *= features.keyLightFactor(position, normal);
    total += incident * diffuse;
    if (features.scatterStrength > 0.0)
      total += incident * (features.scatterStrength *
                           referenceFresnelSchlick(glm::dot(normal, toView), features.scatterF0) *
                           std::max(glm::dot(-toView, toLight), 0.0));
  }
  return total;
}

double referenceBlurSize(double scaledMapValue) {
  return scaledMapValue >= 1.0 / 256.0 ? std::min(scaledMapValue, 65504.0) : 1.0 / 256.0;
}

}  // namespace dermis::test
