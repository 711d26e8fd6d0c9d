// Real draws checked pixel by pixel against the CPU: vertex and index buffers with pushed uniforms, load
// operations, the depth test (with [0, 1] clip depth), depth bias and sRGB targets.
#include <algorithm>
#include <cstring>

#include "gl_test_support.h"

namespace dermis::test {
namespace {

using namespace rhi;
using rhi::MessageId;  // not dermis::MessageId, the plugin's ids

constexpr const char* kQuadVertex = R"(#version 450
layout(location = 0) in vec2 position;
layout(location = 1) in float shade;
layout(std140, binding = 0) uniform Push { vec4 color; vec4 offset; } push;
layout(location = 0) out float vShade;
void main() {
  vShade = shade;
  gl_Position = vec4(position + push.offset.xy, 0.0, 1.0);
}
)";

constexpr const char* kQuadFragment = R"(#version 450
layout(location = 0) in float vShade;
layout(std140, binding = 0) uniform Push { vec4 color; vec4 offset; } push;
layout(location = 0) out vec4 outColor;
void main() { outColor = vec4(push.color.rgb, vShade); }
)";

struct Push {
  float color[4];
  float offset[4];
};

TEST_F(GlBackend, IndexedQuadIntoRgba16fMatchesCpu) {
  constexpr int W = 64, H = 48;
  // Pixel rectangle [16, 48) x [8, 40); shade runs 0..1 left to right across it.
  struct Vertex {
    float x, y, shade;
  };
  const float x0 = 16.0f / W * 2 - 1, x1 = 48.0f / W * 2 - 1, y0 = 8.0f / H * 2 - 1, y1 = 40.0f / H * 2 - 1;
  const std::vector<Vertex> vertices = {{x0, y0, 0}, {x1, y0, 1}, {x0, y1, 0}, {x1, y1, 1}};
  const std::vector<uint16_t> indices = {0, 1, 2, 2, 1, 3};
  // The quad is drawn at an offset of 4 pixels right and 2 up through the pushed uniforms.
  const Push push{{0.25f, 0.5f, 0.75f, 1.0f}, {8.0f / W, 4.0f / H, 0, 0}};
  const PixelRect inside{20, 10, 52, 42};

  BufferHandle vb = buffer(sizeof(Vertex) * 4, BufferUsage::Vertex, bytesOf(vertices));
  BufferHandle ib = buffer(sizeof(uint16_t) * 6, BufferUsage::Index, bytesOf(indices));
  OwnedShader vs(dev(), shader(ShaderStage::Vertex, kQuadVertex, "quad.vert"));
  OwnedShader fs(dev(), shader(ShaderStage::Fragment, kQuadFragment, "quad.frag"));
  GraphicsPipelineDesc desc;
  desc.vertexShader = vs.get();
  desc.fragmentShader = fs.get();
  desc.vertexBuffers = {{sizeof(Vertex), false}};
  desc.vertexAttributes = {{0, 0, VertexFormat::Float2, 0}, {1, 0, VertexFormat::Float1, 8}};
  desc.raster.cull = CullMode::Back;  // the quad is counter-clockwise: culling must keep it
  desc.colorFormats = {Format::RGBA16F};
  desc.bindings = {{0, BindingType::UniformBuffer, StageFlags::Graphics}};
  desc.debugName = "quad";
  ASSERT_OK_AND_ASSIGN(PipelineHandle pipeline, dev().createGraphicsPipeline(desc));

  const TextureDesc targetDesc{
      W,    H, 1, Format::RGBA16F, TextureUsage::RenderTarget | TextureUsage::CopySrc | TextureUsage::CopyDst,
      "hdr"};
  TextureHandle target = texture(targetDesc);
  std::vector<uint16_t> nan(size_t(W) * H * 4, 0x7E00);  // poison: an untouched pixel reads NaN
  ASSERT_OK(dev().writeTexture(target, 0, bytesOf(nan)));

  const float background[4] = {0.125f, 0.0f, 1.0f, 0.5f};
  run([&](CommandList& list) {
    list.transition(target, ResourceState::RenderTarget);
    RenderPassDesc pass;
    pass.colors.push_back({target, 0, LoadOp::Clear, StoreOp::Store, {}});
    std::copy(background, background + 4, pass.colors[0].clearColor);
    list.beginRenderPass(pass);
    list.bindPipeline(pipeline);
    list.bindVertexBuffer(0, vb);
    list.bindIndexBuffer(ib, IndexType::UInt16);
    list.pushUniforms(0, push);
    list.drawIndexed(6);
    list.endRenderPass();
  });
  ASSERT_OK_AND_ASSIGN(auto bytes, readTexture(target, targetDesc));
  const auto halves = valuesOf<uint16_t>(bytes);
  int mismatches = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      float expected[4];
      if (inside.contains(x, y)) {
        std::copy(push.color, push.color + 3, expected);
        expected[3] = (float(x) + 0.5f - float(inside.x0)) / float(inside.x1 - inside.x0);
      } else {
        std::copy(background, background + 4, expected);
      }
      for (int c = 0; c < 4; ++c) {
        const float got = halfToFloat(halves[size_t((y * W + x) * 4 + c)]);
        if (!(std::abs(got - expected[c]) <= 2e-3f) && ++mismatches < 10)
          ADD_FAILURE() << "pixel " << x << "," << y << " channel " << c << ": " << got << ", expected "
                        << expected[c];
      }
    }
  EXPECT_EQ(mismatches, 0);
}

