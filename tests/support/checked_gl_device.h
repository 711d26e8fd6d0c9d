// The one way tests make a GL device: a headless EGL device whose KHR_debug output is watched. Every
// GL_DEBUG_TYPE_ERROR message the driver sends (API misuse, which a correct backend never causes) fails the
// running test with the driver's text, at the GL call that caused it: the backend's debug output is
// synchronous, so the failure is reported inside the test body (or SetUp/TearDown) that made the call.
#pragma once

#include <cstdint>

#include "dermis/foundation/result.h"
#include "dermis/integrations/egl_context.h"
#include "dermis/rhi/log.h"

namespace dermis::test {

// The log callback behind createCheckedGlDevice, for tests that make a device with rhi::gl::createDevice
// themselves (on a loader of their own): fails the running test on a GL error, then forwards to `log`.
rhi::LogCallback checkedGlLog(rhi::LogCallback log = {});

// egl::createHeadlessGlDevice with debug output forced on. `log` still receives every message (errors
// included); left empty, warnings and errors go to stderr as with the backend's default sink.
Result<egl::HeadlessGl> createCheckedGlDevice(rhi::LogCallback log = {});

// While one is alive on this thread, GL error messages are expected (a test provoking one on purpose): they
// are counted instead of failing the test (and not printed). Scopes nest; each counts the errors sent while
// it was innermost.
class ExpectGlErrors {
 public:
  ExpectGlErrors();
  ~ExpectGlErrors();
  ExpectGlErrors(const ExpectGlErrors&) = delete;
  ExpectGlErrors& operator=(const ExpectGlErrors&) = delete;

  uint32_t count() const { return count_; }

 private:
  friend bool countOrFailGlError(const rhi::LogMessage& message);
  ExpectGlErrors* outer_;
  uint32_t count_ = 0;
};

}  // namespace dermis::test
