// The renderer's state, shared by renderer.cpp (characters, queries) and frame.cpp (recording a frame).
#pragma once

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/character.h"
#include "core/character_blur.h"
#include "core/shader_cache.h"
#include "core/shadow_fit.h"
#include "dermis/frame_plan.h"
#include "dermis/renderer.h"
#include "passes/dilation_pass.h"
#include "passes/final_pass.h"
#include "passes/refine_pass.h"
#include "passes/shadow_pass.h"
#include "passes/skinning_pass.h"
#include "passes/texture_light_pass.h"

namespace dermis {

inline constexpr uint32_t kMaxTimedPasses = 64;

// Timestamps of one recorded frame: a query pool and the pass each begin/end pair belongs to.
struct TimingFrame {
  rhi::OwnedQueryPool pool;
  std::vector<std::string> passes;  // pass i wrote queries 2i and 2i+1
  bool recorded = false;
};

// A frame plan with what the executor needs besides it, per character in the plan's order.
struct PlannedCharacter {
  uint32_t id = 0;
  std::optional<BoundingSphere> bounds;  // world space, current pose; set when the shadow pass runs
  LightTextureInputs inputs;             // what the light texture holds once this frame is recorded
  BlurFrame blur;                        // the blur's kernel, band and stretch map; set when it blurs
};
struct PlannedFrame {
  FramePlan plan;
  std::vector<PlannedCharacter> characters;
};

struct Renderer::Impl {
  rhi::Device* device = nullptr;
  RendererDesc desc;
  ShaderCache shaders;
  TextureLightPass textureLight;
  SkinningPass skinning;
  RefinePass refine;
  ShadowPass shadow;
  DilationPass dilation;
  BlurStep blur;  // every blur kernel and the stretch map (core/character_blur.h)
  // Passes whose pipelines depend on settings, created the first time a frame asks for that configuration.
  std::map<uint32_t, FinalPass> finalPasses;  // key: finalKey()
  std::map<uint32_t, Character> characters;
  uint32_t nextId = 1;
  // The key light's shadow map, shared by every character: each renders its shadow into it and reads it
  // before the next does. Exists while the plan has a shadow-casting light.
  rhi::OwnedTexture shadowMap;
  uint32_t shadowMapSize = 0;

  std::array<TimingFrame, 2> timing;  // alternate, so one frame's queries can be read while the next records
  uint32_t timingSlot = 0;

  Impl(rhi::Device& d, const RendererDesc& rd, ShaderCache&& cache)
      : device(&d), desc(rd), shaders(std::move(cache)) {}

  Result<Character*> find(CharacterId id);
  Result<const Character*> find(CharacterId id) const;
  Result<const FinalPass*> finalPass(const FinalPass::Config& config);

  // The plan for a frame (frame_plan.cpp): validates the arguments, decides per character what runs.
  Result<PlannedFrame> planFrame(const Camera& camera, std::span<const Light> lights,
                                 const RenderSettings& settings, const FrameTarget& target) const;
};

Error rendererError(MessageId id, std::string message);

}  // namespace dermis
