// Device creation, limits and strings, loss handling, and teardown.
#include <algorithm>
#include <string>

#include "compatibility.h"
#include "dermis/rhi/validation/validating_device.h"
#include "gl_device_impl.h"
#include "gl_util.h"
#include "loader.h"

namespace dermis::rhi::gl {

Result<std::unique_ptr<Device>> createDevice(const GlDeviceDesc& desc) {
  // The table is large (over a thousand pointers): keep it off the stack.
  auto table = std::make_unique<GladGLContext>();
  DERMIS_TRY(loadGl(*table, desc.getProcAddress));
  CompatibilityGl compatibility;
  DERMIS_TRY(loadCompatibilityGl(*table, desc.getProcAddress, compatibility));
  auto device = std::make_unique<GlDevice>(*table, compatibility, desc.log);
  DERMIS_TRY(device->initialise(desc.debugOutput));
  auto facts = std::make_unique<common::DeviceObjectFacts<GlDevice>>(*device);
  return validated(std::move(device), std::move(facts), desc.validateUsage);
}

uint32_t debugErrorCount(const Device& device) {
  const auto* glDevice = dynamic_cast<const GlDevice*>(&unwrapDevice(device));
  return glDevice ? glDevice->debugErrors() : 0;
}

Result<TextureHandle> importTexture(Device& device, uint32_t glTexture, const TextureDesc& desc) {
  auto* glDevice = dynamic_cast<GlDevice*>(&unwrapDevice(device));
  if (!glDevice)
    return makeError(ErrorCode::InvalidArgument, MessageId::GlImportWrongDevice,
                     "importTexture: the device is not an OpenGL device");
  return glDevice->importTexture(glTexture, desc);
}

Status resetStateCache(Device& device) {
  auto* glDevice = dynamic_cast<GlDevice*>(&unwrapDevice(device));
  if (!glDevice)
    return makeError(ErrorCode::InvalidArgument, MessageId::GlImportWrongDevice,
                     "resetStateCache: the device is not an OpenGL device");
  return glDevice->resetStateCache();
}

uint32_t nativeTexture(const Device& device, TextureHandle texture) {
  const auto* glDevice = dynamic_cast<const GlDevice*>(&unwrapDevice(device));
  const GlTexture* object = glDevice ? glDevice->object(texture) : nullptr;
  return object ? object->name : 0;
}

GlDevice::GlDevice(const GladGLContext& gl, const CompatibilityGl& compatibility, LogCallback log)
    : gl_(gl), compatibility_(compatibility), log_(std::move(log)) {}

GlDevice::~GlDevice() {
  // After a reset the context's objects died with it, and a truly lost context must not be driven further.
  if (!lost_) deleteAll();
  // Always: the context must not keep calling into this object once it is freed.
  debug_.uninstall(gl_);
}

Status GlDevice::initialise(bool debugOutput) {
  if (debugOutput) debug_.install(gl_, &log_);

  auto integer = [&](GLenum name) {
    GLint value = 0;
    gl_.GetIntegerv(name, &value);
    return uint32_t(std::max(value, 0));
  };
  limits_.maxTextureSize = integer(GL_MAX_TEXTURE_SIZE);
  limits_.maxDrawBuffers = std::min(integer(GL_MAX_DRAW_BUFFERS), kMaxColorAttachments);
  limits_.maxVertexAttribs = integer(GL_MAX_VERTEX_ATTRIBS);
  // Vertex-slot masks in command lists are 32 bits wide.
  limits_.maxVertexBindings = std::min(integer(GL_MAX_VERTEX_ATTRIB_BINDINGS), 32u);
  limits_.maxVertexStride = integer(GL_MAX_VERTEX_ATTRIB_STRIDE);
  limits_.maxVertexOffset = integer(GL_MAX_VERTEX_ATTRIB_RELATIVE_OFFSET);
  limits_.maxTextureUnits = integer(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS);
  limits_.maxImageUnits = integer(GL_MAX_IMAGE_UNITS);
  limits_.maxUniformBindings = integer(GL_MAX_UNIFORM_BUFFER_BINDINGS);
  limits_.maxStorageBindings = integer(GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS);
  limits_.uniformAlignment = std::max(integer(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT), 1u);
  limits_.storageAlignment = std::max(integer(GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT), 1u);
  limits_.maxComputeInvocations = integer(GL_MAX_COMPUTE_WORK_GROUP_INVOCATIONS);
  for (GLuint i = 0; i < 3; ++i) {
    GLint count = 0;
    gl_.GetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_COUNT, i, &count);
    limits_.maxComputeGroups[i] = uint32_t(std::max(count, 0));
  }
  limits_.maxDebugMessageLength = integer(GL_MAX_DEBUG_MESSAGE_LENGTH);
  limits_.maxDebugGroupDepth = integer(GL_MAX_DEBUG_GROUP_STACK_DEPTH);
  if (gl_.EXT_texture_filter_anisotropic)
    gl_.GetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &limits_.maxAnisotropy);

  GLint timestampBits = 0;
  gl_.GetQueryiv(GL_TIMESTAMP, GL_QUERY_COUNTER_BITS, &timestampBits);

  auto string = [&](GLenum name) {
    const GLubyte* text = gl_.GetString(name);
    return text ? std::string(reinterpret_cast<const char*>(text)) : std::string();
  };
  info_.backend = Backend::OpenGL;
  info_.name = string(GL_RENDERER);
  info_.version = string(GL_VERSION);
  info_.maxTextureSize = limits_.maxTextureSize;
  info_.maxComputeGroupSize = limits_.maxComputeInvocations;
  info_.timestamps = timestampBits > 0;
  info_.bc5 = true;             // RGTC is core since GL 3.0
  info_.depthZeroToOne = true;  // submit() renders with glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE)
  info_.originTopLeft = false;
  log(LogLevel::Info, MessageId::DeviceInfo,
      "OpenGL device: " + info_.name + ", " + info_.version + " (" + string(GL_VENDOR) + ")");
  return okStatus();
}

