#include "reference_compare.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "dermis/readback.h"
#include "dermis/skeleton.h"
#include "dermis/subdiv.h"

namespace dermis::compare {
namespace {

// E[r^2] of the Poisson disc's weights over the unit disc, w = exp(-r^2 / (2 * 0.5^2)) (poisson_disc.h):
// ∫0^1 r^2 w r dr / ∫0^1 w r dr = (1/4 - 3/4 e^-2) / ((1 - e^-2) / 2).
const double kPoissonSecondMoment = (0.25 - 0.75 * std::exp(-2.0)) / (0.5 * (1.0 - std::exp(-2.0)));

glm::dvec3 profileSecondMoment(const DiffusionProfile& profile) {
  if (profile.kind == ProfileKind::BurleyNormalized) {
    // ∫ r^2 R dA = ∫ r^2 (e^{-r/d} + e^{-r/3d}) / 4d dr = (2 d^3 + 54 d^3) / 4d = 14 d^2.
    return 14.0 * profile.shapeDistanceMm * profile.shapeDistanceMm;
  }
  glm::dvec3 m(0.0);
  for (const GaussianTerm& g : profile.gaussians) m += g.weight * (2.0 * g.varianceMm2);
  return m;
}

}  // namespace

void applyPoissonDiscForProfile(RenderSettings& settings, const DiffusionProfile& profile, double mmPerTexel,
                                uint32_t taps) {
  const glm::dvec3 radiusMm = glm::sqrt(profileSecondMoment(profile) / kPoissonSecondMoment);
  const double red = radiusMm.x / mmPerTexel;
  settings.blurTaps = taps;
  settings.blurRadiusTexels = float(std::min(red, 4096.0));
  settings.blurChannelScale = glm::vec3(1.0f, float(radiusMm.y / radiusMm.x), float(radiusMm.z / radiusMm.x));
}

std::span<const Kernel> kernels() {
  // The kernels engineer's SumOfGaussians and cheaper kernels join here (RenderSettings::blurKernel).
  static const Kernel table[] = {
      {"poisson-disc", applyPoissonDiscForProfile, {8, 16, 32, 64}},
  };
  return table;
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
  settings.timestamps = true;
  settings.reuseUnchangedLighting = false;     // every frame renders the whole chain
  settings.directLightingWithoutBlur = false;  // a light texture to read back, blurred or not
  std::map<std::string, std::vector<double>> samples;
  std::vector<std::string> order;
  for (uint32_t f = 0; f < frames + 2; ++f) {
    DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::CommandList> list, device.createCommandList());
    DERMIS_TRY(renderer.recordFrame(*list, camera, lights, settings, target));
    DERMIS_TRY(device.submit(*list));
    DERMIS_TRY(device.waitIdle());
    DERMIS_ASSIGN_OR_RETURN(std::vector<PassTiming> timings, renderer.lastTimings());
    if (f < 2) continue;  // warm-up: pipelines, allocations, clocks
    for (const PassTiming& t : timings) {
      if (!samples.count(t.pass)) order.push_back(t.pass);
      samples[t.pass].push_back(t.milliseconds);
    }
  }
  FrameMeasurement m;
  for (const std::string& pass : order) {
    std::vector<double>& values = samples[pass];
    std::sort(values.begin(), values.end());
    m.timings.push_back({pass, values[values.size() / 2]});
    m.totalMs += values[values.size() / 2];
  }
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
