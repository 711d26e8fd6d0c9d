#include "gl_test_support.h"
#include "checked_gl_device.h"

#include <bit>
#include <cstdio>
#include <cstdlib>

namespace dermis::test {

using namespace rhi;
using rhi::MessageId;  // not dermis::MessageId, the plugin's ids

std::vector<std::byte> poison(size_t bytes) {
  static constexpr uint8_t kPattern[4] = {0xEF, 0xBE, 0xAD, 0xDE};  // 0xDEADBEEF, little endian
  std::vector<std::byte> data(bytes);
  for (size_t i = 0; i < bytes; ++i) data[i] = std::byte(kPattern[i % 4]);
  return data;
}

uint16_t floatToHalf(float value) {
  // Round-to-nearest-even for normal halves; the tests only use values that are normal or zero.
  const uint32_t bits = std::bit_cast<uint32_t>(value);
  const uint32_t sign = (bits >> 16) & 0x8000u;
  const int32_t exponent = int32_t((bits >> 23) & 0xFF) - 127 + 15;
  uint32_t mantissa = bits & 0x7FFFFFu;
  if (exponent <= 0) return uint16_t(sign);
  uint32_t half = (uint32_t(exponent) << 10) | (mantissa >> 13);
  const uint32_t rest = mantissa & 0x1FFFu;
  if (rest > 0x1000u || (rest == 0x1000u && (half & 1u))) ++half;
  return uint16_t(sign | half);
}

float halfToFloat(uint16_t half) {
  const uint32_t sign = uint32_t(half & 0x8000u) << 16;
  const uint32_t exponent = (half >> 10) & 0x1Fu;
  const uint32_t mantissa = half & 0x3FFu;
  if (exponent == 0) return std::ldexp(float(mantissa), -24) * (sign ? -1.0f : 1.0f);
  if (exponent == 31) return std::bit_cast<float>(sign | 0x7F800000u | (mantissa << 13));
  return std::bit_cast<float>(sign | ((exponent - 15 + 127) << 23) | (mantissa << 13));
}

float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}
float linearToSrgb(float c) {
  return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

void GlBackend::SetUp() {
  auto gl = test::createCheckedGlDevice([this](const LogMessage& message) {
    logged_.push_back({message.level, message.id, std::string(message.text)});
  });
  ASSERT_TRUE(gl.ok()) << "no headless GL device: " << gl.error().describe();
  gl_ = std::move(gl.value());
}

void GlBackend::TearDown() {
  if (!gl_.device) return;
  // GL errors already failed the test where they happened (createCheckedGlDevice); this is for reading the
  // rest. DERMIS_GL_TEST_LOG=1 prints everything the device logged, driver debug messages included.
  if (const char* verbose = std::getenv("DERMIS_GL_TEST_LOG"); verbose && *verbose == '1')
    for (const LoggedMessage& m : logged_)
      std::fprintf(stderr, "  [%s %u] %s\n", logLevelName(m.level), m.id, m.text.c_str());
}

uint32_t GlBackend::countLogged(MessageId id) const {
  uint32_t count = 0;
  for (const LoggedMessage& m : logged_) count += m.id == uint32_t(id);
  return count;
}

ShaderHandle GlBackend::shader(ShaderStage stage, const std::string& glsl, const std::string& name) {
  auto created = dev().createShader({stage, name, glsl, {}, {}});
  EXPECT_TRUE(created.ok()) << created.error().describe();
  return created.ok() ? created.value() : ShaderHandle{};
}

BufferHandle GlBackend::buffer(uint64_t size, BufferUsage usage, std::span<const std::byte> data) {
  auto created = dev().createBuffer({size, usage, "test buffer"}, data);
  EXPECT_TRUE(created.ok()) << created.error().describe();
  return created.ok() ? created.value() : BufferHandle{};
}

TextureHandle GlBackend::texture(const TextureDesc& desc) {
  auto created = dev().createTexture(desc);
  EXPECT_TRUE(created.ok()) << created.error().describe();
  return created.ok() ? created.value() : TextureHandle{};
}

Result<std::vector<std::byte>> GlBackend::readBuffer(BufferHandle source, uint64_t size) {
  std::vector<std::byte> out(size);
  DERMIS_TRY(dev().waitIdle());
  DERMIS_TRY(dev().readBuffer(source, 0, out));
  return out;
}

Result<std::vector<std::byte>> GlBackend::readTexture(TextureHandle source, const TextureDesc& desc,
                                                      uint32_t mipLevel) {
  const uint64_t size =
      textureLevelBytes(desc.format, mipExtent(desc.width, mipLevel), mipExtent(desc.height, mipLevel));
  const std::vector<std::byte> poisoned = poison(size);
  DERMIS_ASSIGN_OR_RETURN(
      BufferHandle readback,
      dev().createBuffer({size, BufferUsage::Readback | BufferUsage::CopyDst, "readback"}, poisoned));
  OwnedBuffer owned(dev(), readback);
  DERMIS_ASSIGN_OR_RETURN(auto list, dev().createCommandList());
  list->transition(source, ResourceState::CopySrc);
  list->copyTextureToBuffer(source, mipLevel, readback, 0);
  list->transition(readback, ResourceState::CopySrc);
  DERMIS_TRY(dev().submit(*list));
  return readBuffer(readback, size);
}

PipelineHandle GlBackend::rectPipeline(std::vector<Format> colors, Format depth, DepthState depthState,
                                       RasterState raster, BlendMode blend) {
  static const char* kVertex = R"(#version 450
layout(std140, binding = 0) uniform Rect { vec4 bounds; vec4 color; float depth; } rect;
void main() {
  // Two counter-clockwise triangles covering the rectangle, without any vertex buffer.
  const int corner[6] = int[](0, 1, 2, 2, 1, 3);
  int c = corner[gl_VertexID];
  vec2 p = vec2((c & 1) != 0 ? rect.bounds.z : rect.bounds.x, (c & 2) != 0 ? rect.bounds.w : rect.bounds.y);
  gl_Position = vec4(p, rect.depth, 1.0);
}
)";
  static const char* kFragment = R"(#version 450
layout(std140, binding = 0) uniform Rect { vec4 bounds; vec4 color; float depth; } rect;
layout(location = 0) out vec4 outColor;
void main() { outColor = rect.color; }
)";
  OwnedShader vertex(dev(), shader(ShaderStage::Vertex, kVertex, "rect.vert"));
  OwnedShader fragment(dev(), shader(ShaderStage::Fragment, kFragment, "rect.frag"));
  GraphicsPipelineDesc desc;
  desc.vertexShader = vertex.get();
  desc.fragmentShader = fragment.get();
  desc.colorFormats = std::move(colors);
  desc.depthFormat = depth;
  desc.depth = depthState;
  desc.raster = raster;
  desc.blend = blend;
  desc.bindings = {{0, BindingType::UniformBuffer, StageFlags::Graphics}};
  desc.debugName = "rect";
  auto created = dev().createGraphicsPipeline(desc);
  EXPECT_TRUE(created.ok()) << created.error().describe();
  return created.ok() ? created.value() : PipelineHandle{};
}

RectUniforms GlBackend::rect(PixelRect pixels, int width, int height, const float color[4], float depth) {
  RectUniforms u{};
  u.bounds[0] = float(pixels.x0) / float(width) * 2.0f - 1.0f;
  u.bounds[1] = float(pixels.y0) / float(height) * 2.0f - 1.0f;
  u.bounds[2] = float(pixels.x1) / float(width) * 2.0f - 1.0f;
  u.bounds[3] = float(pixels.y1) / float(height) * 2.0f - 1.0f;
  std::memcpy(u.color, color, sizeof u.color);
  u.depth = depth;
  return u;
}

}  // namespace dermis::test
