// A character as the renderer keeps it: its posed geometry, material, the textures its passes write, and what
// the last frame produced (for debug views).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "gpu/gpu_material.h"
#include "graph/resource_fitter.h"
#include "model/light_texture_inputs.h"
#include "passes/character_geometry.h"
#include "passes/texel_surface_map.h"

namespace dermis {

struct Character {
  std::string name;
  CharacterGeometry geometry;
  GpuMaterial material;
  // The cage and its influences, kept for CPU bounds of the current pose: a subdivision surface lies inside
  // the convex hull of its control points, so the (skinned) cage bounds the refined surface.
  std::vector<glm::vec3> cagePositions;
  std::vector<glm::uvec4> cageJoints;
  std::vector<glm::vec4> cageWeights;
  std::vector<glm::mat4> jointMatrices;  // empty until the host poses a skinned character
  glm::mat4 modelToWorld{1.0f};

  // Light-texture sizing (CharacterDesc): the largest size, and the coverage-driven minimum (0: fixed).
  uint32_t maxLightWidth = 0, maxLightHeight = 0;
  uint32_t minLightExtent = 0;
  float lightTexelsPerPixel = 2.0f;

  // The blur's stretch map (passes/stretch_pass.h): rasterised, and dilated with the light's band.
  float millimetresPerUnit = 1000.0f;
  double finestMmPerTexelModel = 0.0;  // StretchPass::finestMmPerTexel of the rest mesh, before modelToWorld
  bool stretchStale = true;            // set by addCharacter, a changed transform and every new pose
  uint32_t stretchBand = 0;            // the dilation band the stretch map was made with (0: not dilated)

  // The resources the texture-space passes write, named name + suffix (texture(suffix), buffer(suffix))
  // (".light", ".dilated", ".blurred",
  // ...), all lightWidth x lightHeight; each exists only while the frame plan's passes declare it (the fitter
  // frees what they stop declaring and reallocates on a size change).
  uint32_t lightWidth = 0, lightHeight = 0;
  ResourceSet resources;
  rhi::TextureHandle texture(std::string_view suffix) const {
    return resources.texture(name + std::string(suffix));
  }
  rhi::BufferHandle buffer(std::string_view suffix) const {
    return resources.buffer(name + std::string(suffix));
  }

  // The compute light's texel -> surface map (passes/texel_surface_map.h) of the refined mesh's UV layout,
  // built on the CPU when a frame first needs it at a light-texture size and gutter band, and again only when
  // the plan's size or band changes; `written` is the planned buffers it was last written into (new buffers
  // from the fitter get it again). `zeroedLight` is the light texture whose unlisted tiles were cleared.
  struct TexelMap {
    uint32_t band = 0;
    TexelSurfaceMap map;
    TexelSurfaceMapBuffers written;
  };
  std::optional<TexelMap> texelMap;
  rhi::TextureHandle zeroedLight;

  // Change detection: bumped by setJointMatrices and setTransform (the material cannot change after
  // addCharacter). skinnedPoseVersion is the pose the vertex buffer holds.
  uint64_t poseVersion = 1;
  uint64_t transformVersion = 1;
  uint64_t skinnedPoseVersion = 0;
  // What the texture the final pass reads (light, dilated or blurred) was computed from; empty when it holds
  // nothing reusable.
  std::optional<LightTextureInputs> lit;

  // What the last recorded frame produced (the shadow map is shared: it holds the last shadowed character's).
  bool frameHadShadow = false;
  bool frameHadDilation = false;
  bool frameHadBlur = false;
};

}  // namespace dermis
