#include "model/shadow_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

namespace dermis {
namespace {

// Relative padding of the fitted volumes, so the sphere's extreme points do not land on a clip plane.
constexpr double kPad = 1e-3;

Error shadowError(std::string message) {
  return makeError(ErrorCode::InvalidArgument, MessageId::RendererShadow, std::move(message));
}

bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string text(const glm::dvec3& v) {
  // Appended piecewise: GCC 12's -Wrestrict misfires on "(" + std::string temporaries.
  std::string out("(");
  out.append(std::to_string(v.x)).append(", ").append(std::to_string(v.y)).append(", ");
  return out.append(std::to_string(v.z)).append(")");
}

// An up vector for lookAt that is far from parallel to `forward` (unit).
glm::dvec3 upFor(const glm::dvec3& forward) {
  return std::abs(forward.y) < 0.9 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(1.0, 0.0, 0.0);
}

}  // namespace

Result<BoundingSphere> boundingSphere(std::span<const glm::vec3> positions, const glm::mat4& modelToWorld) {
  if (positions.empty()) return shadowError("bounding sphere of a mesh with no vertices");
  const glm::dmat4 model(modelToWorld);
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const glm::vec3& p : positions) {
    const glm::dvec3 world(model * glm::dvec4(glm::dvec3(p), 1.0));
    lo = glm::min(lo, world);
    hi = glm::max(hi, world);
  }
  const glm::dvec3 center = 0.5 * (lo + hi);
  double radiusSquared = 0.0;
  for (const glm::vec3& p : positions) {
    const glm::dvec3 d = glm::dvec3(model * glm::dvec4(glm::dvec3(p), 1.0)) - center;
    radiusSquared = std::max(radiusSquared, glm::dot(d, d));
  }
  const double radius = std::sqrt(radiusSquared) * (1.0 + 1e-5);
  if (!finite(center) || !std::isfinite(radius))
    return shadowError("bounding sphere is not finite (centre " + text(center) + ", radius " +
                       std::to_string(radius) + "): a vertex position or the model transform is not finite");
  return BoundingSphere{glm::vec3(center), float(radius)};
}

Result<ShadowProjection> fitShadowProjection(const Light& key, glm::vec3 sphereCenter, float sphereRadius) {
  const glm::dvec3 center(sphereCenter);
  const double radius = sphereRadius;
  if (!(radius > 0.0) || !std::isfinite(radius) || !finite(center))
    return shadowError("shadow fit: bounding sphere centre " + text(center) + ", radius " +
                       std::to_string(radius) + " (need a finite centre and a finite positive radius)");

  ShadowProjection out;
  if (key.type == LightType::Directional) {
    const glm::dvec3 direction(key.direction);
    const double length = glm::length(direction);
    if (!(length > 0.0) || !std::isfinite(length))
      return shadowError("shadow fit: directional key light direction " + text(direction) +
                         " is zero or not finite");
    const glm::dvec3 toLight = direction / length;
    // The eye sits two radii out, so the sphere spans view depths radius .. 3 radius, well clear of zero.
    const glm::dvec3 eye = center + toLight * (2.0 * radius);
    const double half = radius * (1.0 + kPad);
    out.view = glm::mat4(glm::lookAtRH(eye, center, upFor(-toLight)));
    out.projection = glm::mat4(
        glm::orthoRH_ZO(-half, half, -half, half, radius * (1.0 - kPad), 3.0 * radius * (1.0 + kPad)));
    return out;
  }

  const glm::dvec3 position(key.position);
  if (!finite(position))
    return shadowError("shadow fit: point key light position " + text(position) + " is not finite");
  const double distance = glm::length(center - position);
  if (!(distance > radius))
    return shadowError("shadow fit: point key light at " + text(position) +
                       " is inside the bounding sphere (centre " + text(center) + ", radius " +
                       std::to_string(radius) + "); no single shadow-map frustum sees the whole character");
  // Tangent to the sphere: sin(half-angle) = radius / distance. (distance - radius)(distance + radius) is
  // positive whenever distance > radius, where distance^2 - radius^2 could round to zero.
  const double tanHalf = radius / std::sqrt((distance - radius) * (distance + radius)) * (1.0 + kPad);
  const glm::dvec3 forward = (center - position) / distance;
  out.view = glm::mat4(glm::lookAtRH(position, center, upFor(forward)));
  // Depth padding in units of the radius (not the distance, which a far light would turn into wasted depth
  // range), and at most half the gap to the light so near stays positive.
  const double gap = distance - radius;
  const double near = gap - std::min(kPad * radius, 0.5 * gap), far = distance + radius + kPad * radius;
  out.projection = glm::mat4(glm::perspectiveRH_ZO(2.0 * std::atan(tanHalf), 1.0, near, far));
  return out;
}

}  // namespace dermis
