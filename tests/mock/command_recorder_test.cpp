// The validation layer's command list (rhi/validation) over the recorder both real backends share
// (rhi/common), and the create-time checks, over a device made of handle pools only: what they record, the
// first error they keep, and the limit names in their messages.
#include <gtest/gtest.h>

#include <string>
#include <variant>
#include <vector>

#include "dermis/rhi/common/command_recorder.h"
#include "dermis/rhi/common/description_checks.h"
#include "dermis/rhi/detail/handle_pool.h"
#include "dermis/rhi/validation/validating_command_list.h"

namespace dermis::rhi::common {
namespace {

struct FakeBuffer {
  BufferDesc desc;
};
struct FakeTexture {
  TextureDesc desc;
};
struct FakeSampler {};
struct FakeShader {
  ShaderStage stage = ShaderStage::Vertex;
  std::string debugName;
};
struct FakePipeline : PipelineInterface {};
struct FakeQueryPool {
  uint32_t count = 0;
  uint32_t size() const { return count; }
};

// What DeviceCommandList and the pipeline checks need of a backend device, and nothing else.
class FakeDevice {
 public:
  static constexpr LimitNames kLimitNames{"fake device",         "fakeMaxTexture", "fakeMaxAttribs",
                                          "fakeMaxStride",       "fakeMaxGroups",  "the fake pass stack",
                                          "the fake label stack"};

  FakeDevice() {
    limits_.maxTextureSize = 256;
    limits_.maxDrawBuffers = 2;
    limits_.maxVertexAttribs = 4;
    limits_.maxVertexBindings = 2;
    limits_.maxVertexStride = 64;
    limits_.maxVertexOffset = 64;
    limits_.maxTextureUnits = 4;
    limits_.maxImageUnits = 4;
    limits_.maxUniformBindings = 4;
    limits_.maxStorageBindings = 4;
    limits_.uniformAlignment = 256;
    limits_.storageAlignment = 16;
    limits_.maxComputeGroups = {8, 8, 1};
    limits_.maxDebugMessageLength = 16;
    limits_.maxDebugGroupDepth = 8;
  }

  const DeviceLimits& limits() const { return limits_; }

  FakeBuffer* object(BufferHandle h) { return buffers.get(h); }
  FakeTexture* object(TextureHandle h) { return textures.get(h); }
  FakeSampler* object(SamplerHandle h) { return samplers.get(h); }
  FakeShader* object(ShaderHandle h) { return shaders.get(h); }
  FakePipeline* object(PipelineHandle h) { return pipelines.get(h); }
  FakeQueryPool* object(QueryPoolHandle h) { return queryPools.get(h); }

  detail::HandlePool<BufferHandle, FakeBuffer> buffers;
  detail::HandlePool<TextureHandle, FakeTexture> textures;
  detail::HandlePool<SamplerHandle, FakeSampler> samplers;
  detail::HandlePool<ShaderHandle, FakeShader> shaders;
  detail::HandlePool<PipelineHandle, FakePipeline> pipelines;
  detail::HandlePool<QueryPoolHandle, FakeQueryPool> queryPools;

 private:
  DeviceLimits limits_;
};

// The facts come first among the bases: the layer's list reads them as it is constructed.
struct FakeFacts {
  explicit FakeFacts(FakeDevice& device) : objectFacts(device) {}
  DeviceObjectFacts<FakeDevice> objectFacts;
};

// The layer's list over the backend recorder, as a validated backend device creates it.
class FakeCommandList : private FakeFacts, public ValidatingCommandList {
 public:
  explicit FakeCommandList(FakeDevice& device)
      : FakeFacts(device),
        ValidatingCommandList(objectFacts, std::make_unique<DeviceCommandList<FakeDevice>>(device)) {}

