// Lights as the host describes them. Up to three light a character; the first shadow-casting one is the key
// light.
#pragma once

#include <span>

#include <glm/glm.hpp>

#include "dermis/result.h"

namespace dermis {

inline constexpr int kMaxLights = 3;

enum class LightType : uint8_t { Directional, Point };

struct Light {
  LightType type = LightType::Directional;
  glm::vec3 position{0.0f};               // world space, point lights
  glm::vec3 direction{0.0f, 0.0f, 1.0f};  // towards the light, directional lights (need not be unit length)
  glm::vec3 color{1.0f};
  // Directional: irradiance on a surface facing the light. Point: radiant intensity (irradiance at distance
  // 1).
  float intensity = 1.0f;
  bool castsShadows = false;
};

// RendererLights error for more than kMaxLights lights, a non-finite or negative colour or intensity, a
// non-finite point-light position, or a directional light whose direction is zero or not finite (it has no
// direction to normalise). Renderer::recordFrame and recordTextureLighting check their lights with it.
Status validateLights(std::span<const Light> lights);

}  // namespace dermis
