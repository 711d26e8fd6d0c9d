// Device faults on the GL backend (llvmpipe, with two GL entry points replaced by the test): GL_OUT_OF_MEMORY
// from the Nth allocation of a session and a context reset are reported by the Renderer call that met them
// with the RHI's ids; the renderer is then destroyed cleanly (no GL error) and a rebuilt one renders. The
// mock RHI's test (device_faults_mock_test.cpp) checks that nothing is leaked; GL cannot count objects.
#include <glad/gl.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "checked_gl_device.h"
#include "dermis/default_scene.h"
#include "dermis/integrations/egl_context.h"
#include "dermis/readback.h"
#include "dermis/renderer.h"
#include "dermis/rhi/gl/gl_device.h"
#include "dermis/rhi/owned.h"

namespace dermis {
namespace {

constexpr uint32_t kSize = 64;

// glGetError and glGetGraphicsResetStatus as the test wants them. The backend checks each allocation with
// the first glGetError after it (it also reads the flags before some calls, for errors the host left
// pending), so the first read after the Nth allocation is the Nth allocation's check.
struct FaultyGl {
  static inline uint32_t failAllocation = 0;  // whose check fails, counted from 1; 0: never
  static inline uint32_t allocationsChecked = 0;
  static inline bool allocated = false;  // an allocation ran since the last glGetError
  static inline GLenum resetStatus = GL_NO_ERROR;
  static inline PFNGLGETERRORPROC realGetError = nullptr;
  static inline PFNGLTEXTURESTORAGE2DPROC realTextureStorage2D = nullptr;
  static inline PFNGLNAMEDBUFFERSTORAGEPROC realNamedBufferStorage = nullptr;

  static GLenum GLAD_API_PTR getError() {
    const bool check = allocated;
    allocated = false;
    if (check && failAllocation != 0 && ++allocationsChecked == failAllocation) return GL_OUT_OF_MEMORY;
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
  static GLenum GLAD_API_PTR getGraphicsResetStatus() { return resetStatus; }
  static void* load(const char* name) {
    if (std::strcmp(name, "glGetError") == 0) return reinterpret_cast<void*>(&getError);
    if (std::strcmp(name, "glTextureStorage2D") == 0) return reinterpret_cast<void*>(&textureStorage2D);
    if (std::strcmp(name, "glNamedBufferStorage") == 0) return reinterpret_cast<void*>(&namedBufferStorage);
    if (std::strcmp(name, "glGetGraphicsResetStatus") == 0)
      return reinterpret_cast<void*>(&getGraphicsResetStatus);
    return egl::HeadlessContext::getProcAddress(name);
  }
  static void arm(uint32_t allocation) {
    realGetError = reinterpret_cast<PFNGLGETERRORPROC>(egl::HeadlessContext::getProcAddress("glGetError"));
    realTextureStorage2D = reinterpret_cast<PFNGLTEXTURESTORAGE2DPROC>(
        egl::HeadlessContext::getProcAddress("glTextureStorage2D"));
    realNamedBufferStorage = reinterpret_cast<PFNGLNAMEDBUFFERSTORAGEPROC>(
        egl::HeadlessContext::getProcAddress("glNamedBufferStorage"));
    failAllocation = allocation;
    allocationsChecked = 0;
    allocated = false;
    resetStatus = GL_NO_ERROR;
  }
};

struct Failure {
  std::string step;
  rhi::Error error;
};

std::string describe(const std::optional<Failure>& failure) {
  return failure ? failure->step + ": " + failure->error.describe() : "no failure";
}

CharacterDesc smallHead() {
  CharacterDesc desc;
  desc.cage = makeDefaultHeadCage();
  desc.material = makeDefaultHeadMaterial(16);
  desc.lightTextureWidth = desc.lightTextureHeight = kSize;
  return desc;
}

// A GL device on its own context through FaultyGl, and a host session on it: create the renderer, add a
// character, record and submit a frame, read the image back (which must be finite).
struct GlSession {
  static Result<std::unique_ptr<GlSession>> create() {
    auto session = std::make_unique<GlSession>();
    DERMIS_ASSIGN_OR_RETURN(session->context, egl::HeadlessContext::create());
    DERMIS_ASSIGN_OR_RETURN(session->device,
                            rhi::gl::createDevice({&FaultyGl::load, test::checkedGlLog(), true}));
    return session;
  }