Status GlDevice::checkLost() const {
  if (!lost_) return okStatus();
  return makeError(ErrorCode::DeviceLost, MessageId::DeviceLost,
                   "the GL context was reset earlier (device lost); recreate the context and the device");
}

Status GlDevice::checkReset() {
  const GLenum status = gl_.GetGraphicsResetStatus();
  if (status == GL_NO_ERROR) return okStatus();
  lost_ = true;
  const char* cause = status == GL_GUILTY_CONTEXT_RESET     ? "caused by this context"
                      : status == GL_INNOCENT_CONTEXT_RESET ? "caused elsewhere"
                                                            : "cause unknown";
  std::string text = std::string("the GL context was reset (") + cause +
                     "): device lost; recreate the context and the device";
  log(LogLevel::Error, MessageId::DeviceLost, text);
  return makeError(ErrorCode::DeviceLost, MessageId::DeviceLost, std::move(text));
}

void GlDevice::takeHostErrors(const char* call) const {
  // One flag per error kind: a few reads drain them all; the bound guards against a context that keeps
  // reporting GL_CONTEXT_LOST (checkReset deals with that).
  for (int i = 0; i < 8; ++i) {
    const GLenum error = gl_.GetError();
    if (error == GL_NO_ERROR) return;
    log(LogLevel::Warning, MessageId::DeviceDebugMessage,
        std::string(glErrorName(error)) + " was pending when " + call +
            " was called: the host's own GL calls raised it before, not Dermis; cleared so that Dermis's "
            "checks read only its own errors");
  }
}

void GlDevice::reportStale(const char* kind, bool wasIssued) const {
  log(LogLevel::Warning, MessageId::HandleStale,
      std::string("destroy: ") + kind +
          (wasIssued ? " handle was already destroyed" : " handle was not created by this device") +
          "; nothing done");
}

Result<std::unique_ptr<CommandList>> GlDevice::createCommandList() {
  DERMIS_TRY(checkLost());
  return std::unique_ptr<CommandList>(std::make_unique<GlCommandList>(*this));
}

Status GlDevice::waitIdle() {
  DERMIS_TRY(checkLost());
  gl_.Finish();
  return checkReset();
}

void GlDevice::deleteAll() {
  buffers_.forEach([&](BufferHandle, GlBuffer& b) { gl_.DeleteBuffers(1, &b.name); });
  textures_.forEach([&](TextureHandle, GlTexture& t) {
    if (!t.imported) gl_.DeleteTextures(1, &t.name);
  });
  samplers_.forEach([&](SamplerHandle, GlSampler& s) { gl_.DeleteSamplers(1, &s.name); });
  shaders_.forEach([&](ShaderHandle, GlShader& s) { gl_.DeleteShader(s.name); });
  pipelines_.forEach([&](PipelineHandle, GlPipeline& p) {
    gl_.DeleteProgram(p.program);
    if (p.vao) gl_.DeleteVertexArrays(1, &p.vao);
  });
  queryPools_.forEach([&](QueryPoolHandle, GlQueryPool& q) {
    gl_.DeleteQueries(GLsizei(q.queries.size()), q.queries.data());
  });
  framebuffers_.clear(gl_);
  uniformRing_.release(gl_);
}

}  // namespace dermis::rhi::gl