  const RecordedList& recorded() const { return static_cast<const CommandRecorder&>(inner()).recorded(); }
};

uint32_t id(MessageId messageId) {
  return uint32_t(messageId);
}

// A colour target, a vertex buffer and a graphics pipeline that reads both a uniform block and a texture.
struct DrawSetup {
  TextureHandle target, sampled;
  SamplerHandle sampler;
  BufferHandle vertices;
  PipelineHandle pipeline;
};

DrawSetup makeDrawSetup(FakeDevice& device) {
  DrawSetup setup;
  setup.target =
      device.textures.insert({{16, 16, 1, Format::RGBA8, TextureUsage::RenderTarget, "common.target"}});
  setup.sampled =
      device.textures.insert({{16, 16, 1, Format::RGBA8, TextureUsage::Sampled, "common.sampled"}});
  setup.sampler = device.samplers.insert({});
  setup.vertices = device.buffers.insert({{192, BufferUsage::Vertex, "common.vertices"}});
  GraphicsPipelineDesc desc;
  desc.vertexBuffers = {{48, false}};
  desc.colorFormats = {Format::RGBA8};
  desc.bindings = {{0, BindingType::UniformBuffer, StageFlags::All},
                   {1, BindingType::SampledTexture, StageFlags::All}};
  desc.debugName = "common.pipeline";
  FakePipeline pipeline;
  static_cast<PipelineInterface&>(pipeline) = interfaceOf(desc);
  setup.pipeline = device.pipelines.insert(std::move(pipeline));
  return setup;
}

RenderPassDesc passOn(TextureHandle target) {
  RenderPassDesc pass;
  pass.colors.push_back({target, 0, LoadOp::Clear, StoreOp::Store, {0, 0, 0, 0}});
  return pass;
}

TEST(CommandRecorder, RecordsEachValidCommandAsDataAndListsTheHandlesItUses) {
  FakeDevice device;
  const DrawSetup setup = makeDrawSetup(device);
  FakeCommandList list(device);
  const std::byte uniforms[16] = {std::byte{7}};
  list.beginRenderPass(passOn(setup.target));
  list.bindPipeline(setup.pipeline);
  list.bindVertexBuffer(0, setup.vertices, 0);
  list.pushUniforms(0, uniforms);
  list.bindTexture(1, setup.sampled, setup.sampler);
  list.draw(3, 1, 0, 0);
  list.endRenderPass();
  ASSERT_TRUE(list.status().ok()) << list.status().error().describe();
  ASSERT_TRUE(list.seal().ok());

  const RecordedList& recorded = list.recorded();
  ASSERT_EQ(recorded.commands.size(), 7u);
  EXPECT_TRUE(std::holds_alternative<cmd::BeginRenderPass>(recorded.commands[0]));
  EXPECT_TRUE(std::holds_alternative<cmd::PushUniforms>(recorded.commands[3]));
  const auto* draw = std::get_if<cmd::Draw>(&recorded.commands[5]);
  ASSERT_NE(draw, nullptr);
  EXPECT_EQ(draw->vertexCount, 3u);
  EXPECT_TRUE(std::holds_alternative<cmd::EndRenderPass>(recorded.commands[6]));
  ASSERT_EQ(recorded.uniforms.size(), 16u);
  EXPECT_EQ(recorded.uniforms[0], std::byte{7});
  EXPECT_EQ(recorded.passes.size(), 1u);
  EXPECT_EQ(list.used().textures, (std::vector<TextureHandle>{setup.target, setup.sampled}));
  EXPECT_EQ(list.used().buffers, (std::vector<BufferHandle>{setup.vertices}));
  EXPECT_EQ(list.used().pipelines, (std::vector<PipelineHandle>{setup.pipeline}));
}

TEST(CommandRecorder, KeepsTheFirstErrorAndRecordsNothingAfterIt) {
  FakeDevice device;
  const DrawSetup setup = makeDrawSetup(device);
  FakeCommandList list(device);
  list.beginRenderPass(passOn(setup.target));
  list.bindPipeline(setup.pipeline);
  list.draw(3, 1, 0, 0);  // nothing at bindings 0 and 1
  list.endRenderPass();   // would be fine, but the list has failed
  list.beginRenderPass(passOn(setup.target));
  ASSERT_FALSE(list.status().ok());
  EXPECT_EQ(list.status().error().id, id(MessageId::CmdMissingBinding));
  EXPECT_NE(list.status().error().message.find("'common.pipeline'"), std::string::npos)
      << list.status().error().message;
  EXPECT_EQ(list.recorded().commands.size(), 2u);  // the pass and the pipeline
  const Status sealed = list.seal();
  ASSERT_FALSE(sealed.ok());
  EXPECT_EQ(sealed.error().id, id(MessageId::CmdMissingBinding));
}

TEST(CommandRecorder, NamesLimitsAsTheBackendDoes) {
  FakeDevice device;
  const PipelineHandle compute = device.pipelines.insert(FakePipeline{interfaceOf(ComputePipelineDesc{})});
  FakeCommandList dispatches(device);
  dispatches.bindPipeline(compute);
  dispatches.dispatch(9, 1, 1);
  ASSERT_FALSE(dispatches.status().ok());
  EXPECT_EQ(dispatches.status().error().id, id(MessageId::CmdBadArgument));
  EXPECT_NE(dispatches.status().error().message.find("exceed fakeMaxGroups 8x8x1"), std::string::npos)
      << dispatches.status().error().message;

  const BufferHandle uniforms = device.buffers.insert({{1024, BufferUsage::Uniform, "common.uniforms"}});
  FakeCommandList binds(device);
  binds.bindUniformBuffer(0, uniforms, 16, 0);
  ASSERT_FALSE(binds.status().ok());
  EXPECT_NE(binds.status().error().message.find("not a multiple of the fake device's 256-byte"),
            std::string::npos)
      << binds.status().error().message;

  FakeCommandList labels(device);
  // Three groups of the 8 stay free (a pass label, the host), so the sixth label fails.
  for (int i = 0; i < 6; ++i) labels.beginDebugLabel("label");
  ASSERT_FALSE(labels.status().ok());
  EXPECT_NE(labels.status().error().message.find("deeper than the fake label stack"), std::string::npos)
      << labels.status().error().message;
}

TEST(CommandRecorder, SealFailsForObjectsDestroyedAfterRecordingAndForASecondSubmit) {
  FakeDevice device;
  const DrawSetup setup = makeDrawSetup(device);
  FakeCommandList list(device);
  list.transition(setup.sampled, ResourceState::ShaderRead);
  ASSERT_TRUE(list.status().ok());
  ASSERT_TRUE(device.textures.erase(setup.sampled));
  const Status sealed = list.seal();
  ASSERT_FALSE(sealed.ok());
  EXPECT_EQ(sealed.error().id, id(MessageId::CmdUseAfterDestroy));
  EXPECT_EQ(sealed.error().message, "submit: a texture the list uses was destroyed after it was recorded");
  const Status again = list.seal();
  ASSERT_FALSE(again.ok());
  EXPECT_EQ(again.error().id, id(MessageId::CmdListReused));
}

TEST(DescriptionChecks, TextureAndBufferDescriptionsFailWithTheirIds) {
  const FakeDevice device;
  TextureDesc texture{512, 16, 1, Format::RGBA8, TextureUsage::Sampled, "common.big"};
  Status status = checkTextureDesc(texture, true, device.limits(), FakeDevice::kLimitNames, "create");
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().id, id(MessageId::TextureTooLarge));
  EXPECT_EQ(status.error().message, "create: 512x16 exceeds fakeMaxTexture 256");
  texture.width = 16;
  EXPECT_TRUE(checkTextureDesc(texture, true, device.limits(), FakeDevice::kLimitNames, "create").ok());
  status = checkTextureDesc(texture, false, device.limits(), FakeDevice::kLimitNames, "create");
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().id, id(MessageId::TextureUnsupportedFormat));
  status = checkTextureUpload(texture, 0, 16 * 16 * 4 - 1, "upload");
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().id, id(MessageId::TextureUploadSize));
  EXPECT_TRUE(checkTextureUpload(texture, 0, 16 * 16 * 4, "upload").ok());

  const BufferDesc buffer{64, BufferUsage::Vertex, "common.buffer"};
  EXPECT_TRUE(checkBufferRange(buffer, 32, 32, "writeBuffer").ok());
  status = checkBufferRange(buffer, 32, 33, "writeBuffer");
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().id, id(MessageId::BufferOutOfRange));
  const std::byte data[8] = {};
  status = checkBufferDesc(buffer, data);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().id, id(MessageId::BufferInitialDataSize));
}

