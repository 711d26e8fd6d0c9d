// Recording errors: the first one is kept, status() and submit() return it, and nothing of the list runs.
#include "gl_test_support.h"

namespace dermis::test {
namespace {

using namespace rhi;
using rhi::MessageId;  // not dermis::MessageId, the plugin's ids

constexpr const char* kComputeSource = R"(#version 450
layout(local_size_x = 1) in;
layout(std430, binding = 0) buffer Out { uint value; };
void main() { value = 7u; }
)";

class GlCommandErrors : public GlBackend {
 protected:
  void SetUp() override {
    GlBackend::SetUp();
    if (HasFatalFailure()) return;
    targetDesc_ = {16, 16, 1, Format::RGBA8, TextureUsage::RenderTarget | TextureUsage::Sampled, "target"};
    target_ = texture(targetDesc_);
    rects_ = rectPipeline({Format::RGBA8});
    OwnedShader cs(dev(), shader(ShaderStage::Compute, kComputeSource, "one.comp"));
    auto compute = dev().createComputePipeline({cs.get(), {{0, BindingType::StorageBuffer}}, "one"});
    ASSERT_OK(compute);
    compute_ = compute.value();
  }

  RenderPassDesc pass() const {
    RenderPassDesc desc;
    desc.colors.push_back({target_});
    return desc;
  }

  // Records with `record`, then expects status() and submit() to fail with `id`.
  template <class Record>
  ::testing::AssertionResult recordingFails(MessageId id, std::initializer_list<std::string_view> needles,
                                            Record&& record) {
    auto list = dev().createCommandList();
    if (!list.ok()) return ::testing::AssertionFailure() << list.error().describe();
    record(*list.value());
    if (auto r = failsWith(list.value()->status(), id, needles); !r) return r << " (status)";
    return failsWith(dev().submit(*list.value()), id, needles) << " (submit)";
  }

