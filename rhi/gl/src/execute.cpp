// Device::submit: replays a validated list on the GL context. Recording already checked every command, so
// execution only translates; the few failures left (an incomplete framebuffer, an allocation) stop the run.
#include <algorithm>
#include <array>
#include <string>
#include <variant>

#include "formats.h"
#include "gl_device_impl.h"
#include "gl_util.h"
#include "host_state.h"

namespace dermis::rhi::gl {
namespace {

class Executor {
 public:
  Executor(GlDevice& device, const RecordedList& list)
      : device_(device), gl_(device.gl()), list_(list), drawBuffers_(device.limits().maxDrawBuffers) {}

  Status run() {
    // Everything below may change is the host's again when run() returns.
    HostStateScope host(gl_, device_.compatibility(), device_.limits().maxDrawBuffers,
                        TouchedBindings::of(list_));
    // The RHI's clip space is [0, 1] depth (DeviceInfo::depthZeroToOne) with GL's bottom-left origin.
    gl_.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    resetState();
    if (!list_.uniforms.empty()) {
      DERMIS_ASSIGN_OR_RETURN(
          uniformBase_, device_.uniformRing().upload(gl_, list_.uniforms, device_.limits().uniformAlignment));
    }
    Status status;
    for (const cmd::Command& command : list_.commands) {
      status = std::visit([this](const auto& c) { return execute(c); }, command);
      if (!status) break;
    }
    // After a failure part-way, the context's debug group stack must still be balanced for the host.
    for (; openGroups_ > 0; --openGroups_) gl_.PopDebugGroup();
    return status;
  }

 private:
  // State that the pipelines never set but a host may have changed. Blend and colour-mask state is set per
  // draw buffer only for the indices a render pass can attach (the host state scope saves exactly those).
  void resetState() {
    for (GLenum cap :
         {GL_STENCIL_TEST, GL_RASTERIZER_DISCARD, GL_COLOR_LOGIC_OP, GL_PRIMITIVE_RESTART,
          GL_PRIMITIVE_RESTART_FIXED_INDEX, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_COVERAGE, GL_SAMPLE_MASK,
          GL_DEPTH_CLAMP, GL_CLIP_DISTANCE0, GL_CLIP_DISTANCE1, GL_CLIP_DISTANCE2, GL_CLIP_DISTANCE3,
          GL_CLIP_DISTANCE4, GL_CLIP_DISTANCE5, GL_CLIP_DISTANCE6, GL_CLIP_DISTANCE7})
      gl_.Disable(cap);
    gl_.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    // GL's default; llvmpipe's triangle setup rounds differently with the other convention.
    gl_.ProvokingVertex(GL_LAST_VERTEX_CONVENTION);
    for (GLuint i = 0; i < drawBuffers_; ++i) gl_.ColorMaski(i, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  }

  void pushGroup(const char* text, size_t length) {
    const size_t limit = device_.limits().maxDebugMessageLength - 1;
    gl_.PushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, GLsizei(std::min(length, limit)), text);
    ++openGroups_;
  }

  void popGroup() {
    gl_.PopDebugGroup();
    --openGroups_;
  }

  // ---- render passes ----