TEST_F(GlBackend, LoadKeepsAndClearReplaces) {
  constexpr int W = 32, H = 32;
  const TextureDesc desc{
      W,    H, 1, Format::RGBA8, TextureUsage::RenderTarget | TextureUsage::CopySrc | TextureUsage::CopyDst,
      "ldr"};
  TextureHandle target = texture(desc);
  ASSERT_OK(dev().writeTexture(target, 0, poison(W * H * 4)));
  PipelineHandle rects = rectPipeline({Format::RGBA8});
  auto pass = [&](LoadOp load, float r, float g, float b) {
    RenderPassDesc p;
    p.colors.push_back({target, 0, load, StoreOp::Store, {r, g, b, 1.0f}});
    return p;
  };
  auto pixels = [&]() {
    auto read = readTexture(target, desc);
    EXPECT_TRUE(read.ok());
    return read.ok() ? valuesOf<uint32_t>(read.value()) : std::vector<uint32_t>{};
  };
  const uint32_t red = 0xFF0000FFu, green = 0xFF00FF00u, blue = 0xFFFF0000u;  // RGBA8 read as little endian

  run([&](CommandList& list) {
    list.beginRenderPass(pass(LoadOp::Clear, 1, 0, 0));
    list.endRenderPass();
  });
  for (uint32_t p : pixels()) ASSERT_EQ(p, red);

  const PixelRect square{4, 8, 12, 20};
  const float greenColor[4] = {0, 1, 0, 1};
  run([&](CommandList& list) {
    list.beginRenderPass(pass(LoadOp::Load, 0, 0, 1));
    list.bindPipeline(rects);
    list.pushUniforms(0, rect(square, W, H, greenColor));
    list.draw(6);
    list.endRenderPass();
  });
  const auto loaded = pixels();
  ASSERT_EQ(loaded.size(), size_t(W * H));
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      ASSERT_EQ(loaded[size_t(y * W + x)], square.contains(x, y) ? green : red) << x << "," << y;

  run([&](CommandList& list) {
    list.beginRenderPass(pass(LoadOp::Clear, 0, 0, 1));
    list.endRenderPass();
  });
  for (uint32_t p : pixels()) ASSERT_EQ(p, blue);
}

