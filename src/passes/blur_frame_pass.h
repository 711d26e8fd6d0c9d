// What every blur kernel's entry in the frame's pass list shares (blur_pass.cpp: the Poisson disc;
// gaussian_blur_pass.cpp: the separable kernels): the Blur slot, declining frames of another kernel, the
// reasons it is left out, the blurred target it keeps, and the textures it reads.
#pragma once

#include <optional>
#include <string>

#include "graph/frame_graph.h"
#include "passes/character.h"
#include "passes/texture_light_pass.h"

namespace dermis {

// Why the kernel `mine` does not serve the frame; nullopt when it does. With the blur off any kernel's entry
// serves (each leaves the pass out alike), whatever RenderSettings::blurKernel holds.
inline std::optional<std::string> otherBlurKernel(const FrameFacts& frame, BlurKernel mine) {
  if (frame.kernel == mine || !frame.blurs) return std::nullopt;
  return std::string(blurKernelName(mine)) + ": RenderSettings::blurKernel is " +
         blurKernelName(frame.kernel);
}

// Declares the blurred target the character keeps while it blurs, and leaves the pass out (true) when the
// blur is off or the frame reuses the lighting.
inline bool blurLeftOut(const FrameFacts& frame, const CharacterFacts& facts, PassSetup& setup) {
  if (!frame.blurs) {
    setup.omit(frame.noBlurReason);
    return true;
  }
  // Both usages, so switching the Poisson disc's implementation between frames needs no reallocation.
  setup.resources.push_back(textureResource(facts.character->name + ".blurred",
                                            TextureLightPass::kLightFormat,
                                            rhi::TextureUsage::Storage | rhi::TextureUsage::RenderTarget |
                                                rhi::TextureUsage::Sampled | rhi::TextureUsage::CopySrc,
                                            facts.lightWidth, facts.lightHeight));
  if (!facts.relights) {
    setup.omit(frame.reuseReason);
    return true;
  }
  return false;
}

// What a kernel reads and writes: the dilated light (the light when the frame does not dilate, or when the
// compute light dilated it in place), the stretch map dilated like it (the compute stretch map always is:
// it follows the light's texel map), and the blurred target.
struct BlurTextures {
  rhi::TextureHandle source, stretch, target;
};
inline BlurTextures blurTextures(const PassContext& context) {
  const bool dilated = context.facts.keepsDilated;
  const bool stretchDilated = dilated || context.facts.computeLight;
  return {context.character.texture(dilated ? ".dilated" : ".light"),
          context.character.texture(stretchDilated ? ".stretch" : ".stretch_raw"),
          context.character.texture(".blurred")};
}

}  // namespace dermis
