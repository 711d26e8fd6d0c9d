// Command validation: each test breaks one rule in an otherwise valid recording and checks the single fault
// it causes: its MessageId, a message naming the resource, the log line and the submit result.
#include <array>
#include <vector>

#include "mock_test_support.h"

namespace dermis::rhi::mock::test {
namespace {

constexpr TextureUsage kTarget = TextureUsage::RenderTarget | TextureUsage::Sampled;

class MockValidation : public MockTest {
 protected:
  void SetUp() override {
    MockTest::SetUp();
    light = texture("light", 64, 64, Format::RGBA16F, kTarget);
    albedo = texture("albedo", 64, 64, Format::RGBA8, TextureUsage::Sampled);
    linear = sampler();
    flat = graphicsPipeline("flat", {Format::RGBA16F});
    list = newList();
  }

  // Opens a valid pass on `light`.
  void beginLight() {
    list->transition(light, ResourceState::RenderTarget);
    list->beginRenderPass(pass("lighting", {light}));
  }

  TextureHandle light, albedo;
  SamplerHandle linear;
  PipelineHandle flat;
  std::unique_ptr<CommandList> list;
};

// ---- fault plumbing ----

TEST_F(MockValidation, FirstFaultBecomesListStatusLogAndSubmitError) {
  list->endRenderPass();
  list->endDebugLabel();
  ASSERT_EQ(device->faults().size(), 2u);
  ASSERT_FALSE(list->status().ok());
  EXPECT_EQ(list->status().error().id, uint32_t(MessageId::CmdEndWithoutBegin));
  EXPECT_EQ(list->status().error().code, ErrorCode::InvalidUsage);
  ASSERT_EQ(logs.size(), 2u);
  EXPECT_EQ(logs[0].level, LogLevel::Error);
  EXPECT_EQ(logs[0].id, uint32_t(MessageId::CmdEndWithoutBegin));
  EXPECT_EQ(logs[0].text, device->faults()[0].message);
  Status status = device->submit(*list);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().id, uint32_t(MessageId::CmdEndWithoutBegin));
  EXPECT_EQ(device->callsOf<SubmitCall>()[0]->error, MessageId::CmdEndWithoutBegin);
}

TEST_F(MockValidation, FailedSubmitExecutesNothing) {
  const std::vector<std::byte> data = bytes({1, 2, 3, 4});
  const BufferHandle src = buffer("src", 4, BufferUsage::CopySrc, data);
  const BufferHandle dst = buffer("dst", 4, BufferUsage::CopyDst | BufferUsage::Readback);
  list->transition(src, ResourceState::CopySrc);
  list->transition(dst, ResourceState::CopyDst);
  list->copyBuffer(src, 0, dst, 0, 4);
  list->endDebugLabel();  // the fault
  EXPECT_TRUE(submitFails(*list, MessageId::CmdUnbalancedDebugLabel));
  std::array<std::byte, 4> out{};
  ASSERT_TRUE(device->readBuffer(dst, 0, out).ok());
  EXPECT_EQ(out[0], std::byte{0});
  EXPECT_EQ(device->state(src), ResourceState::Undefined);
}

// ---- pipelines and passes ----

TEST_F(MockValidation, DrawWithoutPipeline) {
  beginLight();
  list->draw(3);
  list->endRenderPass();
  EXPECT_TRUE(onlyFault(MessageId::CmdDrawWithoutPipeline, {"draw", "no pipeline"}));
  EXPECT_TRUE(submitFails(*list, MessageId::CmdDrawWithoutPipeline));
}

TEST_F(MockValidation, DispatchWithoutPipeline) {
  list->dispatch(1);
  EXPECT_TRUE(onlyFault(MessageId::CmdDispatchWithoutPipeline, {"dispatch"}));
}

TEST_F(MockValidation, DrawWithComputePipeline) {
  const PipelineHandle blur = computePipeline("blur");
  beginLight();
  list->bindPipeline(blur);
  list->draw(3);
  list->endRenderPass();
  EXPECT_TRUE(onlyFault(MessageId::CmdPipelineKindMismatch, {"pipeline 'blur'", "compute"}));
}

TEST_F(MockValidation, DispatchWithGraphicsPipeline) {
  list->bindPipeline(flat);
  list->dispatch(1);
  EXPECT_TRUE(onlyFault(MessageId::CmdPipelineKindMismatch, {"pipeline 'flat'", "graphics"}));
}

TEST_F(MockValidation, DrawOutsideRenderPass) {
  list->bindPipeline(flat);
  list->draw(3);
  EXPECT_TRUE(onlyFault(MessageId::CmdDrawOutsideRenderPass, {"draw"}));
}

TEST_F(MockValidation, DispatchInsideRenderPass) {
  const PipelineHandle blur = computePipeline("blur");
  beginLight();
  list->bindPipeline(blur);
  list->dispatch(4, 4);
  list->endRenderPass();
  EXPECT_TRUE(onlyFault(MessageId::CmdDispatchInsideRenderPass, {"render pass 'lighting'"}));
}

TEST_F(MockValidation, NestedRenderPass) {
  beginLight();
  list->beginRenderPass(pass("inner", {light}));
  list->endRenderPass();
  EXPECT_TRUE(onlyFault(MessageId::CmdNestedRenderPass, {"'inner'", "render pass 'lighting' is still open"}));
}

TEST_F(MockValidation, EndWithoutBegin) {
  list->endRenderPass();
  EXPECT_TRUE(onlyFault(MessageId::CmdEndWithoutBegin, {"endRenderPass"}));
}

TEST_F(MockValidation, UnclosedRenderPassIsFoundAtSubmit) {
  beginLight();
  EXPECT_TRUE(list->status().ok());
  EXPECT_TRUE(submitFails(*list, MessageId::CmdUnclosedRenderPass));
  EXPECT_TRUE(onlyFault(MessageId::CmdUnclosedRenderPass, {"list#1", "render pass 'lighting'"}));
  EXPECT_EQ(device->faults()[0].callIndex, device->calls().size() - 1);  // the submit
}

TEST_F(MockValidation, EndDebugLabelWithoutBegin) {
  list->endDebugLabel();
  EXPECT_TRUE(onlyFault(MessageId::CmdUnbalancedDebugLabel, {"endDebugLabel"}));
}

TEST_F(MockValidation, UnclosedDebugLabelIsFoundAtSubmit) {
  list->beginDebugLabel("frame");
  list->beginDebugLabel("skin");
  list->endDebugLabel();
  EXPECT_TRUE(submitFails(*list, MessageId::CmdUnbalancedDebugLabel));
  EXPECT_TRUE(onlyFault(MessageId::CmdUnbalancedDebugLabel, {"1 debug label"}));
}

TEST_F(MockValidation, RenderPassWithoutAttachments) {
  list->beginRenderPass(RenderPassDesc{});
  list->endRenderPass();
  EXPECT_TRUE(onlyFault(MessageId::CmdBadArgument, {"no attachments"}));
}

// ---- sampling a target ----

TEST_F(MockValidation, BindTextureOfTheOpenPassTarget) {
  beginLight();
  list->bindTexture(1, light, linear);
  list->endRenderPass();
  EXPECT_TRUE(onlyFault(MessageId::CmdSampledWhileTarget, {"texture 'light'", "render pass 'lighting'"}));
}

TEST_F(MockValidation, BindStorageTextureOfTheOpenPassTarget) {
  const TextureHandle image =
      texture("image", 64, 64, Format::RGBA16F, TextureUsage::Storage | TextureUsage::RenderTarget);
  list->transition(image, ResourceState::RenderTarget);
  list->beginRenderPass(pass("p", {image}));
  list->bindStorageTexture(0, image);
  list->endRenderPass();
  EXPECT_TRUE(onlyFault(MessageId::CmdSampledWhileTarget, {"texture 'image'", "binding 0"}));
}

TEST_F(MockValidation, TextureBoundBeforeThePassIsCaughtAtDraw) {
  const PipelineHandle sampling =
      graphicsPipeline("sampling", {Format::RGBA16F}, Format::Undefined, {{1, BindingType::SampledTexture}});
  list->bindTexture(1, light, linear);
  beginLight();
  list->bindPipeline(sampling);
  list->draw(3);
  list->endRenderPass();
  EXPECT_TRUE(onlyFault(MessageId::CmdSampledWhileTarget, {"draw", "texture 'light' at binding 1"}));
}

// ---- formats and sizes ----

TEST_F(MockValidation, AttachmentFormatDiffersFromPipeline) {
  const TextureHandle ldr = texture("ldr", 64, 64, Format::RGBA8, TextureUsage::RenderTarget);
  list->transition(ldr, ResourceState::RenderTarget);
  list->beginRenderPass(pass("tonemap", {ldr}));
  list->bindPipeline(flat);
  list->draw(3);
  list->endRenderPass();
  EXPECT_TRUE(onlyFault(MessageId::CmdAttachmentFormatMismatch,
                        {"pipeline 'flat'", "RGBA16F", "texture 'ldr' (RGBA8)"}));
}

TEST_F(MockValidation, AttachmentCountDiffersFromPipeline) {
  const PipelineHandle two = graphicsPipeline("two", {Format::RGBA16F, Format::RGBA16F});
  beginLight();
  list->bindPipeline(two);
  list->draw(3);
  list->endRenderPass();
  EXPECT_TRUE(onlyFault(MessageId::CmdAttachmentFormatMismatch, {"2 colour attachments", "has 1"}));
}

TEST_F(MockValidation, DepthAttachmentDiffersFromPipeline) {
  const TextureHandle depth = texture("depth", 64, 64, Format::D32F, TextureUsage::DepthTarget);
  list->transition(depth, ResourceState::DepthWrite);
  list->transition(light, ResourceState::RenderTarget);
  list->beginRenderPass(pass("p", {light}, depth));
  list->bindPipeline(flat);  // declares no depth format
  list->draw(3);
  list->endRenderPass();
  EXPECT_TRUE(onlyFault(MessageId::CmdAttachmentFormatMismatch,
                        {"depth format Undefined", "texture 'depth' (D32F)"}));
}

TEST_F(MockValidation, AttachmentsOfDifferentSizes) {
  const TextureHandle small = texture("small", 32, 32, Format::RGBA16F, kTarget);
  list->transition(light, ResourceState::RenderTarget);
  list->transition(small, ResourceState::RenderTarget);
  list->beginRenderPass(pass("mrt", {light, small}));
  list->endRenderPass();
  EXPECT_TRUE(onlyFault(MessageId::CmdAttachmentSizeMismatch,
                        {"texture 'small'", "32x32", "texture 'light'", "64x64"}));
}

TEST_F(MockValidation, AttachmentMipSetsItsSize) {
  const TextureHandle mips = texture("mips", 128, 128, Format::RGBA16F, kTarget, 2);
  list->transition(light, ResourceState::RenderTarget);
  list->transition(mips, ResourceState::RenderTarget);
  RenderPassDesc desc = pass("mip1", {light, mips});
  desc.colors[1].mipLevel = 1;  // 64x64, like `light`
  list->beginRenderPass(desc);
  list->endRenderPass();
  EXPECT_TRUE(noFaults());
}

TEST_F(MockValidation, WriteTextureWithWrongByteCount) {
  const std::vector<std::byte> data(64 * 64 * 4 - 1);
  Status status = device->writeTexture(albedo, 0, data);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().id, uint32_t(MessageId::TextureUploadSize));
  EXPECT_TRUE(onlyFault(MessageId::TextureUploadSize, {"texture 'albedo'", "16383", "16384"}));
}

