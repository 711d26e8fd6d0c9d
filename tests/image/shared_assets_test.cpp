// The Lee Perry-Smith head's maps (../shared/assets, see its README) read at their documented sizes.
#include <algorithm>
#include <array>

#include <gtest/gtest.h>

#include "dermis/image.h"
#include "image_test_util.h"

namespace dermis::image {
namespace {

constexpr const char* kHead = "lee-perry-smith-head/";

Image readAsset(const std::string& name) {
  Result<Image> image = readImage(dermis::test::assetPath(kHead + name));
  EXPECT_TRUE(image.ok()) << image.error().describe();
  return image.ok() ? std::move(image).value() : Image{};
}

std::array<double, 4> channelMeans(const Image& image) {
  std::array<double, 4> sums{};
  for (size_t i = 0; i < image.pixels.size(); ++i) sums[i % image.channels] += image.pixels[i];
  for (double& s : sums) s /= double(image.width) * image.height;
  return sums;
}

TEST(SharedAssets, ColourMapIsSrgb1024) {
  DERMIS_REQUIRE_ASSET("lee-perry-smith-head/Map-COL.jpg");
  const std::string printed = test::stderrOf([] {
    const Image colour = readAsset("Map-COL.jpg");
    EXPECT_EQ(colour.width, 1024u);
    EXPECT_EQ(colour.height, 1024u);
    EXPECT_EQ(colour.channels, 3u);
    EXPECT_TRUE(colour.srgb);
    const auto [minIt, maxIt] = std::minmax_element(colour.pixels.begin(), colour.pixels.end());
    EXPECT_GE(*minIt, 0.f);
    EXPECT_LE(*maxIt, 1.f);
    EXPECT_GT(*maxIt - *minIt, 0.5f) << "a photo, not a flat fill";
  });
  EXPECT_EQ(printed, "");
}

TEST(SharedAssets, NormalAndSpecularMapsMatchTheReadme) {
  DERMIS_REQUIRE_ASSET("lee-perry-smith-head/Infinite-Level_02_Tangent_SmoothUV.jpg");
  DERMIS_REQUIRE_ASSET("lee-perry-smith-head/Map-SPEC.jpg");
  const Image normals = readAsset("Infinite-Level_02_Tangent_SmoothUV.jpg");
  ASSERT_EQ(normals.width, 1024u);
  ASSERT_EQ(normals.height, 1024u);
  ASSERT_EQ(normals.channels, 3u);
  const auto n = channelMeans(normals);  // README: mean about (127, 127, 253)
  EXPECT_NEAR(n[0] * 255.0, 127.0, 3.0);
  EXPECT_NEAR(n[1] * 255.0, 127.0, 3.0);
  EXPECT_NEAR(n[2] * 255.0, 253.0, 3.0);

  const Image specular = readAsset("Map-SPEC.jpg");
  ASSERT_EQ(specular.width, 1024u);
  ASSERT_EQ(specular.height, 1024u);
  EXPECT_NEAR(channelMeans(specular)[0] * 255.0, 64.0, 4.0);  // README: mean about 64/255
}

TEST(SharedAssets, ProgressiveDisplacementJpegIs4096Grey) {
  DERMIS_REQUIRE_ASSET("lee-perry-smith-head/Infinite-Level_02_Disp_NoSmoothUV-4096.jpg");
  const std::string name = "Infinite-Level_02_Disp_NoSmoothUV-4096.jpg";
  const Image fromFile = readAsset(name);
  EXPECT_EQ(fromFile.width, 4096u);
  EXPECT_EQ(fromFile.height, 4096u);
  EXPECT_EQ(fromFile.channels, 1u);
  const auto [minIt, maxIt] = std::minmax_element(fromFile.pixels.begin(), fromFile.pixels.end());
  EXPECT_GT(*maxIt - *minIt, 0.25f) << "a height field, not a flat fill";

  Result<Image> fromMemory =
      readImageFromMemory(test::readBytes(dermis::test::assetPath(kHead + name)), name);
  ASSERT_TRUE(fromMemory.ok()) << fromMemory.error().describe();
  EXPECT_EQ(fromMemory->pixels, fromFile.pixels);
}

}  // namespace
}  // namespace dermis::image
