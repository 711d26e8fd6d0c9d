// The GL device behind dermis::rhi::gl::createDevice. Private to the backend: command lists and the executor
// reach the device's objects and limits through the accessors at the bottom.
#pragma once

#include <glad/gl.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "barriers.h"
#include "compatibility.h"
#include "debug_output.h"
#include "dermis/rhi/common/command_recorder.h"
#include "dermis/rhi/common/object_lookup.h"
#include "dermis/rhi/detail/handle_pool.h"
#include "dermis/rhi/gl/gl_device.h"
#include "framebuffers.h"
#include "uniform_ring.h"

namespace dermis::rhi::gl {

// What the context can do, queried once so recording validates without touching GL.
using Limits = DeviceLimits;

// Resources remember their description for validation, and the executor tracks their shader writes to pick
// memory barriers when another kind of use follows.
struct GlBuffer {
  GLuint name = 0;
  BufferDesc desc;
  WriteTracker writes;
};

struct GlTexture {
  GLuint name = 0;
  TextureDesc desc;
  WriteTracker writes;
  bool imported = false;  // the host's (importTexture): never deleted by the device
};

struct GlSampler {
  GLuint name = 0;
};

struct GlShader {
  GLuint name = 0;
  ShaderStage stage = ShaderStage::Vertex;
  std::string debugName;
};

struct GlPipeline : common::PipelineInterface {
  GLuint program = 0;
  GLuint vao = 0;  // graphics only: attribute formats; buffers are attached at draw time
  GLenum topology = GL_TRIANGLES;
  RasterState raster;
  DepthState depth;
  BlendMode blend = BlendMode::Opaque;
};

struct GlQueryPool {
  std::vector<GLuint> queries;
  std::vector<uint8_t> written;  // set when a submitted list wrote the query
  uint32_t size() const { return uint32_t(queries.size()); }
};

class GlDevice final : public Device {
 public:
  GlDevice(const GladGLContext& gl, const CompatibilityGl& compatibility, LogCallback log);
  ~GlDevice() override;

  // Queries limits and strings, installs debug output. Called once, right after construction.
  Status initialise(bool debugOutput);

  const DeviceInfo& info() const override { return info_; }

  Result<BufferHandle> createBuffer(const BufferDesc& desc, std::span<const std::byte> initialData) override;
  Result<TextureHandle> createTexture(const TextureDesc& desc) override;
  Result<SamplerHandle> createSampler(const SamplerDesc& desc) override;
  Result<ShaderHandle> createShader(const ShaderDesc& desc) override;
  Result<PipelineHandle> createGraphicsPipeline(const GraphicsPipelineDesc& desc) override;
  Result<PipelineHandle> createComputePipeline(const ComputePipelineDesc& desc) override;
  Result<QueryPoolHandle> createTimestampPool(uint32_t count) override;
  Result<TextureHandle> importTexture(GLuint name, const TextureDesc& desc);
  Status resetStateCache();

  void destroy(BufferHandle handle) override;
  void destroy(TextureHandle handle) override;
  void destroy(SamplerHandle handle) override;
  void destroy(ShaderHandle handle) override;
  void destroy(PipelineHandle handle) override;
  void destroy(QueryPoolHandle handle) override;

  Status writeBuffer(BufferHandle buffer, uint64_t offset, std::span<const std::byte> data) override;
  Status writeTexture(TextureHandle texture, uint32_t mipLevel, std::span<const std::byte> data) override;

  Result<std::unique_ptr<CommandList>> createCommandList() override;
  Status submit(CommandList& list) override;
  Status waitIdle() override;

  Status readBuffer(BufferHandle buffer, uint64_t offset, std::span<std::byte> out) override;
  Result<std::vector<uint64_t>> readTimestamps(QueryPoolHandle pool, uint32_t first, uint32_t count) override;

  void setLogCallback(LogCallback callback) override { log_ = std::move(callback); }

  // -- backend internals --
  static constexpr LimitNames kLimitNames{"context",
                                          "GL_MAX_TEXTURE_SIZE",
                                          "GL_MAX_VERTEX_ATTRIBS",
                                          "GL_MAX_VERTEX_ATTRIB_STRIDE",
                                          "GL_MAX_COMPUTE_WORK_GROUP_COUNT",
                                          "the context's stack",
                                          "the context's debug group stack"};
  const GladGLContext& gl() const { return gl_; }
  // The compatibility-only functions; null on a core-profile context.
  const CompatibilityGl* compatibility() const { return compatibility_.TexEnvf ? &compatibility_ : nullptr; }
  const Limits& limits() const { return limits_; }
  uint32_t debugErrors() const { return debug_.errorCount(); }
  void log(LogLevel level, MessageId id, std::string_view text) const { emitLog(log_, level, id, text); }

  // Null for null or stale handles.
  GlBuffer* object(BufferHandle h) { return buffers_.get(h); }
  GlTexture* object(TextureHandle h) { return textures_.get(h); }
  GlSampler* object(SamplerHandle h) { return samplers_.get(h); }
  GlShader* object(ShaderHandle h) { return shaders_.get(h); }
  GlPipeline* object(PipelineHandle h) { return pipelines_.get(h); }
  GlQueryPool* object(QueryPoolHandle h) { return queryPools_.get(h); }
  const GlTexture* object(TextureHandle h) const { return textures_.get(h); }

  FramebufferCache& framebuffers() { return framebuffers_; }
  UniformRing& uniformRing() { return uniformRing_; }

 private:
  Status checkLost() const;
  Status checkTextureDesc(const TextureDesc& desc, const std::string& name) const;
  // Why host texture `name` does not match `desc` (its target, format, mip sizes, base level, swizzle);
  // empty when it does.
  std::string importProblem(GLuint name, const TextureDesc& desc) const;
  // The target `name` was created with (GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP, ...).
  GLenum textureTarget(GLuint name) const;
  // GL error flags still set when a Dermis call starts were raised by the host's own calls before it: they
  // are cleared, so that the call's allocation checks read only Dermis's errors, and each is logged as the
  // host's (DeviceDebugMessage, a warning naming `call`), never returned or counted as Dermis's.
  void takeHostErrors(const char* call) const;
  // Marks the device lost if the context reports a reset (the caller has just run GL work).
  Status checkReset();
  // Logs HandleStale for a destroy() of a handle that is not live.
  void reportStale(const char* kind, bool wasIssued) const;
  Result<GLuint> linkProgram(std::initializer_list<const GlShader*> shaders, const std::string& debugName);
  void deleteAll();

  GladGLContext gl_;
  CompatibilityGl compatibility_;
  LogCallback log_;
  DeviceInfo info_;
  Limits limits_;
  DebugOutput debug_;
  bool lost_ = false;

  detail::HandlePool<BufferHandle, GlBuffer> buffers_;
  detail::HandlePool<TextureHandle, GlTexture> textures_;
  detail::HandlePool<SamplerHandle, GlSampler> samplers_;
  detail::HandlePool<ShaderHandle, GlShader> shaders_;
  detail::HandlePool<PipelineHandle, GlPipeline> pipelines_;
  detail::HandlePool<QueryPoolHandle, GlQueryPool> queryPools_;
  FramebufferCache framebuffers_;
  UniformRing uniformRing_;
};

using common::findObject;

// A command list is the shared recorder over the device's objects; execute.cpp translates what it recorded.
using GlCommandList = common::DeviceCommandList<GlDevice>;
using common::RecordedList;
namespace cmd = common::cmd;

}  // namespace dermis::rhi::gl
