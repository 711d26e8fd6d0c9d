// The renderer's state, shared by renderer.cpp (characters, queries), frame_plan.cpp (planning a frame) and
// frame.cpp (recording it).
#pragma once

#include <any>
#include <array>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "dermis/frame_plan.h"
#include "dermis/renderer.h"
#include "gpu/shader_cache.h"
#include "graph/frame_graph.h"
#include "graph/resource_fitter.h"
#include "model/profile_cache.h"
#include "passes/character.h"
#include "passes/dilation_pass.h"
#include "passes/refine_pass.h"
#include "passes/skinning_pass.h"
#include "passes/texture_light_pass.h"
#include "renderer/decide_facts.h"

namespace dermis {

inline constexpr uint32_t kMaxTimedPasses = 64;

// Timestamps of one recorded frame: a query pool and the pass each begin/end pair belongs to.
struct TimingFrame {
  rhi::OwnedQueryPool pool;
  std::vector<std::string> passes;  // pass i wrote queries 2i and 2i+1
  bool recorded = false;
};

// A pass the plan runs, with the config its setup declared.
struct PlannedStep {
  PlannedPass slot = PlannedPass::Final;
  FramePass* pass = nullptr;
  std::any config;
};
// A frame plan with what the executor needs besides it, per character in the plan's order.
struct PlannedCharacter {
  CharacterFacts facts;
  std::vector<ResourceDecl> resources;  // what the character keeps
  std::vector<PlannedStep> steps;       // the passes that run, in recording order
};
struct PlannedFrame {
  FramePlan plan;
  FrameFacts facts;
  std::vector<ResourceDecl> sharedResources;
  std::vector<PlannedCharacter> characters;
};

struct Renderer::Impl {
  rhi::Device* device = nullptr;
  RendererDesc desc;
  ShaderCache shaders;
  // Passes with more than one user (FramePassDeps).
  TextureLightPass textureLight;
  SkinningPass skinning;
  RefinePass refine;
  DilationPass dilation;
  FramePassList passes;  // the frame graph's list (renderer/frame_passes.cpp)
  std::map<uint32_t, Character> characters;
  uint32_t nextId = 1;
  // Resources every character shares (the key light's shadow map: each renders its shadow into it and reads
  // it before the next does), fitted to the plan's shared resources.
  ResourceSet shared;
  // Planning is const towards the scene; the cache of what profiles give the blur is not part of it.
  mutable ProfileCache profiles;

  std::array<TimingFrame, 2> timing;  // alternate, so one frame's queries can be read while the next records
  uint32_t timingSlot = 0;

  Impl(rhi::Device& d, const RendererDesc& rd, ShaderCache&& cache)
      : device(&d), desc(rd), shaders(std::move(cache)) {}

  Result<Character*> find(CharacterId id);
  Result<const Character*> find(CharacterId id) const;

  // The plan for a frame (frame_plan.cpp): validates the arguments, decides per character what runs.
  Result<PlannedFrame> planFrame(const Camera& camera, std::span<const Light> lights,
                                 const RenderSettings& settings, const FrameTarget& target) const;
};

Error rendererError(MessageId id, std::string message);

}  // namespace dermis
