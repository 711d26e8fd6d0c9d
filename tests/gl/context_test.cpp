// Headless context and device creation, DeviceInfo, the version and loader checks, device loss, and that
// submit leaves the host's context state as it found it.
#include <glad/gl.h>

#include <cstring>

#include "checked_gl_device.h"
#include "gl_test_support.h"

namespace dermis::test {
namespace {

using namespace rhi;
using rhi::MessageId;  // not dermis::MessageId, the plugin's ids

TEST(EglHeadlessContext, CreatesCoreContextWithoutDisplay) {
  auto context = egl::HeadlessContext::create();
  ASSERT_TRUE(context.ok()) << context.error().describe();
  EXPECT_FALSE(context.value()->description().empty());
  EXPECT_NE(egl::HeadlessContext::getProcAddress("glGetString"), nullptr);
  ASSERT_OK(context.value()->makeCurrent());
  // A second context in the same process shares the display; destroying one must leave the other working.
  {
    auto second = egl::HeadlessContext::create();
    ASSERT_TRUE(second.ok()) << second.error().describe();
  }
  ASSERT_OK(context.value()->makeCurrent());
  auto device = gl::createDevice({&egl::HeadlessContext::getProcAddress, {}, true});
  ASSERT_OK(device);
  EXPECT_EQ(gl::debugErrorCount(*device.value()), 0u);
}

TEST(EglHeadlessContext, FailsWithErrorForImpossibleVersion) {
  // No driver offers OpenGL 9.9: the error must name the step and the EGL error, not crash.
  auto context = egl::HeadlessContext::create({9, 9, false});
  ASSERT_FALSE(context.ok());
  EXPECT_EQ(context.error().id, uint32_t(dermis::egl::MessageId::EglContext)) << context.error().describe();
  EXPECT_NE(context.error().message.find("eglCreateContext"), std::string::npos)
      << context.error().describe();
  EXPECT_NE(context.error().message.find("EGL_"), std::string::npos) << context.error().describe();
}

TEST_F(GlBackend, DeviceInfoDescribesTheContext) {
  const DeviceInfo& info = dev().info();
  EXPECT_EQ(info.backend, Backend::OpenGL);
  EXPECT_FALSE(info.name.empty());
  EXPECT_NE(info.version.find("4."), std::string::npos) << info.version;
  EXPECT_GE(info.maxTextureSize, 2048u);
  EXPECT_GE(info.maxComputeGroupSize, 512u);
  EXPECT_TRUE(info.timestamps);
  EXPECT_TRUE(info.bc5);
  EXPECT_TRUE(info.depthZeroToOne);
  EXPECT_FALSE(info.originTopLeft);
  EXPECT_EQ(countLogged(MessageId::DeviceInfo), 2u);  // the EGL context, then the device
}

TEST_F(GlBackend, DebugErrorCountIsZeroForOtherBackends) {
  class NotGl : public Device {
    const DeviceInfo& info() const override { return info_; }
    Result<BufferHandle> createBuffer(const BufferDesc&, std::span<const std::byte>) override {
      return BufferHandle{};
    }
    Result<TextureHandle> createTexture(const TextureDesc&) override { return TextureHandle{}; }
    Result<SamplerHandle> createSampler(const SamplerDesc&) override { return SamplerHandle{}; }
    Result<ShaderHandle> createShader(const ShaderDesc&) override { return ShaderHandle{}; }
    Result<PipelineHandle> createGraphicsPipeline(const GraphicsPipelineDesc&) override {
      return PipelineHandle{};
    }
    Result<PipelineHandle> createComputePipeline(const ComputePipelineDesc&) override {
      return PipelineHandle{};
    }
    Result<QueryPoolHandle> createTimestampPool(uint32_t) override { return QueryPoolHandle{}; }
    void destroy(BufferHandle) override {}
    void destroy(TextureHandle) override {}
    void destroy(SamplerHandle) override {}
    void destroy(ShaderHandle) override {}
    void destroy(PipelineHandle) override {}
    void destroy(QueryPoolHandle) override {}
    Status writeBuffer(BufferHandle, uint64_t, std::span<const std::byte>) override { return okStatus(); }
    Status writeTexture(TextureHandle, uint32_t, std::span<const std::byte>) override { return okStatus(); }
    Result<std::unique_ptr<CommandList>> createCommandList() override {
      return makeError(ErrorCode::Unsupported, MessageId::None, "none");
    }
    Status submit(CommandList&) override { return okStatus(); }
    Status waitIdle() override { return okStatus(); }
    Status readBuffer(BufferHandle, uint64_t, std::span<std::byte>) override { return okStatus(); }
    Result<std::vector<uint64_t>> readTimestamps(QueryPoolHandle, uint32_t, uint32_t) override {
      return std::vector<uint64_t>{};
    }
    void setLogCallback(LogCallback) override {}
    DeviceInfo info_;
  };
  NotGl other;
  EXPECT_EQ(gl::debugErrorCount(other), 0u);
}

// ---- loaders that lie: version, missing functions, reset, out of memory ----------------------------------

struct FakeGl {
  static inline PFNGLGETINTEGERVPROC realGetIntegerv = nullptr;
  static inline PFNGLGETERRORPROC realGetError = nullptr;
  static inline GLenum resetStatus = GL_NO_ERROR;
  static inline bool outOfMemoryOnce = false;
  static inline bool allocated = false;  // an allocation ran since the last glGetError
  static inline PFNGLTEXTURESTORAGE2DPROC realTextureStorage2D = nullptr;
  static inline PFNGLNAMEDBUFFERSTORAGEPROC realNamedBufferStorage = nullptr;
  static inline const char* missing = nullptr;

