// The compute texture-space chain's plan on the mock RHI: the compute light serves by default and says so,
// the dilation is left out with why, the texel -> surface map's buffers are planned (and the live bytes match
// the plan), the map is built and written once per light-texture size, and the raster chain serves where the
// settings or the device ask for it, the plan saying why.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "dermis/default_scene.h"
#include "dermis/frame_plan.h"
#include "dermis/renderer.h"
#include "dermis/rhi/mock/mock_device.h"
#include "dermis/rhi/owned.h"

namespace dermis {
namespace {

using namespace rhi::mock;

constexpr uint32_t kTarget = 64;
constexpr uint32_t kLight = 128;

struct ComputeChainOnMock : ::testing::Test {
  void SetUp() override { start({}); }

  void start(const MockDeviceDesc& desc, uint32_t lightSize = kLight) {
    renderer.reset();
    color = {};
    depth = {};
    device = createMockDevice(desc);
    auto made = Renderer::create(*device);
    ASSERT_TRUE(made.ok()) << made.error().describe();
    renderer = std::move(made.value());
    color = rhi::OwnedTexture(
        *device, device
                     ->createTexture({kTarget, kTarget, 1, rhi::Format::RGBA16F,
                                      rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Sampled, "color"})
                     .value());
    depth = rhi::OwnedTexture(*device, device
                                           ->createTexture({kTarget, kTarget, 1, rhi::Format::D32F,
                                                            rhi::TextureUsage::DepthTarget, "depth"})
                                           .value());
    camera.position = {0.0f, 0.0f, 0.6f};
    camera.view = glm::lookAt(camera.position, glm::vec3(0.0f), glm::vec3(0, 1, 0));
    camera.projection = glm::perspectiveRH_ZO(glm::radians(30.0f), 1.0f, 0.01f, 100.0f);
    lights = makeDefaultLights();
    CharacterDesc head;
    head.name = "head";
    head.cage = makeDefaultHeadCage();
    head.subdivision.level = 1;
    head.material = makeDefaultHeadMaterial(32);
    head.lightTextureWidth = head.lightTextureHeight = lightSize;
    auto id = renderer->addCharacter(head);
    ASSERT_TRUE(id.ok()) << id.error().describe();
    character = id.value();
  }

  FrameTarget target() const {
    return {color.get(), rhi::Format::RGBA16F, depth.get(), kTarget, kTarget, true, glm::vec4(0, 0, 0, 1)};
  }

  // Plans and records one frame; the top-level pass labels recorded, and the plan.
  FramePlan record(std::vector<std::string>* passes = nullptr) {
    auto plan = renderer->plan(camera, lights, settings, target());
    EXPECT_TRUE(plan.ok()) << plan.error().describe();
    device->clearCalls();
    auto list = device->createCommandList();
    EXPECT_TRUE(list.ok());
    auto recorded = renderer->recordFrame(*list.value(), camera, lights, settings, target());
    EXPECT_TRUE(recorded.ok()) << recorded.error().describe();
    EXPECT_TRUE(device->submit(*list.value()).ok());
    EXPECT_TRUE(device->faults().empty()) << device->dumpFaults();
    if (passes)
      for (const BeginDebugLabelCall* call : device->callsOf<BeginDebugLabelCall>())
        if (call->label.starts_with("dermis.") && !call->label.starts_with("dermis.character."))
          passes->push_back(call->label.substr(0, call->label.find('+')));
    return plan.ok() ? plan.value() : FramePlan{};
  }

  // Bytes written into the character's map buffers by the last record().
  uint64_t mapBytesWritten() const {
    uint64_t bytes = 0;
    for (const WriteBufferCall* call : device->callsOf<WriteBufferCall>())
      if (call->buffer.name.starts_with("head.texel_map")) bytes += call->size;
    return bytes;
  }

