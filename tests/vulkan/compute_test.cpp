// Compute: storage buffers through a chain of dispatches (ShaderWrite to ShaderWrite needs a barrier each
// time), and storage images written per mip level then sampled by a copy.
#include "vulkan_test_support.h"

namespace dermis::vulkan_test {
namespace {

using namespace rhi;

struct FillParams {
  uint32_t count;
  float scale;
  float pad[2];
};

TEST_F(VulkanBackend, DispatchChainThroughStorageBuffers) {
  constexpr uint32_t kCount = 1000;
  std::vector<float> input(kCount);
  for (uint32_t i = 0; i < kCount; ++i) input[i] = float(i % 17);
  const BufferHandle a = buffer(kCount * 4, BufferUsage::Storage, bytesOf(input));
  const BufferHandle b = buffer(kCount * 4, BufferUsage::Storage | BufferUsage::CopySrc, poison(kCount * 4));
  const BufferHandle out =
      buffer(kCount * 4, BufferUsage::CopyDst | BufferUsage::Readback, poison(kCount * 4));
  OwnedShader cs(dev(), shader("fill.comp"));
  ComputePipelineDesc pd;
  pd.computeShader = cs.get();
  pd.bindings = {
      {0, BindingType::UniformBuffer}, {1, BindingType::StorageBuffer}, {2, BindingType::StorageBuffer}};
  pd.debugName = "fill";
  auto pipeline = dev().createComputePipeline(pd);
  ASSERT_OK(pipeline);
  run([&](CommandList& list) {
    list.bindPipeline(pipeline.value());
    list.transition(a, ResourceState::ShaderRead);
    list.transition(b, ResourceState::ShaderWrite);
    list.pushUniforms(0, FillParams{kCount, 2.0f, {}});
    list.bindStorageBuffer(1, a);
    list.bindStorageBuffer(2, b);
    list.dispatch((kCount + 63) / 64);  // b = 2a + i
    list.transition(b, ResourceState::ShaderRead);
    list.transition(a, ResourceState::ShaderWrite);
    list.pushUniforms(0, FillParams{kCount, 3.0f, {}});
    list.bindStorageBuffer(1, b);
    list.bindStorageBuffer(2, a);
    list.dispatch((kCount + 63) / 64);               // a = 3b + i
    list.transition(a, ResourceState::ShaderWrite);  // write after write: still a barrier
    list.pushUniforms(0, FillParams{kCount, 1.0f, {}});
    list.bindStorageBuffer(1, b);
    list.dispatch((kCount + 63) / 64);  // a = b + i, over the previous writes
    list.transition(b, ResourceState::CopySrc);
    list.transition(out, ResourceState::CopyDst);
    list.copyBuffer(b, 0, out, 0, kCount * 4);
  });
  ASSERT_OK_AND_ASSIGN(std::vector<std::byte> bytes, readBuffer(out, kCount * 4));
  const std::vector<float> values = valuesOf<float>(bytes);
  int wrong = 0;
  for (uint32_t i = 0; i < kCount; ++i) wrong += values[i] != input[i] * 2.0f + float(i);
  EXPECT_EQ(wrong, 0);
  dev().destroy(pipeline.value());
  for (BufferHandle buffer : {a, b, out}) dev().destroy(buffer);
}

TEST_F(VulkanBackend, StorageImageEveryMipLevel) {
  const TextureDesc desc{40, 24, 3, Format::RGBA8, TextureUsage::Storage | TextureUsage::CopySrc, "storage"};
  const TextureHandle image = texture(desc);
  OwnedShader cs(dev(), shader("gradient.comp"));
  ComputePipelineDesc pd;
  pd.computeShader = cs.get();
  pd.bindings = {{0, BindingType::UniformBuffer}, {1, BindingType::StorageTexture}};
  auto pipeline = dev().createComputePipeline(pd);
  ASSERT_OK(pipeline);
  run([&](CommandList& list) {
    list.transition(image, ResourceState::ShaderWrite);
    list.bindPipeline(pipeline.value());
    for (uint32_t level = 0; level < desc.mipLevels; ++level) {
      const int w = int(mipExtent(desc.width, level)), h = int(mipExtent(desc.height, level));
      const int params[4] = {w, h, int(level), 0};
      list.pushUniforms(0, params);
      list.bindStorageTexture(1, image, level);
      list.dispatch(uint32_t(w + 7) / 8, uint32_t(h + 7) / 8);
    }
  });
  for (uint32_t level = 0; level < desc.mipLevels; ++level) {
    ASSERT_OK_AND_ASSIGN(std::vector<std::byte> pixels, readTexture(image, desc, level));
    const uint32_t w = mipExtent(desc.width, level), h = mipExtent(desc.height, level);
    int wrong = 0;
    for (uint32_t y = 0; y < h; ++y)
      for (uint32_t x = 0; x < w; ++x) {
        const size_t i = (size_t(y) * w + x) * 4;
        wrong += uint8_t(pixels[i]) != x || uint8_t(pixels[i + 1]) != y || uint8_t(pixels[i + 2]) != level ||
                 uint8_t(pixels[i + 3]) != 255;
      }
    EXPECT_EQ(wrong, 0) << "level " << level;
  }
  dev().destroy(pipeline.value());
  dev().destroy(image);
}

}  // namespace
}  // namespace dermis::vulkan_test
