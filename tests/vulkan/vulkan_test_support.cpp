#include "vulkan_test_support.h"

#include <cstdio>
#include <cstdlib>

namespace dermis::vulkan_test {

using namespace rhi;
using rhi::MessageId;

const char* testDeviceName() {
  const char* name = std::getenv("DERMIS_VULKAN_DEVICE");
  return name && *name ? name : "llvmpipe";
}

Result<std::unique_ptr<Device>> createValidatedDevice(uint32_t* messages, std::string* texts) {
  vulkan::VulkanDeviceDesc desc;
  desc.validation = true;
  desc.deviceNameContains = testDeviceName();
  desc.log = [messages, texts](const LogMessage& message) {
    if (message.id != uint32_t(MessageId::DeviceValidationMessage)) return;
    ++*messages;
    texts->append("\n  ").append(message.text);
  };
  return vulkan::createDevice(desc);
}

std::vector<std::byte> poison(size_t bytes) {
  static constexpr uint8_t kPattern[4] = {0xEF, 0xBE, 0xAD, 0xDE};  // 0xDEADBEEF, little endian
  std::vector<std::byte> data(bytes);
  for (size_t i = 0; i < bytes; ++i) data[i] = std::byte(kPattern[i % 4]);
  return data;
}

void VulkanBackend::SetUp() {
  auto created = createValidatedDevice(&validationMessages_, &validationTexts_);
  ASSERT_TRUE(created.ok()) << "no Vulkan test device: " << created.error().describe();
  device_ = std::move(created.value());
}

void VulkanBackend::TearDown() {
  device_.reset();  // destruction reports leaks through the validation layer
  EXPECT_EQ(validationMessages_, 0u) << "Vulkan validation reported:" << validationTexts_;
}

ShaderHandle VulkanBackend::shader(std::string_view name) {
  for (const shaders::EmbeddedShader& embedded : all()) {
    if (name != embedded.name) continue;
    auto created = dev().createShader(shaders::makeShaderDesc(embedded));
    EXPECT_TRUE(created.ok()) << created.error().describe();
    return created.ok() ? created.value() : ShaderHandle{};
  }
  ADD_FAILURE() << "no test shader " << name;
  return {};
}

BufferHandle VulkanBackend::buffer(uint64_t size, BufferUsage usage, std::span<const std::byte> data) {
  auto created = dev().createBuffer({size, usage, "test buffer"}, data);
  EXPECT_TRUE(created.ok()) << created.error().describe();
  return created.ok() ? created.value() : BufferHandle{};
}

TextureHandle VulkanBackend::texture(const TextureDesc& desc) {
  auto created = dev().createTexture(desc);
  EXPECT_TRUE(created.ok()) << created.error().describe();
  return created.ok() ? created.value() : TextureHandle{};
}

Result<std::vector<std::byte>> VulkanBackend::readBuffer(BufferHandle source, uint64_t size) {
  std::vector<std::byte> out(size);
  DERMIS_TRY(dev().waitIdle());
  DERMIS_TRY(dev().readBuffer(source, 0, out));
  return out;
}

Result<std::vector<std::byte>> VulkanBackend::readTexture(TextureHandle source, const TextureDesc& desc,
                                                          uint32_t mipLevel) {
  const uint64_t size =
      textureLevelBytes(desc.format, mipExtent(desc.width, mipLevel), mipExtent(desc.height, mipLevel));
  DERMIS_ASSIGN_OR_RETURN(
      BufferHandle readback,
      dev().createBuffer({size, BufferUsage::Readback | BufferUsage::CopyDst, "readback"}, poison(size)));
  OwnedBuffer owned(dev(), readback);
  DERMIS_ASSIGN_OR_RETURN(auto list, dev().createCommandList());
  list->transition(source, ResourceState::CopySrc);
  list->transition(readback, ResourceState::CopyDst);
  list->copyTextureToBuffer(source, mipLevel, readback, 0);
  list->transition(readback, ResourceState::CopySrc);
  DERMIS_TRY(dev().submit(*list));
  return readBuffer(readback, size);
}

PipelineHandle VulkanBackend::rectPipeline(std::vector<Format> colors, Format depth, DepthState depthState,
                                           BlendMode blend) {
  OwnedShader vertex(dev(), shader("rect.vert"));
  OwnedShader fragment(dev(), shader("rect.frag"));
  GraphicsPipelineDesc desc;
  desc.vertexShader = vertex.get();
  desc.fragmentShader = fragment.get();
  desc.colorFormats = std::move(colors);
  desc.depthFormat = depth;
  desc.depth = depthState;
  desc.blend = blend;
  desc.bindings = {{0, BindingType::UniformBuffer, StageFlags::Graphics}};
  desc.debugName = "rect";
  auto created = dev().createGraphicsPipeline(desc);
  EXPECT_TRUE(created.ok()) << created.error().describe();
  return created.ok() ? created.value() : PipelineHandle{};
}

RectUniforms VulkanBackend::rect(PixelRect pixels, int width, int height, const float color[4], float depth) {
  RectUniforms u{};
  u.bounds[0] = float(pixels.x0) / float(width) * 2.0f - 1.0f;
  u.bounds[1] = float(pixels.y0) / float(height) * 2.0f - 1.0f;
  u.bounds[2] = float(pixels.x1) / float(width) * 2.0f - 1.0f;
  u.bounds[3] = float(pixels.y1) / float(height) * 2.0f - 1.0f;
  std::memcpy(u.color, color, sizeof u.color);
  u.depth = depth;
  return u;
}

}  // namespace dermis::vulkan_test