TEST_F(MockValidation, WriteTextureOfBc5MipCountsWholeBlocks) {
  const TextureHandle normals = texture("normals", 8, 8, Format::BC5, TextureUsage::Sampled, 4);
  EXPECT_TRUE(device->writeTexture(normals, 0, std::vector<std::byte>(64)).ok());
  EXPECT_TRUE(device->writeTexture(normals, 3, std::vector<std::byte>(16)).ok());  // 1x1: one block
  EXPECT_FALSE(device->writeTexture(normals, 2, std::vector<std::byte>(4)).ok());
  EXPECT_TRUE(onlyFault(MessageId::TextureUploadSize, {"mip 2", "16"}));
}

TEST_F(MockValidation, WriteTextureOfMissingMip) {
  EXPECT_FALSE(device->writeTexture(albedo, 1, std::vector<std::byte>(32 * 32 * 4)).ok());
  EXPECT_TRUE(onlyFault(MessageId::TextureBadMip, {"texture 'albedo'", "mip 1"}));
}

TEST_F(MockValidation, CopyBufferOutOfRange) {
  const BufferHandle src = buffer("src", 64, BufferUsage::CopySrc);
  const BufferHandle dst = buffer("dst", 32, BufferUsage::CopyDst);
  list->transition(src, ResourceState::CopySrc);
  list->transition(dst, ResourceState::CopyDst);
  list->copyBuffer(src, 0, dst, 16, 32);
  EXPECT_TRUE(onlyFault(MessageId::CmdCopyOutOfRange, {"destination", "buffer 'dst'", "32 bytes"}));
}

