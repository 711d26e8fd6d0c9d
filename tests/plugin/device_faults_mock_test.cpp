// Device faults on the mock RHI: an allocation that fails (the Nth of a whole host session, for every N it
// makes; or a memory budget) and a device lost after N submits are reported as errors by the call that met
// them, with the RHI's ids; afterwards the renderer can be destroyed with nothing left alive on the device,
// or used again once the fault is gone.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dermis/default_scene.h"
#include "dermis/readback.h"
#include "dermis/renderer.h"
#include "dermis/rhi/mock/mock_device.h"
#include "dermis/rhi/owned.h"

namespace dermis {
namespace {

constexpr uint32_t kTargetSize = 64;

// The injected faults are logged as errors by design; the tests check the returned errors instead.
std::unique_ptr<rhi::mock::MockDevice> quietDevice() {
  return rhi::mock::createMockDevice({.log = [](const rhi::LogMessage&) {}});
}

// The failure a host session met: which step returned it, and the error.
struct Failure {
  std::string step;
  rhi::Error error;
};

std::string describe(const std::optional<Failure>& failure) {
  return failure ? failure->step + ": " + failure->error.describe() : "no failure";
}

CharacterDesc staticHead() {
  CharacterDesc desc;
  desc.name = "static head";
  desc.cage = makeDefaultHeadCage();
  desc.subdivision.level = 1;
  desc.material = makeDefaultHeadMaterial(16);
  desc.lightTextureWidth = desc.lightTextureHeight = 64;
  return desc;
}

// The same cage skinned to two joints (left and right half), refined on the GPU every frame.
CharacterDesc skinnedHead() {
  CharacterDesc desc = staticHead();
  desc.name = "skinned head";
  desc.jointCount = 2;
  for (const glm::vec3& p : desc.cage.positions) {
    desc.cage.joints.push_back(glm::uvec4(p.x < 0.0f ? 0u : 1u, 0u, 0u, 0u));
    desc.cage.weights.push_back(glm::vec4(1.0f, 0.0f, 0.0f, 0.0f));
  }
  return desc;
}

// Everything a host does with a renderer in a session, one step at a time, stopping at the first error:
// create, add a static and a skinned character, pose, record and submit two frames (timestamps on), read
// the final image back and the pass timings.
class HostSession {
 public:
  explicit HostSession(rhi::mock::MockDevice& device) : device_(device) {
    color_ = rhi::OwnedTexture(
        device, device
                    .createTexture({kTargetSize, kTargetSize, 1, rhi::Format::RGBA16F,
                                    rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Sampled |
                                        rhi::TextureUsage::CopySrc,
                                    "host color"})
                    .value());
    depth_ = rhi::OwnedTexture(device, device
                                           .createTexture({kTargetSize, kTargetSize, 1, rhi::Format::D32F,
                                                           rhi::TextureUsage::DepthTarget, "host depth"})
                                           .value());
  }

  // Runs every step (from wherever the session is) and returns the first failure.
  std::optional<Failure> run() {
    if (!renderer) {
      auto made = Renderer::create(device_);
      if (!made.ok()) return Failure{"Renderer::create", made.error()};
      renderer = std::move(made.value());
    }
    while (characters_.size() < 2) {
      auto id = renderer->addCharacter(characters_.empty() ? staticHead() : skinnedHead());
      if (!id.ok()) return Failure{"addCharacter", id.error()};
      characters_.push_back(id.value());
    }
    const std::vector<glm::mat4> pose{glm::mat4(1.0f), glm::mat4(1.0f)};
    if (Status posed = renderer->setJointMatrices(characters_[1], pose); !posed.ok())
      return Failure{"setJointMatrices", posed.error()};
    for (int frame = 0; frame < 2; ++frame) {
      auto list = device_.createCommandList();
      if (!list.ok()) return Failure{"createCommandList", list.error()};
      RenderSettings settings;
      settings.shadowMapSize = 64;
      settings.timestamps = true;
      Camera camera;
      camera.position = {0.0f, 0.0f, 0.6f};
      const FrameTarget target{color_.get(), rhi::Format::RGBA16F, depth_.get(), kTargetSize, kTargetSize,
                               true,         glm::vec4(0, 0, 0, 1)};
      const std::vector<Light> lights = makeDefaultLights();
      if (Status recorded = renderer->recordFrame(*list.value(), camera, lights, settings, target);
          !recorded.ok())
        return Failure{"recordFrame", recorded.error()};
      if (Status submitted = device_.submit(*list.value()); !submitted.ok())
        return Failure{"submit", submitted.error()};
      if (!device_.faults().empty()) return Failure{"validation", rhi::Error{}};
    }
    auto pixels = readTexture(device_, color_.get(), kTargetSize, kTargetSize, rhi::Format::RGBA16F);
    if (!pixels.ok()) return Failure{"readTexture", pixels.error()};
    auto timings = renderer->lastTimings();
    if (!timings.ok()) return Failure{"lastTimings", timings.error()};
    return std::nullopt;
  }

  std::unique_ptr<Renderer> renderer;

 private:
  rhi::mock::MockDevice& device_;
  rhi::OwnedTexture color_, depth_;
  std::vector<CharacterId> characters_;
};

struct DeviceFaults : ::testing::Test {
  void SetUp() override { restart(); }

  // A fresh device and host session (the session goes first: its targets live on the old device).
  void restart() {
    session.reset();
    device = quietDevice();
    session.emplace(*device);
    hostObjects = device->liveObjects();  // the host's own targets
    hostBytes = device->liveBytes();
  }

