// Dilation and blur of the default head's light texture at the extremes of the blur radius: 0, sub-texel
// (0.25 texel), the default 12, and wider than the whole character (1000 texels on a 256^2 texture), each
// through a whole frame with the compute and the fragment blur, checking every stage's output against its
// input:
//   - every texel of every stage finite;
//   - dilation keeps every chart texel bit for bit;
//   - radius 0 leaves the light exactly as dilation gave it;
//   - the blur is a weighted mean of covered texels with weights renormalised per texel (blur.glsl), so every
//     blurred texel lies within [min, max] of the covered input, per channel, up to the half-float store (one
//     step, 2^-10 relative, llvmpipe's imageStore truncates);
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
#include "stability_checks.h"
#include "stability_fixture.h"
#include "stability_frame.h"

namespace dermis::stability {
namespace {

using Blur = OnDevice;

constexpr uint32_t kLightSize = 256;

FrameCase headFrame(float blurRadiusTexels) {
  FrameCase frame;
  frame.character.name = "head";
  frame.character.cage = makeDefaultHeadCage();
  frame.character.subdivision.level = 1;
  frame.character.lightTextureWidth = frame.character.lightTextureHeight = kLightSize;
  frame.camera = lookAtCamera({0.0f, 0.05f, 0.6f}, {0.0f, 0.05f, 0.0f});
  frame.lights = makeDefaultLights();
  frame.settings.blurRadiusTexels = blurRadiusTexels;
  frame.settings.directLightingWithoutBlur = false;  // radius 0 still goes through the light texture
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
  float radius;
  double energyBound;  // |sum(blurred) / sum(light) - 1| over chart texels
  double seamBound;    // relative to the brightest texel
};

TEST_P(Blur, RadiusZeroSubTexelAndWiderThanTheCharacterStayBoundedAndConserveEnergy) {
  SubdivOptions subdiv;
  subdiv.level = 1;
  STABILITY_ASSERT_OK_AND_ASSIGN(RefinedTopology topology, refine(makeDefaultHeadCage(), subdiv));
  const ControlMesh cage = makeDefaultHeadCage();
  STABILITY_ASSERT_OK_AND_ASSIGN(RenderMesh mesh, evaluate(topology, cage.positions, cage.uvs));

  // Measured on llvmpipe (energy ratio per channel; seam):
  //   radius 0:     1, 1, 1; 0.016 (the unblurred light: the two sides of a seam are rasterised separately,
  //                 and bilinear lookups half a texel from the edge differ by the irradiance's slope there)
  //   radius 0.25:  0.99962 .. 0.99963; 0.014
  //   radius 12:    0.99927 .. 0.99971; 0.031
  //   radius 1000:  0.844, 0.857, 0.913; 0.139. Wider than the texture, almost every tap lands outside it and
  //                 clamps to its edge, where dilation copied the nearest chart texels: the blur becomes a
  //                 mix of the centre texel and the texture border's values (crown, neck, the seam's two
  //                 columns), not the chart's mean. Energy goes wherever the border's mean lies, and the two
  //                 sides of the seam, at opposite edges of the texture, read opposite borders. The bound
  //                 that always holds is [min, max] of the input (checked above); 0.2 is the measured loss
  //                 with a margin, on this asset. A profile-driven kernel (issue 6) has to handle this case.
  for (const RadiusCase& c : {RadiusCase{0.0f, 0.0, 0.025}, RadiusCase{0.25f, 1e-3, 0.025},
                              RadiusCase{12.0f, 2e-3, 0.05}, RadiusCase{1000.0f, 0.2, 0.2}}) {
    for (auto variant :
         {RenderSettings::BlurImplementation::Compute, RenderSettings::BlurImplementation::Fragment}) {
      const bool fragment = variant == RenderSettings::BlurImplementation::Fragment;
      SCOPED_TRACE("blur radius " + std::to_string(c.radius) + " texels, " +
                   (fragment ? "fragment" : "compute"));
      FrameCase frame = headFrame(c.radius);
      frame.settings.blurImplementation = variant;
      STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs out, renderFrame(device(), frame));
      ASSERT_TRUE(allFinite(out.light, "light texture"));
      ASSERT_TRUE(allFinite(out.dilated, "dilated light"));
      ASSERT_TRUE(allFinite(out.blurred, "blurred light"));
      ASSERT_TRUE(allFinite(out.color, "final image"));

      const CoveredStats input = coveredStats(out.dilated);
      glm::dvec3 chartLight(0.0), chartBlurred(0.0);
      size_t changed = 0, outside = 0;
      for (uint32_t y = 0; y < kLightSize; ++y)
        for (uint32_t x = 0; x < kLightSize; ++x) {
          const float* l = texel(out.light, x, y);
          const float* d = texel(out.dilated, x, y);
          const float* b = texel(out.blurred, x, y);
          if (l[3] > 0.0f) {
            for (int k = 0; k < 4; ++k) changed += d[k] != l[k];
            for (int k = 0; k < 3; ++k) chartLight[k] += l[k], chartBlurred[k] += b[k];
          }
          if (c.radius == 0.0f) {
            for (int k = 0; k < 4; ++k) changed += b[k] != d[k];
          }
          if (!(d[3] > 0.0f)) continue;
          for (int k = 0; k < 3; ++k)
            outside +=
                b[k] < input.min[k] * (1.0 - 1.0 / 1024.0) || b[k] > input.max[k] * (1.0 + 1.0 / 1024.0);
        }
      EXPECT_EQ(changed, 0u) << "texels dilation changed on the charts, or radius 0 changed at all";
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