TEST_F(MockValidation, CopyTextureToBufferOutOfRange) {
  const TextureHandle src = texture("src", 16, 16, Format::RGBA8, TextureUsage::CopySrc);
  const BufferHandle dst = buffer("dst", 1024, BufferUsage::CopyDst);
  list->transition(src, ResourceState::CopySrc);
  list->transition(dst, ResourceState::CopyDst);
  list->copyTextureToBuffer(src, 0, dst, 4);  // 1024 bytes at offset 4
  EXPECT_TRUE(onlyFault(MessageId::CmdCopyOutOfRange, {"texture 'src'", "1024 bytes", "buffer 'dst'"}));
}

TEST_F(MockValidation, CopyTextureOfDifferentSize) {
  const TextureHandle a = texture("a", 16, 16, Format::RGBA8, TextureUsage::CopySrc);
  const TextureHandle b = texture("b", 32, 16, Format::RGBA8, TextureUsage::CopyDst);
  list->transition(a, ResourceState::CopySrc);
  list->transition(b, ResourceState::CopyDst);
  list->copyTexture(a, b);
  EXPECT_TRUE(onlyFault(MessageId::CmdCopyOutOfRange, {"texture 'a' is 16x16", "texture 'b' is 32x16"}));
}

TEST_F(MockValidation, CopyTextureOfDifferentFormat) {
  const TextureHandle a = texture("a", 16, 16, Format::RGBA8, TextureUsage::CopySrc);
  const TextureHandle b = texture("b", 16, 16, Format::RGBA16F, TextureUsage::CopyDst);
  list->transition(a, ResourceState::CopySrc);
  list->transition(b, ResourceState::CopyDst);
  list->copyTexture(a, b);
  EXPECT_TRUE(onlyFault(MessageId::CmdFormatMismatch, {"texture 'a' is RGBA8", "texture 'b' is RGBA16F"}));
}

// ---- states ----

