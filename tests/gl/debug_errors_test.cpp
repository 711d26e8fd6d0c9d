// The KHR_debug check every GL test runs under (test::createCheckedGlDevice): a GL error-type message fails
// the test that caused it, with the driver's text, unless the test expects it (test::ExpectGlErrors).
#include <gtest/gtest-spi.h>

#include <glad/gl.h>

#include "checked_gl_device.h"
#include "gl_test_support.h"

namespace dermis::test {
namespace {

GLADapiproc loadHostFunction(void*, const char* name) {
  return reinterpret_cast<GLADapiproc>(egl::HeadlessContext::getProcAddress(name));
}

// EXPECT_NONFATAL_FAILURE's statement may not use locals, so the host's GL table lives here.
GladGLContext host{};

// Not a core-profile capability: GL_INVALID_ENUM, sent synchronously to the device's debug callback.
void provokeInvalidEnum() {
  host.Enable(GL_TEXTURE_2D);
}

struct CheckedDevice : ::testing::Test {
  void SetUp() override {
    auto created = createCheckedGlDevice();
    ASSERT_TRUE(created.ok()) << created.error().describe();
    gl = std::move(created.value());
    ASSERT_NE(gladLoadGLContextUserPtr(&host, &loadHostFunction, nullptr), 0);
  }
  egl::HeadlessGl gl;
};

TEST_F(CheckedDevice, AGlErrorFailsTheRunningTestWithTheDriversText) {
  EXPECT_NONFATAL_FAILURE(provokeInvalidEnum(), "GL_INVALID_ENUM");
  EXPECT_EQ(rhi::gl::debugErrorCount(*gl.device), 1u);
}

TEST_F(CheckedDevice, EveryErrorIsReportedNotJustTheFirst) {
  // Two errors, two failures: the spi helper requires exactly one, so each is checked on its own.
  EXPECT_NONFATAL_FAILURE(provokeInvalidEnum(), "GL_INVALID_ENUM");
  EXPECT_NONFATAL_FAILURE(provokeInvalidEnum(), "GL_INVALID_ENUM");
}

TEST_F(CheckedDevice, ExpectedErrorsAreCountedInsteadOfFailing) {
  ExpectGlErrors outer;
  provokeInvalidEnum();
  {
    ExpectGlErrors inner;
    provokeInvalidEnum();
    provokeInvalidEnum();
    EXPECT_EQ(inner.count(), 2u);
  }
  EXPECT_EQ(outer.count(), 1u);
  EXPECT_EQ(rhi::gl::debugErrorCount(*gl.device), 3u);
}

TEST_F(CheckedDevice, TheHostsLogStillHearsEveryMessage) {
  std::vector<std::string> logged;
  auto created = createCheckedGlDevice([&](const rhi::LogMessage& m) {
    if (m.level == rhi::LogLevel::Error) logged.emplace_back(m.text);
  });
  ASSERT_TRUE(created.ok()) << created.error().describe();
  {
    ExpectGlErrors expected;
    provokeInvalidEnum();  // the newest device's callback is the one installed
    EXPECT_EQ(expected.count(), 1u);
  }
  ASSERT_EQ(logged.size(), 1u);
  EXPECT_NE(logged[0].find("GL_INVALID_ENUM"), std::string::npos) << logged[0];
}

TEST_F(GlBackend, TheBackendFixturesDeviceIsCheckedToo) {
  ASSERT_NE(gladLoadGLContextUserPtr(&host, &loadHostFunction, nullptr), 0);
  EXPECT_NONFATAL_FAILURE(provokeInvalidEnum(), "GL_INVALID_ENUM");
}

}  // namespace
}  // namespace dermis::test