  Status execute(const cmd::BeginRenderPass& c) {
    const RenderPassDesc& pass = list_.passes[c.pass];
    passGroup_ = !pass.debugName.empty();
    if (passGroup_) pushGroup(pass.debugName.data(), pass.debugName.size());

    FramebufferKey key;
    bool srgb = false;
    uint32_t width = 0, height = 0;
    for (const ColorAttachment& color : pass.colors) {
      const GlTexture& texture = *device_.object(color.texture);
      key.colors[key.colorCount] = texture.name;
      key.mipLevels[key.colorCount++] = color.mipLevel;
      srgb = srgb || texture.desc.format == Format::RGBA8_SRGB;
      width = mipExtent(texture.desc.width, color.mipLevel);
      height = mipExtent(texture.desc.height, color.mipLevel);
    }
    if (!pass.depth.texture.isNull()) {
      const GlTexture& texture = *device_.object(pass.depth.texture);
      key.depth = texture.name;
      width = texture.desc.width;
      height = texture.desc.height;
    }
    DERMIS_ASSIGN_OR_RETURN(framebuffer_, device_.framebuffers().get(gl_, key));
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
    // sRGB attachments encode on write (and their clear colour, given linear, on clear); other formats are
    // unaffected, but the host's setting is restored after submit anyway.
    if (srgb)
      gl_.Enable(GL_FRAMEBUFFER_SRGB);
    else
      gl_.Disable(GL_FRAMEBUFFER_SRGB);

    // Viewport and scissor 0 only: the shaders never select another, and the host's others stay untouched.
    gl_.ViewportIndexedf(0, 0.0f, 0.0f, float(width), float(height));
    gl_.DepthRangeIndexed(0, 0.0, 1.0);
    gl_.Enablei(GL_SCISSOR_TEST, 0);
    gl_.ScissorIndexed(0, 0, 0, GLsizei(width), GLsizei(height));

    // Clears obey the depth write mask; the bound pipeline's mask is put back below.
    gl_.DepthMask(GL_TRUE);
    std::array<GLenum, kMaxColorAttachments + 1> discard{};
    GLsizei discardCount = 0;
    for (size_t i = 0; i < pass.colors.size(); ++i) {
      const ColorAttachment& color = pass.colors[i];
      if (color.load == LoadOp::Clear)
        gl_.ClearNamedFramebufferfv(framebuffer_, GL_COLOR, GLint(i), color.clearColor);
      if (color.load == LoadOp::DontCare) discard[size_t(discardCount++)] = GLenum(GL_COLOR_ATTACHMENT0 + i);
    }
    if (!pass.depth.texture.isNull()) {
      if (pass.depth.load == LoadOp::Clear)
        gl_.ClearNamedFramebufferfv(framebuffer_, GL_DEPTH, 0, &pass.depth.clearDepth);
      if (pass.depth.load == LoadOp::DontCare) discard[size_t(discardCount++)] = GL_DEPTH_ATTACHMENT;
    }
    // Undefined contents: tell the driver it need not load them (tile-based GPUs skip the read).
    if (discardCount) gl_.InvalidateNamedFramebufferData(framebuffer_, discardCount, discard.data());
    if (pipeline_ && !pipeline_->compute) gl_.DepthMask(pipeline_->depth.write ? GL_TRUE : GL_FALSE);
    pass_ = &pass;
    return okStatus();
  }

  Status execute(const cmd::EndRenderPass&) {
    std::array<GLenum, kMaxColorAttachments + 1> discard{};
    GLsizei discardCount = 0;
    for (size_t i = 0; i < pass_->colors.size(); ++i)
      if (pass_->colors[i].store == StoreOp::DontCare)
        discard[size_t(discardCount++)] = GLenum(GL_COLOR_ATTACHMENT0 + i);
    if (!pass_->depth.texture.isNull() && pass_->depth.store == StoreOp::DontCare)
      discard[size_t(discardCount++)] = GL_DEPTH_ATTACHMENT;
    if (discardCount) gl_.InvalidateNamedFramebufferData(framebuffer_, discardCount, discard.data());
    if (passGroup_) popGroup();
    pass_ = nullptr;
    return okStatus();
  }

  Status execute(const cmd::SetViewport& c) {
    const Viewport& v = c.viewport;
    gl_.ViewportIndexedf(0, v.x, v.y, v.width, v.height);
    gl_.DepthRangeIndexed(0, v.minDepth, v.maxDepth);
    return okStatus();
  }

  Status execute(const cmd::SetScissor& c) {
    gl_.ScissorIndexed(0, c.rect.x, c.rect.y, GLsizei(c.rect.width), GLsizei(c.rect.height));
    return okStatus();
  }

  // ---- state ----

