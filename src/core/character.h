// A character as the renderer keeps it: its posed geometry, material, the textures its passes write, and what
// the last frame produced (for debug views).
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/character_geometry.h"
#include "core/gpu_material.h"
#include "passes/dilation_pass.h"
#include "passes/gaussian_blur_pass.h"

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
  // The blur's stretch map (core/character_blur.h): rasterised, and dilated with the light's band.
  float millimetresPerUnit = 1000.0f;
  double finestMmPerTexelModel = 0.0;  // StretchPass::finestMmPerTexel of the rest mesh, before modelToWorld
  rhi::OwnedTexture stretchRaw, stretch;
  bool stretchStale = true;                   // set by addCharacter, a changed transform and every new pose
  uint32_t stretchBand = 0;                   // the dilation band `stretch` was made with (0: not dilated)
  GaussianBlurPass::Scratch gaussianScratch;  // created on the first frame with a separable kernel
  rhi::OwnedTexture shadowMap;  // sized by RenderSettings::shadowMapSize, reallocated when that changes
  uint32_t shadowMapSize = 0;

  // What the last recorded frame produced.
  bool frameHadShadow = false;
  bool frameHadDilation = false;
  bool frameHadBlur = false;
};

}  // namespace dermis