TEST_F(GlBackend, DepthTestWithD32fUsesZeroToOneDepth) {
  constexpr int W = 32, H = 32;
  const TextureDesc colorDesc{
      W,      H, 1, Format::RGBA8, TextureUsage::RenderTarget | TextureUsage::CopySrc | TextureUsage::CopyDst,
      "color"};
  const TextureDesc depthDesc{
      W,      H, 1, Format::D32F, TextureUsage::DepthTarget | TextureUsage::CopySrc | TextureUsage::CopyDst,
      "depth"};
  TextureHandle color = texture(colorDesc);
  TextureHandle depth = texture(depthDesc);
  ASSERT_OK(dev().writeTexture(color, 0, poison(W * H * 4)));
  ASSERT_OK(dev().writeTexture(depth, 0, bytesOf(std::vector<float>(W * H, 0.0f))));  // would hide everything
  PipelineHandle rects = rectPipeline({Format::RGBA8}, Format::D32F, {true, true, CompareOp::Less});

  struct Shape {
    PixelRect rect;
    float depth;
    uint32_t rgba;
    float color[4];
  };
  // Drawn in this order: B is behind A where they overlap, C is in front of both.
  const std::vector<Shape> shapes = {{{0, 0, 20, 20}, 0.5f, 0xFF0000FFu, {1, 0, 0, 1}},
                                     {{10, 10, 30, 30}, 0.75f, 0xFF00FF00u, {0, 1, 0, 1}},
                                     {{5, 5, 15, 15}, 0.25f, 0xFFFF0000u, {0, 0, 1, 1}}};
  run([&](CommandList& list) {
    list.transition(color, ResourceState::RenderTarget);
    list.transition(depth, ResourceState::DepthWrite);
    RenderPassDesc pass;
    pass.colors.push_back({color, 0, LoadOp::Clear, StoreOp::Store, {0, 0, 0, 0}});
    pass.depth = {depth, LoadOp::Clear, StoreOp::Store, 1.0f};
    list.beginRenderPass(pass);
    list.bindPipeline(rects);
    for (const Shape& s : shapes) {
      list.pushUniforms(0, rect(s.rect, W, H, s.color, s.depth));
      list.draw(6);
    }
    list.endRenderPass();
  });
  ASSERT_OK_AND_ASSIGN(auto colorBytes, readTexture(color, colorDesc));
  ASSERT_OK_AND_ASSIGN(auto depthBytes, readTexture(depth, depthDesc));
  const auto pixels = valuesOf<uint32_t>(colorBytes);
  const auto depths = valuesOf<float>(depthBytes);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      float nearest = 1.0f;
      uint32_t expected = 0;
      for (const Shape& s : shapes)
        if (s.rect.contains(x, y) && s.depth < nearest) nearest = s.depth, expected = s.rgba;
      const size_t i = size_t(y * W + x);
      ASSERT_EQ(pixels[i], expected) << x << "," << y;
      // With GL's default [-1, 1] clip depth, 0.5 would land at 0.75.
      ASSERT_NEAR(depths[i], nearest, 1e-6f) << x << "," << y;
    }
}

TEST_F(GlBackend, DepthBiasPushesDepthBack) {
  constexpr int W = 8, H = 8;
  const TextureDesc depthDesc{W,       H, 1, Format::D32F, TextureUsage::DepthTarget | TextureUsage::CopySrc,
                              "shadow"};
  TextureHandle depth = texture(depthDesc);
  RasterState biased;
  biased.depthBiasConstant = 1000.0f;
  // A depth-only pipeline: the rect shaders' colour output goes nowhere.
  PipelineHandle rects = rectPipeline({}, Format::D32F, {true, true, CompareOp::Less}, biased);
  const float white[4] = {1, 1, 1, 1};
  run([&](CommandList& list) {
    RenderPassDesc pass;
    pass.depth = {depth, LoadOp::Clear, StoreOp::Store, 1.0f};
    list.beginRenderPass(pass);
    list.bindPipeline(rects);
    list.pushUniforms(0, rect({0, 0, W, H}, W, H, white, 0.5f));
    list.draw(6);
    list.endRenderPass();
  });
  ASSERT_OK_AND_ASSIGN(auto bytes, readTexture(depth, depthDesc));
  for (float d : valuesOf<float>(bytes)) {
    EXPECT_GT(d, 0.5f);
    EXPECT_LT(d, 0.51f);
  }
}

