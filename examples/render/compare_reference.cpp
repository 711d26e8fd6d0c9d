#include "compare_reference.h"

#include <chrono>
#include <cstdio>

#include "final_image_compare.h"
#include "reference_compare.h"

namespace dermis::render {

Status printReferenceComparison(rhi::Device& device, Renderer& renderer, CharacterId id, const Scene& scene,
                                const Camera& camera, const RenderSettings& settings,
                                const FrameTarget& target, const Options& options) {
  const auto start = std::chrono::steady_clock::now();
  DERMIS_ASSIGN_OR_RETURN(RenderMesh mesh, compare::posedRenderMesh(scene.character, scene.jointMatrices));
  reference::ReferenceScene referenceScene{&mesh, scene.character.modelToWorld, scene.lights,
                                           options.millimetresPerUnit};
  reference::ReferenceOptions referenceOptions;
  referenceOptions.profile = settings.profile;  // the profile the render's blur follows
  referenceOptions.spacingMm = options.referenceSpacingMm;
  referenceOptions.irradiance.shadows = settings.shadows;
  referenceOptions.irradiance.faceShadowFactor = settings.faceShadowFactor;
  referenceOptions.irradiance.forwardScatter = settings.forwardScatter;
  referenceOptions.irradiance.cameraPositionWorld = glm::dvec3(camera.position);
  int shown = -1;
  referenceOptions.progress = [&shown](double f) {
    if (int(f * 100.0) == shown) return;
    shown = int(f * 100.0);
    std::fprintf(stderr, "\rdermis-render: CPU reference %3d%%", shown);
  };
  DERMIS_ASSIGN_OR_RETURN(
      reference::ReferenceLight ref,
      reference::computeReferenceLight(referenceScene, referenceOptions, scene.character.lightTextureWidth,
                                       scene.character.lightTextureHeight));
  std::fprintf(stderr, "\n");
  const double referenceSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The same settings as the render, timed: three frames after warm-up, median per pass.
  DERMIS_ASSIGN_OR_RETURN(
      compare::FrameMeasurement m,
      compare::measureFrame(device, renderer, id, camera, scene.lights, settings, target, ref, 3));
  DERMIS_ASSIGN_OR_RETURN(const glm::dvec3 image,
                          compare::finalImageError(device, renderer, id, scene.character, mesh, camera,
                                                   scene.lights, ref, target.width, target.height));
  const reference::LightTextureError& e = m.error;
  std::printf(
      "error against the CPU reference (%s profile, %.3g mm per unit, %llu samples at %.3g mm, cut-off "
      "%.2f mm; %.1f s):\n",
      referenceOptions.profile.name(), options.millimetresPerUnit,
      static_cast<unsigned long long>(ref.sampleCount), options.referenceSpacingMm, ref.cutoffMm,
      referenceSeconds);
  std::printf("  relative RMSE r g b   chart interiors %.4f %.4f %.4f (%zu texels)\n", e.interior.x,
              e.interior.y, e.interior.z, e.interiorTexels);
  std::printf("                        seam band       %.4f %.4f %.4f (%zu texels)\n", e.seam.x, e.seam.y,
              e.seam.z, e.seamTexels);
  std::printf("                        final image     %.4f %.4f %.4f (diffuse only)\n", image.x, image.y,
              image.z);
  std::printf("  energy out / in r g b GPU blur %.4f %.4f %.4f, reference %.4f %.4f %.4f\n", e.energyRatio.x,
              e.energyRatio.y, e.energyRatio.z, e.referenceEnergyRatio.x, e.referenceEnergyRatio.y,
              e.referenceEnergyRatio.z);
  std::printf("GPU time per pass (timestamps, median of 3 frames%s):\n",
              device.info().name.find("llvmpipe") != std::string::npos ? "; llvmpipe: not meaningful" : "");
  for (const PassTiming& t : m.timings) std::printf("  %-14s %8.3f ms\n", t.pass.c_str(), t.milliseconds);
  std::printf("  %-14s %8.3f ms\n", "total", m.totalMs);
  return okStatus();
}

}  // namespace dermis::render
