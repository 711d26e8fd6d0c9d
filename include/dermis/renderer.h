// The plugin's entry point. A Renderer lives on a host's rhi::Device and records its passes into command
// lists the host owns (it never submits or presents on its own).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include <glm/glm.hpp>

#include "dermis/frame.h"
#include "dermis/frame_plan.h"
#include "dermis/lights.h"
#include "dermis/material.h"
#include "dermis/mesh.h"
#include "dermis/result.h"
#include "dermis/rhi/command_list.h"
#include "dermis/rhi/device.h"
#include "dermis/subdiv.h"

namespace dermis {

struct RendererDesc {
  rhi::LogCallback log;  // warnings and errors of the plugin; default: stderr
};

struct CharacterDesc {
  std::string name = "character";
  ControlMesh cage;           // with joints and weights when the character is skinned
  SubdivOptions subdivision;  // level 0 draws the cage as it is
  uint32_t jointCount = 0;    // joints of the skin (ControlMesh::joints index them); 0 for a static mesh
  // Applied after skinning. glTF skinned meshes come out of skinning in world space: pass identity for them.
  glm::mat4 modelToWorld{1.0f};
  // Millimetres of skin per world unit (model units times modelToWorld's scale): turns the mesh's stretch
  // into the blur's millimetres per texel. glTF is metres, hence 1000; finite and > 0.
  float millimetresPerUnit = 1000.0f;
  uint32_t lightTextureWidth = 1024;  // texels of the texture-space light texture (the largest, see below)
  uint32_t lightTextureHeight = 1024;
  // Light-texture size from screen coverage: with a minimum extent > 0, each frame's plan picks the largest
  // power-of-two division of lightTextureWidth x lightTextureHeight whose longer side is still >=
  // lightTexelsPerPixel times the character's projected diameter in target pixels, never below this minimum
  // (so a distant head does not get 2048^2). It shrinks only once the wanted size is 20% below the next
  // smaller one, so a character at a steady distance does not flap between sizes. 0 keeps the size fixed.
  uint32_t minLightTextureExtent = 0;
  float lightTexelsPerPixel = 2.0f;
  Material material;  // every texture optional: see material.h for the defaults
};

struct CharacterId {
  uint32_t value = 0;
  friend bool operator==(CharacterId, CharacterId) = default;
};

class Renderer {
 public:
  static Result<std::unique_ptr<Renderer>> create(rhi::Device& device, const RendererDesc& desc = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Refines and uploads the mesh and allocates the character's light texture. Nothing is kept on failure.
  Result<CharacterId> addCharacter(const CharacterDesc& desc);
  Status removeCharacter(CharacterId id);
  Status setTransform(CharacterId id, const glm::mat4& modelToWorld);
  // The pose for the next recorded frame of a skinned character: jointCount matrices, each global(joint) *
  // inverseBind (see dermis::jointMatrices). Copied; checked for count and finiteness.
  Status setJointMatrices(CharacterId id, std::span<const glm::mat4> jointMatrices);

  // Records the character's posing (skinning and refinement, when skinned) and texture-space lighting (up to
  // kMaxLights lights) into its light texture, left in ShaderRead. Texels outside the UV charts are cleared
  // to alpha 0. A skinned character needs setJointMatrices() first.
  Status recordTextureLighting(rhi::CommandList& list, CharacterId id, std::span<const Light> lights);

  // The character's light texture: RGBA16F, irradiance in rgb, coverage in alpha. RendererResource error
  // after a frame that lit the character directly (no blur), which frees it; recordTextureLighting brings it
  // back.
  Result<rhi::TextureHandle> lightTexture(CharacterId id) const;

  // The plan recordFrame would execute for these arguments now: per character the passes it records (and
  // why each left-out one is omitted), their shader variants, the resources with sizes. Nothing is recorded
  // or allocated. Errors are those recordFrame returns for invalid arguments.
  Result<FramePlan> plan(const Camera& camera, std::span<const Light> lights, const RenderSettings& settings,
                         const FrameTarget& target) const;

  // Records a whole frame into `list`: for every character its posing, shadow map, texture-space lighting,
  // dilation and blur, then the final pass into `target`, as plan() describes it: only what `settings` and
  // the scene need is recorded, and a character whose light texture inputs (pose, transform, lights,
  // settings, and the camera when forward scatter is on) did not change since the last recorded frame
  // records only its final pass. That reuse assumes every recorded list is submitted, in order.
  Status recordFrame(rhi::CommandList& list, const Camera& camera, std::span<const Light> lights,
                     const RenderSettings& settings, const FrameTarget& target);

  // An intermediate texture of the last recorded frame, for debug views (ShaderRead state between frames),
  // with its format and size. Error if that view was not produced (e.g. ShadowMap with shadows off).
  struct DebugTexture {
    rhi::TextureHandle texture;
    rhi::Format format = rhi::Format::Undefined;
    uint32_t width = 0, height = 0;
  };
  Result<DebugTexture> debugTexture(CharacterId id, DebugView view) const;

  // GPU time of each pass of the most recent frame recorded with settings.timestamps whose results are
  // available (call after that frame's submission completed). Empty before any.
  Result<std::vector<PassTiming>> lastTimings();

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace dermis