  std::unique_ptr<MockDevice> device;
  std::unique_ptr<Renderer> renderer;
  CharacterId character;
  rhi::OwnedTexture color, depth;
  Camera camera;
  std::vector<Light> lights;
  RenderSettings settings;
};

const PlannedResource* resource(const CharacterPlan& plan, const std::string& name) {
  for (const PlannedResource& r : plan.resources)
    if (r.name == name) return &r;
  return nullptr;
}

TEST_F(ComputeChainOnMock, TheComputeLightServesByDefaultAndTheDilationIsLeftOut) {
  std::vector<std::string> passes;
  const FramePlan plan = record(&passes);
  ASSERT_EQ(plan.characters.size(), 1u);
  const CharacterPlan& p = plan.characters[0];
  EXPECT_EQ(p.pass(PlannedPass::TextureLight).variant, "texture_light.compute+shadows+blur_size_map+pcf8");
  EXPECT_TRUE(p.pass(PlannedPass::TextureLight).declined.empty());
  EXPECT_FALSE(p.runs(PlannedPass::Dilation));
  EXPECT_NE(p.pass(PlannedPass::Dilation).omittedBecause.find("dilated already"), std::string::npos)
      << p.pass(PlannedPass::Dilation).omittedBecause;
  EXPECT_FALSE(p.keepsDilated);
  EXPECT_GE(p.dilationBandTexels, 2u);  // the map's gutter band
  EXPECT_EQ(p.pass(PlannedPass::Stretch).variant, "stretch.compute");
  EXPECT_TRUE(p.runs(PlannedPass::Blur));
  EXPECT_EQ(passes, (std::vector<std::string>{"dermis.shadow", "dermis.texture_light_compute",
                                              "dermis.stretch.compute", "dermis.blur", "dermis.final"}));
  EXPECT_TRUE(std::find(plan.shaderVariants.begin(), plan.shaderVariants.end(),
                        "texture_light.comp[DERMIS_SHADOWS 1,DERMIS_PCF_TAPS 8,DERMIS_BLUR_SIZE_MAP 1]") !=
              plan.shaderVariants.end())
      << describe(plan);
  const std::string text = describe(plan);
  EXPECT_NE(text.find("+ texture_light [texture_light.compute+shadows+blur_size_map+pcf8]"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("- dilation: the compute light texture is dilated already"), std::string::npos) << text;
}

TEST_F(ComputeChainOnMock, TheMapsBuffersArePlannedAndNothingOfTheRasterChainIsKept) {
  const FramePlan plan = record();
  const CharacterPlan& p = plan.characters[0];
  const PlannedResource* texels = resource(p, "head.texel_map");
  const PlannedResource* triangles = resource(p, "head.texel_map.triangles");
  const PlannedResource* tiles = resource(p, "head.texel_map.tiles");
  ASSERT_TRUE(texels && triangles && tiles) << describe(plan);
  EXPECT_TRUE(texels->isBuffer);
  EXPECT_EQ(texels->bytes, uint64_t(kLight) * kLight * 8);
  EXPECT_EQ(tiles->bytes, (1 + uint64_t(kLight / 8) * (kLight / 8)) * 4);
  EXPECT_GT(triangles->bytes, 0u);
  EXPECT_EQ(triangles->bytes % 12, 0u);
  for (const char* absent : {"head.dilated", "head.seeds.ping", "head.seeds.pong", "head.stretch_raw"})
    EXPECT_EQ(resource(p, absent), nullptr) << absent;
  // The live resources are the plan's, byte for byte.
  uint64_t live = 0;
  for (const rhi::TextureDesc& desc : device->liveTextures())
    if (desc.debugName.starts_with("head.") || desc.debugName == "dermis.shadow")
      live += rhi::textureLevelBytes(desc.format, desc.width, desc.height);
  for (const rhi::BufferDesc& desc : device->liveBuffers())
    if (desc.debugName.starts_with("head.texel_map")) live += desc.size;
  EXPECT_EQ(live, plan.resourceBytes());
  // The map was written into them: every texel and triangle, the counted list of some of the tiles.
  const uint64_t written = mapBytesWritten();
  EXPECT_GT(written, texels->bytes + triangles->bytes + 4);
  EXPECT_LE(written, texels->bytes + triangles->bytes + tiles->bytes);
}

TEST_F(ComputeChainOnMock, TheMapIsBuiltOncePerLightTextureSize) {
  settings.reuseUnchangedLighting = false;
  record();
  const uint64_t first = mapBytesWritten();
  EXPECT_GT(first, uint64_t(kLight) * kLight * 8);
  record();
  EXPECT_EQ(mapBytesWritten(), 0u) << "re-lighting the same size writes no map";
  // A wider band (a wider profile) is a new gutter: the map is rebuilt and written into the same buffers.
  settings.profile = DiffusionProfile::burley({2.0, 1.0, 0.5});
  const FramePlan wider = record();
  EXPECT_GT(mapBytesWritten(), uint64_t(kLight) * kLight * 8) << describe(wider);
}

TEST_F(ComputeChainOnMock, RasterServesWhenTheSettingsAskAndThePlanSaysWhy) {
  settings.textureLightImplementation = RenderSettings::TextureLightImplementation::Raster;
  std::vector<std::string> passes;
  const FramePlan plan = record(&passes);
  const CharacterPlan& p = plan.characters[0];
  EXPECT_EQ(p.pass(PlannedPass::TextureLight).variant, "texture_light+shadows+blur_size_map+pcf8");
  EXPECT_EQ(p.pass(PlannedPass::TextureLight).declined,
            (std::vector<std::string>{
                "texture_light.compute: RenderSettings::textureLightImplementation is Raster"}));
  EXPECT_TRUE(p.runs(PlannedPass::Dilation));
  EXPECT_EQ(resource(p, "head.texel_map"), nullptr);
  EXPECT_NE(describe(plan).find("not texture_light.compute: RenderSettings::textureLightImplementation is "
                                "Raster"),
            std::string::npos)
      << describe(plan);
  EXPECT_TRUE(std::find(passes.begin(), passes.end(), "dermis.dilation") != passes.end());
  // Back to compute: the dilation's scratch goes, the map's buffers come.
  settings.textureLightImplementation = RenderSettings::TextureLightImplementation::Compute;
  const FramePlan back = record();
  EXPECT_FALSE(back.characters[0].runs(PlannedPass::Dilation));
  EXPECT_TRUE(back.characters[0].runs(PlannedPass::TextureLight)) << "the switch re-lights";
  EXPECT_NE(resource(back.characters[0], "head.texel_map"), nullptr);
}

// The default head (level 1, the default blur's band) at the light-texture sizes a close-up uses: the share
// of 8 x 8 tiles the light and stretch passes never dispatch.
TEST_F(ComputeChainOnMock, EmptyTilesOfTheDefaultHeadAreNotListed) {
  for (uint32_t size : {1024u, 2048u}) {
    start({}, size);
    const FramePlan plan = record();
    uint64_t listBytes = 0;
    for (const WriteBufferCall* call : device->callsOf<WriteBufferCall>())
      if (call->buffer.name == "head.texel_map.tiles") listBytes = call->size;
    const uint64_t total = uint64_t(size / 8) * (size / 8), listed = listBytes / 4 - 1;
    const double skipped = 1.0 - double(listed) / double(total);
    std::printf("  %u^2, band %u texels: %llu of %llu tiles listed, %.1f%% skipped\n", size,
                plan.characters[0].dilationBandTexels, (unsigned long long)listed, (unsigned long long)total,
                100.0 * skipped);
    EXPECT_GT(listBytes, 4u);
    EXPECT_GT(skipped, 0.05) << size;
  }
}

// A map past the storage-buffer range every device addresses (2^27 bytes: 4096² texels) is not built: that
// character takes the raster chain, the plan saying why.
TEST_F(ComputeChainOnMock, RasterServesACharacterWhoseMapWouldPassTheStorageBufferRange) {
  start({}, 8192);
  auto plan = renderer->plan(camera, lights, settings, target());
  ASSERT_TRUE(plan.ok()) << plan.error().describe();
  const CharacterPlan& p = plan.value().characters[0];
  EXPECT_EQ(p.pass(PlannedPass::TextureLight).variant, "texture_light+shadows+blur_size_map+pcf8");
  EXPECT_EQ(
      p.pass(PlannedPass::TextureLight).declined,
      (std::vector<std::string>{"texture_light.compute: the 8192x8192 texel map takes 512 MiB, past the "
                                "128 MiB a storage buffer is sure to address"}));
  EXPECT_TRUE(p.runs(PlannedPass::Dilation));
  EXPECT_EQ(resource(p, "head.texel_map"), nullptr);
}

TEST_F(ComputeChainOnMock, RasterServesWhereTheDevicesGroupsCannotHoldATile) {
  MockDeviceDesc small;
  small.info.maxComputeGroupSize = 32;
  start(small);
  auto plan = renderer->plan(camera, lights, settings, target());
  ASSERT_TRUE(plan.ok()) << plan.error().describe();
  const PassPlan& light = plan.value().characters[0].pass(PlannedPass::TextureLight);
  EXPECT_EQ(light.variant, "texture_light+shadows+blur_size_map+pcf8");
  ASSERT_EQ(light.declined.size(), 1u);
  EXPECT_EQ(light.declined[0],
            "texture_light.compute: the device's compute groups hold 32 threads, a tile needs 64");
}

}  // namespace
}  // namespace dermis