  std::optional<Failure> run() {
    if (!renderer) {
      auto made = Renderer::create(*device);
      if (!made.ok()) return Failure{"Renderer::create", made.error()};
      renderer = std::move(made.value());
    }
    if (!character) {
      auto id = renderer->addCharacter(smallHead());
      if (!id.ok()) return Failure{"addCharacter", id.error()};
      character = id.value();
    }
    if (!color) {
      auto made = rhi::own(
          *device, device->createTexture({kSize, kSize, 1, rhi::Format::RGBA16F,
                                          rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Sampled |
                                              rhi::TextureUsage::CopySrc,
                                          "color"}));
      if (!made.ok()) return Failure{"createTexture", made.error()};
      color = std::move(made.value());
    }
    if (!depth) {
      auto made = rhi::own(*device, device->createTexture({kSize, kSize, 1, rhi::Format::D32F,
                                                           rhi::TextureUsage::DepthTarget, "depth"}));
      if (!made.ok()) return Failure{"createTexture", made.error()};
      depth = std::move(made.value());
    }
    auto list = device->createCommandList();
    if (!list.ok()) return Failure{"createCommandList", list.error()};
    RenderSettings settings;
    settings.shadowMapSize = 64;
    Camera camera;
    camera.position = {0.0f, 0.0f, 0.6f};
    const FrameTarget target{color.get(), rhi::Format::RGBA16F, depth.get(), kSize, kSize,
                             true,        glm::vec4(0, 0, 0, 1)};
    const std::vector<Light> lights = makeDefaultLights();
    if (Status recorded = renderer->recordFrame(*list.value(), camera, lights, settings, target);
        !recorded.ok())
      return Failure{"recordFrame", recorded.error()};
    if (Status submitted = device->submit(*list.value()); !submitted.ok())
      return Failure{"submit", submitted.error()};
    auto pixels = readTexture(*device, color.get(), kSize, kSize, rhi::Format::RGBA16F);
    if (!pixels.ok()) return Failure{"readTexture", pixels.error()};
    for (float v : pixels.value().values)
      if (!std::isfinite(v)) return Failure{"finite pixels", rhi::Error{}};
    return std::nullopt;
  }

  // Members in creation order; destroyed in reverse, the context last.
  std::unique_ptr<egl::HeadlessContext> context;
  std::unique_ptr<rhi::Device> device;
  rhi::OwnedTexture color, depth;
  std::unique_ptr<Renderer> renderer;
  std::optional<CharacterId> character;
};

TEST(DeviceFaultsGl, OutOfMemoryAtEveryAllocationOfASessionIsReportedAndTheRendererRecovers) {
  // One renderer is kept across the sweep (its shaders compile once); each step fails the Nth allocation of
  // adding a character and rendering a frame, until one runs out of allocations to fail.
  FaultyGl::arm(0);
  auto created = GlSession::create();
  ASSERT_TRUE(created.ok()) << created.error().describe();
  GlSession& session = *created.value();
  ASSERT_FALSE(session.run().has_value());
  uint32_t failed = 0;
  for (uint32_t n = 1; n < 200; ++n) {
    SCOPED_TRACE("GL_OUT_OF_MEMORY at allocation " + std::to_string(n));
    ASSERT_TRUE(session.renderer->removeCharacter(*session.character).ok());
    session.character.reset();
    FaultyGl::arm(n);
    const std::optional<Failure> failure = session.run();
    FaultyGl::arm(0);
    if (!failure) break;  // n is past the session's last allocation
    ++failed;
    EXPECT_EQ(failure->error.id, uint32_t(rhi::MessageId::DeviceOutOfMemory)) << describe(failure);
    EXPECT_EQ(failure->error.code, rhi::ErrorCode::OutOfMemory) << describe(failure);
    // Memory is back: the same renderer finishes the session.
    const std::optional<Failure> retry = session.run();
    EXPECT_FALSE(retry.has_value()) << "after " << describe(failure) << "\n  retry: " << describe(retry);
  }
  RecordProperty("allocations_failed", int(failed));
  EXPECT_GE(failed, 5u)
      << "adding a character and a first frame allocate meshes, material and light textures";
  created.value().reset();  // destroys renderer, targets, device and context; GL errors would fail the test
}

TEST(DeviceFaultsGl, AContextResetIsReportedAsDeviceLostAndARebuiltRendererRenders) {
  FaultyGl::arm(0);
  {
    auto created = GlSession::create();
    ASSERT_TRUE(created.ok()) << created.error().describe();
    GlSession& session = *created.value();
    ASSERT_FALSE(session.run().has_value());
    FaultyGl::resetStatus = GL_GUILTY_CONTEXT_RESET;
    const std::optional<Failure> failure = session.run();
    ASSERT_TRUE(failure.has_value());
    EXPECT_EQ(failure->error.id, uint32_t(rhi::MessageId::DeviceLost)) << describe(failure);
    EXPECT_EQ(failure->error.code, rhi::ErrorCode::DeviceLost) << describe(failure);
    FaultyGl::resetStatus = GL_NO_ERROR;  // the device must stay lost without asking the context again
    const std::optional<Failure> again = session.run();
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(again->error.id, uint32_t(rhi::MessageId::DeviceLost)) << describe(again);
    // A host whose context was reset builds the renderer again on the device it keeps (after
    // destroying everything on the lost one) or on a new context, as here.
    session.renderer.reset();
  }
  auto rebuilt = GlSession::create();
  ASSERT_TRUE(rebuilt.ok()) << rebuilt.error().describe();
  EXPECT_EQ(describe(rebuilt.value()->run()), "no failure");
}

}  // namespace
}  // namespace dermis
