#include "reference_compare.h"

#include "frame_timing.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "dermis/readback.h"
#include "dermis/skeleton.h"
#include "dermis/subdiv.h"

namespace dermis::compare {
std::span<const Kernel> kernels() {
  // The separable kernels take odd 3..31 taps per 1D pass; 3, 7 (d'Eon & Luebke's) and 15 span the range.
  static const Kernel table[] = {
      {BlurKernel::PoissonDisc, {8, 16, 32, 64}},
      {BlurKernel::SeparableSumOfGaussians, {3, 7, 15}},
      {BlurKernel::SeparableGaussian, {3, 7, 15}},
  };
  return table;
}

void applyKernel(RenderSettings& settings, const DiffusionProfile& profile, BlurKernel kernel,
                 uint32_t taps) {
  settings.profile = profile;
  settings.blurKernel = kernel;
  if (kernel == BlurKernel::PoissonDisc)
    settings.blurTaps = taps;
  else
    settings.gaussianTaps = taps;
}

Result<RenderMesh> posedRenderMesh(const CharacterDesc& character, std::span<const glm::mat4> jointMatrices) {
  DERMIS_ASSIGN_OR_RETURN(RefinedTopology topology, refine(character.cage, character.subdivision));
  std::vector<glm::vec3> positions = character.cage.positions;
  if (character.jointCount > 0) {
    DERMIS_ASSIGN_OR_RETURN(SkinnedVertices skinned,
                            skinVertices(character.cage.positions, {}, character.cage.joints,
                                         character.cage.weights, jointMatrices));
    positions = std::move(skinned.positions);
  }
  return evaluate(topology, positions, character.cage.uvs);
}

double millimetresPerTexel(const reference::ReferenceLight& reference) {
  std::vector<float> areas;
  for (size_t i = 0; i < reference.texelCount(); ++i)
    if (reference.coverage[i] == reference::TexelCoverage::Covered) areas.push_back(reference.areaMm2[i]);
  if (areas.empty()) return 1.0;
  std::nth_element(areas.begin(), areas.begin() + areas.size() / 2, areas.end());
  return std::sqrt(double(areas[areas.size() / 2]));
}

Result<FrameMeasurement> measureFrame(rhi::Device& device, Renderer& renderer, CharacterId id,
                                      const Camera& camera, std::span<const Light> lights,
                                      RenderSettings settings, const FrameTarget& target,
                                      const reference::ReferenceLight& reference, uint32_t frames) {
  settings.reuseUnchangedLighting = false;     // every frame renders the whole chain
  settings.directLightingWithoutBlur = false;  // a light texture to read back, blurred or not
  timing::TimingRun run;
  run.warmUpFrames = 2;
  run.timedFrames = frames;
  DERMIS_ASSIGN_OR_RETURN(timing::FrameTimes times,
                          timing::timeFrames(device, renderer, camera, lights, settings, target, run));
  FrameMeasurement m;
  m.timings = times.passes;
  m.totalMs = times.gpuMs;
  auto read = [&](DebugView view) -> Result<TexturePixels> {
    DERMIS_ASSIGN_OR_RETURN(Renderer::DebugTexture t, renderer.debugTexture(id, view));
    return readTexture(device, t.texture, t.width, t.height, t.format);
  };
  DERMIS_ASSIGN_OR_RETURN(TexturePixels light, read(DebugView::LightTexture));
  DERMIS_ASSIGN_OR_RETURN(TexturePixels blurred,
                          read(settings.blur ? DebugView::BlurredLight : DebugView::LightTexture));
  DERMIS_ASSIGN_OR_RETURN(m.error, reference::compareLightTexture(reference, blurred.values, light.values));
  return m;
}

}  // namespace dermis::compare
