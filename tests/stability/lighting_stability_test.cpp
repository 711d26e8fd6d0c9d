// Whole frames of a flat square under extreme lights, where the exact answer is known: a directional light at
// angle theta to the normal gives irradiance I cos(theta) on every covered texel (0 behind the surface), the
// plane cannot shadow itself, dilation keeps chart texels as they are, the blur of a constant is that
// constant, and the final pass (white albedo, specular off) shows it unchanged.
//
// Tolerances are half-float conversions, counted per stage (every texture here is RGBA16F). A conversion
// that rounds to nearest is off by at most half a step, 2^-11 of the value; one that truncates (llvmpipe's
// and lavapipe's imageStore does: the compute blur's weighted mean of a constant, a few float roundings below
// it, lands one step lower) by less than a step, 2^-10. Light texture: one rounding (2^-11). Dilated: copies
// it (2^-11). Blurred: that plus a truncating store (3 x 2^-11). Final image: that plus the target's rounding
// (2^-9).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "stability_checks.h"
#include "stability_fixture.h"
#include "stability_frame.h"

namespace dermis::stability {
namespace {

using Lighting = OnDevice;

constexpr float kHalfSize = 0.1f;
constexpr uint32_t kLightSize = 64;
constexpr uint32_t kImageSize = 64;
constexpr double kLightTolerance = 1.0 / 2048.0;
constexpr double kBlurredTolerance = 3.0 / 2048.0;
constexpr double kFinalTolerance = 4.0 / 2048.0;

FrameCase planeFrame(std::vector<Light> lights) {
  FrameCase frame;
  frame.character.name = "plane";
  frame.character.cage = planeCage(kHalfSize);
  frame.character.subdivision.level = 0;
  frame.character.lightTextureWidth = frame.character.lightTextureHeight = kLightSize;
  frame.camera = lookAtCamera({0.0f, 0.0f, 0.4f}, {0.0f, 0.0f, 0.0f});
  frame.lights = std::move(lights);
  frame.settings.specular = false;
  frame.settings.normalMap = false;
  frame.imageSize = kImageSize;
  return frame;
}

// Every covered texel of `pixels` (every texel with alpha > 0; for the final image: every pixel that is not
// the black background) holds `expected` in rgb, within half-float rounding.
::testing::AssertionResult coveredTexelsHold(const TexturePixels& pixels, const glm::dvec3& expected,
                                             bool finalImage, double relativeTolerance,
                                             const std::string& what) {
  size_t checked = 0, wrong = 0;
  std::string first;
  for (uint32_t y = 0; y < pixels.height; ++y)
    for (uint32_t x = 0; x < pixels.width; ++x) {
      const float* t = texel(pixels, x, y);
      const bool background = finalImage && t[0] == 0.0f && t[1] == 0.0f && t[2] == 0.0f;
      if (finalImage ? background && glm::all(glm::greaterThan(expected, glm::dvec3(0.0))) : !(t[3] > 0.0f))
        continue;
      ++checked;
      for (int c = 0; c < 3; ++c)
        if (!(std::abs(t[c] - expected[c]) <= relativeTolerance * expected[c])) {
          if (wrong++ == 0)
            first = "(" + std::to_string(x) + ", " + std::to_string(y) + ") channel " + std::to_string(c) +
                    " = " + std::to_string(t[c]) + ", expected " + std::to_string(expected[c]);
          break;
        }
    }
  if (checked == 0) return ::testing::AssertionFailure() << what << ": no covered texel";
  if (wrong == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << what << ": " << wrong << " of " << checked << " texels off by more than " << relativeTolerance
         << " of the value (half-float conversions); first " << first;
}

// Runs the plane under one shadow-casting directional light at `degrees` and checks every stage.
void expectPlaneIrradiance(rhi::Device& device, double degrees, float intensity, double expected) {
  SCOPED_TRACE("light at " + std::to_string(degrees) + " degrees, intensity " + std::to_string(intensity));
  FrameCase frame = planeFrame({directionalAt(degrees, intensity, true)});
  STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs out, renderFrame(device, frame));
  EXPECT_TRUE(allFinite(out.light, "light texture"));
  EXPECT_TRUE(allFinite(out.dilated, "dilated light"));
  EXPECT_TRUE(allFinite(out.blurred, "blurred light"));
  EXPECT_TRUE(allFinite(out.color, "final image"));
  const glm::dvec3 e(expected);
  // The plane shadows nothing, itself included, at any angle: the shadow-map lookup must find every texel lit
  // (a grazing light is the shadow camera nearly parallel to the surface: acne shows as texels below e).
  EXPECT_TRUE(coveredTexelsHold(out.light, e, false, kLightTolerance, "light texture"));
  EXPECT_TRUE(coveredTexelsHold(out.dilated, e, false, kLightTolerance, "dilated light"));
  EXPECT_TRUE(coveredTexelsHold(out.blurred, e, false, kBlurredTolerance, "blurred light"));
  EXPECT_TRUE(coveredTexelsHold(out.color, e, true, kFinalTolerance, "final image"));
  EXPECT_GT(coveredStats(out.light).texels, size_t(0.7 * 0.7 * kLightSize * kLightSize))
      << "the square covers 0.75^2 of its light texture";
}

TEST_P(Lighting, DirectionalLightAtZeroGrazingAndBehindGivesExactlyICosTheta) {
  const double kDegree = std::numbers::pi / 180.0;
  expectPlaneIrradiance(device(), 0.0, 1.0f, 1.0);
  expectPlaneIrradiance(device(), 89.9, 1.0f, std::cos(89.9 * kDegree));
  expectPlaneIrradiance(device(), 120.0, 1.0f, 0.0);
  expectPlaneIrradiance(device(), 180.0, 1.0f, 0.0);
}

TEST_P(Lighting, IntensityTenThousandStaysExactAndSumsPastHalfMaxClampTo65504) {
  // One light of 1e4 is exact; three of 1e4 (3e4) still fit a half; seven lights' worth cannot be given (at
  // most three), so 3 x 2.5e4 = 7.5e4 > 65504 must clamp to the largest finite half instead of turning into
  // +Inf.
  expectPlaneIrradiance(device(), 0.0, 1e4f, 1e4);
  FrameCase three =
      planeFrame({directionalAt(0.0, 1e4f, true), directionalAt(0.0, 1e4f), directionalAt(0.0, 1e4f)});
  STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs sum, renderFrame(device(), three));
  EXPECT_TRUE(
      coveredTexelsHold(sum.light, glm::dvec3(3e4), false, kLightTolerance, "light texture, 3 x 1e4"));
  FrameCase over =
      planeFrame({directionalAt(0.0, 2.5e4f, true), directionalAt(0.0, 2.5e4f), directionalAt(0.0, 2.5e4f)});
  over.settings.specular = true;  // adds up to 0.18 x (20 + 8) / 8 x 7.5e4 on top in the final image
  STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs clamped, renderFrame(device(), over));
  EXPECT_TRUE(coveredTexelsHold(clamped.light, glm::dvec3(65504.0), false, kLightTolerance,
                                "light texture, 3 x 2.5e4"));
  EXPECT_TRUE(coveredTexelsHold(clamped.blurred, glm::dvec3(65504.0), false, kBlurredTolerance,
                                "blurred light, 3 x 2.5e4"));
  EXPECT_TRUE(allFinite(clamped.color, "final image, 3 x 2.5e4 with specular"));
  // Diffuse alone is 65504 and the highlight adds to it everywhere on the square (N.H >= cos 7 degrees): the
  // linear HDR output must saturate at the largest finite half, not overflow.
  EXPECT_TRUE(coveredTexelsHold(clamped.color, glm::dvec3(65504.0), true, 0.0, "final image, 3 x 2.5e4"));
}

