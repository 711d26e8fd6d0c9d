// The recorded stream: order, full arguments, list ids, filters and the exact text form.
#include <array>
#include <cstring>
#include <string>

#include "mock_test_support.h"

namespace dermis::rhi::mock::test {
namespace {

class MockRecording : public MockTest {};

TEST_F(MockRecording, ShortFrameDumpsExactly) {
  const TextureHandle light =
      texture("light", 512, 512, Format::RGBA16F, TextureUsage::Sampled | TextureUsage::RenderTarget);
  const PipelineHandle skin = graphicsPipeline("skin", {Format::RGBA16F});
  std::unique_ptr<CommandList> list = newList();
  list->beginDebugLabel("lighting");
  list->transition(light, ResourceState::RenderTarget);
  RenderPassDesc lighting = pass("lighting", {light});
  lighting.colors[0].clearColor[3] = 1.0f;
  list->beginRenderPass(lighting);
  list->setViewport({0, 0, 512, 512, 0, 1});
  list->bindPipeline(skin);
  list->pushUniforms(0, std::array<float, 4>{1, 2, 3, 4});
  list->draw(3);
  list->endRenderPass();
  list->transition(light, ResourceState::ShaderRead);
  list->endDebugLabel();
  ASSERT_TRUE(device->submit(*list).ok());
  ASSERT_TRUE(device->waitIdle().ok());
  device->destroy(light);

  EXPECT_EQ(device->dump(),
            "createTexture \"light\" 512x512 RGBA16F usage=Sampled|RenderTarget\n"
            "createShader \"skin.vert\" vertex glslBytes=14 spirvWords=0\n"
            "createShader \"skin.frag\" fragment glslBytes=14 spirvWords=0\n"
            "createGraphicsPipeline \"skin\" vs=\"skin.vert\" fs=\"skin.frag\" colors=[RGBA16F] bindings=[]\n"
            "createCommandList list#1\n"
            "list#1 beginDebugLabel \"lighting\"\n"
            "list#1 transition \"light\" RenderTarget\n"
            "list#1 beginRenderPass \"lighting\" color0=\"light\" Clear(0,0,0,1) Store\n"
            "list#1 setViewport 0,0 512x512 depth=0..1\n"
            "list#1 bindPipeline \"skin\"\n"
            "list#1 pushUniforms binding=0 bytes=16\n"
            "list#1 draw vertexCount=3 instanceCount=1 firstVertex=0 firstInstance=0\n"
            "list#1 endRenderPass\n"
            "list#1 transition \"light\" ShaderRead\n"
            "list#1 endDebugLabel\n"
            "submit list#1\n"
            "waitIdle\n"
            "destroyTexture \"light\"\n");
  EXPECT_TRUE(noFaults());
}

TEST_F(MockRecording, CommandsAppearWhenRecordedAndSubmitNamesTheList) {
  const BufferHandle a = buffer("a", 64, BufferUsage::CopySrc | BufferUsage::CopyDst);
  std::unique_ptr<CommandList> first = newList();
  std::unique_ptr<CommandList> second = newList();
  device->clearCalls();
  first->transition(a, ResourceState::CopySrc);
  second->beginDebugLabel("second");
  first->beginDebugLabel("first");
  second->endDebugLabel();
  first->endDebugLabel();
  ASSERT_TRUE(device->submit(*second).ok());
  ASSERT_TRUE(device->submit(*first).ok());
  EXPECT_EQ(device->dump(),
            "list#1 transition \"a\" CopySrc\n"
            "list#2 beginDebugLabel \"second\"\n"
            "list#1 beginDebugLabel \"first\"\n"
            "list#2 endDebugLabel\n"
            "list#1 endDebugLabel\n"
            "submit list#2\n"
            "submit list#1\n");
  const std::vector<const SubmitCall*> submits = device->callsOf<SubmitCall>();
  ASSERT_EQ(submits.size(), 2u);
  EXPECT_EQ(submits[0]->list, 2u);
  EXPECT_EQ(submits[1]->list, 1u);
  EXPECT_EQ(device->callsOf<BeginDebugLabelCall>()[0]->list, 2u);
}

TEST_F(MockRecording, CallsCarryTheirFullArguments) {
  const TextureHandle albedo = texture("albedo", 256, 128, Format::RGBA8_SRGB, TextureUsage::Sampled, 3);
  const SamplerHandle linear = sampler();
  std::unique_ptr<CommandList> list = newList();
  list->bindTexture(4, albedo, linear);
  const std::array<uint32_t, 2> constants{0x01020304u, 7u};
  list->pushUniforms(2, constants);
  list->dispatch(8, 4, 2);

  const std::vector<const CreateTextureCall*> creates = device->callsOf<CreateTextureCall>();
  ASSERT_EQ(creates.size(), 1u);
  EXPECT_EQ(creates[0]->desc.width, 256u);
  EXPECT_EQ(creates[0]->desc.mipLevels, 3u);
  EXPECT_EQ(creates[0]->desc.format, Format::RGBA8_SRGB);
  EXPECT_EQ(creates[0]->texture.handle, albedo);
  EXPECT_EQ(creates[0]->error, MessageId::None);

  const BindTextureCall* bind = device->callsOf<BindTextureCall>().at(0);
  EXPECT_EQ(bind->list, 1u);
  EXPECT_EQ(bind->binding, 4u);
  EXPECT_EQ(bind->texture, (Ref<TextureHandle>{albedo, "albedo"}));
  EXPECT_EQ(bind->sampler.handle, linear);

  const PushUniformsCall* push = device->callsOf<PushUniformsCall>().at(0);
  ASSERT_EQ(push->data.size(), sizeof constants);
  EXPECT_EQ(std::memcmp(push->data.data(), constants.data(), sizeof constants), 0);

  const DispatchCall* dispatch = device->callsOf<DispatchCall>().at(0);
  EXPECT_EQ(dispatch->groupsX, 8u);
  EXPECT_EQ(dispatch->groupsY, 4u);
  EXPECT_EQ(dispatch->groupsZ, 2u);
}

TEST_F(MockRecording, CountAndCallsOfFilterByType) {
  const TextureHandle target = texture("target", 64, 64, Format::RGBA8, TextureUsage::RenderTarget);
  const PipelineHandle pipeline = graphicsPipeline("flat", {Format::RGBA8});
  std::unique_ptr<CommandList> list = newList();
  list->transition(target, ResourceState::RenderTarget);
  list->beginRenderPass(pass("p", {target}));
  list->bindPipeline(pipeline);
  list->draw(3);
  list->draw(6, 2, 1, 1);
  list->endRenderPass();
  EXPECT_EQ(device->count<DrawCall>(), 2u);
  EXPECT_EQ(device->count<CreateShaderCall>(), 2u);
  EXPECT_EQ(device->count<DispatchCall>(), 0u);
  const std::vector<const DrawCall*> draws = device->callsOf<DrawCall>();
  ASSERT_EQ(draws.size(), 2u);
  EXPECT_EQ(draws[1]->vertexCount, 6u);
  EXPECT_EQ(draws[1]->instanceCount, 2u);
  EXPECT_TRUE(isCommandCall(RecordedCall{*draws[0]}));
  EXPECT_FALSE(isCommandCall(RecordedCall{SubmitCall{1}}));
  EXPECT_FALSE(isCommandCall(RecordedCall{CreateCommandListCall{1}}));
}

TEST_F(MockRecording, FailedCallsAreRecordedWithTheirError) {
  EXPECT_FALSE(device->createTexture({0, 16, 1, Format::RGBA8, TextureUsage::Sampled, "empty"}).ok());
  EXPECT_EQ(device->dump(),
            "createTexture \"empty\" 0x16 RGBA8 usage=Sampled -> error rhi.texture.zero_size\n");
  EXPECT_EQ(device->callsOf<CreateTextureCall>()[0]->error, MessageId::TextureZeroSize);
  EXPECT_TRUE(device->callsOf<CreateTextureCall>()[0]->texture.handle.isNull());
}

TEST_F(MockRecording, ClearCallsForgetsTheStreamButKeepsObjects) {
  const BufferHandle b = buffer("b", 16, BufferUsage::Uniform);
  EXPECT_FALSE(device->createBuffer({0, BufferUsage::Uniform, "zero"}).ok());
  EXPECT_EQ(device->faults().size(), 1u);
  device->clearCalls();
  EXPECT_TRUE(device->calls().empty());
  EXPECT_TRUE(device->faults().empty());
  EXPECT_EQ(device->liveObjects().buffers, 1u);
  device->destroy(b);
  EXPECT_EQ(device->dump(), "destroyBuffer \"b\"\n");
}

TEST_F(MockRecording, DestroyedObjectsKeepTheirNameInLaterCalls) {
  const TextureHandle albedo = texture("albedo", 4, 4, Format::RGBA8, TextureUsage::Sampled);
  device->destroy(albedo);
  std::unique_ptr<CommandList> list = newList();
  device->clearCalls();
  list->bindTexture(0, albedo, {});
  EXPECT_EQ(device->dump(), "list#1 bindTexture binding=0 \"albedo\" sampler=null\n");
}

TEST_F(MockRecording, FaultIndexPointsAtTheCall) {
  std::unique_ptr<CommandList> list = newList();
  list->beginDebugLabel("a");
  list->endDebugLabel();
  list->endDebugLabel();
  ASSERT_EQ(device->faults().size(), 1u);
  const ValidationFault& fault = device->faults()[0];
  EXPECT_EQ(fault.callIndex, 3u);
  EXPECT_EQ(fault.list, 1u);
  EXPECT_TRUE(std::holds_alternative<EndDebugLabelCall>(device->calls()[fault.callIndex]));
  EXPECT_EQ(toString(fault),
            "#3 list#1 [2019 rhi.cmd.unbalanced_debug_label] endDebugLabel: no debug label is open");
  EXPECT_EQ(device->dumpFaults(), toString(fault) + "\n");
}

TEST_F(MockRecording, ListOutlivingItsDeviceStillRecords) {
  std::unique_ptr<CommandList> list = newList();
  device.reset();
  list->beginDebugLabel("orphan");
  list->endDebugLabel();
  EXPECT_TRUE(list->status().ok());
}

// ---- the text form of each call ----

TEST(MockCallText, DeviceCalls) {
  const TextureHandle t3{3, 1};
  const BufferHandle b1{1, 1};
  EXPECT_EQ(toString(CreateBufferCall{
                {256, BufferUsage::Vertex | BufferUsage::CopyDst, "verts"}, 256, {b1, "verts"}}),
            "createBuffer \"verts\" size=256 usage=Vertex|CopyDst data=256");
  EXPECT_EQ(toString(CreateTextureCall{{64, 32, 7, Format::BC5, TextureUsage::Sampled, ""}, {t3, ""}}),
            "createTexture texture#3 64x32 BC5 mips=7 usage=Sampled");
  SamplerDesc shadow;
  shadow.debugName = "shadow";
  shadow.compareEnable = true;
  shadow.addressU = AddressMode::ClampToBorder;
  shadow.maxAnisotropy = 4;
  EXPECT_EQ(toString(CreateSamplerCall{shadow, {{0, 1}, "shadow"}}),
            "createSampler \"shadow\" filter=Linear,Linear,Linear address=ClampToBorder,ClampToEdge "
            "border=OpaqueWhite compare=LessEqual anisotropy=4");
  GraphicsPipelineDesc g;
  g.colorFormats = {Format::RGBA16F, Format::RG8};
  g.depthFormat = Format::D32F;
  g.bindings = {{0, BindingType::UniformBuffer}, {3, BindingType::SampledTexture}};
  g.vertexBuffers = {{12}};
  EXPECT_EQ(toString(CreateGraphicsPipelineCall{g, {{0, 1}, "v"}, {{}, ""}, {{2, 1}, "skin"}}),
            "createGraphicsPipeline \"skin\" vs=\"v\" fs=null colors=[RGBA16F RG8] depth=D32F "
            "bindings=[0:UniformBuffer 3:SampledTexture] vertexBuffers=1");
  EXPECT_EQ(
      toString(CreateComputePipelineCall{{{}, {{1, BindingType::StorageTexture}}, "blur"}, {{4, 1}, ""}, {}}),
      "createComputePipeline null cs=shader#4 bindings=[1:StorageTexture]");
  EXPECT_EQ(toString(CreateTimestampPoolCall{8, {{0, 1}, ""}}), "createTimestampPool timestamps#0 count=8");
  EXPECT_EQ(toString(DestroyPipelineCall{{{1, 2}, "skin"}}), "destroyPipeline \"skin\"");
  EXPECT_EQ(toString(DestroyTimestampPoolCall{{{0, 1}, ""}, MessageId::HandleStale}),
            "destroyTimestampPool timestamps#0 -> error rhi.handle.stale");
  EXPECT_EQ(toString(WriteBufferCall{{b1, "u"}, 16, 48}), "writeBuffer \"u\" offset=16 bytes=48");
  EXPECT_EQ(toString(WriteTextureCall{{t3, "a"}, 2, 1024}), "writeTexture \"a\" mip=2 bytes=1024");
  EXPECT_EQ(toString(ReadBufferCall{{b1, "rb"}, 0, 64}), "readBuffer \"rb\" offset=0 bytes=64");
  EXPECT_EQ(toString(ReadTimestampsCall{{{0, 1}, ""}, 1, 2}), "readTimestamps timestamps#0 first=1 count=2");
  EXPECT_EQ(toString(WaitIdleCall{MessageId::DeviceLost}), "waitIdle -> error rhi.device.lost");
}

TEST(MockCallText, CommandCalls) {
  const Ref<BufferHandle> buf{{1, 1}, "buf"};
  const Ref<TextureHandle> tex{{2, 1}, "tex"};
  RenderPassDesc rp;
  rp.colors.push_back({{2, 1}, 1, LoadOp::Load, StoreOp::DontCare, {}});
  rp.depth = {{5, 1}, LoadOp::Clear, StoreOp::Store, 0.5f};
  EXPECT_EQ(toString(BeginRenderPassCall{7, rp, {tex}, {{5, 1}, ""}}),
            "list#7 beginRenderPass color0=\"tex\" mip=1 Load DontCare depth=texture#5 Clear(0.5) Store");
  EXPECT_EQ(toString(SetScissorCall{1, {-2, 4, 16, 8}}), "list#1 setScissor -2,4 16x8");
  EXPECT_EQ(toString(BindVertexBufferCall{1, 2, buf, 12}),
            "list#1 bindVertexBuffer slot=2 \"buf\" offset=12");
  EXPECT_EQ(toString(BindIndexBufferCall{1, buf, IndexType::UInt16, 0}),
            "list#1 bindIndexBuffer \"buf\" UInt16 offset=0");
  EXPECT_EQ(toString(BindUniformBufferCall{1, 0, buf, 0, 0}),
            "list#1 bindUniformBuffer binding=0 \"buf\" offset=0 size=whole");
  EXPECT_EQ(toString(BindStorageBufferCall{1, 5, buf, 64, 32}),
            "list#1 bindStorageBuffer binding=5 \"buf\" offset=64 size=32");
  EXPECT_EQ(toString(BindStorageTextureCall{1, 1, tex, 2}),
            "list#1 bindStorageTexture binding=1 \"tex\" mip=2");
  EXPECT_EQ(toString(DrawIndexedCall{1, 36, 1, 6, -3, 0}),
            "list#1 drawIndexed indexCount=36 instanceCount=1 firstIndex=6 vertexOffset=-3 firstInstance=0");
  EXPECT_EQ(toString(DispatchCall{1, 16, 16, 1}), "list#1 dispatch 16x16x1");
  EXPECT_EQ(toString(CopyBufferCall{1, buf, 0, {{3, 1}, "dst"}, 8, 24}),
            "list#1 copyBuffer \"buf\" offset=0 -> \"dst\" offset=8 size=24");
  EXPECT_EQ(toString(CopyTextureToBufferCall{1, tex, 0, buf, 4}),
            "list#1 copyTextureToBuffer \"tex\" mip=0 -> \"buf\" offset=4");
  EXPECT_EQ(toString(CopyTextureCall{1, tex, {{}, ""}}), "list#1 copyTexture \"tex\" -> null");
  EXPECT_EQ(toString(TransitionBufferCall{1, buf, ResourceState::UniformBuffer}),
            "list#1 transition \"buf\" UniformBuffer");
  EXPECT_EQ(toString(WriteTimestampCall{1, {{0, 1}, ""}, 3}), "list#1 writeTimestamp timestamps#0 index=3");
}

TEST(MockCallText, UsageStrings) {
  EXPECT_EQ(textureUsageString(TextureUsage::None), "None");
  EXPECT_EQ(textureUsageString(TextureUsage::Storage | TextureUsage::CopySrc), "Storage|CopySrc");
  EXPECT_EQ(bufferUsageString(BufferUsage::Readback | BufferUsage::Index), "Index|Readback");
}

TEST_F(MockRecording, UpdateBufferWritesAtSubmitInCommandOrder) {
  const BufferHandle joints = buffer("joints", 16, BufferUsage::CopyDst | BufferUsage::Readback);
  std::unique_ptr<CommandList> list = newList();
  list->transition(joints, ResourceState::CopyDst);
  const std::array<uint32_t, 2> first{1, 2}, second{3, 4};
  list->updateBuffer(joints, 0, std::as_bytes(std::span(first)));
  list->updateBuffer(joints, 4, std::as_bytes(std::span(second)));  // overlaps: the later write wins
  ASSERT_TRUE(device->submit(*list).ok());
  ASSERT_TRUE(device->waitIdle().ok());
  std::array<uint32_t, 3> out{};
  ASSERT_TRUE(device->readBuffer(joints, 0, std::as_writable_bytes(std::span(out))).ok());
  EXPECT_EQ(out, (std::array<uint32_t, 3>{1, 3, 4}));
  EXPECT_NE(device->dump().find("list#1 updateBuffer \"joints\" offset=4 size=8"), std::string::npos);
  EXPECT_TRUE(noFaults());
}

TEST_F(MockRecording, UpdateBufferFaults) {
  const BufferHandle noCopy = buffer("no-copy", 16, BufferUsage::Storage);
  const BufferHandle small = buffer("small", 8, BufferUsage::CopyDst);
  const std::array<uint32_t, 4> data{};
  std::unique_ptr<CommandList> list = newList();
  list->updateBuffer(noCopy, 0, std::as_bytes(std::span(data)));
  list->transition(small, ResourceState::CopyDst);
  list->updateBuffer(small, 0, std::as_bytes(std::span(data)));
  EXPECT_FALSE(device->submit(*list).ok());
  EXPECT_EQ(device->countFaults(MessageId::CmdWrongUsage), 1u);
  EXPECT_EQ(device->countFaults(MessageId::CmdCopyOutOfRange), 1u);
}

}  // namespace
}  // namespace dermis::rhi::mock::test
