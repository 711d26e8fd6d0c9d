// Shared pieces of the GL backend tests: a fixture with a headless device whose GL debug errors must stay at
// zero, result assertions, readback, half floats, and a pipeline that fills pixel rectangles.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dermis/integrations/egl_context.h"
#include "dermis/rhi/gl/gl_device.h"
#include "dermis/rhi/rhi.h"

#define DERMIS_TEST_CONCAT_INNER_(a, b) a##b
#define DERMIS_TEST_CONCAT_(a, b) DERMIS_TEST_CONCAT_INNER_(a, b)

// Fails the test (returning from it) with the error's text when `expr` is not ok.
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

namespace dermis::test {

// True when `result` failed with message id `id` and a message containing every needle.
template <class T>
::testing::AssertionResult failsWith(const rhi::Result<T>& result, uint32_t id,
                                     std::initializer_list<std::string_view> needles = {}) {
  if (result.ok()) return ::testing::AssertionFailure() << "succeeded, expected message id " << id;
  const rhi::Error& error = result.error();
  if (error.id != id)
    return ::testing::AssertionFailure() << "expected id " << id << ", got " << error.describe();
  for (std::string_view needle : needles)
    if (error.message.find(needle) == std::string::npos)
      return ::testing::AssertionFailure() << "message lacks \"" << needle << "\": " << error.describe();
  return ::testing::AssertionSuccess();
}
template <class T>
::testing::AssertionResult failsWith(const rhi::Result<T>& result, rhi::MessageId id,
                                     std::initializer_list<std::string_view> needles = {}) {
  return failsWith(result, uint32_t(id), needles);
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

uint16_t floatToHalf(float value);
float halfToFloat(uint16_t half);
float srgbToLinear(float encoded);
float linearToSrgb(float linear);

struct LoggedMessage {
  rhi::LogLevel level;
  uint32_t id;
  std::string text;
};

// Pixel rectangle [x0, x1) x [y0, y1) in framebuffer pixels (row 0 at the bottom, as in GL).
struct PixelRect {
  int x0, y0, x1, y1;
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

// std140 layout of the rectangle shaders' uniform block.
struct RectUniforms {
  float bounds[4];  // NDC x0, y0, x1, y1
  float color[4];
  float depth;
  float pad[3];
};

class GlBackend : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  rhi::Device& dev() { return *gl_.device; }
  egl::HeadlessContext& context() { return *gl_.context; }
  uint32_t countLogged(rhi::MessageId id) const;

  // Creation helpers that fail the test (and return a null handle) on error.
  rhi::ShaderHandle shader(rhi::ShaderStage stage, const std::string& glsl, const std::string& name = "test");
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

  // Whole mip level of `texture` (created from `desc`, with CopySrc usage), read through a Readback buffer
  // that is poisoned first.
  rhi::Result<std::vector<std::byte>> readTexture(rhi::TextureHandle texture, const rhi::TextureDesc& desc,
                                                  uint32_t mipLevel = 0);
  rhi::Result<std::vector<std::byte>> readBuffer(rhi::BufferHandle buffer, uint64_t size);

  // A pipeline drawing one rectangle per draw(6) with RectUniforms pushed at binding 0.
  rhi::PipelineHandle rectPipeline(std::vector<rhi::Format> colors,
                                   rhi::Format depth = rhi::Format::Undefined,
                                   rhi::DepthState depthState = {}, rhi::RasterState raster = {},
                                   rhi::BlendMode blend = rhi::BlendMode::Opaque);
  static RectUniforms rect(PixelRect pixels, int width, int height, const float color[4], float depth = 0.0f);

  std::vector<LoggedMessage> logged_;
  egl::HeadlessGl gl_;  // after logged_: the device logs until it is destroyed
};

}  // namespace dermis::test
