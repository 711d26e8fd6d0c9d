#include "checked_gl_device.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>

namespace dermis::test {
namespace {

thread_local ExpectGlErrors* innermostExpectation = nullptr;

bool isGlError(const rhi::LogMessage& message) {
  // The GL backend logs exactly the GL_DEBUG_TYPE_ERROR messages it counts in gl::debugErrorCount at Error
  // level (shader compiler errors come back as ShaderCompileFailed results and are logged at Debug).
  return message.id == uint32_t(rhi::MessageId::DeviceDebugMessage) && message.level == rhi::LogLevel::Error;
}

}  // namespace

// True when the error was expected.
bool countOrFailGlError(const rhi::LogMessage& message) {
  if (innermostExpectation) {
    ++innermostExpectation->count_;
    return true;
  }
  ADD_FAILURE() << "GL debug output reported an error: " << message.text;
  return false;
}

ExpectGlErrors::ExpectGlErrors() : outer_(innermostExpectation) {
  innermostExpectation = this;
}
ExpectGlErrors::~ExpectGlErrors() {
  innermostExpectation = outer_;
}

rhi::LogCallback checkedGlLog(rhi::LogCallback log) {
  return [log = std::move(log)](const rhi::LogMessage& message) {
    const bool expected = isGlError(message) && countOrFailGlError(message);
    if (log)
      log(message);
    else if (!expected)
      rhi::logToStderr(message);
  };
}

Result<egl::HeadlessGl> createCheckedGlDevice(rhi::LogCallback log) {
  egl::HeadlessContextDesc desc;
  desc.debug = true;
  return egl::createHeadlessGlDevice(desc, checkedGlLog(std::move(log)));
}

}  // namespace dermis::test