TEST_F(MockValidation, SampledTextureNeedsShaderRead) {
  const PipelineHandle sampling =
      graphicsPipeline("sampling", {Format::RGBA16F}, Format::Undefined, {{0, BindingType::SampledTexture}});
  beginLight();
  list->bindPipeline(sampling);
  list->bindTexture(0, albedo, linear);
  list->draw(3);
  list->endRenderPass();
  EXPECT_TRUE(list->status().ok());  // the list cannot know albedo's state at submit
  EXPECT_TRUE(submitFails(*list, MessageId::CmdMissingTransition));
  EXPECT_TRUE(onlyFault(MessageId::CmdMissingTransition,
                        {"texture 'albedo'", "state Undefined", "needs ShaderRead"}));
  EXPECT_TRUE(std::holds_alternative<DrawCall>(device->calls()[device->faults()[0].callIndex]));
}

TEST_F(MockValidation, StateKnownToTheListIsCheckedWhenRecorded) {
  const PipelineHandle sampling =
      graphicsPipeline("sampling", {Format::RGBA16F}, Format::Undefined, {{0, BindingType::SampledTexture}});
  list->transition(albedo, ResourceState::CopyDst);
  beginLight();
  list->bindPipeline(sampling);
  list->bindTexture(0, albedo, linear);
  list->draw(3);
  list->endRenderPass();
  EXPECT_TRUE(
      onlyFault(MessageId::CmdMissingTransition, {"texture 'albedo'", "state CopyDst", "needs ShaderRead"}));
  EXPECT_FALSE(list->status().ok());
}

TEST_F(MockValidation, StorageImageNeedsShaderWrite) {
  const TextureHandle image = texture("image", 64, 64, Format::RGBA16F, TextureUsage::Storage);
  const PipelineHandle blur = computePipeline("blur", {{0, BindingType::StorageTexture}});
  list->transition(image, ResourceState::ShaderRead);
  list->bindPipeline(blur);
  list->bindStorageTexture(0, image);
  list->dispatch(8, 8);
  EXPECT_TRUE(
      onlyFault(MessageId::CmdMissingTransition, {"texture 'image'", "ShaderRead", "needs ShaderWrite"}));
}

TEST_F(MockValidation, StorageBufferNeedsAShaderState) {
  const BufferHandle data = buffer("data", 256, BufferUsage::Storage);
  const PipelineHandle reduce = computePipeline("reduce", {{2, BindingType::StorageBuffer}});
  list->bindPipeline(reduce);
  list->bindStorageBuffer(2, data);
  list->dispatch(1);
  EXPECT_TRUE(submitFails(*list, MessageId::CmdMissingTransition));
  EXPECT_TRUE(onlyFault(MessageId::CmdMissingTransition,
                        {"buffer 'data'", "Undefined", "ShaderRead or ShaderWrite"}));
}

TEST_F(MockValidation, ColourAttachmentMustBeTransitionedEvenWhenCleared) {
  list->beginRenderPass(pass("lighting", {light}, {}, LoadOp::Clear));
  list->endRenderPass();
  EXPECT_TRUE(submitFails(*list, MessageId::CmdMissingTransition));
  EXPECT_TRUE(onlyFault(MessageId::CmdMissingTransition,
                        {"colour attachment 0", "texture 'light'", "needs RenderTarget"}));
}

TEST_F(MockValidation, DepthAttachmentNeedsDepthWrite) {
  const TextureHandle depth = texture("depth", 64, 64, Format::D32F, TextureUsage::DepthTarget);
  list->transition(depth, ResourceState::RenderTarget);
  list->beginRenderPass(pass("shadow", {}, depth, LoadOp::DontCare));
  list->endRenderPass();
  EXPECT_TRUE(onlyFault(MessageId::CmdMissingTransition,
                        {"depth attachment", "texture 'depth'", "needs DepthWrite"}));
}

TEST_F(MockValidation, ClearedAttachmentMayComeFromUndefined) {
  beginLight();  // Undefined -> RenderTarget, then Clear
  list->endRenderPass();
  EXPECT_TRUE(device->submit(*list).ok());
  EXPECT_TRUE(noFaults());
}

TEST_F(MockValidation, LoadedAttachmentMustHaveDefinedContents) {
  list->transition(light, ResourceState::RenderTarget);
  list->beginRenderPass(pass("accumulate", {light}, {}, LoadOp::Load));
  list->endRenderPass();
  EXPECT_TRUE(submitFails(*list, MessageId::CmdMissingTransition));
  EXPECT_TRUE(onlyFault(MessageId::CmdMissingTransition, {"texture 'light'", "LoadOp::Load", "undefined"}));
}

TEST_F(MockValidation, LoadedAttachmentWrittenByAnEarlierListIsFine) {
  beginLight();
  list->endRenderPass();
  ASSERT_TRUE(device->submit(*list).ok());
  std::unique_ptr<CommandList> next = newList();
  next->beginRenderPass(pass("accumulate", {light}, {}, LoadOp::Load));  // still RenderTarget
  next->endRenderPass();
  EXPECT_TRUE(device->submit(*next).ok());
  EXPECT_TRUE(noFaults());
}

