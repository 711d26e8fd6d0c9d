// Renderer::recordFrame on the mock RHI: the recorded stream holds the passes the settings ask for, in order,
// with zero validation faults, and leaves out what they switch off.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dermis/default_scene.h"
#include "dermis/renderer.h"
#include "dermis/rhi/mock/mock_device.h"
#include "dermis/rhi/owned.h"

namespace dermis {
namespace {

using rhi::mock::BeginDebugLabelCall;

// The raster chain (texture-space lighting drawn in UV space, then dilated), whose passes these tests list;
// the compute chain's stream is tested in compute_chain_plan_mock_test.cpp.
RenderSettings rasterChain() {
  RenderSettings settings;
  settings.textureLightImplementation = RenderSettings::TextureLightImplementation::Raster;
  return settings;
}

struct FrameOnMock : ::testing::Test {
  void SetUp() override {
    device = rhi::mock::createMockDevice();
    auto made = Renderer::create(*device);
    ASSERT_TRUE(made.ok()) << made.error().describe();
    renderer = std::move(made.value());
    CharacterDesc desc;
    desc.name = "head";
    desc.cage = makeDefaultHeadCage();
    desc.subdivision.level = 1;
    desc.material = makeDefaultHeadMaterial(64);
    desc.lightTextureWidth = desc.lightTextureHeight = 128;
    auto id = renderer->addCharacter(desc);
    ASSERT_TRUE(id.ok()) << id.error().describe();
    character = id.value();
    color = rhi::OwnedTexture(
        *device, device
                     ->createTexture({64, 64, 1, rhi::Format::RGBA16F,
                                      rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Sampled, "color"})
                     .value());
    depth = rhi::OwnedTexture(
        *device,
        device->createTexture({64, 64, 1, rhi::Format::D32F, rhi::TextureUsage::DepthTarget, "depth"})
            .value());
  }

  // The top-level pass labels of one recorded frame, in order.
  std::vector<std::string> recordFrame(const RenderSettings& settings) {
    device->clearCalls();
    auto list = device->createCommandList();
    EXPECT_TRUE(list.ok());
    Camera camera;
    camera.position = {0.0f, 0.0f, 0.6f};
    const FrameTarget target{color.get(), rhi::Format::RGBA16F, depth.get(), 64, 64,
                             true,        glm::vec4(0, 0, 0, 1)};
    const std::vector<Light> lights = makeDefaultLights();
    auto recorded = renderer->recordFrame(*list.value(), camera, lights, settings, target);
    EXPECT_TRUE(recorded.ok()) << recorded.error().describe();
    auto submitted = device->submit(*list.value());
    EXPECT_TRUE(submitted.ok()) << (submitted.ok() ? "" : submitted.error().describe());
    EXPECT_TRUE(device->faults().empty()) << device->dumpFaults();
    std::vector<std::string> labels;
    for (const BeginDebugLabelCall* call : device->callsOf<BeginDebugLabelCall>())
      if (call->label.rfind("dermis.", 0) == 0 && call->label.rfind("dermis.character.", 0) != 0)
        labels.push_back(call->label.substr(0, call->label.find('+')));
    return labels;
  }

