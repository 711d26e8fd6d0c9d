// The compute texture-space lighting pass against the raster pass on OpenGL (llvmpipe); what is compared and
// how closely is in texture_light_compute_support.h. The same checks run on Vulkan (lavapipe) in
// tests/vulkan/texture_light_compute_test.cpp.
#include <gtest/gtest.h>

#include "checked_gl_device.h"
#include "texture_light_compute_support.h"

namespace dermis {
namespace {

struct ComputeLightGl : ::testing::Test {
  void SetUp() override {
    auto created = test::createCheckedGlDevice();
    ASSERT_TRUE(created.ok()) << created.error().describe();
    gl = std::move(created.value());
    harness.emplace();
    harness->setUp(*gl.device);
  }
  egl::HeadlessGl gl;
  std::optional<test::ComputeLightHarness> harness;  // after the device: destroyed before it
};

TEST_F(ComputeLightGl, MatchesTheRasterPassOnEveryTexelBothCover) {
  harness->expectComputeMatchesRaster();
}

TEST_F(ComputeLightGl, GutterTexelsLightTheExtrapolatedSurface) {
  harness->expectGutterLightsTheExtrapolatedSurface();
}

TEST_F(ComputeLightGl, EmptyTilesAreNotDispatched) {
  harness->expectEmptyTilesAreUntouched();
}

TEST_F(ComputeLightGl, AnUnpreparedVariantFailsTheList) {
  harness->expectAnUnpreparedVariantFailsTheList();
}

}  // namespace
}  // namespace dermis
