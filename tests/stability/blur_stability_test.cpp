// Dilation and blur of the default head's light texture at the extremes of the blur radius, which follows
// from the profile (mm) and CharacterDesc::millimetresPerUnit: far below a texel (a head kilometres across),
// the glTF default (metres), and wider than the whole character (a head a fraction of a millimetre across),
// each through a whole frame with every kernel (the Poisson disc as compute and fragment pass, and the two
// separable ones), checking every stage's output against its input:
//   - every texel of every stage finite;
//   - dilation keeps every chart texel bit for bit;
//   - a sub-texel kernel leaves the light as dilation gave it, up to the half-float store (the Poisson disc,
//     which still blurs over its ~1e-5-texel radius, up to a 4e-6 absolute floor besides);
//   - the blur is a weighted mean of covered texels with weights renormalised per texel (blur.glsl), so every
//     blurred texel lies within [min, max] of the covered input, per channel, up to the half-float store (one
//     step, 2^-10 relative: llvmpipe's and lavapipe's imageStore truncates);
//   - energy over the chart texels: sum(blurred) / sum(light). A gather blur conserves it only approximately:
//     texels near a chart border renormalise over the taps left, and a curved light field's second-order term
//     does not cancel. The bounds below are the measured ratio with a margin, per radius;
//   - UV seams: the two sides of every seam edge of the refined mesh, sampled as the final pass does
//     (bilinear), differ by at most the bound below, relative to the brightest texel.
#include <algorithm>
#include <cmath>
#include <map>

#include "dermis/default_scene.h"
#include "dermis/subdiv.h"
#include "profile_cases.h"
#include "stability_checks.h"
#include "stability_fixture.h"
#include "stability_frame.h"

