// The frame graph's pieces on the mock RHI: the one resource fitter (creates what is declared, recreates what
// changed description, frees what is no longer declared, and says when something was lost), and the profile
// cache (the same kernels as computing them afresh, errors included, across profiles and finest texels).
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dermis/rhi/mock/mock_device.h"
#include "graph/resource_fitter.h"
#include "model/blur_kernel.h"
#include "model/profile_cache.h"

namespace dermis {
namespace {

std::vector<std::string> liveNames(const rhi::mock::MockDevice& device) {
  std::vector<std::string> names;
  for (const rhi::TextureDesc& d : device.liveTextures()) names.push_back(d.debugName);
  for (const rhi::BufferDesc& d : device.liveBuffers()) names.push_back(d.debugName);
  std::sort(names.begin(), names.end());
  return names;
}

ResourceDecl light(uint32_t size) {
  return textureResource("c.light", rhi::Format::RGBA16F,
                         rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Sampled, size, size);
}
ResourceDecl seeds(uint32_t size) {
  return bufferResource("c.seeds", rhi::BufferUsage::Storage, uint64_t(size) * size * 4);
}

TEST(ResourceFitter, CreatesRecreatesAndFreesExactlyWhatIsDeclared) {
  rhi::mock::MockDevice device;
  ResourceSet set;
  const std::vector<ResourceDecl> both{light(64), seeds(64)};
  auto fitted = set.fit(device, both);
  ASSERT_TRUE(fitted.ok()) << fitted.error().describe();
  EXPECT_FALSE(fitted.value());  // nothing held before, so nothing lost
  EXPECT_EQ(liveNames(device), (std::vector<std::string>{"c.light", "c.seeds"}));
  const rhi::TextureHandle first = set.texture("c.light");
  EXPECT_FALSE(first.isNull());
  EXPECT_FALSE(set.buffer("c.seeds").isNull());
  EXPECT_TRUE(set.texture("c.seeds").isNull());  // a buffer is not a texture
  EXPECT_TRUE(set.holds(light(64)));
  ASSERT_NE(set.held("c.light"), nullptr);
  EXPECT_EQ(set.held("c.light")->bytes, rhi::textureLevelBytes(rhi::Format::RGBA16F, 64, 64));

  // The same declarations again: nothing changes.
  fitted = set.fit(device, both);
  ASSERT_TRUE(fitted.ok());
  EXPECT_FALSE(fitted.value());
  EXPECT_EQ(set.texture("c.light"), first);

  // A new size recreates both; dropping one frees it; each time something was lost.
  const std::vector<ResourceDecl> resized{light(32), seeds(32)};
  fitted = set.fit(device, resized);
  ASSERT_TRUE(fitted.ok());
  EXPECT_TRUE(fitted.value());
  EXPECT_EQ(device.liveTextures().size(), 1u);
  EXPECT_EQ(device.liveTextures()[0].width, 32u);
  EXPECT_EQ(device.liveBuffers()[0].size, 32u * 32u * 4u);
  const std::vector<ResourceDecl> lightOnly{light(32)};
  fitted = set.fit(device, lightOnly);
  ASSERT_TRUE(fitted.ok());
  EXPECT_TRUE(fitted.value());
  EXPECT_EQ(liveNames(device), (std::vector<std::string>{"c.light"}));
  EXPECT_TRUE(set.buffer("c.seeds").isNull());
  EXPECT_EQ(set.held("c.seeds"), nullptr);

  // ensure() adds one and leaves the rest alone.
  ASSERT_TRUE(set.ensure(device, seeds(8)).ok());
  EXPECT_EQ(liveNames(device), (std::vector<std::string>{"c.light", "c.seeds"}));
  fitted = set.fit(device, {});
  ASSERT_TRUE(fitted.ok());
  EXPECT_TRUE(fitted.value());
  EXPECT_TRUE(liveNames(device).empty());
}

TEST(ResourceFitter, AFailedAllocationKeepsWhatFittedAndTheNextFitCreatesTheRest) {
  rhi::mock::MockDevice device;
  ResourceSet set;
  rhi::mock::FaultInjection faults;
  faults.failAllocation = 2;
  device.setFaultInjection(faults);
  const std::vector<ResourceDecl> both{light(16), seeds(16)};
  EXPECT_FALSE(set.fit(device, both).ok());
  EXPECT_TRUE(set.holds(light(16)));
  EXPECT_FALSE(set.holds(seeds(16)));
  device.setFaultInjection({});
  auto fitted = set.fit(device, both);
  ASSERT_TRUE(fitted.ok());
  EXPECT_FALSE(fitted.value());
  EXPECT_EQ(liveNames(device), (std::vector<std::string>{"c.light", "c.seeds"}));
}

void expectSameKernel(const SeparableKernel& a, const SeparableKernel& b) {
  EXPECT_EQ(a.identityWeight, b.identityWeight);
  EXPECT_EQ(a.supportMm, b.supportMm);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].sigmaMm, b.steps[i].sigmaMm) << i;
    EXPECT_EQ(a.steps[i].weight, b.steps[i].weight) << i;
  }
}

TEST(ProfileCache, GivesTheKernelsSeparableKernelGivesForEveryProfileAndTexel) {
  ProfileCache cache;
  const DiffusionProfile skin = DiffusionProfile::sixGaussianSkin();
  const DiffusionProfile burley = DiffusionProfile::burley(glm::dvec3(1.0, 0.5, 0.25));
  for (int round = 0; round < 2; ++round)  // the second round is served from the cache
    for (const DiffusionProfile& profile : {skin, burley})
      for (BlurKernel kernel : {BlurKernel::SeparableSumOfGaussians, BlurKernel::SeparableGaussian})
        for (double finest : {0.05, 0.4}) {
          auto cached = cache.separable(profile, kernel, finest);
          auto fresh = separableKernel(profile, kernel, finest);
          ASSERT_TRUE(cached.ok() && fresh.ok());
          expectSameKernel(cached.value(), fresh.value());
        }
}

TEST(ProfileCache, AnInvalidProfileStaysAnErrorWithTheValidatorsId) {
  ProfileCache cache;
  DiffusionProfile bad = DiffusionProfile::sixGaussianSkin();
  bad.gaussians[0].varianceMm2 = -1.0;
  for (int round = 0; round < 2; ++round) {
    const Status valid = cache.validate(bad);
    ASSERT_FALSE(valid.ok());
    EXPECT_EQ(valid.error().id, validateProfile(bad).error().id);
    EXPECT_FALSE(cache.separable(bad, BlurKernel::SeparableGaussian, 0.1).ok());
  }
  EXPECT_TRUE(cache.validate(DiffusionProfile::sixGaussianSkin()).ok());
}

}  // namespace
}  // namespace dermis
