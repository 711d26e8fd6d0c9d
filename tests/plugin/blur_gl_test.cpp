// BlurPass on OpenGL (llvmpipe), both variants, against the double-precision CPU reference and the kernel's
// defining properties (identity at radius 0, dropped uncovered taps, sum preservation, the per-channel
// kernel).
#include <cmath>
#include <cstring>
#include <random>
#include <tuple>

#include <gtest/gtest.h>

#include "blur_reference.h"
#include "light_texture_support.h"

namespace dermis::test {
namespace {

using Variant = BlurPass::Variant;
using BlurPassGl = LightTextureGl;

// GPU against reference: one half-float step (2^-10 relative; llvmpipe rounds towards zero when it stores
// half floats) over float arithmetic (below 1e-5 relative), and a floor for values near zero.
constexpr double kRelativeTolerance = 1.0 / 1024.0 + 1e-5;
constexpr double kAbsoluteTolerance = 1e-6;
// Red widest, blue narrowest, as skin scatters (Jensen et al. 2001, Skin1: 3.67, 1.37, 0.68 mm).
const glm::vec3 kSkinChannelScale{1.0f, 0.37f, 0.19f};

const char* name(Variant variant) {
  return variant == Variant::Compute ? "compute" : "fragment";
}

std::vector<float> randomTexture(uint32_t width, uint32_t height, uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<float> rgba(size_t(width) * height * 4);
  for (float& value : rgba) value = unit(random);
  return rgba;
}

struct Comparison {
  size_t compared = 0, ambiguous = 0, mismatches = 0, poisoned = 0, alphaChanged = 0;
  double maxRelativeError = 0.0;
};

Comparison compare(const TexturePixels& input, const TexturePixels& gpu,
                   const std::vector<ReferenceBlurTexel>& reference) {
  Comparison result;
  for (size_t i = 0; i < reference.size(); ++i) {
    const float* texel = &gpu.values[i * 4];
    if (texel[3] != input.values[i * 4 + 3]) ++result.alphaChanged;
    for (int c = 0; c < 4; ++c)
      if (texel[c] == kPoison) ++result.poisoned;
    if (reference[i].ambiguous) {
      ++result.ambiguous;
      continue;
    }
    ++result.compared;
    for (int c = 0; c < 3; ++c) {
      const double expected = reference[i].value[c];
      const double error = std::abs(double(texel[c]) - expected);
      if (!(error <= kRelativeTolerance * std::abs(expected) + kAbsoluteTolerance)) ++result.mismatches;
      if (std::abs(expected) > 1e-3)
        result.maxRelativeError =
            std::max(result.maxRelativeError, std::isfinite(error) ? error / std::abs(expected) : 1e30);
    }
  }
  return result;
}

TEST_F(BlurPassGl, UnsupportedTapCountIsAnError) {
  auto pass = BlurPass::create(device(), *shaders, {Variant::Compute, 12, true});
  ASSERT_FALSE(pass.ok());
  EXPECT_EQ(pass.error().id, uint32_t(MessageId::RendererSettings));
}

class BlurVariants : public BlurPassGl, public ::testing::WithParamInterface<Variant> {};

TEST_P(BlurVariants, RadiusZeroIsTheIdentityBitForBit) {
  constexpr uint32_t kWidth = 64, kHeight = 48;
  std::vector<float> rgba = randomTexture(kWidth, kHeight, 7);
  for (size_t i = 0; i < rgba.size() / 4; ++i) {
    if (i % 5 == 0) rgba[i * 4 + 3] = 0.0f;     // uncovered
    if (i % 7 == 0) rgba[i * 4 + 3] = 1.2e-7f;  // a half subnormal: alpha x 4 texels < 1e-6
  }
  rhi::OwnedTexture source = createTexture(kWidth, kHeight, rgba, "source");
  const TexturePixels input = read(source.get(), kWidth, kHeight);
  const BlurPass::Options options{GetParam(), 16, true};
  const TexturePixels none =
      read(blur(options, source.get(), kWidth, kHeight, 0.0f, glm::vec3(1.0f)).get(), kWidth, kHeight);
  EXPECT_EQ(std::memcmp(none.values.data(), input.values.data(), input.values.size() * sizeof(float)), 0);
  // With a radius, texels of zero or tiny blur size still come back exactly.
  const TexturePixels some =
      read(blur(options, source.get(), kWidth, kHeight, 4.0f, glm::vec3(1.0f)).get(), kWidth, kHeight);
  size_t checked = 0, changed = 0;
  for (size_t i = 0; i < input.values.size() / 4; ++i) {
    if (input.values[i * 4 + 3] * 4.0f >= 1e-6f) continue;
    ++checked;
    if (std::memcmp(&some.values[i * 4], &input.values[i * 4], 4 * sizeof(float)) != 0) ++changed;
  }
  EXPECT_GT(checked, size_t(kWidth * kHeight) / 4);
  EXPECT_EQ(changed, 0u);
}

TEST_P(BlurVariants, UncoveredTapsAreDropped) {
  // A constant chart next to uncovered black, not dilated: every chart texel must keep the constant, to
  // within one half-float step (the store's rounding), as no tap that reaches the black may count.
  constexpr uint32_t kWidth = 64, kHeight = 64, kChartWidth = 40;
  const float kLight[4] = {0.25f, 0.5f, 1.0f, 1.0f};
  std::vector<float> rgba(size_t(kWidth) * kHeight * 4, 0.0f);
  for (uint32_t y = 0; y < kHeight; ++y)
    for (uint32_t x = 0; x < kChartWidth; ++x)
      std::memcpy(&rgba[(size_t(y) * kWidth + x) * 4], kLight, sizeof kLight);
  rhi::OwnedTexture source = createTexture(kWidth, kHeight, rgba, "half_plane");
  const TexturePixels out = read(
      blur({GetParam(), 32, true}, source.get(), kWidth, kHeight, 12.0f, glm::vec3(1.0f, 0.5f, 0.25f)).get(),
      kWidth, kHeight);
  size_t wrong = 0;
  for (size_t i = 0; i < rgba.size(); ++i)
    if (!(std::abs(out.values[i] - rgba[i]) <= rgba[i] / 1024.0f)) ++wrong;
  EXPECT_EQ(wrong, 0u);
}

TEST_P(BlurVariants, SumIsPreservedAwayFromTheBorders) {
  constexpr uint32_t kSize = 256;
  constexpr float kRadius = 6.0f;
  std::vector<float> rgba = randomTexture(kSize, kSize, 11);
  for (size_t i = 0; i < rgba.size() / 4; ++i) rgba[i * 4 + 3] = 1.0f;  // fully covered, constant radius
  rhi::OwnedTexture source = createTexture(kSize, kSize, rgba, "random");
  const TexturePixels input = read(source.get(), kSize, kSize);
  const TexturePixels out = read(
      blur({GetParam(), 16, true}, source.get(), kSize, kSize, kRadius, glm::vec3(1.0f, 0.37f, 0.19f)).get(),
      kSize, kSize);
  const uint32_t margin = uint32_t(std::ceil(kRadius)) + 1;  // farther than the radius from every edge
  double in[3] = {}, blurred[3] = {};
  for (uint32_t y = margin; y < kSize - margin; ++y) {
    for (uint32_t x = margin; x < kSize - margin; ++x) {
      for (int c = 0; c < 3; ++c) {
        in[c] += input.values[(size_t(y) * kSize + x) * 4 + size_t(c)];
        blurred[c] += out.values[(size_t(y) * kSize + x) * 4 + size_t(c)];
      }
    }
  }
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(blurred[c] / in[c], 1.0, 0.005) << "channel " << c;
    RecordProperty("sum_ratio_ppm_" + std::to_string(c), int(std::lround((blurred[c] / in[c] - 1.0) * 1e6)));
  }
}

TEST_P(BlurVariants, DeltaInputGivesTheKernelBack) {
  constexpr uint32_t kSize = 65, kCentre = 32;
  constexpr float kRadius = 12.0f;
  std::vector<float> rgba(size_t(kSize) * kSize * 4, 0.0f);
  for (size_t i = 0; i < rgba.size() / 4; ++i) rgba[i * 4 + 3] = 1.0f;
  for (int c = 0; c < 3; ++c) rgba[(size_t(kCentre) * kSize + kCentre) * 4 + size_t(c)] = 1.0f;
  rhi::OwnedTexture source = createTexture(kSize, kSize, rgba, "delta");
  const BlurSettings settings{kRadius, kSkinChannelScale, 32, false};
  const TexturePixels input = read(source.get(), kSize, kSize);
  const TexturePixels out = read(blur({GetParam(), settings.taps, settings.rotate}, source.get(), kSize,
                                      kSize, settings.maxRadiusTexels, settings.channelScale)
                                     .get(),
                                 kSize, kSize);
  const std::vector<ReferenceBlurTexel> reference = referenceBlur(input, settings);
  const Comparison result = compare(input, out, reference);
  EXPECT_EQ(result.mismatches, 0u);
  EXPECT_EQ(result.poisoned, 0u);
  EXPECT_EQ(result.ambiguous, 0u);
  // Spread of each channel's response: its root-mean-square distance from the delta.
  double spread[3];
  for (int c = 0; c < 3; ++c) {
    double total = 0.0, moment = 0.0;
    for (uint32_t y = 0; y < kSize; ++y) {
      for (uint32_t x = 0; x < kSize; ++x) {
        const double value = out.values[(size_t(y) * kSize + x) * 4 + size_t(c)];
        total += value;
        moment += value * (std::pow(double(x) - kCentre, 2.0) + std::pow(double(y) - kCentre, 2.0));
      }
    }
    spread[c] = std::sqrt(moment / total);
  }
  EXPECT_GT(spread[0], spread[1]);
  EXPECT_GT(spread[1], spread[2]);
  EXPECT_GT(spread[0], 0.3 * kRadius);
  RecordProperty("spread_milli_texels_red", int(std::lround(spread[0] * 1000)));
  RecordProperty("spread_milli_texels_blue", int(std::lround(spread[2] * 1000)));
}

INSTANTIATE_TEST_SUITE_P(Variants, BlurVariants, ::testing::Values(Variant::Compute, Variant::Fragment),
                         [](const auto& param) { return std::string(name(param.param)); });

// The default head's texture-space lighting with a blur-size pattern, dilated on the GPU.
struct HeadLight {
  static constexpr uint32_t kWidth = 256, kHeight = 192;
  static constexpr float kRadius = 6.0f;
  static constexpr uint32_t kBand = 8;  // ceil(kRadius) + 2
};

class BlurHead : public BlurPassGl,
                 public ::testing::WithParamInterface<std::tuple<Variant, uint32_t, bool>> {};

TEST_P(BlurHead, MatchesTheCpuReferenceEveryTexel) {
  const auto [variant, taps, rotate] = GetParam();
  const TexturePixels light = headLightWithBlurSizes(HeadLight::kWidth, HeadLight::kHeight);
  rhi::OwnedTexture source = createTexture(HeadLight::kWidth, HeadLight::kHeight, light.values, "head");
  rhi::OwnedTexture dilated = dilate(source.get(), HeadLight::kWidth, HeadLight::kHeight, HeadLight::kBand);
  const TexturePixels input = read(dilated.get(), HeadLight::kWidth, HeadLight::kHeight);
  const BlurSettings settings{HeadLight::kRadius, kSkinChannelScale, taps, rotate};
  const TexturePixels out = read(blur({variant, taps, rotate}, dilated.get(), HeadLight::kWidth,
                                      HeadLight::kHeight, settings.maxRadiusTexels, settings.channelScale)
                                     .get(),
                                 HeadLight::kWidth, HeadLight::kHeight);
  const Comparison result = compare(input, out, referenceBlur(input, settings));
  EXPECT_EQ(result.mismatches, 0u) << "max relative error " << result.maxRelativeError;
  EXPECT_EQ(result.poisoned, 0u);
  EXPECT_EQ(result.alphaChanged, 0u);
  EXPECT_LT(result.ambiguous, result.compared / 1000);
  RecordProperty("max_relative_error_ppm", int(std::lround(result.maxRelativeError * 1e6)));
  RecordProperty("ambiguous_texels", int(result.ambiguous));
}

INSTANTIATE_TEST_SUITE_P(
    Taps, BlurHead,
    ::testing::Values(std::tuple(Variant::Compute, 8u, true), std::tuple(Variant::Compute, 16u, true),
                      std::tuple(Variant::Compute, 32u, true), std::tuple(Variant::Compute, 64u, true),
                      std::tuple(Variant::Fragment, 8u, true), std::tuple(Variant::Fragment, 16u, true),
                      std::tuple(Variant::Fragment, 32u, true), std::tuple(Variant::Fragment, 64u, true),
                      std::tuple(Variant::Compute, 16u, false), std::tuple(Variant::Fragment, 16u, false)),
    [](const auto& param) {
      return std::string(name(std::get<0>(param.param))) + "_" + std::to_string(std::get<1>(param.param)) +
             "taps" + (std::get<2>(param.param) ? "" : "_unrotated");
    });

// The disc in mm on a varying, anisotropic stretch map: an ellipse in texels, per texel, as the reference.
TEST_P(BlurVariants, MatchesTheCpuReferenceOnAVaryingStretch) {
  const TexturePixels light = headLightWithBlurSizes(HeadLight::kWidth, HeadLight::kHeight);
  rhi::OwnedTexture source = createTexture(HeadLight::kWidth, HeadLight::kHeight, light.values, "head");
  rhi::OwnedTexture dilated = dilate(source.get(), HeadLight::kWidth, HeadLight::kHeight, 16);
  rhi::OwnedTexture stretch = createTexture(HeadLight::kWidth, HeadLight::kHeight,
                                            varyingStretch(HeadLight::kWidth, HeadLight::kHeight), "stretch");
  const TexturePixels input = read(dilated.get(), HeadLight::kWidth, HeadLight::kHeight);
  const TexturePixels stretchPixels = read(stretch.get(), HeadLight::kWidth, HeadLight::kHeight);
  const float radiusMm = 2.5f;  // 4 to 17 texels
  BlurSettings settings{radiusMm, kSkinChannelScale, 16, true};
  settings.stretch = &stretchPixels;
  const TexturePixels out = read(blur({GetParam(), 16, true}, dilated.get(), HeadLight::kWidth,
                                      HeadLight::kHeight, radiusMm, kSkinChannelScale, stretch.get())
                                     .get(),
                                 HeadLight::kWidth, HeadLight::kHeight);
  const Comparison result = compare(input, out, referenceBlur(input, settings));
  EXPECT_EQ(result.mismatches, 0u) << "max relative error " << result.maxRelativeError;
  EXPECT_EQ(result.poisoned, 0u);
  EXPECT_EQ(result.alphaChanged, 0u);
  EXPECT_LT(result.ambiguous, result.compared / 1000);
}

TEST_F(BlurPassGl, ComputeAndFragmentAgree) {
  const TexturePixels light = headLightWithBlurSizes(HeadLight::kWidth, HeadLight::kHeight);
  rhi::OwnedTexture source = createTexture(HeadLight::kWidth, HeadLight::kHeight, light.values, "head");
  rhi::OwnedTexture dilated = dilate(source.get(), HeadLight::kWidth, HeadLight::kHeight, HeadLight::kBand);
  const glm::vec3 scale = kSkinChannelScale;
  const TexturePixels compute = read(blur({Variant::Compute, 32, true}, dilated.get(), HeadLight::kWidth,
                                          HeadLight::kHeight, HeadLight::kRadius, scale)
                                         .get(),
                                     HeadLight::kWidth, HeadLight::kHeight);
  const TexturePixels fragment = read(blur({Variant::Fragment, 32, true}, dilated.get(), HeadLight::kWidth,
                                           HeadLight::kHeight, HeadLight::kRadius, scale)
                                          .get(),
                                      HeadLight::kWidth, HeadLight::kHeight);
  // Within one half-float step of each other (2^-10 relative), texel by texel.
  size_t differing = 0, apart = 0;
  for (size_t i = 0; i < compute.values.size(); ++i) {
    const double a = compute.values[i], b = fragment.values[i];
    if (a != b) ++differing;
    if (!(std::abs(a - b) <= std::max(std::abs(a), std::abs(b)) / 1024.0)) ++apart;
  }
  EXPECT_EQ(apart, 0u);
  RecordProperty("differing_values", int(differing));
}

}  // namespace
}  // namespace dermis::test
