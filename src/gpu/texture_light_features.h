// The keys texture-space lighting is compiled and looked up by: which optional terms a variant compiles in,
// and the key light's shadow map with how to test against it. The texture-light pass and the final pass's
// direct lighting take them, and the frame facts decide them once a frame, so they sit below all three.
#pragma once

#include <array>
#include <cstdint>

#include "dermis/rhi/handles.h"
#include "model/shadow_fit.h"

namespace dermis {

// PCF tap counts a variant can compile in (DERMIS_PCF_TAPS); ShadowLookup::pcfTaps rounds up to the next one.
inline constexpr std::array<uint32_t, 5> kShadowPcfTapCounts = {1, 4, 8, 16, 32};

// The smallest of kShadowPcfTapCounts >= taps (the largest for more).
uint32_t supportedShadowPcfTaps(uint32_t taps);

// The feature key: which optional terms a pipeline variant compiles in.
struct TextureLightFeatures {
  bool shadows = false;         // DERMIS_SHADOWS
  bool forwardScatter = false;  // DERMIS_FORWARD_SCATTER
  bool blurSizeMap = false;     // DERMIS_BLUR_SIZE_MAP
  uint32_t pcfTaps = 1;         // DERMIS_PCF_TAPS, one of kShadowPcfTapCounts; ignored without shadows
  uint32_t index() const;       // 0 .. 8 * kShadowPcfTapCounts.size() - 1, unique per distinct variant
  friend bool operator==(TextureLightFeatures a, TextureLightFeatures b) { return a.index() == b.index(); }
};

// The key light's shadow map and how to test against it.
struct ShadowLookup {
  rhi::TextureHandle map;       // ShadowPass::kDepthFormat, Sampled usage; null: no shadows
  ShadowProjection projection;  // the one the map was rendered with (fitShadowProjection)
  uint32_t size = 0;            // texels along each side of `map`
  // Normal offset k in shadow-map texels (see shadow.glsl). A bilinear lookup reads texel centres up to
  // sqrt(2) texels away across the surface's slope, PCF taps pcfRadiusTexels more, and k must exceed that
  // reach to keep grazing surfaces free of acne: the default suits one tap; use k >= pcfRadiusTexels + 1.5
  // with PCF.
  float normalOffsetTexels = 2.0f;
  float depthBias = 1e-4f;  // subtracted from the reference depth (clip depth, [0, 1])
  // 1 = one hardware-filtered (bilinear PCF) lookup; otherwise rounded up to one of kShadowPcfTapCounts (at
  // most 32), which the variant compiles in.
  uint32_t pcfTaps = 1;
  float pcfRadiusTexels = 1.0f;   // disc radius of taps > 1
  float faceShadowFactor = 1.0f;  // lit = mix(1, visibility, factor); clamped to [0, 1], NaN counts as 0
};

}  // namespace dermis