TEST_F(MockValidation, CopyNeedsCopyStates) {
  const BufferHandle src = buffer("src", 16, BufferUsage::CopySrc);
  const BufferHandle dst = buffer("dst", 16, BufferUsage::CopyDst);
  list->transition(src, ResourceState::CopySrc);
  list->copyBuffer(src, 0, dst, 0, 16);
  EXPECT_TRUE(submitFails(*list, MessageId::CmdMissingTransition));
  EXPECT_TRUE(onlyFault(MessageId::CmdMissingTransition, {"destination buffer 'dst'", "needs CopyDst"}));
}

TEST_F(MockValidation, CopySourceTextureNeedsCopySrc) {
  const TextureHandle src = texture("src", 4, 4, Format::RGBA8, TextureUsage::CopySrc);
  const BufferHandle dst = buffer("dst", 64, BufferUsage::CopyDst);
  list->transition(src, ResourceState::ShaderRead);
  list->transition(dst, ResourceState::CopyDst);
  list->copyTextureToBuffer(src, 0, dst, 0);
  EXPECT_TRUE(
      onlyFault(MessageId::CmdMissingTransition, {"source texture 'src'", "ShaderRead", "needs CopySrc"}));
}

TEST_F(MockValidation, VertexIndexAndUniformBuffersNeedTheirStates) {
  const BufferHandle verts = buffer("verts", 36, BufferUsage::Vertex);
  const BufferHandle indices = buffer("indices", 6, BufferUsage::Index);
  const BufferHandle camera = buffer("camera", 64, BufferUsage::Uniform);
  const PipelineHandle mesh =
      graphicsPipeline("mesh", {Format::RGBA16F}, Format::Undefined, {{0, BindingType::UniformBuffer}}, 1);
  list->transition(verts, ResourceState::VertexBuffer);
  list->transition(indices, ResourceState::IndexBuffer);
  list->transition(camera, ResourceState::CopyDst);
  beginLight();
  list->bindPipeline(mesh);
  list->bindVertexBuffer(0, verts);
  list->bindIndexBuffer(indices, IndexType::UInt16);
  list->bindUniformBuffer(0, camera);
  list->drawIndexed(3);
  list->endRenderPass();
  EXPECT_TRUE(
      onlyFault(MessageId::CmdMissingTransition, {"buffer 'camera' at binding 0", "needs UniformBuffer"}));

  std::unique_ptr<CommandList> wrongVertex = newList();
  device->clearCalls();
  wrongVertex->transition(verts, ResourceState::IndexBuffer);
  wrongVertex->transition(indices, ResourceState::VertexBuffer);
  wrongVertex->transition(camera, ResourceState::UniformBuffer);
  wrongVertex->transition(light, ResourceState::RenderTarget);
  wrongVertex->beginRenderPass(pass("p", {light}));
  wrongVertex->bindPipeline(mesh);
  wrongVertex->bindVertexBuffer(0, verts);
  wrongVertex->bindIndexBuffer(indices, IndexType::UInt16);
  wrongVertex->bindUniformBuffer(0, camera);
  wrongVertex->drawIndexed(3);
  wrongVertex->endRenderPass();
  ASSERT_EQ(device->faults().size(), 2u) << device->dumpFaults();
  EXPECT_NE(device->faults()[0].message.find(
                "buffer 'verts' at vertex slot 0 is in state IndexBuffer, needs VertexBuffer"),
            std::string::npos);
  EXPECT_NE(device->faults()[1].message.find("buffer 'indices' as index buffer is in state VertexBuffer"),
            std::string::npos);
}

TEST_F(MockValidation, StatesPersistAcrossListsInSubmitOrder) {
  const PipelineHandle sampling =
      graphicsPipeline("sampling", {Format::RGBA16F}, Format::Undefined, {{0, BindingType::SampledTexture}});
  // `use` samples albedo without transitioning it; `prepare` transitions it. Recorded use-first, they are
  // valid only if `prepare` is submitted first.
  std::unique_ptr<CommandList> use = std::move(list);
  use->transition(light, ResourceState::RenderTarget);
  use->beginRenderPass(pass("p", {light}));
  use->bindPipeline(sampling);
  use->bindTexture(0, albedo, linear);
  use->draw(3);
  use->endRenderPass();
  std::unique_ptr<CommandList> prepare = newList();
  prepare->transition(albedo, ResourceState::ShaderRead);

  ASSERT_TRUE(device->submit(*prepare).ok());
  EXPECT_EQ(device->state(albedo), ResourceState::ShaderRead);
  EXPECT_TRUE(device->submit(*use).ok());
  EXPECT_TRUE(noFaults());
  EXPECT_EQ(device->state(light), ResourceState::RenderTarget);
}

TEST_F(MockValidation, StatesOfTheWrongOrderAreCaught) {
  std::unique_ptr<CommandList> use = std::move(list);
  const BufferHandle src = buffer("src", 16, BufferUsage::CopySrc);
  const BufferHandle dst = buffer("dst", 16, BufferUsage::CopyDst);
  use->transition(dst, ResourceState::CopyDst);
  use->copyBuffer(src, 0, dst, 0, 16);
  std::unique_ptr<CommandList> prepare = newList();
  prepare->transition(src, ResourceState::CopySrc);
  EXPECT_TRUE(submitFails(*use, MessageId::CmdMissingTransition));
  EXPECT_TRUE(
      onlyFault(MessageId::CmdMissingTransition, {"source buffer 'src'", "Undefined", "needs CopySrc"}));
}

