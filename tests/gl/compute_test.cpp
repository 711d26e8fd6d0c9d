// Compute dispatches writing storage images and buffers (with the transitions that make the writes visible),
// copies, timestamps and debug labels.
#include <glad/gl.h>

#include "gl_test_support.h"

namespace dermis::test {
namespace {

using namespace rhi;
using rhi::MessageId;  // not dermis::MessageId, the plugin's ids

constexpr const char* kWriteSource = R"(#version 450
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, rgba32f) uniform writeonly image2D outImage;
layout(std430, binding = 1) buffer Values { uint values[]; };
layout(std140, binding = 2) uniform Params { uint width; uint scale; } params;
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  imageStore(outImage, p, vec4(p.x, p.y, p.x * p.y, 1.0));
  uint i = uint(p.y) * params.width + uint(p.x);
  values[i] = i * params.scale;
}
)";

// Reads the image written above through a sampler: only correct after a texture-fetch barrier.
constexpr const char* kSumSource = R"(#version 450
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D written;
layout(std430, binding = 1) buffer Sums { float sums[]; };
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  vec4 t = texelFetch(written, p, 0);
  sums[p.y * textureSize(written, 0).x + p.x] = t.x + t.y + t.z + t.w;
}
)";

TEST_F(GlBackend, ComputeWritesStorageImageAndBuffer) {
  constexpr uint32_t W = 32, H = 16, N = W * H;
  const TextureDesc imageDesc{
      W,      H, 1, Format::RGBA32F, TextureUsage::Storage | TextureUsage::Sampled | TextureUsage::CopySrc,
      "field"};
  TextureHandle image = texture(imageDesc);
  BufferHandle values = buffer(N * 4, BufferUsage::Storage | BufferUsage::CopySrc, poison(N * 4));
  BufferHandle readback = buffer(N * 4, BufferUsage::Readback | BufferUsage::CopyDst, poison(N * 4));
  BufferHandle sums = buffer(N * 4, BufferUsage::Storage | BufferUsage::Readback, poison(N * 4));
  OwnedShader write(dev(), shader(ShaderStage::Compute, kWriteSource, "write.comp"));
  OwnedShader sum(dev(), shader(ShaderStage::Compute, kSumSource, "sum.comp"));
  ASSERT_OK_AND_ASSIGN(PipelineHandle writer, dev().createComputePipeline({write.get(),
                                                                           {{0, BindingType::StorageTexture},
                                                                            {1, BindingType::StorageBuffer},
                                                                            {2, BindingType::UniformBuffer}},
                                                                           "writer"}));
  ASSERT_OK_AND_ASSIGN(
      PipelineHandle summer,
      dev().createComputePipeline(
          {sum.get(), {{0, BindingType::SampledTexture}, {1, BindingType::StorageBuffer}}, "summer"}));
  ASSERT_OK_AND_ASSIGN(SamplerHandle nearest,
                       dev().createSampler({Filter::Nearest, Filter::Nearest, Filter::Nearest}));
  // Parameters in a real uniform buffer, bound at an offset that satisfies any context's alignment (<= 256).
  std::vector<uint32_t> paramWords(128, 0);
  paramWords[64] = W;
  paramWords[65] = 3;
  BufferHandle params = buffer(512, BufferUsage::Uniform, bytesOf(paramWords));

  run([&](CommandList& list) {
    list.transition(image, ResourceState::ShaderWrite);
    list.transition(values, ResourceState::ShaderWrite);
    list.bindPipeline(writer);
    list.bindStorageTexture(0, image);
    list.bindStorageBuffer(1, values);
    list.bindUniformBuffer(2, params, 256, 16);
    list.dispatch(W / 8, H / 8);

    list.transition(image, ResourceState::ShaderRead);
    list.transition(sums, ResourceState::ShaderWrite);
    list.bindPipeline(summer);
    list.bindTexture(0, image, nearest);
    list.bindStorageBuffer(1, sums);
    list.dispatch(W / 8, H / 8);

    list.transition(values, ResourceState::CopySrc);
    list.transition(readback, ResourceState::CopyDst);
    list.copyBuffer(values, 0, readback, 0, N * 4);
    list.transition(readback, ResourceState::CopySrc);
    list.transition(sums, ResourceState::CopySrc);
  });

  ASSERT_OK_AND_ASSIGN(auto valueBytes, readBuffer(readback, N * 4));
  const auto words = valuesOf<uint32_t>(valueBytes);
  for (uint32_t i = 0; i < N; ++i) ASSERT_EQ(words[i], i * 3) << i;
  ASSERT_OK_AND_ASSIGN(auto sumBytes, readBuffer(sums, N * 4));
  const auto sumValues = valuesOf<float>(sumBytes);
  ASSERT_OK_AND_ASSIGN(auto imageBytes, readTexture(image, imageDesc));
  const auto texels = valuesOf<float>(imageBytes);
  for (uint32_t y = 0; y < H; ++y)
    for (uint32_t x = 0; x < W; ++x) {
      const size_t i = y * W + x;
      ASSERT_EQ(texels[i * 4 + 0], float(x));
      ASSERT_EQ(texels[i * 4 + 1], float(y));
      ASSERT_EQ(texels[i * 4 + 2], float(x * y));
      ASSERT_EQ(texels[i * 4 + 3], 1.0f);
      ASSERT_EQ(sumValues[i], float(x + y + x * y + 1)) << x << "," << y;
    }
}

