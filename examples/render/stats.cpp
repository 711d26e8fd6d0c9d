#include "stats.h"

#include <chrono>
#include <cstdio>

#include "dermis/skeleton.h"
#include "dermis/subdiv.h"
#include "passes/character_geometry.h"

namespace dermis::render {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Median wall time of `iterations` runs of `work`.
template <class F>
Result<double> medianMs(int iterations, F&& work) {
  std::vector<double> times;
  for (int i = 0; i < iterations; ++i) {
    const Clock::time_point start = Clock::now();
    DERMIS_TRY(work());
    times.push_back(millisecondsSince(start));
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

}  // namespace

Status printStats(rhi::Device& device, const Scene& scene, uint32_t maxLevel) {
  const CharacterDesc& c = scene.character;
  std::printf("%s: control cage %zu vertices, %zu faces\n", c.name.c_str(), c.cage.positions.size(),
              c.cage.faceCount());
  std::printf("%-6s %12s %14s %12s %12s\n", "level", "vertices", "render verts", "triangles", "refine ms");
  for (uint32_t level = 0; level <= maxLevel; ++level) {
    SubdivOptions options = c.subdivision;
    options.level = level;
    const Clock::time_point start = Clock::now();
    DERMIS_ASSIGN_OR_RETURN(RefinedTopology topology, refine(c.cage, options));
    std::printf("%-6u %12zu %14zu %12zu %12.1f\n", level, topology.refinedVertexCount(),
                topology.renderVertexCount(), topology.triangleCount(), millisecondsSince(start));
  }
  if (c.jointCount == 0) return okStatus();

  // Skinning + refinement per frame at the scene's level: the CPU reference against the GPU passes
  // (wall clock of record + submit + waitIdle, so it includes the driver's overhead).
  DERMIS_ASSIGN_OR_RETURN(CharacterGeometry geometry,
                          CharacterGeometry::create(device, c.cage, c.subdivision, c.jointCount, c.name));
  ShaderCache shaders(device);
  DERMIS_ASSIGN_OR_RETURN(SkinningPass skinning, SkinningPass::create(device, shaders));
  DERMIS_ASSIGN_OR_RETURN(RefinePass refinePass, RefinePass::create(device, shaders));
  constexpr int kIterations = 20;
  DERMIS_ASSIGN_OR_RETURN(double cpu, medianMs(kIterations, [&]() -> Status {
                            DERMIS_ASSIGN_OR_RETURN(SkinnedVertices skinned,
                                                    skinVertices(c.cage.positions, {}, c.cage.joints,
                                                                 c.cage.weights, scene.jointMatrices));
                            DERMIS_TRY(evaluate(geometry.topology(), skinned.positions, c.cage.uvs));
                            return okStatus();
                          }));
  DERMIS_ASSIGN_OR_RETURN(double gpu, medianMs(kIterations, [&]() -> Status {
                            DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::CommandList> list,
                                                    device.createCommandList());
                            DERMIS_TRY(geometry.record(*list, skinning, refinePass, scene.jointMatrices));
                            DERMIS_TRY(device.submit(*list));
                            return device.waitIdle();
                          }));
  std::printf(
      "skin + refine at level %u (%u render vertices): CPU reference %.2f ms, GPU %.2f ms (%s), ratio %.2f\n",
      c.subdivision.level, geometry.mesh().vertexCount, cpu, gpu, device.info().name.c_str(), cpu / gpu);
  return okStatus();
}

}  // namespace dermis::render