namespace dermis::stability {
namespace {

using Blur = OnDevice;

constexpr uint32_t kLightSize = 256;

FrameCase headFrame(float millimetresPerUnit) {
  FrameCase frame;
  frame.character.name = "head";
  frame.character.cage = makeDefaultHeadCage();
  frame.character.subdivision.level = 1;
  frame.character.lightTextureWidth = frame.character.lightTextureHeight = kLightSize;
  frame.camera = lookAtCamera({0.0f, 0.05f, 0.6f}, {0.0f, 0.05f, 0.0f});
  frame.character.millimetresPerUnit = millimetresPerUnit;
  frame.lights = makeDefaultLights();
  frame.settings.shadowMapSize = 256;
  frame.imageSize = 64;
  return frame;
}

// Largest difference between the two sides of the mesh's UV seams in `light`, sampled bilinearly at five
// points along every seam edge, relative to the brightest covered texel (luminance-free: max over channels).
double seamDifference(const TexturePixels& light, const RenderMesh& mesh) {
  // Edges by their welded end positions; a seam edge appears with two different UV pairs.
  struct Side {
    glm::vec2 uv0, uv1;
  };
  std::map<std::pair<std::array<float, 3>, std::array<float, 3>>, std::vector<Side>> edges;
  auto key = [](const glm::vec3& p) { return std::array<float, 3>{p.x, p.y, p.z}; };
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      uint32_t a = mesh.indices[t + k], b = mesh.indices[t + (k + 1) % 3];
      if (key(mesh.positions[b]) < key(mesh.positions[a])) std::swap(a, b);
      edges[{key(mesh.positions[a]), key(mesh.positions[b])}].push_back({mesh.uvs[a], mesh.uvs[b]});
    }
  const CoveredStats stats = coveredStats(light);
  const double brightest = std::max({stats.max.x, stats.max.y, stats.max.z});
  double worst = 0.0;
  size_t seams = 0;
  for (const auto& [positions, sides] : edges) {
    if (sides.size() != 2 || (sides[0].uv0 == sides[1].uv0 && sides[0].uv1 == sides[1].uv1)) continue;
    ++seams;
    for (double s : {0.1, 0.3, 0.5, 0.7, 0.9}) {
      const glm::dvec3 a =
          sampleBilinear(light, glm::mix(glm::dvec2(sides[0].uv0), glm::dvec2(sides[0].uv1), s));
      const glm::dvec3 b =
          sampleBilinear(light, glm::mix(glm::dvec2(sides[1].uv0), glm::dvec2(sides[1].uv1), s));
      const glm::dvec3 d = glm::abs(a - b);
      worst = std::max({worst, d.x / brightest, d.y / brightest, d.z / brightest});
    }
  }
  EXPECT_GT(seams, 0u) << "the default head has a UV seam down the back";
  return worst;
}

struct RadiusCase {
  const char* name;
  float millimetresPerUnit;
  bool subTexel;       // the kernel is narrower than a texel: the blur leaves the light as it was
  double energyBound;  // |sum(blurred) / sum(light) - 1| over chart texels
  double seamBound;    // relative to the brightest texel
};

TEST_P(Blur, RadiusZeroSubTexelAndWiderThanTheCharacterStayBoundedAndConserveEnergy) {
  SubdivOptions subdiv;
  subdiv.level = 1;
  STABILITY_ASSERT_OK_AND_ASSIGN(RefinedTopology topology, refine(makeDefaultHeadCage(), subdiv));
  const ControlMesh cage = makeDefaultHeadCage();
  STABILITY_ASSERT_OK_AND_ASSIGN(RenderMesh mesh, evaluate(topology, cage.positions, cage.uvs));

  // Bounds (energy ratio per channel; seam) from the fixed-radius blur's llvmpipe measurements, with margin
  // (lavapipe measures the same values to the digits docs/stability.md lists):
  //   sub-texel (a head kilometres across): the unblurred light; seam 0.016 (the two sides of a seam are
  //   rasterised separately, and
  //               bilinear lookups half a texel from the edge differ by the irradiance's slope there)
  //   metres:     a radius of a few texels; energy within 2e-3, seam 0.031 at 12 texels
  //   wider than the head (a head a fraction of a millimetre across): wider than the texture, almost every
  //   tap lands outside the charts; the bound that always
  //               holds is [min, max] of the input (checked above); 0.2 is the fixed-radius blur's measured
  //               loss with a margin.
  for (const RadiusCase& c :
       {RadiusCase{"sub-texel", 1e9f, true, 1e-3, 0.025}, RadiusCase{"metres", 1000.0f, false, 2e-3, 0.05},
        RadiusCase{"wider than the head", 1e-3f, false, 0.2, 0.2}}) {
    for (const KernelCase& run : kStabilityKernels) {
      const bool fragment = run.implementation == RenderSettings::BlurImplementation::Fragment;
      SCOPED_TRACE(std::string(c.name) + ", " + blurKernelName(run.kernel) + (fragment ? " fragment" : ""));
      FrameCase frame = headFrame(c.millimetresPerUnit);
      frame.settings.profile = stabilityProfiles()[0].profile;  // the six-Gaussian stiff case
      frame.settings.blurKernel = run.kernel;
      frame.settings.blurImplementation = run.implementation;
      STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs out, renderFrame(device(), frame));
      ASSERT_TRUE(allFinite(out.light, "light texture"));
      ASSERT_TRUE(allFinite(out.dilated, "dilated light"));
      ASSERT_TRUE(allFinite(out.blurred, "blurred light"));
      ASSERT_TRUE(allFinite(out.color, "final image"));

      const CoveredStats input = coveredStats(out.dilated);
      glm::dvec3 chartLight(0.0), chartBlurred(0.0);
      size_t dilationChanged = 0, subTexelChanged = 0, outside = 0;
      for (uint32_t y = 0; y < kLightSize; ++y)
        for (uint32_t x = 0; x < kLightSize; ++x) {
          const float* l = texel(out.light, x, y);
          const float* d = texel(out.dilated, x, y);
          const float* b = texel(out.blurred, x, y);
          if (l[3] > 0.0f) {
            for (int k = 0; k < 4; ++k) dilationChanged += d[k] != l[k];
            for (int k = 0; k < 3; ++k) chartLight[k] += l[k], chartBlurred[k] += b[k];
          }
          // The separable kernels copy a texel whose Gaussian is sub-texel. The Poisson disc has no such
          // rule: it really blurs over its radius, here ~1e-5 texel, so a texel whose light is exactly 0
          // (shadowed, facing away) beside lit ones picks up ~1e-5 of the difference through the bilinear
          // taps — up to 1.3e-6 on the default head (215 such values on llvmpipe and lavapipe alike, every
          // one of them a 0). Hence an absolute floor of 4e-6 (3x that) for the disc, none for the separable
          // kernels.
          if (c.subTexel && d[3] > 0.0f) {
            const float floor = run.kernel == BlurKernel::PoissonDisc ? 4e-6f : 0.0f;
            for (int k = 0; k < 3; ++k)
              subTexelChanged += std::abs(b[k] - d[k]) > std::abs(d[k]) / 1024.0f + floor;
          }
          if (!(d[3] > 0.0f)) continue;
          for (int k = 0; k < 3; ++k)
            outside +=
                b[k] < input.min[k] * (1.0 - 1.0 / 1024.0) || b[k] > input.max[k] * (1.0 + 1.0 / 1024.0);
        }
      EXPECT_EQ(dilationChanged, 0u) << "values dilation changed on the charts";
      EXPECT_EQ(subTexelChanged, 0u) << "values a sub-texel kernel moved by more than the half-float store";
      EXPECT_EQ(outside, 0u) << "blurred texels outside [min, max] of the covered input";
      for (int k = 0; k < 3; ++k) {
        const double ratio = chartBlurred[k] / chartLight[k];
        EXPECT_LE(std::abs(ratio - 1.0), c.energyBound) << "channel " << k << ": energy ratio " << ratio;
      }
      const double seam = seamDifference(out.blurred, mesh);
      EXPECT_LE(seam, c.seamBound) << "seam difference relative to the brightest texel";
    }
  }
}

}  // namespace

STABILITY_ON_EVERY_BACKEND(Blur);

}  // namespace dermis::stability