TEST_F(MockValidation, TextureCannotTakeABufferState) {
  list->transition(albedo, ResourceState::VertexBuffer);
  EXPECT_TRUE(onlyFault(MessageId::CmdBadArgument, {"texture 'albedo'", "VertexBuffer"}));
}

// ---- handles ----

TEST_F(MockValidation, BindingADestroyedTexture) {
  device->destroy(albedo);
  list->bindTexture(0, albedo, linear);
  EXPECT_TRUE(onlyFault(MessageId::CmdUseAfterDestroy, {"bindTexture", "texture 'albedo' was destroyed"}));
}

TEST_F(MockValidation, ResourceDestroyedBetweenRecordAndSubmit) {
  const BufferHandle staging = buffer("staging", 16, BufferUsage::CopySrc);
  list->transition(staging, ResourceState::CopySrc);
  device->destroy(staging);
  EXPECT_TRUE(submitFails(*list, MessageId::CmdUseAfterDestroy));
  EXPECT_TRUE(onlyFault(MessageId::CmdUseAfterDestroy, {"buffer 'staging'", "destroyed before submit"}));
}

TEST_F(MockValidation, BoundTextureDestroyedBeforeTheDraw) {
  const PipelineHandle sampling =
      graphicsPipeline("sampling", {Format::RGBA16F}, Format::Undefined, {{0, BindingType::SampledTexture}});
  list->transition(albedo, ResourceState::ShaderRead);
  list->bindTexture(0, albedo, linear);
  device->destroy(albedo);
  beginLight();
  list->bindPipeline(sampling);
  list->draw(3);
  list->endRenderPass();
  ASSERT_FALSE(device->faults().empty());
  EXPECT_EQ(device->faults()[0].id, MessageId::CmdUseAfterDestroy);
  EXPECT_NE(device->faults()[0].message.find("draw: texture 'albedo' was destroyed"), std::string::npos);
}

TEST_F(MockValidation, NullHandleInACommand) {
  list->bindTexture(0, TextureHandle{}, linear);
  EXPECT_TRUE(onlyFault(MessageId::CmdUseAfterDestroy, {"bindTexture", "null texture"}));
}

TEST_F(MockValidation, NeverIssuedHandleInACommand) {
  list->transition(BufferHandle{42, 1}, ResourceState::CopySrc);
  EXPECT_TRUE(onlyFault(MessageId::CmdUseAfterDestroy, {"buffer#42", "not created by this device"}));
}

TEST_F(MockValidation, DeviceCallWithADestroyedHandle) {
  const BufferHandle b = buffer("b", 16, BufferUsage::Uniform);
  device->destroy(b);
  Status status = device->writeBuffer(b, 0, bytes({1}));
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().code, ErrorCode::InvalidHandle);
  EXPECT_TRUE(onlyFault(MessageId::HandleStale, {"writeBuffer", "buffer 'b' was destroyed"}));
}

TEST_F(MockValidation, DeviceCallWithANullHandle) {
  EXPECT_FALSE(device->writeTexture(TextureHandle{}, 0, {}).ok());
  EXPECT_TRUE(onlyFault(MessageId::HandleNull, {"writeTexture", "null texture"}));
}

TEST_F(MockValidation, DestroyTwiceIsReported) {
  device->destroy(albedo);
  device->destroy(albedo);
  EXPECT_TRUE(onlyFault(MessageId::HandleStale, {"destroyTexture", "texture 'albedo' was destroyed"}));
  EXPECT_EQ(logs.size(), 1u);
  device->destroy(TextureHandle{});  // null: ignored
  EXPECT_EQ(device->faults().size(), 1u);
}

// ---- usage flags ----

TEST_F(MockValidation, SamplingATextureWithoutSampledUsage) {
  const TextureHandle storageOnly = texture("storageOnly", 8, 8, Format::RGBA8, TextureUsage::Storage);
  list->bindTexture(0, storageOnly, linear);
  EXPECT_TRUE(onlyFault(MessageId::CmdWrongUsage, {"texture 'storageOnly'", "lacks Sampled", "has Storage"}));
}

TEST_F(MockValidation, StorageBindingOfATextureWithoutStorageUsage) {
  list->bindStorageTexture(0, albedo);
  EXPECT_TRUE(onlyFault(MessageId::CmdWrongUsage, {"texture 'albedo'", "lacks Storage"}));
}

TEST_F(MockValidation, AttachmentWithoutRenderTargetUsage) {
  list->transition(albedo, ResourceState::RenderTarget);
  list->beginRenderPass(pass("p", {albedo}));
  list->endRenderPass();
  EXPECT_TRUE(onlyFault(MessageId::CmdWrongUsage, {"texture 'albedo'", "lacks RenderTarget"}));
}