  TextureDesc targetDesc_;
  TextureHandle target_;
  PipelineHandle rects_;
  PipelineHandle compute_;
};

TEST_F(GlCommandErrors, DrawWithoutPipelineExecutesNothing) {
  // The list's first command would overwrite `dst`: after the failed submit it must still hold its poison.
  BufferHandle src = buffer(64, BufferUsage::CopySrc, std::vector<std::byte>(64, std::byte{0}));
  BufferHandle dst = buffer(64, BufferUsage::CopyDst | BufferUsage::Readback, poison(64));
  EXPECT_TRUE(recordingFails(MessageId::CmdDrawWithoutPipeline, {"draw without a bound graphics pipeline"},
                             [&](CommandList& list) {
                               list.copyBuffer(src, 0, dst, 0, 64);
                               list.beginRenderPass(pass());
                               list.draw(3);
                               list.endRenderPass();
                             }));
  ASSERT_OK_AND_ASSIGN(auto bytes, readBuffer(dst, 64));
  EXPECT_EQ(bytes, poison(64));
}

TEST_F(GlCommandErrors, ListsAreSubmittedOnce) {
  auto list = dev().createCommandList();
  ASSERT_OK(list);
  list.value()->beginRenderPass(pass());
  list.value()->endRenderPass();
  ASSERT_OK(dev().submit(*list.value()));
  EXPECT_TRUE(failsWith(dev().submit(*list.value()), MessageId::CmdListReused, {"submitted before"}));
}

TEST_F(GlCommandErrors, ListsOfAnotherDeviceAreRefused) {
  auto other = gl::createDevice({&egl::HeadlessContext::getProcAddress, {}, false});
  ASSERT_OK(other);
  auto list = other.value()->createCommandList();
  ASSERT_OK(list);
  EXPECT_TRUE(failsWith(dev().submit(*list.value()), MessageId::CmdBadArgument, {"another device"}));
}

TEST_F(GlCommandErrors, PassStructure) {
  EXPECT_TRUE(
      recordingFails(MessageId::CmdNestedRenderPass, {"inside an open render pass"}, [&](CommandList& l) {
        l.beginRenderPass(pass());
        l.beginRenderPass(pass());
      }));
  EXPECT_TRUE(recordingFails(MessageId::CmdEndWithoutBegin, {}, [&](CommandList& l) { l.endRenderPass(); }));
  auto open = dev().createCommandList();
  ASSERT_OK(open);
  open.value()->beginRenderPass(pass());
  EXPECT_TRUE(open.value()->status().ok());  // legitimately open while recording...
  EXPECT_TRUE(failsWith(dev().submit(*open.value()), MessageId::CmdUnclosedRenderPass));  // ...not at submit
  EXPECT_TRUE(recordingFails(MessageId::CmdBadArgument, {"no attachments"},
                             [&](CommandList& l) { l.beginRenderPass(RenderPassDesc{}); }));
}

TEST_F(GlCommandErrors, DrawAndDispatchPlacement) {
  EXPECT_TRUE(
      recordingFails(MessageId::CmdDrawOutsideRenderPass, {"outside a render pass"}, [&](CommandList& l) {
        l.bindPipeline(rects_);
        l.draw(6);
      }));
  EXPECT_TRUE(recordingFails(MessageId::CmdDispatchInsideRenderPass, {}, [&](CommandList& l) {
    l.beginRenderPass(pass());
    l.bindPipeline(compute_);
    l.dispatch(1);
  }));
  EXPECT_TRUE(
      recordingFails(MessageId::CmdDispatchWithoutPipeline, {}, [&](CommandList& l) { l.dispatch(1); }));
  EXPECT_TRUE(
      recordingFails(MessageId::CmdPipelineKindMismatch, {"is a compute pipeline"}, [&](CommandList& l) {
        l.beginRenderPass(pass());
        l.bindPipeline(compute_);
        l.draw(3);
      }));
  EXPECT_TRUE(
      recordingFails(MessageId::CmdPipelineKindMismatch, {"is a graphics pipeline"}, [&](CommandList& l) {
        l.bindPipeline(rects_);
        l.dispatch(1);
      }));
}

TEST_F(GlCommandErrors, Bindings) {
  EXPECT_TRUE(recordingFails(MessageId::CmdMissingBinding, {"uniform buffer binding 0"}, [&](CommandList& l) {
    l.beginRenderPass(pass());
    l.bindPipeline(rects_);
    l.draw(6);
  }));
  BufferHandle storage = buffer(16, BufferUsage::Storage);
  EXPECT_TRUE(
      recordingFails(MessageId::CmdBindingTypeMismatch, {"storage buffer is bound"}, [&](CommandList& l) {
        l.beginRenderPass(pass());
        l.bindPipeline(rects_);
        l.bindStorageBuffer(0, storage);
        l.draw(6);
      }));
  EXPECT_TRUE(recordingFails(MessageId::CmdWrongUsage, {"lacks Uniform usage"},
                             [&](CommandList& l) { l.bindUniformBuffer(0, storage); }));
  EXPECT_TRUE(recordingFails(MessageId::CmdUniformTooLarge, {"4097 bytes"}, [&](CommandList& l) {
    // As a span: a vector argument would pick the template overload and push the vector object itself.
    const std::vector<std::byte> big(4097);
    l.pushUniforms(0, std::span<const std::byte>(big));
  }));
  ASSERT_OK_AND_ASSIGN(SamplerHandle sampler, dev().createSampler({}));
  // Sampling the pass's own target: a feedback loop.
  const std::string sampling = R"(#version 450
layout(binding = 1) uniform sampler2D source;
layout(location = 0) out vec4 color;
void main() { color = texelFetch(source, ivec2(0), 0); }
)";
  const std::string fullscreen = "#version 450\nvoid main() { gl_Position = vec4(0.0); }\n";
  OwnedShader vs(dev(), shader(ShaderStage::Vertex, fullscreen, "point.vert"));
  OwnedShader fs(dev(), shader(ShaderStage::Fragment, sampling, "sample.frag"));
  GraphicsPipelineDesc desc;
  desc.vertexShader = vs.get();
  desc.fragmentShader = fs.get();
  desc.colorFormats = {Format::RGBA8};
  desc.bindings = {{1, BindingType::SampledTexture}};
  ASSERT_OK_AND_ASSIGN(PipelineHandle sampler2d, dev().createGraphicsPipeline(desc));
  EXPECT_TRUE(recordingFails(MessageId::CmdSampledWhileTarget, {"binding 1"}, [&](CommandList& l) {
    l.bindTexture(1, target_, sampler);
    l.beginRenderPass(pass());
    l.bindPipeline(sampler2d);
    l.draw(3);
  }));
}

