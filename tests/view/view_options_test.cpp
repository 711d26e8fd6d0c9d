// dermis-view's command line: defaults, every option, and the errors a script would hit.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "options.h"

namespace dermis::view {
namespace {

Result<Options> parse(std::vector<std::string> args) {
  return parseOptions(args);
}

TEST(ViewOptions, DefaultsShowTheDefaultHeadInA720pWindowUntilClosed) {
  auto options = parse({});
  ASSERT_TRUE(options.ok()) << options.error().describe();
  EXPECT_TRUE(options->scene.empty());
  EXPECT_EQ(options->width, 1280u);
  EXPECT_EQ(options->height, 720u);
  EXPECT_EQ(options->level, 2u);
  EXPECT_EQ(options->frames, 0u);
  EXPECT_TRUE(options->screenshot.empty());
  EXPECT_EQ(options->view, ViewMode::Final);
  EXPECT_FALSE(options->flipUv);
  EXPECT_EQ(options->backend, Backend::Gl);
  EXPECT_FALSE(options->validate);
}

TEST(ViewOptions, ParsesEveryOption) {
  auto options = parse({"head.glb", "--flip-uv", "--material", "head.dermis.json", "--level", "0", "--size",
                        "640x360", "--frames", "5", "--screenshot", "out.png", "--view", "shadow-map",
                        "--backend", "vulkan", "--validate"});
  ASSERT_TRUE(options.ok()) << options.error().describe();
  EXPECT_EQ(options->scene, "head.glb");
  EXPECT_TRUE(options->flipUv);
  EXPECT_EQ(options->material, "head.dermis.json");
  EXPECT_EQ(options->level, 0u);
  EXPECT_EQ(options->width, 640u);
  EXPECT_EQ(options->height, 360u);
  EXPECT_EQ(options->frames, 5u);
  EXPECT_EQ(options->screenshot, "out.png");
  EXPECT_EQ(options->view, ViewMode::ShadowMap);
  EXPECT_EQ(options->backend, Backend::Vulkan);
  EXPECT_TRUE(options->validate);
}

TEST(ViewOptions, BackendGlIsTheDefaultNamedOrNot) {
  auto options = parse({"--backend", "gl"});
  ASSERT_TRUE(options.ok()) << options.error().describe();
  EXPECT_EQ(options->backend, Backend::Gl);
}

TEST(ViewOptions, AcceptsEveryViewName) {
  for (size_t i = 0; i < std::size(kViewModeNames); ++i) {
    auto options = parse({"--view", kViewModeNames[i]});
    ASSERT_TRUE(options.ok()) << options.error().describe();
    EXPECT_EQ(options->view, ViewMode(i));
  }
}

TEST(ViewOptions, RejectsBadValuesNamingThem) {
  struct Case {
    std::vector<std::string> args;
    std::string named;  // what the message must quote
  };
  const Case cases[] = {
      {{"--size", "640"}, "'640'"},
      {{"--size", "0x360"}, "'0x360'"},
      {{"--size", "640x360x2"}, "'640x360x2'"},
      {{"--level", "7"}, "'7'"},
      {{"--level", "-1"}, "'-1'"},
      {{"--frames", "0"}, "'0'"},
      {{"--frames", "many"}, "'many'"},
      {{"--view", "normals"}, "'normals'"},
      {{"--screenshot"}, "--screenshot needs a value"},
      {{"--bogus"}, "'--bogus'"},
      {{"a.glb", "b.glb"}, "'b.glb'"},
      {{"--material", "m.json"}, "--material"},
      {{"--backend", "metal"}, "'metal'"},
      {{"--backend"}, "--backend needs a value"},
      {{"--validate"}, "--validate applies to --backend vulkan"},
  };
  for (const Case& c : cases) {
    auto options = parse(c.args);
    ASSERT_FALSE(options.ok()) << c.named;
    EXPECT_EQ(options.error().code, ErrorCode::InvalidArgument);
    EXPECT_NE(options.error().message.find(c.named), std::string::npos) << options.error().message;
  }
}

TEST(ViewOptions, HelpIsAnOptionLikeAnyOther) {
  auto options = parse({"--help"});
  ASSERT_TRUE(options.ok());
  EXPECT_TRUE(options->help);
  EXPECT_NE(std::string(usage()).find("--screenshot"), std::string::npos);
}

}  // namespace
}  // namespace dermis::view