  Status execute(const cmd::BindPipeline& c) {
    pipeline_ = device_.object(c.pipeline);
    gl_.UseProgram(pipeline_->program);
    if (pipeline_->compute) return okStatus();
    gl_.BindVertexArray(pipeline_->vao);

    const RasterState& raster = pipeline_->raster;
    if (raster.cull == CullMode::None) {
      gl_.Disable(GL_CULL_FACE);
    } else {
      gl_.Enable(GL_CULL_FACE);
      gl_.CullFace(raster.cull == CullMode::Back ? GL_BACK : GL_FRONT);
    }
    gl_.FrontFace(raster.frontFace == FrontFace::CounterClockwise ? GL_CCW : GL_CW);
    if (raster.depthBiasConstant != 0.0f || raster.depthBiasSlope != 0.0f) {
      gl_.Enable(GL_POLYGON_OFFSET_FILL);
      gl_.PolygonOffset(raster.depthBiasSlope, raster.depthBiasConstant);
    } else {
      gl_.Disable(GL_POLYGON_OFFSET_FILL);
    }

    // GL writes depth only while the depth test is on: a write without a test becomes an ALWAYS test.
    const DepthState& depth = pipeline_->depth;
    if (depth.test || depth.write) {
      gl_.Enable(GL_DEPTH_TEST);
      gl_.DepthFunc(depth.test ? compareFunc(depth.compare) : GL_ALWAYS);
    } else {
      gl_.Disable(GL_DEPTH_TEST);
    }
    gl_.DepthMask(depth.write ? GL_TRUE : GL_FALSE);

    for (GLuint i = 0; i < drawBuffers_; ++i) {
      switch (pipeline_->blend) {
        case BlendMode::Opaque:
          gl_.Disablei(GL_BLEND, i);
          break;
        case BlendMode::Additive:
          gl_.Enablei(GL_BLEND, i);
          gl_.BlendEquationi(i, GL_FUNC_ADD);
          gl_.BlendFunci(i, GL_ONE, GL_ONE);
          break;
        case BlendMode::AlphaBlend:
          gl_.Enablei(GL_BLEND, i);
          gl_.BlendEquationi(i, GL_FUNC_ADD);
          gl_.BlendFuncSeparatei(i, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
          break;
      }
    }
    return okStatus();
  }

  Status execute(const cmd::BindVertexBuffer& c) {
    vertexBuffers_[c.slot] = {device_.object(c.buffer)->name, c.offset};
    return okStatus();
  }

  Status execute(const cmd::BindIndexBuffer& c) {
    indexBuffer_ = device_.object(c.buffer)->name;
    indexType_ = c.type;
    indexOffset_ = c.offset;
    return okStatus();
  }

  Status execute(const cmd::BindBufferRange& c) {
    const GLenum target = c.type == BindingType::UniformBuffer ? GL_UNIFORM_BUFFER : GL_SHADER_STORAGE_BUFFER;
    gl_.BindBufferRange(target, c.binding, device_.object(c.buffer)->name, GLintptr(c.offset),
                        GLsizeiptr(c.size));
    return okStatus();
  }

  Status execute(const cmd::BindTexture& c) {
    gl_.BindTextureUnit(c.binding, device_.object(c.texture)->name);
    gl_.BindSampler(c.binding, device_.object(c.sampler)->name);
    return okStatus();
  }

  Status execute(const cmd::BindStorageTexture& c) {
    const GlTexture& texture = *device_.object(c.texture);
    gl_.BindImageTexture(c.binding, texture.name, GLint(c.mipLevel), GL_FALSE, 0, GL_READ_WRITE,
                         glFormat(texture.desc.format).internalFormat);
    return okStatus();
  }

  Status execute(const cmd::PushUniforms& c) {
    gl_.BindBufferRange(GL_UNIFORM_BUFFER, c.binding, device_.uniformRing().buffer(),
                        GLintptr(uniformBase_ + c.offset), GLsizeiptr(c.size));
    return okStatus();
  }

  // ---- work ----

  // Buffers join the pipeline's vertex array at draw time, because binds and pipeline changes may come in
  // any order and the stride lives in the pipeline.
  void attachVertexBuffers(bool indexed) {
    for (size_t slot = 0; slot < pipeline_->vertexBuffers.size(); ++slot)
      gl_.VertexArrayVertexBuffer(pipeline_->vao, GLuint(slot), vertexBuffers_[slot].name,
                                  GLintptr(vertexBuffers_[slot].offset),
                                  GLsizei(pipeline_->vertexBuffers[slot].stride));
    if (indexed) gl_.VertexArrayElementBuffer(pipeline_->vao, indexBuffer_);
  }

  Status execute(const cmd::Draw& c) {
    attachVertexBuffers(false);
    gl_.DrawArraysInstancedBaseInstance(pipeline_->topology, GLint(c.firstVertex), GLsizei(c.vertexCount),
                                        GLsizei(c.instanceCount), c.firstInstance);
    return okStatus();
  }

  Status execute(const cmd::DrawIndexed& c) {
    attachVertexBuffers(true);
    const uint64_t indexSize = indexType_ == IndexType::UInt16 ? 2 : 4;
    const auto* offset = reinterpret_cast<const void*>(uintptr_t(indexOffset_ + c.firstIndex * indexSize));
    gl_.DrawElementsInstancedBaseVertexBaseInstance(
        pipeline_->topology, GLsizei(c.indexCount),
        indexType_ == IndexType::UInt16 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT, offset,
        GLsizei(c.instanceCount), c.vertexOffset, c.firstInstance);
    return okStatus();
  }

  Status execute(const cmd::Dispatch& c) {
    gl_.DispatchCompute(c.x, c.y, c.z);
    return okStatus();
  }

  // ---- copies ----

  // In command order: GL runs the upload after the queued work that still reads the old contents.
  Status execute(const cmd::UpdateBuffer& c) {
    gl_.NamedBufferSubData(device_.object(c.dst)->name, GLintptr(c.offset), GLsizeiptr(c.size),
                           list_.updates.data() + c.dataOffset);
    return okStatus();
  }

  Status execute(const cmd::CopyBuffer& c) {
    gl_.CopyNamedBufferSubData(device_.object(c.src)->name, device_.object(c.dst)->name,
                               GLintptr(c.srcOffset), GLintptr(c.dstOffset), GLsizeiptr(c.size));
    return okStatus();
  }

  Status execute(const cmd::CopyTextureToBuffer& c) {
    const GlTexture& texture = *device_.object(c.src);
    const GlBuffer& buffer = *device_.object(c.dst);
    // Into the buffer as a pixel-pack target: the copy stays on the GPU, no host round trip.
    PixelStoreScope pack(gl_, device_.compatibility(), PixelStoreScope::Direction::Pack);
    gl_.BindBuffer(GL_PIXEL_PACK_BUFFER, buffer.name);
    const auto space = GLsizei(std::min<uint64_t>(buffer.desc.size - c.dstOffset, uint64_t(INT32_MAX)));
    auto* offset = reinterpret_cast<void*>(uintptr_t(c.dstOffset));
    const GlFormat format = glFormat(texture.desc.format);
    if (formatInfo(texture.desc.format).isCompressed)
      gl_.GetCompressedTextureImage(texture.name, GLint(c.mipLevel), space, offset);
    else
      gl_.GetTextureImage(texture.name, GLint(c.mipLevel), format.pixelFormat, format.pixelType, space,
                          offset);
    return okStatus();
  }

  Status execute(const cmd::CopyTexture& c) {
    const GlTexture& src = *device_.object(c.src);
    const GlTexture& dst = *device_.object(c.dst);
    for (uint32_t level = 0; level < src.desc.mipLevels; ++level)
      gl_.CopyImageSubData(src.name, GL_TEXTURE_2D, GLint(level), 0, 0, 0, dst.name, GL_TEXTURE_2D,
                           GLint(level), 0, 0, 0, GLsizei(mipExtent(src.desc.width, level)),
                           GLsizei(mipExtent(src.desc.height, level)), 1);
    return okStatus();
  }

  // ---- synchronisation and instrumentation ----

  // GL orders everything except shader image stores and SSBO writes, so only uses that follow such writes
  // need a barrier, with the bits of that use.
  Status execute(const cmd::TransitionTexture& c) {
    GlTexture& texture = *device_.object(c.texture);
    if (const GLbitfield bits = texture.writes.transition(c.state, textureBarrierBits(c.state)))
      gl_.MemoryBarrier(bits);
    return okStatus();
  }

  Status execute(const cmd::TransitionBuffer& c) {
    GlBuffer& buffer = *device_.object(c.buffer);
    if (const GLbitfield bits = buffer.writes.transition(c.state, bufferBarrierBits(c.state)))
      gl_.MemoryBarrier(bits);
    return okStatus();
  }

  Status execute(const cmd::WriteTimestamp& c) {
    GlQueryPool& pool = *device_.object(c.pool);
    gl_.QueryCounter(pool.queries[c.index], GL_TIMESTAMP);
    pool.written[c.index] = 1;
    return okStatus();
  }

  Status execute(const cmd::BeginDebugLabel& c) {
    pushGroup(list_.labels.data() + c.offset, c.size);
    return okStatus();
  }

  Status execute(const cmd::EndDebugLabel&) {
    popGroup();
    return okStatus();
  }

  struct VertexBinding {
    GLuint name = 0;
    uint64_t offset = 0;
  };

  GlDevice& device_;
  const GladGLContext& gl_;
  const RecordedList& list_;
  const GLuint drawBuffers_;
  uint64_t uniformBase_ = 0;
  const GlPipeline* pipeline_ = nullptr;
  const RenderPassDesc* pass_ = nullptr;
  GLuint framebuffer_ = 0;
  bool passGroup_ = false;
  uint32_t openGroups_ = 0;
  std::array<VertexBinding, 32> vertexBuffers_{};
  GLuint indexBuffer_ = 0;
  IndexType indexType_ = IndexType::UInt32;
  uint64_t indexOffset_ = 0;
};

}  // namespace

Status GlDevice::submit(CommandList& list) {
  DERMIS_TRY(checkLost());
  auto* glList = dynamic_cast<GlCommandList*>(&list);
  if (!glList || &glList->device() != this)
    return makeError(ErrorCode::InvalidArgument, MessageId::CmdBadArgument,
                     "submit: the command list was created by another device");
  takeHostErrors("submit");  // the uniform ring's allocation check reads the error flags
  const Status status = Executor(*this, glList->recorded()).run();
  // A reset outranks whatever else went wrong: nothing else is worth reporting on a lost device.
  DERMIS_TRY(checkReset());
  return status;
}

}  // namespace dermis::rhi::gl