TEST_F(MockValidation, DepthAttachmentWithoutDepthTargetUsage) {
  const TextureHandle depth = texture("depth", 64, 64, Format::D32F, TextureUsage::Sampled);
  list->transition(depth, ResourceState::DepthWrite);
  list->beginRenderPass(pass("p", {}, depth));
  list->endRenderPass();
  EXPECT_TRUE(onlyFault(MessageId::CmdWrongUsage, {"texture 'depth'", "lacks DepthTarget"}));
}

TEST_F(MockValidation, BuffersWithoutTheUsageOfTheirBinding) {
  const BufferHandle plain = buffer("plain", 64, BufferUsage::Readback);
  list->bindVertexBuffer(0, plain);
  list->bindIndexBuffer(plain, IndexType::UInt32);
  list->bindUniformBuffer(0, plain);
  list->bindStorageBuffer(1, plain);
  list->copyBuffer(plain, 0, plain, 32, 16);
  const std::vector<ValidationFault>& faults = device->faults();
  ASSERT_EQ(faults.size(), 6u) << device->dumpFaults();
  const char* expected[] = {"lacks Vertex",  "lacks Index",   "lacks Uniform",
                            "lacks Storage", "lacks CopySrc", "lacks CopyDst"};
  for (size_t i = 0; i < faults.size(); ++i) {
    EXPECT_EQ(faults[i].id, MessageId::CmdWrongUsage);
    EXPECT_NE(faults[i].message.find("buffer 'plain'"), std::string::npos) << faults[i].message;
    EXPECT_NE(faults[i].message.find(expected[i]), std::string::npos) << faults[i].message;
  }
}

TEST_F(MockValidation, ReadBufferWithoutReadbackUsage) {
  const BufferHandle b = buffer("b", 16, BufferUsage::Storage);
  std::array<std::byte, 16> out{};
  Status status = device->readBuffer(b, 0, out);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().id, uint32_t(MessageId::BufferNotReadable));
  EXPECT_TRUE(onlyFault(MessageId::BufferNotReadable, {"buffer 'b'", "Readback"}));
}

TEST_F(MockValidation, ReadBufferBeforeWaitIdle) {
  const BufferHandle src = buffer("src", 16, BufferUsage::CopySrc);
  const BufferHandle rb = buffer("rb", 16, BufferUsage::CopyDst | BufferUsage::Readback);
  list->transition(src, ResourceState::CopySrc);
  list->transition(rb, ResourceState::CopyDst);
  list->copyBuffer(src, 0, rb, 0, 16);
  ASSERT_TRUE(device->submit(*list).ok());
  std::array<std::byte, 16> out{};
  EXPECT_FALSE(device->readBuffer(rb, 0, out).ok());
  EXPECT_TRUE(onlyFault(MessageId::BufferNotReadable, {"buffer 'rb'", "waitIdle"}));
  ASSERT_TRUE(device->waitIdle().ok());
  EXPECT_TRUE(device->readBuffer(rb, 0, out).ok());
}

TEST_F(MockValidation, BufferRangesOutsideTheBuffer) {
  const BufferHandle u = buffer("u", 64, BufferUsage::Uniform);
  EXPECT_FALSE(device->writeBuffer(u, 60, std::vector<std::byte>(8)).ok());
  list->bindUniformBuffer(0, u, 32, 64);
  ASSERT_EQ(device->faults().size(), 2u);
  EXPECT_EQ(device->faults()[0].id, MessageId::BufferOutOfRange);
  EXPECT_EQ(device->faults()[1].id, MessageId::BufferOutOfRange);
  EXPECT_NE(device->faults()[1].message.find("buffer 'u'"), std::string::npos);
}

// ---- bindings ----

TEST_F(MockValidation, DeclaredBindingNotBound) {
  const PipelineHandle sampling =
      graphicsPipeline("sampling", {Format::RGBA16F}, Format::Undefined, {{3, BindingType::SampledTexture}});
  beginLight();
  list->bindPipeline(sampling);
  list->draw(3);
  list->endRenderPass();
  EXPECT_TRUE(
      onlyFault(MessageId::CmdMissingBinding, {"pipeline 'sampling'", "binding 3 (sampled texture)"}));
}

TEST_F(MockValidation, BindingOfAnotherType) {
  const BufferHandle data = buffer("data", 64, BufferUsage::Storage);
  const PipelineHandle sampling =
      graphicsPipeline("sampling", {Format::RGBA16F}, Format::Undefined, {{3, BindingType::SampledTexture}});
  beginLight();
  list->bindPipeline(sampling);
  list->bindStorageBuffer(3, data);
  list->draw(3);
  list->endRenderPass();
  EXPECT_TRUE(
      onlyFault(MessageId::CmdBindingTypeMismatch, {"binding 3 (sampled texture)", "storage buffer"}));
}

TEST_F(MockValidation, PushUniformsSatisfyAUniformBinding) {
  const PipelineHandle constants =
      graphicsPipeline("constants", {Format::RGBA16F}, Format::Undefined, {{0, BindingType::UniformBuffer}});
  beginLight();
  list->bindPipeline(constants);
  list->pushUniforms(0, 1.0f);
  list->draw(3);
  list->endRenderPass();
  EXPECT_TRUE(device->submit(*list).ok());
  EXPECT_TRUE(noFaults());
}

