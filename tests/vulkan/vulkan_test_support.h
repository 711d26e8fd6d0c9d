// Shared pieces of the Vulkan backend tests: a fixture with a device on Mesa lavapipe and
// VK_LAYER_KHRONOS_validation, whose validation messages must stay at zero (checked in TearDown, after the
// device is destroyed, so leaks count too); result assertions; readback; test shaders compiled to SPIR-V at
// build time (tests/vulkan/shaders).
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dermis/rhi/rhi.h"
#include "dermis/rhi/vulkan/vulkan_device.h"
#include "dermis/shaders/embedded.h"

#define DERMIS_TEST_CONCAT_INNER_(a, b) a##b
#define DERMIS_TEST_CONCAT_(a, b) DERMIS_TEST_CONCAT_INNER_(a, b)

#define ASSERT_OK(expr)                                                    \
  do {                                                                     \
    const auto& dermis_result_ = (expr);                                   \
    ASSERT_TRUE(dermis_result_.ok()) << dermis_result_.error().describe(); \
  } while (0)

#define ASSERT_OK_AND_ASSIGN(lhs, expr) \
  ASSERT_OK_AND_ASSIGN_IMPL_(DERMIS_TEST_CONCAT_(dermis_result_, __LINE__), lhs, expr)
#define ASSERT_OK_AND_ASSIGN_IMPL_(tmp, lhs, expr) \
  auto tmp = (expr);                               \
  ASSERT_TRUE(tmp.ok()) << tmp.error().describe(); \
  lhs = std::move(tmp).value()

namespace dermis::vulkan_test {

// The test shaders of tests/vulkan/shaders, embedded with their SPIR-V (generated at build time).
std::span<const shaders::EmbeddedShader> all();

// The device the tests use: lavapipe ("llvmpipe" in its name) unless DERMIS_VULKAN_DEVICE names another.
const char* testDeviceName();

// Creates the validated test device; `messages` counts validation warnings and errors (and must outlive it).
rhi::Result<std::unique_ptr<rhi::Device>> createValidatedDevice(uint32_t* messages, std::string* texts);

template <class T>
::testing::AssertionResult failsWith(const rhi::Result<T>& result, rhi::MessageId id,
                                     std::initializer_list<std::string_view> needles = {}) {
  if (result.ok()) return ::testing::AssertionFailure() << "succeeded, expected message id " << uint32_t(id);
  const rhi::Error& error = result.error();
  if (error.id != uint32_t(id))
    return ::testing::AssertionFailure() << "expected id " << uint32_t(id) << ", got " << error.describe();
  for (std::string_view needle : needles)
    if (error.message.find(needle) == std::string::npos)
      return ::testing::AssertionFailure() << "message lacks \"" << needle << "\": " << error.describe();
  return ::testing::AssertionSuccess();
}

template <class T>
std::span<const std::byte> bytesOf(const std::vector<T>& values) {
  return std::as_bytes(std::span<const T>(values));
}

template <class T>
std::vector<T> valuesOf(const std::vector<std::byte>& bytes) {
  std::vector<T> values(bytes.size() / sizeof(T));
  std::memcpy(values.data(), bytes.data(), values.size() * sizeof(T));
  return values;
}

// 0xDEADBEEF repeated: what an output holds when nothing wrote it.
std::vector<std::byte> poison(size_t bytes);

// Pixel rectangle [x0, x1) x [y0, y1) in attachment rows and columns (row 0 first in memory).
struct PixelRect {
  int x0, y0, x1, y1;
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

// std140 layout of rect.vert/rect.frag's uniform block.
struct RectUniforms {
  float bounds[4];  // NDC x0, y0, x1, y1
  float color[4];
  float depth;
  float pad[3];
};

class VulkanBackend : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  rhi::Device& dev() { return *device_; }

  // Creation helpers that fail the test (and return a null handle) on error.
  rhi::ShaderHandle shader(std::string_view name);
  rhi::BufferHandle buffer(uint64_t size, rhi::BufferUsage usage, std::span<const std::byte> data = {});
  rhi::TextureHandle texture(const rhi::TextureDesc& desc);

  // Records and submits one list, then waits; fails the test on any error.
  template <class Record>
  void run(Record&& record) {
    auto list = dev().createCommandList();
    ASSERT_OK(list);
    record(*list.value());
    ASSERT_OK(list.value()->status());
    ASSERT_OK(dev().submit(*list.value()));
    ASSERT_OK(dev().waitIdle());
  }

  // Whole mip level of `texture` (CopySrc usage) through a poisoned Readback buffer; leaves it in CopySrc.
  rhi::Result<std::vector<std::byte>> readTexture(rhi::TextureHandle texture, const rhi::TextureDesc& desc,
                                                  uint32_t mipLevel = 0);
  rhi::Result<std::vector<std::byte>> readBuffer(rhi::BufferHandle buffer, uint64_t size);

  // A pipeline drawing one rectangle per draw(6) with RectUniforms pushed at binding 0.
  rhi::PipelineHandle rectPipeline(std::vector<rhi::Format> colors,
                                   rhi::Format depth = rhi::Format::Undefined,
                                   rhi::DepthState depthState = {},
                                   rhi::BlendMode blend = rhi::BlendMode::Opaque);
  static RectUniforms rect(PixelRect pixels, int width, int height, const float color[4], float depth = 0.0f);

  uint32_t validationMessages_ = 0;
  std::string validationTexts_;
  std::unique_ptr<rhi::Device> device_;  // after the counters: the device reports until it is destroyed
};

}  // namespace dermis::vulkan_test