TEST_F(GlCommandErrors, VertexAndIndexBuffers) {
  const std::string source =
      "#version 450\nlayout(location = 0) in vec4 p;\nvoid main() { gl_Position = p; }\n";
  OwnedShader vs(dev(), shader(ShaderStage::Vertex, source, "p.vert"));
  GraphicsPipelineDesc desc;
  desc.vertexShader = vs.get();
  desc.vertexBuffers = {{16}};
  desc.vertexAttributes = {{0, 0, VertexFormat::Float4, 0}};
  desc.colorFormats = {Format::RGBA8};
  ASSERT_OK_AND_ASSIGN(PipelineHandle pipeline, dev().createGraphicsPipeline(desc));
  BufferHandle vertices = buffer(64, BufferUsage::Vertex);
  EXPECT_TRUE(recordingFails(MessageId::CmdMissingVertexBuffer, {"slot 0"}, [&](CommandList& l) {
    l.beginRenderPass(pass());
    l.bindPipeline(pipeline);
    l.draw(3);
  }));
  EXPECT_TRUE(recordingFails(MessageId::CmdMissingIndexBuffer, {}, [&](CommandList& l) {
    l.beginRenderPass(pass());
    l.bindPipeline(pipeline);
    l.bindVertexBuffer(0, vertices);
    l.drawIndexed(3);
  }));
  EXPECT_TRUE(recordingFails(MessageId::CmdWrongUsage, {"lacks Index usage"},
                             [&](CommandList& l) { l.bindIndexBuffer(vertices, IndexType::UInt32); }));
}

TEST_F(GlCommandErrors, AttachmentsMustMatch) {
  PipelineHandle hdr = rectPipeline({Format::RGBA16F});
  EXPECT_TRUE(
      recordingFails(MessageId::CmdAttachmentFormatMismatch, {"[RGBA16F]", "[RGBA8]"}, [&](CommandList& l) {
        l.beginRenderPass(pass());
        l.bindPipeline(hdr);
        l.pushUniforms(0, RectUniforms{});
        l.draw(6);
      }));
  TextureHandle small = texture({8, 8, 1, Format::RGBA8, TextureUsage::RenderTarget, "small"});
  EXPECT_TRUE(recordingFails(MessageId::CmdAttachmentSizeMismatch, {"'small' is 8x8"}, [&](CommandList& l) {
    RenderPassDesc desc = pass();
    desc.colors.push_back({small});
    l.beginRenderPass(desc);
  }));
  TextureHandle sampledOnly = texture({16, 16, 1, Format::RGBA8, TextureUsage::Sampled, "sampled"});
  EXPECT_TRUE(recordingFails(MessageId::CmdWrongUsage, {"without RenderTarget usage"}, [&](CommandList& l) {
    RenderPassDesc desc;
    desc.colors.push_back({sampledOnly});
    l.beginRenderPass(desc);
  }));
}

