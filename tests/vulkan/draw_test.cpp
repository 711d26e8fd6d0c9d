// Rendering: clears, rectangles from pushed uniforms, depth testing, additive blending, vertex and index
// buffers with instancing, and sampling a texture, every pixel compared with what it must hold.
#include "vulkan_test_support.h"

namespace dermis::vulkan_test {
namespace {

using namespace rhi;

constexpr int kSize = 64;

std::array<uint8_t, 4> pixelAt(const std::vector<std::byte>& rgba8, int x, int y) {
  const size_t i = (size_t(y) * kSize + size_t(x)) * 4;
  return {uint8_t(rgba8[i]), uint8_t(rgba8[i + 1]), uint8_t(rgba8[i + 2]), uint8_t(rgba8[i + 3])};
}

TEST_F(VulkanBackend, RectanglesOverAClearColour) {
  const TextureDesc desc{kSize,   kSize, 1, Format::RGBA8, TextureUsage::RenderTarget | TextureUsage::CopySrc,
                         "target"};
  const TextureHandle target = texture(desc);
  const PipelineHandle pipeline = rectPipeline({Format::RGBA8});
  const float red[4] = {1, 0, 0, 1}, green[4] = {0, 1, 0, 1};
  const PixelRect a{4, 8, 20, 40}, b{30, 2, 60, 12};
  run([&](CommandList& list) {
    list.transition(target, ResourceState::RenderTarget);
    RenderPassDesc pass;
    pass.colors.push_back({target, 0, LoadOp::Clear, StoreOp::Store, {0, 0, 1, 1}});
    list.beginRenderPass(pass);
    list.bindPipeline(pipeline);
    list.pushUniforms(0, rect(a, kSize, kSize, red));
    list.draw(6);
    list.pushUniforms(0, rect(b, kSize, kSize, green));
    list.draw(6);
    list.endRenderPass();
  });
  ASSERT_OK_AND_ASSIGN(std::vector<std::byte> pixels, readTexture(target, desc));
  int wrong = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const std::array<uint8_t, 4> expected = b.contains(x, y)   ? std::array<uint8_t, 4>{0, 255, 0, 255}
                                              : a.contains(x, y) ? std::array<uint8_t, 4>{255, 0, 0, 255}
                                                                 : std::array<uint8_t, 4>{0, 0, 255, 255};
      wrong += pixelAt(pixels, x, y) != expected;
    }
  EXPECT_EQ(wrong, 0);
  dev().destroy(pipeline);
  dev().destroy(target);
}

TEST_F(VulkanBackend, DepthTestKeepsTheNearerRectangleAndAdditiveBlendingSums) {
  const TextureDesc colorDesc{
      kSize, kSize, 1, Format::RGBA8, TextureUsage::RenderTarget | TextureUsage::CopySrc, "colour"};
  const TextureDesc depthDesc{
      kSize, kSize, 1, Format::D32F, TextureUsage::DepthTarget | TextureUsage::CopySrc, "depth"};
  const TextureHandle color = texture(colorDesc), depth = texture(depthDesc);
  const PipelineHandle depthTested =
      rectPipeline({Format::RGBA8}, Format::D32F, {true, true, CompareOp::Less});
  const PipelineHandle additive =
      rectPipeline({Format::RGBA8}, Format::D32F, {false, false, CompareOp::Always}, BlendMode::Additive);
  const float near[4] = {1, 0, 0, 1}, far[4] = {0, 1, 0, 1}, add[4] = {0, 0, 0.5f, 0};
  const PixelRect nearRect{0, 0, 40, 40}, farRect{20, 20, 64, 64}, addRect{0, 56, 64, 64};
  run([&](CommandList& list) {
    list.transition(color, ResourceState::RenderTarget);
    list.transition(depth, ResourceState::DepthWrite);
    RenderPassDesc pass;
    pass.colors.push_back({color, 0, LoadOp::Clear, StoreOp::Store, {0, 0, 0, 1}});
    pass.depth = {depth, LoadOp::Clear, StoreOp::Store, 1.0f};
    list.beginRenderPass(pass);
    list.bindPipeline(depthTested);
    list.pushUniforms(0, rect(nearRect, kSize, kSize, near, 0.25f));
    list.draw(6);
    list.pushUniforms(0, rect(farRect, kSize, kSize, far, 0.75f));  // drawn later, behind where they overlap
    list.draw(6);
    list.bindPipeline(additive);
    list.pushUniforms(0, rect(addRect, kSize, kSize, add, 0.5f));
    list.draw(6);
    list.endRenderPass();
  });
  ASSERT_OK_AND_ASSIGN(std::vector<std::byte> pixels, readTexture(color, colorDesc));
  ASSERT_OK_AND_ASSIGN(std::vector<std::byte> depthBytes, readTexture(depth, depthDesc));
  const std::vector<float> depths = valuesOf<float>(depthBytes);
  int wrong = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      std::array<uint8_t, 4> expected{0, 0, 0, 255};
      float expectedDepth = 1.0f;
      if (farRect.contains(x, y)) expected = {0, 255, 0, 255}, expectedDepth = 0.75f;
      if (nearRect.contains(x, y)) expected = {255, 0, 0, 255}, expectedDepth = 0.25f;
      if (addRect.contains(x, y)) expected[2] = 128;
      wrong += pixelAt(pixels, x, y) != expected;
      wrong += depths[size_t(y) * kSize + size_t(x)] != expectedDepth;
    }
  EXPECT_EQ(wrong, 0);
  dev().destroy(depthTested);
  dev().destroy(additive);
  dev().destroy(color);
  dev().destroy(depth);
}