  static void GLAD_API_PTR getIntegerv33(GLenum name, GLint* value) {
    realGetIntegerv(name, value);
    if (name == GL_MAJOR_VERSION) *value = 3;
    if (name == GL_MINOR_VERSION) *value = 3;
  }
  static GLenum GLAD_API_PTR getGraphicsResetStatus() { return resetStatus; }
  // GL_OUT_OF_MEMORY on the allocation check: the first glGetError after an allocation (the backend also
  // reads the flags before one, for errors the host left pending).
  static GLenum GLAD_API_PTR getError() {
    const bool check = allocated;
    allocated = false;
    if (outOfMemoryOnce && check) {
      outOfMemoryOnce = false;
      return GL_OUT_OF_MEMORY;
    }
    return realGetError();
  }
  static void GLAD_API_PTR textureStorage2D(GLuint texture, GLsizei levels, GLenum format, GLsizei width,
                                            GLsizei height) {
    realTextureStorage2D(texture, levels, format, width, height);
    allocated = true;
  }
  static void GLAD_API_PTR namedBufferStorage(GLuint buffer, GLsizeiptr size, const void* data,
                                              GLbitfield flags) {
    realNamedBufferStorage(buffer, size, data, flags);
    allocated = true;
  }

  static void* versionTooLow(const char* name) {
    if (std::strcmp(name, "glGetIntegerv") == 0) return reinterpret_cast<void*>(&getIntegerv33);
    return egl::HeadlessContext::getProcAddress(name);
  }
  static void* withoutOne(const char* name) {
    if (std::strcmp(name, missing) == 0) return nullptr;
    return egl::HeadlessContext::getProcAddress(name);
  }
  static void* controllable(const char* name) {
    if (std::strcmp(name, "glGetGraphicsResetStatus") == 0)
      return reinterpret_cast<void*>(&getGraphicsResetStatus);
    if (std::strcmp(name, "glGetError") == 0) return reinterpret_cast<void*>(&getError);
    if (std::strcmp(name, "glTextureStorage2D") == 0) return reinterpret_cast<void*>(&textureStorage2D);
    if (std::strcmp(name, "glNamedBufferStorage") == 0) return reinterpret_cast<void*>(&namedBufferStorage);
    return egl::HeadlessContext::getProcAddress(name);
  }
  static void install() {
    realGetIntegerv =
        reinterpret_cast<PFNGLGETINTEGERVPROC>(egl::HeadlessContext::getProcAddress("glGetIntegerv"));
    realGetError = reinterpret_cast<PFNGLGETERRORPROC>(egl::HeadlessContext::getProcAddress("glGetError"));
    realTextureStorage2D = reinterpret_cast<PFNGLTEXTURESTORAGE2DPROC>(
        egl::HeadlessContext::getProcAddress("glTextureStorage2D"));
    realNamedBufferStorage = reinterpret_cast<PFNGLNAMEDBUFFERSTORAGEPROC>(
        egl::HeadlessContext::getProcAddress("glNamedBufferStorage"));
    resetStatus = GL_NO_ERROR;
    outOfMemoryOnce = false;
    allocated = false;
  }
};

TEST_F(GlBackend, RefusesContextsBelow45) {
  FakeGl::install();
  auto device = gl::createDevice({&FakeGl::versionTooLow, {}, true});
  EXPECT_TRUE(failsWith(device, MessageId::DeviceVersionTooLow, {"OpenGL 3.3 found", "needs OpenGL 4.5"}));
}

TEST_F(GlBackend, RefusesLoadersMissingFunctions) {
  FakeGl::install();
  FakeGl::missing = "glCreateTextures";
  auto device = gl::createDevice({&FakeGl::withoutOne, {}, true});
  EXPECT_TRUE(failsWith(device, MessageId::DeviceLoaderFailed, {"glCreateTextures"}));
  EXPECT_TRUE(failsWith(gl::createDevice({}), MessageId::DeviceLoaderFailed, {"getProcAddress is null"}));
}

TEST_F(GlBackend, ResetMakesTheDeviceLost) {
  FakeGl::install();
  std::vector<LoggedMessage> log;
  auto created = gl::createDevice({&FakeGl::controllable, [&](const LogMessage& m) {
                                     log.push_back({m.level, m.id, std::string(m.text)});
                                   }});
  ASSERT_OK(created);
  Device& device = *created.value();
  ASSERT_OK_AND_ASSIGN(BufferHandle kept, device.createBuffer({64, BufferUsage::Storage, "kept"}));

  auto first = device.createCommandList();
  ASSERT_OK(first);
  ASSERT_OK(device.submit(*first.value()));

  FakeGl::resetStatus = GL_GUILTY_CONTEXT_RESET;
  auto second = device.createCommandList();
  ASSERT_OK(second);
  EXPECT_TRUE(failsWith(device.submit(*second.value()), MessageId::DeviceLost, {"reset"}));
  FakeGl::resetStatus = GL_NO_ERROR;  // a lost device must not look at the context again anyway

  EXPECT_TRUE(failsWith(device.createBuffer({64, BufferUsage::Storage}), MessageId::DeviceLost));
  EXPECT_TRUE(failsWith(device.createCommandList(), MessageId::DeviceLost));
  EXPECT_TRUE(failsWith(device.waitIdle(), MessageId::DeviceLost));
  std::vector<std::byte> out(4);
  EXPECT_TRUE(failsWith(device.readBuffer(kept, 0, out), MessageId::DeviceLost));
  device.destroy(kept);  // safe, and does nothing
  bool loggedLoss = false;
  for (const LoggedMessage& m : log) loggedLoss = loggedLoss || m.id == uint32_t(MessageId::DeviceLost);
  EXPECT_TRUE(loggedLoss);
  created.value().reset();  // destroying a lost device is safe
}

TEST_F(GlBackend, OutOfMemoryIsAnError) {
  FakeGl::install();
  auto created = gl::createDevice({&FakeGl::controllable, {}, true});
  ASSERT_OK(created);
  Device& device = *created.value();
  FakeGl::outOfMemoryOnce = true;
  auto texture = device.createTexture({64, 64, 1, Format::RGBA8, TextureUsage::Sampled, "huge"});
  ASSERT_TRUE(failsWith(texture, MessageId::DeviceOutOfMemory, {"huge", "GL_OUT_OF_MEMORY"}));
  EXPECT_EQ(texture.error().code, ErrorCode::OutOfMemory);
  FakeGl::outOfMemoryOnce = true;
  EXPECT_TRUE(failsWith(device.createBuffer({64, BufferUsage::Vertex, "big"}), MessageId::DeviceOutOfMemory,
                        {"big"}));
  // The device goes on working after a failed allocation.
  EXPECT_TRUE(device.createTexture({64, 64, 1, Format::RGBA8, TextureUsage::Sampled}).ok());
}

// ---- the host's state -------------------------------------------------------------------------------------

GLADapiproc loadHostFunction(void*, const char* name) {
  return reinterpret_cast<GLADapiproc>(egl::HeadlessContext::getProcAddress(name));
}

TEST_F(GlBackend, SubmitRestoresHostClipControlSrgbAndPixelStore) {
  GladGLContext host{};
  ASSERT_NE(gladLoadGLContextUserPtr(&host, &loadHostFunction, nullptr), 0);
  host.ClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
  host.Enable(GL_FRAMEBUFFER_SRGB);
  host.PixelStorei(GL_PACK_ALIGNMENT, 8);
  host.PixelStorei(GL_UNPACK_ALIGNMENT, 2);
  GLint hostGroups = 0;
  host.GetIntegerv(GL_DEBUG_GROUP_STACK_DEPTH, &hostGroups);

  const TextureDesc desc{8,
                         8,
                         1,
                         Format::RGBA8,
                         TextureUsage::RenderTarget | TextureUsage::CopySrc | TextureUsage::CopyDst,
                         "target"};
  TextureHandle target = texture(desc);
  ASSERT_OK(dev().writeTexture(target, 0, poison(8 * 8 * 4)));
  run([&](CommandList& list) {
    list.beginDebugLabel("frame");
    list.transition(target, ResourceState::RenderTarget);
    RenderPassDesc pass;
    pass.colors.push_back({target, 0, LoadOp::Clear, StoreOp::Store, {0, 1, 0, 1}});
    pass.debugName = "clear";
    list.beginRenderPass(pass);
    list.endRenderPass();
    list.endDebugLabel();
  });
  ASSERT_OK_AND_ASSIGN(auto pixels, readTexture(target, desc));
  EXPECT_EQ(valuesOf<uint32_t>(pixels)[0], 0xFF00FF00u);

  GLint origin = 0, depthMode = 0, pack = 0, unpack = 0, groups = 0;
  host.GetIntegerv(GL_CLIP_ORIGIN, &origin);
  host.GetIntegerv(GL_CLIP_DEPTH_MODE, &depthMode);
  host.GetIntegerv(GL_PACK_ALIGNMENT, &pack);
  host.GetIntegerv(GL_UNPACK_ALIGNMENT, &unpack);
  host.GetIntegerv(GL_DEBUG_GROUP_STACK_DEPTH, &groups);
  EXPECT_EQ(origin, GL_LOWER_LEFT);
  EXPECT_EQ(depthMode, GL_NEGATIVE_ONE_TO_ONE);
  EXPECT_TRUE(host.IsEnabled(GL_FRAMEBUFFER_SRGB));
  EXPECT_EQ(pack, 8);
  EXPECT_EQ(unpack, 2);
  EXPECT_EQ(groups, hostGroups);
}

struct HostCallback {
  static inline int calls = 0;
  static void GLAD_API_PTR onMessage(GLenum, GLenum type, GLuint, GLenum, GLsizei, const GLchar*,
                                     const void*) {
    calls += type == GL_DEBUG_TYPE_ERROR;
  }
};

TEST(GlDebugOutput, CountsApiErrorsAndKeepsTheHostCallback) {
  auto context = egl::HeadlessContext::create();
  ASSERT_TRUE(context.ok()) << context.error().describe();
  GladGLContext host{};
  ASSERT_NE(gladLoadGLContextUserPtr(&host, &loadHostFunction, nullptr), 0);
  host.DebugMessageCallback(&HostCallback::onMessage, nullptr);
  HostCallback::calls = 0;

  std::vector<LoggedMessage> log;
  auto device = gl::createDevice({&egl::HeadlessContext::getProcAddress, [&](const LogMessage& m) {
                                    log.push_back({m.level, m.id, std::string(m.text)});
                                  }});
  ASSERT_OK(device);
  host.Enable(GL_TEXTURE_2D);  // not a core-profile capability: GL_INVALID_ENUM
  EXPECT_EQ(gl::debugErrorCount(*device.value()), 1u);
  EXPECT_EQ(HostCallback::calls, 1);  // the host's callback still hears about it
  ASSERT_FALSE(log.empty());
  EXPECT_EQ(log.back().id, uint32_t(MessageId::DeviceDebugMessage));
  EXPECT_EQ(log.back().level, LogLevel::Error);
  EXPECT_NE(log.back().text.find("GL_INVALID_ENUM"), std::string::npos) << log.back().text;

  device.value().reset();
  void* restored = nullptr;
  host.GetPointerv(GL_DEBUG_CALLBACK_FUNCTION, &restored);
  EXPECT_EQ(reinterpret_cast<GLDEBUGPROC>(restored), &HostCallback::onMessage);
}

TEST(GlDebugOutput, DevicesDestroyedInCreationOrderAreSafe) {
  auto context = egl::HeadlessContext::create();
  ASSERT_TRUE(context.ok()) << context.error().describe();
  GladGLContext host{};
  ASSERT_NE(gladLoadGLContextUserPtr(&host, &loadHostFunction, nullptr), 0);
  auto first = gl::createDevice({&egl::HeadlessContext::getProcAddress, {}, true});
  auto second = gl::createDevice({&egl::HeadlessContext::getProcAddress, {}, true});
  ASSERT_OK(first);
  ASSERT_OK(second);
  first.value().reset();  // its callback is still chained behind the second device's
  host.Enable(GL_TEXTURE_2D);
  EXPECT_EQ(gl::debugErrorCount(*second.value()), 1u);
  second.value().reset();  // puts back the first device's callback, which must now do nothing
  host.Enable(GL_TEXTURE_2D);
}

TEST(GlDeviceLifetime, DestructionFreesEveryGlObject) {
  auto gl = test::createCheckedGlDevice();
  ASSERT_TRUE(gl.ok()) << gl.error().describe();
  Device& device = *gl.value().device;
  const std::string compute = "#version 450\nlayout(local_size_x = 1) in;\nvoid main() {}\n";
  ASSERT_OK_AND_ASSIGN(ShaderHandle shader,
                       device.createShader({ShaderStage::Compute, "empty.comp", compute}));
  ASSERT_OK(device.createComputePipeline({shader}));
  ASSERT_OK(device.createBuffer({64, BufferUsage::Uniform}));
  ASSERT_OK(device.createSampler({}));
  ASSERT_OK(device.createTimestampPool(4));
  ASSERT_OK_AND_ASSIGN(TextureHandle target,
                       device.createTexture({4, 4, 1, Format::RGBA8, TextureUsage::RenderTarget}));
  ASSERT_OK_AND_ASSIGN(auto list, device.createCommandList());
  RenderPassDesc pass;
  pass.colors.push_back({target});
  list->beginRenderPass(pass);  // creates a framebuffer
  list->endRenderPass();
  list->pushUniforms(0, uint32_t{1});  // creates the uniform ring
  ASSERT_OK(device.submit(*list));
  gl.value().device.reset();

  // GL names are small integers handed out in order; none of the first few hundred may be left.
  GladGLContext host{};
  ASSERT_NE(gladLoadGLContextUserPtr(&host, &loadHostFunction, nullptr), 0);
  for (GLuint name = 1; name < 256; ++name) {
    EXPECT_FALSE(host.IsBuffer(name) || host.IsTexture(name) || host.IsSampler(name) || host.IsShader(name) ||
                 host.IsProgram(name) || host.IsVertexArray(name) || host.IsFramebuffer(name) ||
                 host.IsQuery(name))
        << "GL object " << name << " survived the device";
  }
}

}  // namespace
}  // namespace dermis::test