TEST_F(GlBackend, SrgbTargetsEncodeLinearColour) {
  constexpr int W = 8, H = 8;
  const TextureDesc desc{W,
                         H,
                         1,
                         Format::RGBA8_SRGB,
                         TextureUsage::RenderTarget | TextureUsage::CopySrc | TextureUsage::CopyDst,
                         "display"};
  TextureHandle target = texture(desc);
  ASSERT_OK(dev().writeTexture(target, 0, poison(W * H * 4)));
  PipelineHandle rects = rectPipeline({Format::RGBA8_SRGB});
  const float linear[4] = {0.2140f, 0.5f, 1.0f, 0.5f};
  const PixelRect half{0, 0, W / 2, H};
  run([&](CommandList& list) {
    RenderPassDesc pass;
    pass.colors.push_back({target, 0, LoadOp::Clear, StoreOp::Store, {0.5f, 0.0f, 0.05f, 1.0f}});
    list.beginRenderPass(pass);
    list.bindPipeline(rects);
    list.pushUniforms(0, rect(half, W, H, linear));
    list.draw(6);
    list.endRenderPass();
  });
  ASSERT_OK_AND_ASSIGN(auto bytes, readTexture(target, desc));
  auto encode = [](float v) { return int(std::lround(linearToSrgb(v) * 255.0f)); };
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const uint8_t* p = reinterpret_cast<const uint8_t*>(bytes.data()) + (y * W + x) * 4;
      const bool drawn = half.contains(x, y);
      const float r = drawn ? linear[0] : 0.5f, g = drawn ? linear[1] : 0.0f, b = drawn ? linear[2] : 0.05f;
      EXPECT_NEAR(p[0], encode(r), 1) << x << "," << y;
      EXPECT_NEAR(p[1], encode(g), 1) << x << "," << y;
      EXPECT_NEAR(p[2], encode(b), 1) << x << "," << y;
      EXPECT_NEAR(p[3], drawn ? 128 : 255, 1) << x << "," << y;  // alpha is never encoded
    }
}

TEST_F(GlBackend, ViewportAndScissorIntoAMipLevel) {
  // Mip 1 of a 32x16 texture is 16x8: the pass, viewport and scissor all work at that size.
  const TextureDesc desc{
      32,    16, 2, Format::RGBA8, TextureUsage::RenderTarget | TextureUsage::CopySrc | TextureUsage::CopyDst,
      "mips"};
  TextureHandle target = texture(desc);
  ASSERT_OK(dev().writeTexture(target, 1, poison(16 * 8 * 4)));
  PipelineHandle rects = rectPipeline({Format::RGBA8});
  const float red[4] = {1, 0, 0, 1}, green[4] = {0, 1, 0, 1};
  run([&](CommandList& list) {
    RenderPassDesc pass;
    pass.colors.push_back({target, 1, LoadOp::DontCare, StoreOp::Store});
    list.beginRenderPass(pass);
    list.bindPipeline(rects);
    list.pushUniforms(0, rect({0, 0, 16, 8}, 16, 8, red));  // covers everything: DontCare leaves nothing
    list.draw(6);
    list.setViewport({0, 0, 8, 8});  // the left half: the whole-target rectangle lands there
    list.setScissor({0, 0, 16, 4});  // and only its bottom half passes
    list.pushUniforms(0, rect({0, 0, 16, 8}, 16, 8, green));
    list.draw(6);
    list.endRenderPass();
  });
  ASSERT_OK_AND_ASSIGN(auto bytes, readTexture(target, desc, 1));
  const auto pixels = valuesOf<uint32_t>(bytes);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x)
      ASSERT_EQ(pixels[size_t(y * 16 + x)], x < 8 && y < 4 ? 0xFF00FF00u : 0xFF0000FFu) << x << "," << y;
}

