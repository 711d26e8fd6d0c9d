#include "frame_timing.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <map>
#include <string>

namespace dermis::timing {
namespace {

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 2];
}

}  // namespace

double FrameTimes::pass(const char* name) const {
  for (const PassTiming& t : passes)
    if (t.pass == name) return t.milliseconds;
  return 0.0;
}

Result<FrameTimes> timeFrames(rhi::Device& device, Renderer& renderer, const Camera& camera,
                              std::span<const Light> lights, RenderSettings settings,
                              const FrameTarget& target, const TimingRun& run) {
  settings.timestamps = true;
  std::map<std::string, std::vector<double>> perPass;
  std::vector<std::string> order;
  std::vector<double> gpu, wall, cpu;
  for (uint32_t f = 0; f < run.warmUpFrames + run.timedFrames; ++f) {
    if (run.beforeFrame) DERMIS_TRY(run.beforeFrame(f));
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpuStart = std::clock();
    DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::CommandList> list, device.createCommandList());
    DERMIS_TRY(renderer.recordFrame(*list, camera, lights, settings, target));
    DERMIS_TRY(device.submit(*list));
    DERMIS_TRY(device.waitIdle());
    const double wallMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const double cpuMs = 1000.0 * double(std::clock() - cpuStart) / CLOCKS_PER_SEC;
    DERMIS_ASSIGN_OR_RETURN(std::vector<PassTiming> timings, renderer.lastTimings());
    if (f < run.warmUpFrames) continue;
    double total = 0.0;
    for (const PassTiming& t : timings) {
      if (!perPass.count(t.pass)) order.push_back(t.pass);
      perPass[t.pass].push_back(t.milliseconds);
      total += t.milliseconds;
    }
    gpu.push_back(total);
    wall.push_back(wallMs);
    cpu.push_back(cpuMs);
  }
  FrameTimes times;
  for (const std::string& pass : order) times.passes.push_back({pass, median(perPass[pass])});
  times.gpuMs = median(gpu);
  times.wallMs = median(wall);
  times.cpuMs = median(cpu);
  return times;
}

}  // namespace dermis::timing
