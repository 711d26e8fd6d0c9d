// recordFrame's work grows linearly with the character count: on the mock RHI, a steady frame of 16 heads
// records at most about 16 times the calls (commands and device calls, allocations among them) of one head,
// static and animated, and the same number every frame. Counted, not timed, so the test is deterministic.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "dermis/default_scene.h"
#include "dermis/renderer.h"
#include "dermis/rhi/mock/mock_device.h"
#include "dermis/rhi/owned.h"

namespace dermis {
namespace {

constexpr uint32_t kTarget = 64;
constexpr uint32_t kLight = 64;
constexpr uint32_t kWarmUpFrames = 3;  // the first full frame, then static frames reuse its lighting

glm::mat4 pose(uint32_t frame, uint32_t character) {
  const float angle = 0.05f * std::sin(0.3f * float(frame) + float(character));
  return glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0.0f, 1.0f, 0.0f));
}

struct FrameCounts {
  size_t calls = 0;                    // everything the mock recorded during recordFrame of one frame
  size_t callsOfAnother = 0;           // the same for the frame after it
  rhi::mock::LiveObjectCounts before;  // live objects before and after the steady frames
  rhi::mock::LiveObjectCounts after;
};

FrameCounts countSteadyFrames(uint32_t characters, bool animated) {
  auto device = rhi::mock::createMockDevice();
  auto color = rhi::own(*device, device->createTexture({kTarget, kTarget, 1, rhi::Format::RGBA16F,
                                                        rhi::TextureUsage::RenderTarget, "color"}));
  auto depth = rhi::own(*device, device->createTexture({kTarget, kTarget, 1, rhi::Format::D32F,
                                                        rhi::TextureUsage::DepthTarget, "depth"}));
  EXPECT_TRUE(color.ok() && depth.ok());
  const FrameTarget target{color->get(), rhi::Format::RGBA16F, depth->get(), kTarget, kTarget,
                           true,         glm::vec4(0)};
  auto renderer = Renderer::create(*device);
  EXPECT_TRUE(renderer.ok());
  const ControlMesh cage = makeDefaultHeadCage();
  std::vector<CharacterId> ids;
  for (uint32_t i = 0; i < characters; ++i) {
    CharacterDesc desc;
    desc.name = "head" + std::to_string(i);
    desc.cage = cage;
    desc.cage.joints.assign(cage.positions.size(), glm::uvec4(0));
    desc.cage.weights.assign(cage.positions.size(), glm::vec4(1, 0, 0, 0));
    desc.jointCount = 1;
    desc.material = makeDefaultHeadMaterial(32);
    desc.lightTextureWidth = desc.lightTextureHeight = kLight;
    desc.modelToWorld = glm::translate(
        glm::mat4(1.0f), glm::vec3(0.3f * (float(i % 4) - 1.5f), 0.3f * (float(i / 4) - 1.5f), 0));
    auto id = (*renderer)->addCharacter(desc);
    EXPECT_TRUE(id.ok()) << id.error().describe();
    const glm::mat4 rest = pose(0, i);
    EXPECT_TRUE((*renderer)->setJointMatrices(*id, std::span(&rest, 1)).ok());
    ids.push_back(*id);
  }
  Camera camera;
  camera.position = {0.0f, 0.0f, 2.4f};
  camera.view = glm::lookAt(camera.position, glm::vec3(0.0f), glm::vec3(0, 1, 0));
  camera.projection = glm::perspectiveRH_ZO(glm::radians(40.0f), 1.0f, 0.05f, 10.0f);
  const std::vector<Light> lights = makeDefaultLights();
  FrameCounts counts;
  for (uint32_t f = 0; f < kWarmUpFrames + 2; ++f) {
    if (animated)
      for (uint32_t i = 0; i < ids.size(); ++i) {
        const glm::mat4 m = pose(f + 1, i);
        EXPECT_TRUE((*renderer)->setJointMatrices(ids[i], std::span(&m, 1)).ok());
      }
    if (f == kWarmUpFrames) counts.before = device->liveObjects();
    auto list = device->createCommandList();
    EXPECT_TRUE(list.ok());
    device->clearCalls();
    const Status recorded = (*renderer)->recordFrame(**list, camera, lights, RenderSettings{}, target);
    EXPECT_TRUE(recorded.ok()) << recorded.error().describe();
    if (f == kWarmUpFrames) counts.calls = device->calls().size();
    if (f == kWarmUpFrames + 1) counts.callsOfAnother = device->calls().size();
    EXPECT_TRUE(device->submit(**list).ok());
    EXPECT_TRUE(device->waitIdle().ok());
  }
  counts.after = device->liveObjects();
  EXPECT_TRUE(device->faults().empty()) << device->dumpFaults();
  return counts;
}

void expectLinear(bool animated) {
  const FrameCounts one = countSteadyFrames(1, animated);
  const FrameCounts sixteen = countSteadyFrames(16, animated);
  ASSERT_GT(one.calls, 0u);
  EXPECT_LE(sixteen.calls, 2 * 16 * one.calls)
      << "one head: " << one.calls << " calls, 16: " << sixteen.calls;
  // A steady frame records the same every time and creates nothing.
  EXPECT_EQ(one.calls, one.callsOfAnother);
  EXPECT_EQ(sixteen.calls, sixteen.callsOfAnother);
  EXPECT_EQ(one.before, one.after);
  EXPECT_EQ(sixteen.before, sixteen.after);
}

TEST(RecordCostMock, StaticFramesGrowLinearlyWithCharacters) {
  expectLinear(false);
}

TEST(RecordCostMock, AnimatedFramesGrowLinearlyWithCharacters) {
  expectLinear(true);
}

}  // namespace
}  // namespace dermis