TEST_P(Lighting, LightsUpToFloatMaxSaturateInHdrAndToneMapToWhite) {
  // 3 x 2.5e4, and one light of 3e38 (finite, so valid): its highlight, 0.18 x (20 + 8) / 8 x 3e38, overflows
  // float to +Inf in the shader, which the ACES fit would turn into Inf / Inf = NaN. The final pass saturates
  // at 65504 first: the HDR image holds 65504 and the tone-mapped one is white on the whole square.
  const std::vector<std::vector<Light>> cases = {
      {directionalAt(0.0, 2.5e4f, true), directionalAt(0.0, 2.5e4f), directionalAt(0.0, 2.5e4f)},
      {directionalAt(0.0, 3e38f, true)}};
  for (const std::vector<Light>& lights : cases) {
    SCOPED_TRACE(std::to_string(lights.size()) + " lights of " + std::to_string(lights[0].intensity));
    for (bool toneMap : {false, true}) {
      FrameCase frame = planeFrame(lights);
      frame.settings.specular = true;
      frame.settings.toneMap = toneMap;
      STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs out, renderFrame(device(), frame));
      EXPECT_TRUE(allFinite(out.light, "light texture"));
      EXPECT_TRUE(allFinite(out.blurred, "blurred light"));
      EXPECT_TRUE(allFinite(out.color, "final image"));
      EXPECT_TRUE(coveredTexelsHold(out.color, glm::dvec3(toneMap ? 1.0 : 65504.0), true, 0.0,
                                    toneMap ? "tone-mapped image" : "HDR image"));
    }
  }
}

TEST_P(Lighting, PointLightOnTheSurfaceAndBehindItStaysFinite) {
  // A point light at the square's centre: its distance is clamped to 1e-4 (lights.glsl), so irradiance near
  // the centre is at most I / 1e-8 and clamps to 65504; everywhere it is finite and non-negative. Behind the
  // square (z < 0) it lights nothing.
  for (float z : {0.0f, 1e-6f, -0.05f}) {
    SCOPED_TRACE("point light at z = " + std::to_string(z));
    Light point;
    point.type = LightType::Point;
    point.position = {0.0f, 0.0f, z};
    point.intensity = 1.0f;
    STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs out, renderFrame(device(), planeFrame({point})));
    EXPECT_TRUE(allFinite(out.light, "light texture"));
    EXPECT_TRUE(allFinite(out.blurred, "blurred light"));
    EXPECT_TRUE(allFinite(out.color, "final image"));
    const CoveredStats stats = coveredStats(out.light);
    EXPECT_GE(stats.min.x, 0.0);
    EXPECT_LE(stats.max.x, 65504.0);
    if (z < 0.0f) {
      EXPECT_EQ(stats.max.x, 0.0);
    }
  }
}

}  // namespace

STABILITY_ON_EVERY_BACKEND(Lighting);

}  // namespace dermis::stability
