// The frame graph, in the shape of Filament's FrameGraph: each pass of a character's frame declares itself
// (setup: whether it runs or why not, its variant and shader variants, the resources it keeps with format,
// usage and size, and its typed config); planFrame collects the declarations of the one list
// (renderer/frame_passes.cpp), one fitter allocates what they keep (graph/resource_fitter.h), and recordFrame
// hands each planned pass its config and the resolved resources (execute).
//
// A slot of the plan (PlannedPass) may have alternative implementations, e.g. the blur kernels: the list
// holds one entry each, and the plan takes the first that does not decline the frame (each declines with
// why).
#pragma once

#include <any>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dermis/frame_plan.h"
#include "gpu/shader_cache.h"
#include "graph/frame_facts.h"
#include "graph/resource_fitter.h"

namespace dermis {

class DilationPass;
class SkinningPass;
class RefinePass;
class TextureLightPass;

// What a pass declares for one character's frame.
struct PassSetup {
  bool runs = false;
  std::string variant;         // when it runs, e.g. "texture_light+shadows+pcf8"
  std::string omittedBecause;  // when it is left out
  // The shader variants it uses when it runs, e.g. "final.frag[DERMIS_SPECULAR 1]".
  std::vector<std::string> shaderVariants;
  // What the character keeps for it while the pass is in the chain, whether it runs this frame or its
  // result is reused; named character name + suffix (Character::texture).
  std::vector<ResourceDecl> resources;
  std::any config;  // the pass's typed config, handed back to its execute

  void run(std::string variantName, std::vector<std::string> shaders) {
    runs = true;
    variant = std::move(variantName);
    shaderVariants = std::move(shaders);
  }
  void omit(std::string why) { omittedBecause = std::move(why); }
};

// What a pass's execute receives besides its config: the frame, the character, and their resources.
struct PassContext {
  rhi::CommandList& list;
  rhi::Device& device;
  ShaderCache& shaders;
  const FrameFacts& frame;
  const CharacterFacts& facts;
  Character& character;
  const ResourceSet& shared;    // the frame's shared resources (the shadow map)
  bool firstCharacter = false;  // the first drawn into the host's target this frame
  // What this character's passes hand each other within the frame: the shadow lookup the shadow pass made.
  CharacterProducts& products;
  // Run once the whole frame recorded without error: a host drops a failed list, and nothing may then
  // claim its results.
  std::vector<std::function<void()>>& onCommit;
};

class FramePass {
 public:
  virtual ~FramePass() = default;
  virtual PlannedPass slot() const = 0;
  // Why another implementation of the slot serves this frame; nullopt: this one does.
  virtual std::optional<std::string> declines(const FrameFacts&) const { return std::nullopt; }
  // The same for one character, for an implementation whose limits depend on it (declines by default).
  virtual std::optional<std::string> declinesFor(const FrameFacts& frame, const CharacterFacts&) const {
    return declines(frame);
  }
  // Resources shared by every character, declared once per frame.
  virtual Status declareShared(const FrameFacts&, std::vector<ResourceDecl>&) const { return okStatus(); }
  // `plan` is the character's public plan, for the fields this pass owns (e.g. CharacterPlan::final).
  virtual Result<PassSetup> setup(const FrameFacts& frame, const CharacterFacts& facts,
                                  CharacterPlan& plan) const = 0;
  virtual Status execute(PassContext& context, const std::any& config) = 0;
};

// A pass with a typed config: declare() fills it, run() receives it.
template <class Config>
class TypedFramePass : public FramePass {
 public:
  Result<PassSetup> setup(const FrameFacts& frame, const CharacterFacts& facts,
                          CharacterPlan& plan) const final {
    PassSetup setup;
    Config config;
    DERMIS_TRY(declare(frame, facts, plan, setup, config));
    setup.config = std::move(config);
    return setup;
  }
  Status execute(PassContext& context, const std::any& config) final {
    return run(context, std::any_cast<const Config&>(config));
  }

 protected:
  virtual Status declare(const FrameFacts& frame, const CharacterFacts& facts, CharacterPlan& plan,
                         PassSetup& setup, Config& config) const = 0;
  virtual Status run(PassContext& context, const Config& config) = 0;
};

// What a list entry is made from: the device, the shader cache, and the passes that more than one user
// records: the renderer outside a frame (Renderer::recordTextureLighting), or the stretch map's resolve with
// the dilation's seeds.
struct FramePassDeps {
  rhi::Device& device;
  ShaderCache& shaders;
  const SkinningPass& skinning;
  const RefinePass& refine;
  TextureLightPass& textureLight;
  const DilationPass& dilation;
};
// The one list of the frame's passes, in recording order (renderer/frame_passes.h).
using FramePassList = std::vector<std::unique_ptr<FramePass>>;

// "name[DEFINE 1,OTHER 2]", or the name alone without defines.
std::string shaderVariant(const char* shader, const std::vector<std::string>& defines);

}  // namespace dermis
