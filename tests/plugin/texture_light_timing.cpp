// dermis_texture_light_timing: wall-clock time of the raster (TextureLightPass) and compute
// (TextureLightComputePass) texture-space lighting of the embedded default head, and of the CPU build of the
// compute pass's texel -> surface map (the thread's CPU time), printed as a table. On llvmpipe only the ratio
// of the two passes means anything (docs/performance.md); each figure is the median of record + submit +
// waitIdle over the runs.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <vector>

#include <time.h>

#include "checked_gl_device.h"
#include "dermis/default_scene.h"
#include "dermis/subdiv.h"
#include "gpu/shader_cache.h"
#include "model/shadow_fit.h"
#include "passes/shadow_pass.h"
#include "passes/texel_surface_map.h"
#include "passes/texture_light_compute_pass.h"
#include "passes/texture_light_pass.h"

namespace dermis {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kRuns = 9;
constexpr uint32_t kShadowSize = 1024;
constexpr uint32_t kBand = 8;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double threadCpuMs() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return 1e3 * double(now.tv_sec) + 1e-6 * double(now.tv_nsec);
}

Result<RenderMesh> head(uint32_t level) {
  const ControlMesh cage = makeDefaultHeadCage();
  SubdivOptions options;
  options.level = level;
  DERMIS_ASSIGN_OR_RETURN(RefinedTopology topology, refine(cage, options));
  return evaluate(topology, cage.positions, cage.uvs);
}

// Median wall-clock milliseconds of `record` into a fresh list, submitted and waited for.
template <typename Record>
Result<double> medianMs(rhi::Device& device, Record record) {
  std::vector<double> times;
  for (int run = 0; run < kRuns + 1; ++run) {  // the first run compiles and warms caches: not counted
    const Clock::time_point start = Clock::now();
    DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::CommandList> list, device.createCommandList());
    record(*list);
    DERMIS_TRY(device.submit(*list));
    DERMIS_TRY(device.waitIdle());
    if (run > 0) times.push_back(millisecondsSince(start));
  }
  std::nth_element(times.begin(), times.begin() + kRuns / 2, times.end());
  return times[kRuns / 2];
}

struct Passes {
  std::unique_ptr<ShaderCache> shaders;
  std::optional<TextureLightPass> raster;
  std::optional<TextureLightComputePass> compute;
  std::optional<ShadowPass> shadow;
  rhi::OwnedTexture shadowMap;
};

Result<Passes> createPasses(rhi::Device& device) {
  Passes passes;
  passes.shaders = std::make_unique<ShaderCache>(device);
  DERMIS_ASSIGN_OR_RETURN(TextureLightPass raster, TextureLightPass::create(device, *passes.shaders));
  passes.raster.emplace(std::move(raster));
  DERMIS_ASSIGN_OR_RETURN(TextureLightComputePass compute,
                          TextureLightComputePass::create(device, *passes.shaders));
  passes.compute.emplace(std::move(compute));
  DERMIS_ASSIGN_OR_RETURN(ShadowPass shadow, ShadowPass::create(device, *passes.shaders));
  passes.shadow.emplace(std::move(shadow));
  DERMIS_ASSIGN_OR_RETURN(passes.shadowMap,
                          ShadowPass::createShadowMap(device, kShadowSize, "timing.shadow"));
  return passes;
}

// One row: the head at `level` into a size x size light texture, plain N.L or with shadows (16 PCF taps) and
// forward scatter.
Status timeRow(rhi::Device& device, Passes& passes, uint32_t level, uint32_t size, bool features) {
  DERMIS_ASSIGN_OR_RETURN(RenderMesh mesh, head(level));
  DERMIS_ASSIGN_OR_RETURN(GpuMesh gpuMesh, GpuMesh::upload(device, mesh, "timing.head"));
  // This thread's CPU time: the build is single-threaded, and the machine may be shared.
  const double buildStart = threadCpuMs();
  DERMIS_ASSIGN_OR_RETURN(TexelSurfaceMap map,
                          buildTexelSurfaceMap(mesh.uvs, mesh.indices, size, size, kBand));
  const double buildMs = threadCpuMs() - buildStart;
  DERMIS_ASSIGN_OR_RETURN(GpuTexelSurfaceMap gpuMap,
                          GpuTexelSurfaceMap::upload(device, map, mesh.indices, "timing.head"));
  using Usage = rhi::TextureUsage;
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedTexture target,
      rhi::own(device, device.createTexture({size, size, 1, TextureLightPass::kLightFormat,
                                             Usage::RenderTarget | Usage::Storage | Usage::Sampled,
                                             "timing.light"})));
  std::vector<Light> lights = makeDefaultLights();
  TextureLightPass::Inputs inputs{&gpuMesh, glm::mat4(1.0f), lights, target.get(), size, size};
  inputs.cameraPosition = {0.0f, 0.0f, 0.6f};
  if (features) {
    lights[0].castsShadows = true;
    DERMIS_ASSIGN_OR_RETURN(BoundingSphere sphere, boundingSphere(mesh.positions, inputs.modelToWorld));
    DERMIS_ASSIGN_OR_RETURN(inputs.shadow.projection,
                            fitShadowProjection(lights[0], sphere.center, sphere.radius));
    inputs.shadow.map = passes.shadowMap.get();
    inputs.shadow.size = kShadowSize;
    inputs.shadow.pcfTaps = 16;
    inputs.scatterStrength = 0.5f;
    DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::CommandList> list, device.createCommandList());
    passes.shadow->record(*list, {&gpuMesh, inputs.modelToWorld, inputs.shadow.projection.viewProjection(),
                                  inputs.shadow.map, kShadowSize});
    DERMIS_TRY(device.submit(*list));
  }
  const TextureLightPass::Features wanted = TextureLightPass::featuresOf(inputs);
  DERMIS_TRY(passes.raster->prepare(device, *passes.shaders, wanted));
  DERMIS_TRY(passes.compute->prepare(device, *passes.shaders, wanted));
  DERMIS_ASSIGN_OR_RETURN(double rasterMs, medianMs(device, [&](rhi::CommandList& list) {
                            passes.raster->record(list, inputs);
                          }));
  DERMIS_ASSIGN_OR_RETURN(double computeMs, medianMs(device, [&](rhi::CommandList& list) {
                            passes.compute->record(list, {inputs, gpuMap.buffers()});
                          }));
  std::printf("| %u | %zu | %u^2 | %s | %.2f | %.2f | %.2f | %.0f |\n", level, mesh.triangleCount(), size,
              features ? "shadows (16 taps) + scatter" : "N.L", rasterMs, computeMs, rasterMs / computeMs,
              buildMs);
  return okStatus();
}

Status timeAll() {
  DERMIS_ASSIGN_OR_RETURN(egl::HeadlessGl gl, test::createCheckedGlDevice());
  DERMIS_ASSIGN_OR_RETURN(Passes passes, createPasses(*gl.device));
  std::printf(
      "| level | triangles | light texture | features | raster ms | compute ms | raster / compute |"
      " map build ms (CPU) |\n|---|---|---|---|---|---|---|---|\n");
  for (uint32_t level : {1u, 2u})
    for (uint32_t size : {512u, 1024u})
      for (bool features : {false, true}) DERMIS_TRY(timeRow(*gl.device, passes, level, size, features));
  return okStatus();
}

}  // namespace
}  // namespace dermis

int main() {
  const dermis::Status status = dermis::timeAll();
  if (!status.ok()) {
    std::fprintf(stderr, "%s\n", status.error().describe().c_str());
    return 1;
  }
  return 0;
}
