// rhi::gl::nativeTexture, which dermis-view uses to draw the device's textures with its own GL: the name it
// gives is the texture's (checked through GL itself), and nothing else ever gets a name.
#include <gtest/gtest.h>

#include <glad/gl.h>

#include <memory>

#include "checked_gl_device.h"
#include "dermis/integrations/egl_context.h"
#include "dermis/rhi/gl/gl_device.h"
#include "dermis/rhi/mock/mock_device.h"

namespace dermis {
namespace {

GLADapiproc load(void* /*userptr*/, const char* name) {
  return reinterpret_cast<GLADapiproc>(egl::HeadlessContext::getProcAddress(name));
}

class NativeTexture : public ::testing::Test {
 protected:
  void SetUp() override {
    auto gl = test::createCheckedGlDevice();
    ASSERT_TRUE(gl.ok()) << gl.error().describe();
    gl_ = std::move(gl.value());
    ASSERT_TRUE(gladLoadGLContextUserPtr(&table_, &load, nullptr));
  }

  rhi::TextureHandle texture(uint32_t width, uint32_t height) {
    auto created =
        gl_.device->createTexture({width, height, 1, rhi::Format::RGBA8, rhi::TextureUsage::Sampled, "t"});
    EXPECT_TRUE(created.ok()) << created.error().describe();
    return created.ok() ? created.value() : rhi::TextureHandle{};
  }

  GLint width(uint32_t name) const {
    GLint value = 0;
    table_.GetTextureLevelParameteriv(name, 0, GL_TEXTURE_WIDTH, &value);
    return value;
  }

  egl::HeadlessGl gl_;
  GladGLContext table_{};
};

TEST_F(NativeTexture, NamesTheTextureBehindALiveHandle) {
  const rhi::TextureHandle a = texture(32, 8);
  const rhi::TextureHandle b = texture(16, 8);
  const uint32_t nameA = rhi::gl::nativeTexture(*gl_.device, a);
  const uint32_t nameB = rhi::gl::nativeTexture(*gl_.device, b);
  ASSERT_NE(nameA, 0u);
  ASSERT_NE(nameB, 0u);
  EXPECT_NE(nameA, nameB);
  EXPECT_TRUE(table_.IsTexture(nameA));
  EXPECT_EQ(width(nameA), 32);
  EXPECT_EQ(width(nameB), 16);
}

TEST_F(NativeTexture, IsZeroForNullAndDestroyedHandles) {
  EXPECT_EQ(rhi::gl::nativeTexture(*gl_.device, rhi::TextureHandle{}), 0u);
  const rhi::TextureHandle stale = texture(4, 4);
  gl_.device->destroy(stale);
  EXPECT_EQ(rhi::gl::nativeTexture(*gl_.device, stale), 0u);
  // The slot is reused with a new generation: the old handle must not name the new texture.
  const rhi::TextureHandle reused = texture(4, 4);
  EXPECT_EQ(reused.index, stale.index);
  EXPECT_EQ(rhi::gl::nativeTexture(*gl_.device, stale), 0u);
  EXPECT_NE(rhi::gl::nativeTexture(*gl_.device, reused), 0u);
}

TEST(NativeTextureMock, IsZeroOnOtherBackends) {
  auto device = rhi::mock::createMockDevice();
  auto created = device->createTexture({4, 4, 1, rhi::Format::RGBA8, rhi::TextureUsage::Sampled, "t"});
  ASSERT_TRUE(created.ok()) << created.error().describe();
  EXPECT_EQ(rhi::gl::nativeTexture(*device, created.value()), 0u);
}

}  // namespace
}  // namespace dermis