TEST_F(GlBackend, CopyBufferCopiesOnlyTheRange) {
  std::vector<uint32_t> source(64);
  for (uint32_t i = 0; i < 64; ++i) source[i] = 0x1000u + i;
  BufferHandle src = buffer(256, BufferUsage::CopySrc, bytesOf(source));
  BufferHandle dst = buffer(256, BufferUsage::CopyDst | BufferUsage::Readback, poison(256));
  run([&](CommandList& list) { list.copyBuffer(src, 32, dst, 128, 64); });
  ASSERT_OK_AND_ASSIGN(auto bytes, readBuffer(dst, 256));
  const auto words = valuesOf<uint32_t>(bytes);
  for (uint32_t i = 0; i < 64; ++i)
    EXPECT_EQ(words[i], i >= 32 && i < 48 ? source[i - 24] : 0xDEADBEEFu) << i;
}

TEST_F(GlBackend, UpdateBufferRunsInCommandOrder) {
  const std::vector<uint32_t> first(8, 0x11111111u), second(4, 0x22222222u);
  BufferHandle b =
      buffer(32, BufferUsage::CopyDst | BufferUsage::CopySrc | BufferUsage::Readback, poison(32));
  BufferHandle snapshot = buffer(32, BufferUsage::CopyDst | BufferUsage::Readback, poison(32));
  run([&](CommandList& list) {
    list.transition(b, ResourceState::CopyDst);
    list.updateBuffer(b, 0, bytesOf(first));
    list.transition(b, ResourceState::CopySrc);
    list.copyBuffer(b, 0, snapshot, 0, 32);  // sees the first update only
    list.transition(b, ResourceState::CopyDst);
    list.updateBuffer(b, 8, bytesOf(second));
  });
  ASSERT_OK_AND_ASSIGN(auto snapshotBytes, readBuffer(snapshot, 32));
  EXPECT_EQ(valuesOf<uint32_t>(snapshotBytes), first);
  ASSERT_OK_AND_ASSIGN(auto finalBytes, readBuffer(b, 32));
  const auto words = valuesOf<uint32_t>(finalBytes);
  for (size_t i = 0; i < 8; ++i) EXPECT_EQ(words[i], i >= 2 && i < 6 ? 0x22222222u : 0x11111111u) << i;
}