  // Nothing of the renderer is left alive on the device: only the host's targets remain.
  void expectOnlyHostObjectsLive() {
    EXPECT_EQ(device->liveObjects(), hostObjects) << "live buffers " << device->liveObjects().buffers
                                                  << ", textures " << device->liveObjects().textures;
    EXPECT_EQ(device->liveBytes(), hostBytes);
  }

  std::unique_ptr<rhi::mock::MockDevice> device;
  std::optional<HostSession> session;
  rhi::mock::LiveObjectCounts hostObjects;
  uint64_t hostBytes = 0;
};

// Number of allocations a whole fault-free session makes, which bounds the sweeps below.
uint32_t allocationsOfASession() {
  for (uint32_t n = 1;; ++n) {
    auto device = quietDevice();
    HostSession session(*device);
    device->setFaultInjection({.failAllocation = n});
    if (!session.run()) return n - 1;
    if (n > 10000) return 0;  // a session never ends: the sweep below reports it
  }
}

TEST_F(DeviceFaults, FailingTheNthAllocationIsReportedAndLeavesNothingBehind) {
  const uint32_t allocations = allocationsOfASession();
  ASSERT_GT(allocations, 10u) << "a session allocates its meshes, materials, light textures, ...";
  for (uint32_t n = 1; n <= allocations; ++n) {
    SCOPED_TRACE("failing allocation " + std::to_string(n) + " of " + std::to_string(allocations));
    restart();
    device->setFaultInjection({.failAllocation = n});
    const std::optional<Failure> failure = session->run();
    ASSERT_TRUE(failure.has_value());
    EXPECT_EQ(failure->error.code, rhi::ErrorCode::OutOfMemory) << describe(failure);
    EXPECT_EQ(failure->error.id, uint32_t(rhi::MessageId::DeviceOutOfMemory)) << describe(failure);

    // The same renderer finishes the session once memory is back: nothing was left half-made.
    device->setFaultInjection({});
    const std::optional<Failure> retry = session->run();
    EXPECT_FALSE(retry.has_value()) << "after " << describe(failure) << "\n  retry: " << describe(retry);
    session->renderer.reset();
    expectOnlyHostObjectsLive();
  }
}

TEST_F(DeviceFaults, DestroyingTheRendererRightAfterAFailedAllocationFreesEverything) {
  const uint32_t allocations = allocationsOfASession();
  for (uint32_t n = 1; n <= allocations; ++n) {
    SCOPED_TRACE("failing allocation " + std::to_string(n));
    restart();
    device->setFaultInjection({.failAllocation = n});
    ASSERT_TRUE(session->run().has_value());
    session->renderer.reset();
    expectOnlyHostObjectsLive();
    // Rebuilt from scratch on the same device, the whole session works.
    device->setFaultInjection({});
    HostSession rebuilt(*device);
    EXPECT_FALSE(rebuilt.run().has_value());
  }
}

TEST_F(DeviceFaults, AMemoryBudgetTooSmallFailsWithOutOfMemory) {
  // Half of what a session needs at its peak.
  uint64_t peak = 0;
  {
    auto probe = quietDevice();
    HostSession whole(*probe);
    ASSERT_FALSE(whole.run().has_value());
    peak = probe->peakBytes();
  }
  device->setFaultInjection({.memoryBudget = peak / 2});
  const std::optional<Failure> failure = session->run();
  ASSERT_TRUE(failure.has_value());
  EXPECT_EQ(failure->error.id, uint32_t(rhi::MessageId::DeviceOutOfMemory)) << describe(failure);
  EXPECT_LE(device->peakBytes(), peak / 2);
  session->renderer.reset();
  expectOnlyHostObjectsLive();
}

TEST_F(DeviceFaults, ADeviceLostAfterTheNthSubmitIsReportedAndTheRendererCanBeDestroyed) {
  // A session submits (frames and the readback's copy) a handful of times; lose the device after each.
  for (uint32_t n = 1; n <= 3; ++n) {
    SCOPED_TRACE("device lost after submit " + std::to_string(n));
    restart();
    device->setFaultInjection({.loseDeviceAfterSubmits = n});
    const std::optional<Failure> failure = session->run();
    ASSERT_TRUE(failure.has_value());
    EXPECT_TRUE(device->isLost());
    EXPECT_EQ(failure->error.code, rhi::ErrorCode::DeviceLost) << describe(failure);
    EXPECT_EQ(failure->error.id, uint32_t(rhi::MessageId::DeviceLost)) << describe(failure);
    // Still lost: every further call of the session fails the same way rather than crashing.
    const std::optional<Failure> again = session->run();
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(again->error.id, uint32_t(rhi::MessageId::DeviceLost)) << describe(again);
    session->renderer.reset();  // destroy works on a lost device
    expectOnlyHostObjectsLive();
  }
}

TEST_F(DeviceFaults, ARendererCannotBeMadeOnALostDeviceAndARebuiltDeviceWorks) {
  device->loseDevice();
  const std::optional<Failure> failure = session->run();
  ASSERT_TRUE(failure.has_value());
  EXPECT_EQ(failure->step, "Renderer::create");
  EXPECT_EQ(failure->error.id, uint32_t(rhi::MessageId::DeviceLost)) << describe(failure);
  expectOnlyHostObjectsLive();
  // The host replaces the lost device and builds everything again.
  session.reset();
  device = quietDevice();
  HostSession rebuilt(*device);
  EXPECT_FALSE(rebuilt.run().has_value());
}

}  // namespace
}  // namespace dermis