TEST_F(VulkanBackend, VertexAndIndexBuffersWithInstances) {
  const TextureDesc desc{kSize,   kSize, 1, Format::RGBA8, TextureUsage::RenderTarget | TextureUsage::CopySrc,
                         "target"};
  const TextureHandle target = texture(desc);
  // A quad over the left half of NDC [-1, 0] x [-1, 1]; instance 1 moves it right by 1 (the right half).
  const std::vector<float> positions = {-1, -1, 0, -1, -1, 1, 0, 1};
  const std::vector<uint16_t> indices = {0, 1, 2, 2, 1, 3};
  const std::vector<uint8_t> colors = {255, 0, 0, 255, 0, 255, 0, 255};
  const BufferHandle vertices = buffer(positions.size() * 4, BufferUsage::Vertex, bytesOf(positions));
  const BufferHandle perInstance = buffer(colors.size(), BufferUsage::Vertex, bytesOf(colors));
  const BufferHandle index = buffer(indices.size() * 2, BufferUsage::Index, bytesOf(indices));
  OwnedShader vs(dev(), shader("attributes.vert")), fs(dev(), shader("attributes.frag"));
  GraphicsPipelineDesc pd;
  pd.vertexShader = vs.get();
  pd.fragmentShader = fs.get();
  pd.vertexBuffers = {{8, false}, {4, true}};
  pd.vertexAttributes = {{0, 0, VertexFormat::Float2, 0}, {1, 1, VertexFormat::UByte4Norm, 0}};
  pd.colorFormats = {Format::RGBA8};
  pd.debugName = "attributes";
  auto pipeline = dev().createGraphicsPipeline(pd);
  ASSERT_OK(pipeline);
  run([&](CommandList& list) {
    list.transition(vertices, ResourceState::VertexBuffer);
    list.transition(perInstance, ResourceState::VertexBuffer);
    list.transition(index, ResourceState::IndexBuffer);
    list.transition(target, ResourceState::RenderTarget);
    RenderPassDesc pass;
    pass.colors.push_back({target, 0, LoadOp::Clear, StoreOp::Store, {0, 0, 0, 0}});
    list.beginRenderPass(pass);
    list.bindPipeline(pipeline.value());
    list.bindVertexBuffer(0, vertices);
    list.bindVertexBuffer(1, perInstance);
    list.bindIndexBuffer(index, IndexType::UInt16);
    list.drawIndexed(6, 2);
    list.endRenderPass();
  });
  ASSERT_OK_AND_ASSIGN(std::vector<std::byte> pixels, readTexture(target, desc));
  int wrong = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      wrong += pixelAt(pixels, x, y) != (x < kSize / 2 ? std::array<uint8_t, 4>{255, 0, 0, 255}
                                                       : std::array<uint8_t, 4>{0, 255, 0, 255});
  EXPECT_EQ(wrong, 0);
  dev().destroy(pipeline.value());
  for (BufferHandle b : {vertices, perInstance, index}) dev().destroy(b);
  dev().destroy(target);
}

TEST_F(VulkanBackend, SampledTextureIsCopiedTexelForTexel) {
  const TextureDesc sourceDesc{kSize, kSize, 1, Format::RGBA8, TextureUsage::Sampled, "source"};
  const TextureDesc targetDesc{
      kSize, kSize, 1, Format::RGBA8, TextureUsage::RenderTarget | TextureUsage::CopySrc, "target"};
  const TextureHandle source = texture(sourceDesc), target = texture(targetDesc);
  std::vector<std::byte> texels(kSize * kSize * 4);
  for (size_t i = 0; i < texels.size(); ++i) texels[i] = std::byte((i * 31 + i / 7) & 0xFF);
  ASSERT_OK(dev().writeTexture(source, 0, texels));
  auto sampler = dev().createSampler({Filter::Nearest, Filter::Nearest, Filter::Nearest});
  ASSERT_OK(sampler);
  OwnedShader vs(dev(), shader("rect.vert")), fs(dev(), shader("copy_texel.frag"));
  GraphicsPipelineDesc pd;
  pd.vertexShader = vs.get();
  pd.fragmentShader = fs.get();
  pd.colorFormats = {Format::RGBA8};
  pd.bindings = {{0, BindingType::UniformBuffer, StageFlags::Vertex},
                 {1, BindingType::SampledTexture, StageFlags::Fragment}};
  auto pipeline = dev().createGraphicsPipeline(pd);
  ASSERT_OK(pipeline);
  const float unused[4] = {};
  run([&](CommandList& list) {
    list.transition(source, ResourceState::ShaderRead);
    list.transition(target, ResourceState::RenderTarget);
    RenderPassDesc pass;
    pass.colors.push_back({target, 0, LoadOp::DontCare, StoreOp::Store});
    list.beginRenderPass(pass);
    list.bindPipeline(pipeline.value());
    list.pushUniforms(0, rect({0, 0, kSize, kSize}, kSize, kSize, unused));
    list.bindTexture(1, source, sampler.value());
    list.draw(6);
    list.endRenderPass();
  });
  ASSERT_OK_AND_ASSIGN(std::vector<std::byte> pixels, readTexture(target, targetDesc));
  EXPECT_TRUE(pixels == texels);
  dev().destroy(pipeline.value());
  dev().destroy(sampler.value());
  dev().destroy(source);
  dev().destroy(target);
}

}  // namespace
}  // namespace dermis::vulkan_test