TEST_F(GlBackend, CopyTextureCopiesEveryMip) {
  for (Format format : {Format::RGBA8, Format::BC5}) {
    const TextureDesc desc{16,
                           16,
                           3,
                           format,
                           TextureUsage::Sampled | TextureUsage::CopySrc | TextureUsage::CopyDst,
                           formatName(format)};
    TextureHandle src = texture(desc);
    TextureHandle dst = texture(desc);
    std::vector<std::vector<std::byte>> levels;
    for (uint32_t mip = 0; mip < 3; ++mip) {
      const uint64_t size = textureLevelBytes(format, mipExtent(16, mip), mipExtent(16, mip));
      std::vector<std::byte> data(size);
      for (size_t i = 0; i < size; ++i) data[i] = std::byte((i * 7 + mip * 50) & 0xFF);
      ASSERT_OK(dev().writeTexture(src, mip, data));
      ASSERT_OK(dev().writeTexture(dst, mip, poison(size)));
      levels.push_back(std::move(data));
    }
    run([&](CommandList& list) {
      list.transition(src, ResourceState::CopySrc);
      list.transition(dst, ResourceState::CopyDst);
      list.copyTexture(src, dst);
    });
    for (uint32_t mip = 0; mip < 3; ++mip) {
      ASSERT_OK_AND_ASSIGN(auto read, readTexture(dst, desc, mip));
      EXPECT_EQ(read, levels[mip]) << formatName(format) << " mip " << mip;
    }
  }
}

TEST_F(GlBackend, TimestampsAreMonotone) {
  ASSERT_OK_AND_ASSIGN(QueryPoolHandle pool, dev().createTimestampPool(3));
  const TextureDesc desc{64, 64, 1, Format::RGBA8, TextureUsage::RenderTarget, "timed"};
  TextureHandle target = texture(desc);
  PipelineHandle rects = rectPipeline({Format::RGBA8});
  const float grey[4] = {0.5f, 0.5f, 0.5f, 1};
  run([&](CommandList& list) {
    list.writeTimestamp(pool, 0);
    RenderPassDesc pass;
    pass.colors.push_back({target, 0, LoadOp::DontCare, StoreOp::DontCare});  // only the timing matters
    list.beginRenderPass(pass);
    list.bindPipeline(rects);
    list.pushUniforms(0, rect({0, 0, 64, 64}, 64, 64, grey));
    list.draw(6);
    list.endRenderPass();
    list.writeTimestamp(pool, 1);
    list.writeTimestamp(pool, 2);
  });
  ASSERT_OK_AND_ASSIGN(auto ns, dev().readTimestamps(pool, 0, 3));
  ASSERT_EQ(ns.size(), 3u);
  EXPECT_GT(ns[0], 0u);
  EXPECT_LE(ns[0], ns[1]);
  EXPECT_LE(ns[1], ns[2]);
  EXPECT_LT(ns[2] - ns[0], 10'000'000'000ull);  // nanoseconds: well under ten seconds
}

TEST_F(GlBackend, DebugLabelsNestAndBalance) {
  const TextureDesc desc{8, 8, 1, Format::RGBA8, TextureUsage::RenderTarget, "labelled"};
  TextureHandle target = texture(desc);
  run([&](CommandList& list) {
    ScopedDebugLabel frame(list, "frame");
    {
      ScopedDebugLabel shadows(list, std::string(100000, 'x'));  // longer than GL allows: shortened
      RenderPassDesc pass;
      pass.colors.push_back({target});
      pass.debugName = "clear pass";
      list.beginRenderPass(pass);
      list.beginDebugLabel("inside");
      list.endDebugLabel();
      list.endRenderPass();
    }
  });
  // Every group pushed was popped: the context's stack is back at the host's depth.
  auto getIntegerv =
      reinterpret_cast<PFNGLGETINTEGERVPROC>(egl::HeadlessContext::getProcAddress("glGetIntegerv"));
  GLint depth = -1;
  getIntegerv(GL_DEBUG_GROUP_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 1);  // the default group, which is always there
}

}  // namespace
}  // namespace dermis::test