constexpr const char* kInstancedVertex = R"(#version 450
layout(location = 0) in vec4 bounds;  // per instance: NDC x0, y0, x1, y1
layout(location = 1) in vec4 color;   // per instance, unorm bytes
layout(location = 0) out vec4 vColor;
void main() {
  const int corner[6] = int[](0, 1, 2, 2, 1, 3);
  int c = corner[gl_VertexID];
  vColor = color;
  gl_Position = vec4((c & 1) != 0 ? bounds.z : bounds.x, (c & 2) != 0 ? bounds.w : bounds.y, 0.0, 1.0);
}
)";

constexpr const char* kColorFragment = R"(#version 450
layout(location = 0) in vec4 vColor;
layout(location = 0) out vec4 outColor;
void main() { outColor = vColor; }
)";

TEST_F(GlBackend, InstancedDrawReadsPerInstanceAttributes) {
  constexpr int W = 24, H = 8;
  struct Instance {
    float bounds[4];
    uint8_t color[4];
  };
  // Three 8x8 squares side by side; the first instance is skipped through firstInstance.
  std::vector<Instance> instances;
  for (int i = 0; i < 4; ++i) {
    const int x = (i - 1) * 8;
    instances.push_back({{float(x) / W * 2 - 1, -1, float(x + 8) / W * 2 - 1, 1},
                         {uint8_t(60 * i), uint8_t(255 - 60 * i), 7, 255}});
  }
  BufferHandle vb = buffer(sizeof(Instance) * 4, BufferUsage::Vertex, bytesOf(instances));
  OwnedShader vs(dev(), shader(ShaderStage::Vertex, kInstancedVertex, "instanced.vert"));
  OwnedShader fs(dev(), shader(ShaderStage::Fragment, kColorFragment, "color.frag"));
  GraphicsPipelineDesc desc;
  desc.vertexShader = vs.get();
  desc.fragmentShader = fs.get();
  desc.vertexBuffers = {{sizeof(Instance), true}};
  desc.vertexAttributes = {{0, 0, VertexFormat::Float4, 0}, {1, 0, VertexFormat::UByte4Norm, 16}};
  desc.colorFormats = {Format::RGBA8};
  ASSERT_OK_AND_ASSIGN(PipelineHandle pipeline, dev().createGraphicsPipeline(desc));
  const TextureDesc targetDesc{W,    H, 1, Format::RGBA8, TextureUsage::RenderTarget | TextureUsage::CopySrc,
                               "row"};
  TextureHandle target = texture(targetDesc);
  run([&](CommandList& list) {
    RenderPassDesc pass;
    pass.colors.push_back({target});
    list.beginRenderPass(pass);
    list.bindPipeline(pipeline);
    list.bindVertexBuffer(0, vb);
    list.draw(6, 3, 0, 1);
    list.endRenderPass();
  });
  ASSERT_OK_AND_ASSIGN(auto bytes, readTexture(target, targetDesc));
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const uint8_t* p = reinterpret_cast<const uint8_t*>(bytes.data()) + (y * W + x) * 4;
      const Instance& instance = instances[size_t(x / 8 + 1)];
      ASSERT_EQ(std::memcmp(p, instance.color, 4), 0) << x << "," << y;
    }
}

