// A character as the renderer keeps it: its posed geometry, material, the textures its passes write, and what
// the last frame produced (for debug views).
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/character_geometry.h"
#include "core/gpu_material.h"
#include "passes/dilation_pass.h"

namespace dermis {

struct Character {
  std::string name;
  CharacterGeometry geometry;
  GpuMaterial material;
  // The cage and its influences, kept for CPU bounds of the current pose: a subdivision surface lies inside the
  // convex hull of its control points, so the (skinned) cage bounds the refined surface.
  std::vector<glm::vec3> cagePositions;
  std::vector<glm::uvec4> cageJoints;
  std::vector<glm::vec4> cageWeights;
  std::vector<glm::mat4> jointMatrices;  // empty until the host poses a skinned character
  glm::mat4 modelToWorld{1.0f};

  uint32_t lightWidth = 0, lightHeight = 0;
  rhi::OwnedTexture light;    // always
  rhi::OwnedTexture dilated;  // created on the first frame that dilates
  rhi::OwnedTexture blurred;  // created on the first frame that blurs
  DilationPass::SeedBuffers seeds;
  rhi::OwnedTexture shadowMap;  // sized by RenderSettings::shadowMapSize, reallocated when that changes
  uint32_t shadowMapSize = 0;

  // What the last recorded frame produced.
  bool frameHadShadow = false;
  bool frameHadDilation = false;
  bool frameHadBlur = false;
};

}  // namespace dermis