TEST_F(MockValidation, VertexBufferNotBound) {
  const PipelineHandle mesh = graphicsPipeline("mesh", {Format::RGBA16F}, Format::Undefined, {}, 2);
  const BufferHandle verts = buffer("verts", 48, BufferUsage::Vertex);
  list->transition(verts, ResourceState::VertexBuffer);
  beginLight();
  list->bindPipeline(mesh);
  list->bindVertexBuffer(0, verts);
  list->draw(3);
  list->endRenderPass();
  EXPECT_TRUE(onlyFault(MessageId::CmdMissingVertexBuffer, {"pipeline 'mesh'", "slot 1"}));
}

TEST_F(MockValidation, DrawIndexedWithoutIndexBuffer) {
  beginLight();
  list->bindPipeline(flat);
  list->drawIndexed(3);
  list->endRenderPass();
  EXPECT_TRUE(onlyFault(MessageId::CmdMissingIndexBuffer, {"drawIndexed"}));
}

TEST_F(MockValidation, PushUniformsOverTheLimit) {
  // Explicit spans: a std::vector argument would pick the pushUniforms<T> template and push the vector
  // object.
  const std::vector<std::byte> big(4097);
  list->pushUniforms(5, std::span<const std::byte>(big));
  EXPECT_TRUE(onlyFault(MessageId::CmdUniformTooLarge, {"binding 5", "4097", "4096"}));
  std::unique_ptr<CommandList> atLimit = newList();
  const std::vector<std::byte> limit(4096);
  atLimit->pushUniforms(5, std::span<const std::byte>(limit));
  EXPECT_EQ(device->faults().size(), 1u);
  EXPECT_EQ(device->callsOf<PushUniformsCall>().back()->data.size(), 4096u);
}

// ---- instrumentation and submission ----

TEST_F(MockValidation, TimestampBeyondThePool) {
  const QueryPoolHandle pool = device->createTimestampPool(2).value();
  list->writeTimestamp(pool, 2);
  EXPECT_TRUE(onlyFault(MessageId::CmdQueryOutOfRange, {"index 2", "timestamp pool#0", "2 queries"}));
}

TEST_F(MockValidation, ListSubmittedTwice) {
  list->beginDebugLabel("once");
  list->endDebugLabel();
  ASSERT_TRUE(device->submit(*list).ok());
  EXPECT_TRUE(submitFails(*list, MessageId::CmdListReused));
  EXPECT_TRUE(onlyFault(MessageId::CmdListReused, {"list#1", "submitted before"}));
  EXPECT_EQ(device->faults()[0].list, 1u);
}

class ForeignList final : public CommandList {
 public:
  Status status() const override { return okStatus(); }
  void beginRenderPass(const RenderPassDesc&) override {}
  void endRenderPass() override {}
  void setViewport(const Viewport&) override {}
  void setScissor(const Rect&) override {}
  void bindPipeline(PipelineHandle) override {}
  void bindVertexBuffer(uint32_t, BufferHandle, uint64_t) override {}
  void bindIndexBuffer(BufferHandle, IndexType, uint64_t) override {}
  void bindUniformBuffer(uint32_t, BufferHandle, uint64_t, uint64_t) override {}
  void bindStorageBuffer(uint32_t, BufferHandle, uint64_t, uint64_t) override {}
  void bindTexture(uint32_t, TextureHandle, SamplerHandle) override {}
  void bindStorageTexture(uint32_t, TextureHandle, uint32_t) override {}
  void pushUniforms(uint32_t, std::span<const std::byte>) override {}
  void draw(uint32_t, uint32_t, uint32_t, uint32_t) override {}
  void drawIndexed(uint32_t, uint32_t, uint32_t, int32_t, uint32_t) override {}
  void dispatch(uint32_t, uint32_t, uint32_t) override {}
  void copyBuffer(BufferHandle, uint64_t, BufferHandle, uint64_t, uint64_t) override {}
  void updateBuffer(BufferHandle, uint64_t, std::span<const std::byte>) override {}
  void copyTextureToBuffer(TextureHandle, uint32_t, BufferHandle, uint64_t) override {}
  void copyTexture(TextureHandle, TextureHandle) override {}
  void transition(TextureHandle, ResourceState) override {}
  void transition(BufferHandle, ResourceState) override {}
  void writeTimestamp(QueryPoolHandle, uint32_t) override {}
  void beginDebugLabel(std::string_view) override {}
  void endDebugLabel() override {}
};

TEST_F(MockValidation, ListOfAnotherDevice) {
  ForeignList foreign;
  EXPECT_FALSE(device->submit(foreign).ok());
  std::unique_ptr<MockDevice> other = createMockDevice();
  std::unique_ptr<CommandList> otherList = other->createCommandList().value();
  EXPECT_FALSE(device->submit(*otherList).ok());
  ASSERT_EQ(device->faults().size(), 2u);
  EXPECT_EQ(device->faults()[0].id, MessageId::HandleStale);
  EXPECT_EQ(device->faults()[1].id, MessageId::HandleStale);
  EXPECT_EQ(device->callsOf<SubmitCall>()[0]->list, 0u);
}

}  // namespace
}  // namespace dermis::rhi::mock::test
