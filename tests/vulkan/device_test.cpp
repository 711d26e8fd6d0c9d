// Device creation and what it reports; errors for devices that cannot exist.
#include "vulkan_test_support.h"

namespace dermis::vulkan_test {
namespace {

using namespace rhi;

TEST_F(VulkanBackend, ReportsVulkanOnTheTestDevice) {
  const DeviceInfo& info = dev().info();
  EXPECT_EQ(info.backend, Backend::Vulkan);
  EXPECT_NE(info.name.find(testDeviceName()), std::string::npos) << info.name;
  EXPECT_NE(info.version.find("Vulkan 1."), std::string::npos) << info.version;
  EXPECT_TRUE(info.depthZeroToOne);
  EXPECT_TRUE(info.originTopLeft);
  EXPECT_TRUE(info.timestamps);
  EXPECT_GE(info.maxTextureSize, 4096u);
}

TEST(VulkanDevice, UnknownDeviceNameIsAnErrorNamingWhatWasFound) {
  vulkan::VulkanDeviceDesc desc;
  desc.deviceNameContains = "no such GPU";
  desc.log = [](const LogMessage&) {};
  auto device = vulkan::createDevice(desc);
  ASSERT_FALSE(device.ok());
  // No device of that name: not "too old", which is for a device of that name below Vulkan 1.3.
  EXPECT_EQ(device.error().id, uint32_t(MessageId::DeviceNoVulkanDevice)) << device.error().describe();
  EXPECT_NE(device.error().message.find("no such GPU"), std::string::npos) << device.error().describe();
  EXPECT_NE(device.error().message.find("llvmpipe"), std::string::npos) << device.error().describe();
}

TEST(VulkanDevice, AdoptingWithoutHandlesFails) {
  vulkan::VulkanHostDevice host;
  EXPECT_TRUE(failsWith(vulkan::adoptDevice(host), MessageId::DeviceContextFailed));
}

TEST_F(VulkanBackend, ShadersNeedSpirv) {
  ShaderDesc desc;
  desc.stage = ShaderStage::Fragment;
  desc.name = "glsl_only.frag";
  desc.glsl = "#version 450\nvoid main() {}\n";
  EXPECT_TRUE(failsWith(dev().createShader(desc), MessageId::ShaderNoSpirv, {"glsl_only.frag", "SPIR-V"}));
  desc.spirv = {1, 2, 3, 4, 5};
  EXPECT_TRUE(failsWith(dev().createShader(desc), MessageId::ShaderCompileFailed, {"magic"}));
}

TEST_F(VulkanBackend, EveryEmbeddedShaderVariantLoads) {
  // The plugin's shaders/variants.json, all compiled to SPIR-V at build time: each makes a shader module.
  size_t variants = 0;
  for (const shaders::EmbeddedShader& embedded : shaders::all()) {
    ASSERT_GT(embedded.variantCount, 0u) << embedded.name;
    for (size_t i = 0; i < embedded.variantCount; ++i, ++variants) {
      ShaderDesc desc;
      desc.stage = embedded.stage;
      desc.name = embedded.name;
      desc.spirv.assign(embedded.variants[i].words,
                        embedded.variants[i].words + embedded.variants[i].wordCount);
      auto shader = dev().createShader(desc);
      ASSERT_OK(shader);
      dev().destroy(shader.value());
    }
  }
  EXPECT_GE(variants, 40u);
}

TEST(VulkanShaders, VariantsAreFoundWhateverTheDefineOrder) {
  const shaders::EmbeddedShader* frag = shaders::find("texture_light.frag");
  ASSERT_NE(frag, nullptr);
  EXPECT_NE(shaders::findVariant(*frag, {"DERMIS_SHADOWS 1", "DERMIS_PCF_TAPS 8"}), nullptr);
  EXPECT_NE(shaders::findVariant(*frag, {"DERMIS_PCF_TAPS  8", "DERMIS_SHADOWS 1"}), nullptr);
  EXPECT_EQ(shaders::findVariant(*frag, {"DERMIS_SHADOWS 1", "DERMIS_PCF_TAPS 7"}), nullptr);
  const rhi::ShaderDesc missing = shaders::makeShaderDesc(*frag, {"DERMIS_SHADOWS 1", "DERMIS_PCF_TAPS 7"});
  EXPECT_TRUE(missing.spirv.empty());
  EXPECT_FALSE(missing.glsl.empty());  // GL compiles any combination
}

TEST_F(VulkanBackend, DebugLabelsAndNamesRecordWithoutValidationMessages) {
  const TextureDesc desc{16,     16, 1, Format::RGBA8, TextureUsage::RenderTarget | TextureUsage::CopySrc,
                         "named"};
  const TextureHandle target = texture(desc);
  run([&](CommandList& list) {
    ScopedDebugLabel outer(list, "outer label");
    list.transition(target, ResourceState::RenderTarget);
    RenderPassDesc pass;
    pass.colors.push_back({target, 0, LoadOp::Clear, StoreOp::Store, {1, 0, 0, 1}});
    pass.debugName = "labelled pass";
    list.beginRenderPass(pass);
    list.beginDebugLabel("inside the pass");
    list.endDebugLabel();
    list.endRenderPass();
  });
  ASSERT_OK_AND_ASSIGN(std::vector<std::byte> pixels, readTexture(target, desc));
  EXPECT_EQ(uint8_t(pixels[0]), 255);
  EXPECT_EQ(uint8_t(pixels[1]), 0);
  dev().destroy(target);
}

TEST_F(VulkanBackend, TimestampsAreOrderedNanoseconds) {
  auto pool = dev().createTimestampPool(2);
  ASSERT_OK(pool);
  EXPECT_TRUE(failsWith(dev().readTimestamps(pool.value(), 0, 2), MessageId::QueryNotReady));
  const TextureDesc desc{64, 64, 1, Format::RGBA8, TextureUsage::RenderTarget, "timed"};
  const TextureHandle target = texture(desc);
  run([&](CommandList& list) {
    list.writeTimestamp(pool.value(), 0);
    list.transition(target, ResourceState::RenderTarget);
    RenderPassDesc pass;
    pass.colors.push_back({target});
    list.beginRenderPass(pass);
    list.endRenderPass();
    list.writeTimestamp(pool.value(), 1);
  });
  ASSERT_OK_AND_ASSIGN(std::vector<uint64_t> ns, dev().readTimestamps(pool.value(), 0, 2));
  EXPECT_GT(ns[0], 0u);
  EXPECT_GE(ns[1], ns[0]);
  EXPECT_LT(ns[1] - ns[0], 10'000'000'000ull);  // under 10 s: nanoseconds, not raw ticks of a slow clock
  EXPECT_TRUE(failsWith(dev().readTimestamps(pool.value(), 1, 2), MessageId::CmdQueryOutOfRange));
  // Submitting the same list shape again rewrites the queries (they are reset by each list).
  run([&](CommandList& list) { list.writeTimestamp(pool.value(), 0); });
  dev().destroy(target);
  dev().destroy(pool.value());
}

TEST_F(VulkanBackend, RecordingErrorsComeBackFromSubmit) {
  auto list = dev().createCommandList();
  ASSERT_OK(list);
  list.value()->draw(3);
  EXPECT_TRUE(failsWith(list.value()->status(), MessageId::CmdDrawWithoutPipeline));
  EXPECT_TRUE(failsWith(dev().submit(*list.value()), MessageId::CmdDrawWithoutPipeline));
  EXPECT_TRUE(failsWith(dev().submit(*list.value()), MessageId::CmdListReused));

  const BufferHandle gone = buffer(16, BufferUsage::CopyDst);
  auto stale = dev().createCommandList();
  ASSERT_OK(stale);
  stale.value()->transition(gone, ResourceState::CopyDst);
  dev().destroy(gone);
  EXPECT_TRUE(failsWith(dev().submit(*stale.value()), MessageId::CmdUseAfterDestroy));
}

}  // namespace
}  // namespace dermis::vulkan_test
