// The fixture of every device-backed stability case: a fresh device from the suite's factory per case,
// parameterised by backend name, whose driver must report no API error by the end of the case (its
// destruction included). A backend this machine lacks skips its cases with the reason.
#pragma once

#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "stability_device.h"

#define STABILITY_CONCAT_INNER_(a, b) a##b
#define STABILITY_CONCAT_(a, b) STABILITY_CONCAT_INNER_(a, b)

// Fails the case (returning from it) with the error's text when `expr` is not ok.
#define STABILITY_ASSERT_OK(expr)                                                \
  do {                                                                           \
    const auto& stability_result_ = (expr);                                      \
    ASSERT_TRUE(stability_result_.ok()) << stability_result_.error().describe(); \
  } while (0)

#define STABILITY_ASSERT_OK_AND_ASSIGN(lhs, expr) \
  STABILITY_ASSIGN_IMPL_(STABILITY_CONCAT_(stability_result_, __LINE__), lhs, expr)
#define STABILITY_ASSIGN_IMPL_(tmp, lhs, expr)     \
  auto tmp = (expr);                               \
  ASSERT_TRUE(tmp.ok()) << tmp.error().describe(); \
  lhs = std::move(tmp).value()

namespace dermis::stability {

class OnDevice : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    auto created = createStabilityDevice(GetParam());
    if (!created.ok() && backendUnavailable(created.error()))
      GTEST_SKIP() << "backend " << GetParam() << " unavailable: " << created.error().describe();
    ASSERT_TRUE(created.ok()) << "backend " << GetParam() << ": " << created.error().describe();
    backend_ = std::move(created.value());
  }
  void TearDown() override {
    if (!backend_) return;
    backend_->destroyDevice();  // what the driver reports on destruction (leaked objects) counts too
    EXPECT_EQ(backend_->driverErrorCount(), 0u)
        << "the " << GetParam() << " driver reported API errors:" << backend_->driverMessages();
  }
  rhi::Device& device() { return backend_->device(); }

  std::unique_ptr<StabilityDevice> backend_;
};

}  // namespace dermis::stability

// Runs `Suite` over every backend of stabilityBackends(), named by backend ("Backends/Suite.Case/gl",
// ".../vulkan").
#define STABILITY_ON_EVERY_BACKEND(Suite)                                             \
  INSTANTIATE_TEST_SUITE_P(                                                           \
      Backends, Suite, ::testing::ValuesIn(::dermis::stability::stabilityBackends()), \
      [](const ::testing::TestParamInfo<std::string>& backend) { return backend.param; })
