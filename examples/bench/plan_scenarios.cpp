// dermis-bench --plan: what the frame plan saves. The embedded default head (refined twice, bound to one
// joint so it can be animated) static vs animated, shadows on and off, and one vs eight heads at mixed
// distances with the light-texture size chosen from screen coverage. Per scenario: GPU time per frame (sum of
// the passes' timestamps), CPU wall time per frame (record + submit + wait: on llvmpipe the meaningful
// figure), the passes recorded per frame, and the memory of the plan's resources; ratios against the animated
// single head with shadows.
#include "plan_scenarios.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "dermis/default_scene.h"
#include "dermis/renderer.h"
#include "dermis/rhi/owned.h"
#include "frame_timing.h"

namespace dermis::bench {
namespace {

struct Scenario {
  const char* name;
  uint32_t characters = 1;
  bool animated = false;
  bool shadows = true;
  bool coverageSizing = false;  // light-texture size from screen coverage (min 64, max 1024)
};

struct Measured {
  double gpuMs = 0.0, wallMs = 0.0;
  // Process CPU time (every thread): on llvmpipe the work the frame costs, robust to other load on the
  // machine.
  double cpuMs = 0.0;
  uint32_t passes = 0;     // passes the last frame's plan runs, over all characters
  uint64_t planBytes = 0;  // memory of the last frame's planned resources
  std::string lightSizes;  // each character's light-texture side, e.g. "1024,512,256"
};

glm::mat4 pose(uint32_t frame, uint32_t character) {
  const float angle = 0.05f * std::sin(0.3f * float(frame) + float(character));
  return glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0.0f, 1.0f, 0.0f));
}

Result<Measured> measure(rhi::Device& device, const Scenario& scenario, const FrameTarget& target,
                         uint32_t frames) {
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<Renderer> renderer, Renderer::create(device));
  const Material material = makeDefaultHeadMaterial();
  const ControlMesh cage = makeDefaultHeadCage();
  std::vector<CharacterId> ids;
  for (uint32_t i = 0; i < scenario.characters; ++i) {
    CharacterDesc desc;
    desc.name = "head" + std::to_string(i);
    desc.cage = cage;
    desc.cage.joints.assign(cage.positions.size(), glm::uvec4(0));
    desc.cage.weights.assign(cage.positions.size(), glm::vec4(1, 0, 0, 0));
    desc.jointCount = 1;
    desc.subdivision.level = 2;
    desc.material = material;
    desc.lightTextureWidth = desc.lightTextureHeight = 1024;
    if (scenario.coverageSizing) desc.minLightTextureExtent = 64;
    // The first at 0.6 units, the others spread left and right, further and further away (up to ~8 units).
    const float distance = 0.6f * std::pow(1.45f, float(i));
    const float side = (i % 2 ? -1.0f : 1.0f) * 0.18f * distance * (i > 0);
    desc.modelToWorld = glm::translate(glm::mat4(1.0f), glm::vec3(side, 0.0f, 0.6f - distance));
    DERMIS_ASSIGN_OR_RETURN(CharacterId id, renderer->addCharacter(desc));
    const glm::mat4 rest = pose(0, i);
    DERMIS_TRY(renderer->setJointMatrices(id, std::span(&rest, 1)));
    ids.push_back(id);
  }
  Camera camera;
  camera.position = {0.0f, 0.02f, 0.6f};
  camera.view = glm::lookAt(camera.position, glm::vec3(0.0f, 0.0f, -1.0f), glm::vec3(0, 1, 0));
  camera.projection = glm::perspectiveRH_ZO(glm::radians(30.0f), 1.0f, 0.05f, 50.0f);
  std::vector<Light> lights = makeDefaultLights();
  if (!scenario.shadows)
    for (Light& light : lights) light.castsShadows = false;
  const RenderSettings settings;

  Measured out;
  timing::TimingRun run;
  run.timedFrames = frames;
  run.beforeFrame = [&](uint32_t f) -> Status {
    if (scenario.animated)
      for (uint32_t i = 0; i < ids.size(); ++i) {
        const glm::mat4 m = pose(f + 1, i);
        DERMIS_TRY(renderer->setJointMatrices(ids[i], std::span(&m, 1)));
      }
    if (f + 1 == run.warmUpFrames + run.timedFrames) {  // the last frame's plan
      DERMIS_ASSIGN_OR_RETURN(FramePlan plan, renderer->plan(camera, lights, settings, target));
      out.planBytes = plan.resourceBytes();
      for (const CharacterPlan& c : plan.characters) {
        for (const PassPlan& pass : c.passes) out.passes += pass.runs;
        if (!out.lightSizes.empty()) out.lightSizes += ',';
        out.lightSizes += std::to_string(c.lightWidth);
      }
    }
    return okStatus();
  };
  DERMIS_ASSIGN_OR_RETURN(timing::FrameTimes times,
                          timing::timeFrames(device, *renderer, camera, lights, settings, target, run));
  out.gpuMs = times.gpuMs;
  out.wallMs = times.wallMs;
  out.cpuMs = times.cpuMs;
  return out;
}

}  // namespace

Status runPlanScenarios(rhi::Device& device, const FrameTarget& target, uint32_t frames) {
  const Scenario scenarios[] = {
      {"head animated, shadows", 1, true, true, false},
      {"head static, shadows", 1, false, true, false},
      {"head animated, no shadows", 1, true, false, false},
      {"head static, no shadows", 1, false, false, false},
      {"8 heads animated, fixed 1024^2", 8, true, true, false},
      {"8 heads animated, coverage-sized", 8, true, true, true},
      {"8 heads static, coverage-sized", 8, false, true, true},
  };
  std::printf("%-34s %6s %10s %10s %10s %7s %6s %6s %6s %6s  %s\n", "scenario", "passes", "gpu ms", "wall ms",
              "cpu ms", "MiB", "gpu x", "wall x", "cpu x", "mem x", "light-texture sides");
  Measured base;
  for (const Scenario& scenario : scenarios) {
    DERMIS_ASSIGN_OR_RETURN(Measured m, measure(device, scenario, target, frames));
    if (&scenario == &scenarios[0]) base = m;
    auto ratio = [](double a, double b) { return b > 0.0 ? a / b : 0.0; };
    std::printf("%-34s %6u %10.3f %10.3f %10.3f %7.2f %6.3f %6.3f %6.3f %6.3f  %s\n", scenario.name, m.passes,
                m.gpuMs, m.wallMs, m.cpuMs, double(m.planBytes) / (1024.0 * 1024.0),
                ratio(m.gpuMs, base.gpuMs), ratio(m.wallMs, base.wallMs), ratio(m.cpuMs, base.cpuMs),
                ratio(double(m.planBytes), double(base.planBytes)), m.lightSizes.c_str());
    std::fflush(stdout);
  }
  std::printf(
      "(median of %u frames after 3 warm-up frames; passes: recorded per frame over all characters, "
      "refinement counted apart from skinning; MiB: the frame plan's resources; ratios against the first "
      "row (x); gpu ms from timestamps, wall ms = record + submit + wait, cpu ms = process CPU time of the "
      "same)\n",
      frames);
  return okStatus();
}

}  // namespace dermis::bench
