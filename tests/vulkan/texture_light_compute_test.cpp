// The compute texture-space lighting pass against the raster pass on Vulkan (lavapipe, validated), from the
// SPIR-V variants built at build time; what is compared and how closely is in
// tests/plugin/texture_light_compute_support.h, whose checks also run on OpenGL.
#include <optional>

#include "texture_light_compute_support.h"
#include "vulkan_test_support.h"

namespace dermis::vulkan_test {
namespace {

class ComputeLightVulkan : public VulkanBackend {
 protected:
  void SetUp() override {
    VulkanBackend::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    harness.emplace();
    harness->setUp(dev());
  }
  // The harness's resources go before the device, which VulkanBackend::TearDown destroys.
  void TearDown() override {
    harness.reset();
    VulkanBackend::TearDown();
  }
  std::optional<test::ComputeLightHarness> harness;
};

TEST_F(ComputeLightVulkan, MatchesTheRasterPassOnEveryTexelBothCover) {
  harness->expectComputeMatchesRaster();
}

TEST_F(ComputeLightVulkan, GutterTexelsLightTheExtrapolatedSurface) {
  harness->expectGutterLightsTheExtrapolatedSurface();
}

TEST_F(ComputeLightVulkan, EmptyTilesAreNotDispatched) {
  harness->expectEmptyTilesAreUntouched();
}

TEST_F(ComputeLightVulkan, AnUnpreparedVariantFailsTheList) {
  harness->expectAnUnpreparedVariantFailsTheList();
}

}  // namespace
}  // namespace dermis::vulkan_test