TEST(DescriptionChecks, GraphicsPipelineShadersAreResolvedOnlyWhenTheWholeDescriptionPasses) {
  FakeDevice device;
  const ShaderHandle vertex = device.shaders.insert({ShaderStage::Vertex, "common.vert"});
  const ShaderHandle fragment = device.shaders.insert({ShaderStage::Fragment, "common.frag"});
  GraphicsPipelineDesc desc;
  desc.vertexShader = vertex;
  desc.fragmentShader = fragment;
  desc.colorFormats = {Format::RGBA8};
  auto shaders = checkGraphicsPipelineDesc(device, desc, "createGraphicsPipeline");
  ASSERT_TRUE(shaders.ok()) << shaders.error().describe();
  EXPECT_EQ(shaders.value().vertex, device.object(vertex));
  EXPECT_EQ(shaders.value().fragment, device.object(fragment));

  desc.fragmentShader = vertex;
  shaders = checkGraphicsPipelineDesc(device, desc, "createGraphicsPipeline");
  ASSERT_FALSE(shaders.ok());
  EXPECT_EQ(shaders.error().id, id(MessageId::ShaderWrongStage));

  desc.fragmentShader = fragment;
  desc.vertexBuffers = {{128, false}};
  shaders = checkGraphicsPipelineDesc(device, desc, "createGraphicsPipeline");
  ASSERT_FALSE(shaders.ok());
  EXPECT_EQ(shaders.error().id, id(MessageId::PipelineInvalid));
  EXPECT_EQ(shaders.error().message, "createGraphicsPipeline: vertex stride 128 exceeds fakeMaxStride");
}

}  // namespace
}  // namespace dermis::rhi::common