  std::unique_ptr<rhi::mock::MockDevice> device;
  std::unique_ptr<Renderer> renderer;
  CharacterId character;
  rhi::OwnedTexture color, depth;
};

TEST_F(FrameOnMock, FullFrameRecordsEveryPassInOrderWithoutFaults) {
  // The first frame also makes the static character's stretch map (rasterised, then dilated with the seeds
  // the light's dilation left); later frames reuse it.
  const std::vector<std::string> first{"dermis.shadow",  "dermis.texture_light",    "dermis.dilation",
                                       "dermis.stretch", "dermis.dilation.resolve", "dermis.blur",
                                       "dermis.final"};
  EXPECT_EQ(recordFrame(rasterChain()), first);
  const std::vector<std::string> expected{"dermis.shadow", "dermis.texture_light", "dermis.dilation",
                                          "dermis.blur", "dermis.final"};
  RenderSettings relit = rasterChain();
  relit.reuseUnchangedLighting = false;
  EXPECT_EQ(recordFrame(relit), expected);
  EXPECT_TRUE(renderer->debugTexture(character, DebugView::ShadowMap).ok());
}

// Every kernel records without faults; the separable ones as the Gaussian chain. The stretch map is made
// again only when the transform or the dilation band changes.
TEST_F(FrameOnMock, EveryBlurKernelRecordsAndTheStretchMapIsRemadeOnlyWhenStale) {
  RenderSettings settings = rasterChain();
  settings.shadows = false;
  ASSERT_FALSE(recordFrame(settings).empty());
  auto count = [](const std::vector<std::string>& labels, const char* label) {
    return std::count(labels.begin(), labels.end(), std::string(label));
  };
  for (BlurKernel kernel :
       {BlurKernel::SeparableSumOfGaussians, BlurKernel::SeparableGaussian, BlurKernel::PoissonDisc}) {
    settings.blurKernel = kernel;
    const std::vector<std::string> labels = recordFrame(settings);
    const bool separable = kernel != BlurKernel::PoissonDisc;
    EXPECT_EQ(count(labels, "dermis.gaussian_blur"), separable ? 1 : 0) << blurKernelName(kernel);
    EXPECT_EQ(count(labels, "dermis.blur"), separable ? 0 : 1) << blurKernelName(kernel);
  }
  settings.blurKernel = BlurKernel::PoissonDisc;
  EXPECT_EQ(count(recordFrame(settings), "dermis.stretch"), 0);
  ASSERT_TRUE(renderer->setTransform(character, glm::mat4(1.0f)).ok());  // unchanged: still fresh
  EXPECT_EQ(count(recordFrame(settings), "dermis.stretch"), 0);
  ASSERT_TRUE(renderer->setTransform(character, glm::mat4(2.0f)).ok());
  EXPECT_EQ(count(recordFrame(settings), "dermis.stretch"), 1);
  settings.profile = DiffusionProfile::burley({2.0, 1.0, 0.5});  // a wider reach: a wider band
  EXPECT_EQ(count(recordFrame(settings), "dermis.stretch"), 1);
  // Bad settings are errors, before anything is recorded.
  settings.gaussianTaps = 4;
  settings.blurKernel = BlurKernel::SeparableGaussian;
  auto list = device->createCommandList();
  ASSERT_TRUE(list.ok());
  const FrameTarget target{color.get(), rhi::Format::RGBA16F, depth.get(), 64, 64, true, glm::vec4(1)};
  const Status status = renderer->recordFrame(*list.value(), Camera{}, {}, settings, target);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().id, uint32_t(MessageId::KernelSettings));
}

TEST_F(FrameOnMock, MillimetresPerUnitIsValidated) {
  for (float bad : {0.0f, -1.0f, std::nanf(""), INFINITY}) {
    CharacterDesc desc;
    desc.cage = makeDefaultHeadCage();
    desc.millimetresPerUnit = bad;
    auto added = renderer->addCharacter(desc);
    ASSERT_FALSE(added.ok());
    EXPECT_EQ(added.error().id, uint32_t(MessageId::KernelMillimetresPerUnit));
  }
}

TEST_F(FrameOnMock, SwitchedOffFeaturesAreNotRecordedAndTheShadowMapIsFreed) {
  ASSERT_FALSE(recordFrame(rasterChain()).empty());
  const uint64_t withShadows = device->liveTextureBytes();
  RenderSettings settings = rasterChain();
  settings.shadows = false;
  settings.dilation = false;
  settings.blur = false;
  // No blur: the final pass lights directly, and the light texture and its copies go with the shadow map.
  const std::vector<std::string> expected{"dermis.final"};
  EXPECT_EQ(recordFrame(settings), expected);
  EXPECT_EQ(withShadows - device->liveTextureBytes(),
            rhi::textureLevelBytes(rhi::Format::D32F, 1024, 1024) +
                5 * rhi::textureLevelBytes(rhi::Format::RGBA16F, 128, 128));  // + the two stretch maps
  EXPECT_FALSE(renderer->debugTexture(character, DebugView::ShadowMap).ok());
}

}  // namespace
}  // namespace dermis