TEST_F(GlBackend, BlendModesAndCulling) {
  constexpr int W = 12, H = 4;
  const TextureDesc desc{W,      H, 1, Format::RGBA16F, TextureUsage::RenderTarget | TextureUsage::CopySrc,
                         "blend"};
  TextureHandle target = texture(desc);
  PipelineHandle additive = rectPipeline({Format::RGBA16F}, Format::Undefined, {}, {}, BlendMode::Additive);
  PipelineHandle alpha = rectPipeline({Format::RGBA16F}, Format::Undefined, {}, {}, BlendMode::AlphaBlend);
  // The rectangles are counter-clockwise: with clockwise front faces, back-face culling removes them.
  RasterState cw;
  cw.cull = CullMode::Back;
  cw.frontFace = FrontFace::Clockwise;
  PipelineHandle culled = rectPipeline({Format::RGBA16F}, Format::Undefined, {}, cw);
  const float add[4] = {0.5f, 0.25f, 0.0f, 1.0f}, over[4] = {1.0f, 0.0f, 0.0f, 0.25f},
              never[4] = {9, 9, 9, 9};
  run([&](CommandList& list) {
    RenderPassDesc pass;
    pass.colors.push_back({target, 0, LoadOp::Clear, StoreOp::Store, {0.25f, 0.25f, 0.25f, 1.0f}});
    list.beginRenderPass(pass);
    list.bindPipeline(additive);
    list.pushUniforms(0, rect({0, 0, 4, H}, W, H, add));
    list.draw(6);
    list.bindPipeline(alpha);
    list.pushUniforms(0, rect({4, 0, 8, H}, W, H, over));
    list.draw(6);
    list.bindPipeline(culled);
    list.pushUniforms(0, rect({0, 0, W, H}, W, H, never));
    list.draw(6);
    list.endRenderPass();
  });
  ASSERT_OK_AND_ASSIGN(auto bytes, readTexture(target, desc));
  const auto halves = valuesOf<uint16_t>(bytes);
  const float expected[3][4] = {{0.75f, 0.5f, 0.25f, 2.0f},         // dst + src
                                {0.4375f, 0.1875f, 0.1875f, 1.0f},  // src*a + dst*(1-a)
                                {0.25f, 0.25f, 0.25f, 1.0f}};       // only the clear
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (int c = 0; c < 4; ++c)
        ASSERT_NEAR(halfToFloat(halves[size_t((y * W + x) * 4 + c)]), expected[x / 4][c], 1e-3f)
            << x << "," << c;
}

TEST_F(GlBackend, ManyLargePushesGrowAndWrapTheUniformRing) {
  // 96 pushes of 4 KiB each outgrow the ring's first 64 KiB; a second list wraps around the grown ring.
  constexpr int W = 96, H = 2;
  const TextureDesc desc{W,        H, 1, Format::RGBA8, TextureUsage::RenderTarget | TextureUsage::CopySrc,
                         "columns"};
  TextureHandle target = texture(desc);
  PipelineHandle rects = rectPipeline({Format::RGBA8});
  for (int round = 0; round < 2; ++round) {
    run([&](CommandList& list) {
      RenderPassDesc pass;
      pass.colors.push_back({target});
      list.beginRenderPass(pass);
      list.bindPipeline(rects);
      for (int x = 0; x < W; ++x) {
        std::vector<std::byte> block(4096);
        const float color[4] = {float(x) / 255.0f, float(round) / 255.0f, 0.0f, 1.0f};
        const RectUniforms u = rect({x, 0, x + 1, H}, W, H, color);
        std::memcpy(block.data(), &u, sizeof u);
        list.pushUniforms(0, std::span<const std::byte>(block));
        list.draw(6);
      }
      list.endRenderPass();
    });
    ASSERT_OK_AND_ASSIGN(auto bytes, readTexture(target, desc));
    const auto pixels = valuesOf<uint32_t>(bytes);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        ASSERT_EQ(pixels[size_t(y * W + x)], 0xFF000000u | uint32_t(round) << 8 | uint32_t(x))
            << x << " round " << round;
  }
}

}  // namespace
}  // namespace dermis::test