TEST_F(GlCommandErrors, CopiesAndQueries) {
  BufferHandle src = buffer(64, BufferUsage::CopySrc);
  BufferHandle dst = buffer(32, BufferUsage::CopyDst);
  EXPECT_TRUE(recordingFails(MessageId::CmdCopyOutOfRange, {"64 bytes"},
                             [&](CommandList& l) { l.copyBuffer(src, 0, dst, 0, 64); }));
  EXPECT_TRUE(
      recordingFails(MessageId::CmdWrongUsage, {}, [&](CommandList& l) { l.copyBuffer(dst, 0, src, 0, 8); }));
  TextureHandle t = texture({16, 16, 1, Format::RGBA8, TextureUsage::CopySrc, "t"});
  EXPECT_TRUE(recordingFails(MessageId::CmdCopyOutOfRange, {"1024 bytes"},
                             [&](CommandList& l) { l.copyTextureToBuffer(t, 0, dst, 0); }));
  EXPECT_TRUE(recordingFails(MessageId::CmdBadArgument, {"inside a render pass"}, [&](CommandList& l) {
    l.beginRenderPass(pass());
    l.copyBuffer(src, 0, dst, 0, 8);
  }));
  EXPECT_TRUE(recordingFails(MessageId::CmdCopyOutOfRange, {"do not fit"},
                             [&](CommandList& l) { l.updateBuffer(dst, 30, poison(4)); }));
  EXPECT_TRUE(recordingFails(MessageId::CmdBadArgument, {"65536"}, [&](CommandList& l) {
    l.updateBuffer(dst, 0, std::vector<std::byte>(CommandList::kMaxUpdateBufferBytes + 1));
  }));
  EXPECT_TRUE(recordingFails(MessageId::CmdWrongUsage, {"lacks CopyDst"},
                             [&](CommandList& l) { l.updateBuffer(src, 0, poison(4)); }));
  ASSERT_OK_AND_ASSIGN(QueryPoolHandle pool, dev().createTimestampPool(2));
  EXPECT_TRUE(recordingFails(MessageId::CmdQueryOutOfRange, {"index 2 in a pool of 2"},
                             [&](CommandList& l) { l.writeTimestamp(pool, 2); }));
}

TEST_F(GlCommandErrors, DebugLabelsMustBalance) {
  EXPECT_TRUE(recordingFails(MessageId::CmdUnbalancedDebugLabel, {"without beginDebugLabel"},
                             [&](CommandList& l) { l.endDebugLabel(); }));
  EXPECT_TRUE(
      recordingFails(MessageId::CmdUnbalancedDebugLabel, {"opened before the pass"}, [&](CommandList& l) {
        l.beginDebugLabel("outer");
        l.beginRenderPass(pass());
        l.endDebugLabel();
      }));
  EXPECT_TRUE(
      recordingFails(MessageId::CmdUnbalancedDebugLabel, {"opened inside the pass"}, [&](CommandList& l) {
        l.beginRenderPass(pass());
        l.beginDebugLabel("inner");
        l.endRenderPass();
      }));
  auto list = dev().createCommandList();
  ASSERT_OK(list);
  list.value()->beginDebugLabel("never closed");
  EXPECT_TRUE(failsWith(dev().submit(*list.value()), MessageId::CmdUnbalancedDebugLabel, {"still open"}));
}

TEST_F(GlCommandErrors, StaleHandles) {
  BufferHandle gone = buffer(16, BufferUsage::Storage);
  dev().destroy(gone);
  EXPECT_TRUE(recordingFails(MessageId::CmdUseAfterDestroy, {"destroyed (stale) storage buffer handle"},
                             [&](CommandList& l) { l.bindStorageBuffer(0, gone); }));
  EXPECT_TRUE(recordingFails(MessageId::CmdUseAfterDestroy, {"null pipeline handle"},
                             [&](CommandList& l) { l.bindPipeline(PipelineHandle{}); }));
  // Destroyed after recording, before submit: caught before anything runs.
  BufferHandle later = buffer(16, BufferUsage::Storage);
  auto list = dev().createCommandList();
  ASSERT_OK(list);
  list.value()->bindPipeline(compute_);
  list.value()->bindStorageBuffer(0, later);
  list.value()->dispatch(1);
  ASSERT_OK(list.value()->status());
  dev().destroy(later);
  EXPECT_TRUE(failsWith(dev().submit(*list.value()), MessageId::CmdUseAfterDestroy,
                        {"destroyed after it was recorded"}));
}

TEST_F(GlCommandErrors, FirstErrorIsKept) {
  auto list = dev().createCommandList();
  ASSERT_OK(list);
  list.value()->endRenderPass();  // first
  list.value()->dispatch(1);      // second: ignored
  EXPECT_TRUE(failsWith(list.value()->status(), MessageId::CmdEndWithoutBegin));
}

}  // namespace
}  // namespace dermis::test
