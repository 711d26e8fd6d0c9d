// Sampler state as shaders see it: depth comparison (nearest and filtered PCF) and border colours.
#include "gl_test_support.h"

namespace dermis::test {
namespace {

using namespace rhi;
using rhi::MessageId;  // not dermis::MessageId, the plugin's ids

constexpr const char* kSampleSource = R"(#version 450
layout(local_size_x = 1) in;
layout(binding = 0) uniform sampler2DShadow nearestShadow;
layout(binding = 1) uniform sampler2DShadow linearShadow;
layout(binding = 2) uniform sampler2D transparentBorder;
layout(binding = 3) uniform sampler2D whiteBorder;
layout(binding = 4) uniform sampler2D blackBorder;
layout(std430, binding = 5) buffer Results { vec4 results[4]; };
void main() {
  // The depth map is 2x1: texel centres at u = 0.25 and 0.75, the edge between them at u = 0.5.
  results[0] = vec4(texture(nearestShadow, vec3(0.25, 0.5, 0.5)), texture(nearestShadow, vec3(0.75, 0.5, 0.5)),
                    texture(linearShadow, vec3(0.5, 0.5, 0.5)), 0.0);
  // Outside the 1x1 colour map: the border colour, never the texel.
  results[1] = texture(transparentBorder, vec2(-0.5, 0.5));
  results[2] = texture(whiteBorder, vec2(-0.5, 0.5));
  results[3] = texture(blackBorder, vec2(1.5, 0.5));
}
)";

TEST_F(GlBackend, ShadowComparisonAndBorderColours) {
  TextureHandle depth = texture({2, 1, 1, Format::D32F, TextureUsage::Sampled, "shadow map"});
  ASSERT_OK(dev().writeTexture(depth, 0, bytesOf(std::vector<float>{0.25f, 0.75f})));
  TextureHandle color = texture({1, 1, 1, Format::RGBA8, TextureUsage::Sampled, "grey"});
  ASSERT_OK(dev().writeTexture(color, 0, bytesOf(std::vector<uint8_t>{128, 128, 128, 255})));

  auto sampler = [&](Filter filter, bool compare, BorderColor border) {
    SamplerDesc desc{filter, filter, Filter::Nearest};
    desc.addressU = desc.addressV = AddressMode::ClampToBorder;
    desc.border = border;
    desc.compareEnable = compare;
    desc.compare = CompareOp::LessEqual;  // lit (1) where the reference is not beyond the stored depth
    auto created = dev().createSampler(desc);
    EXPECT_TRUE(created.ok());
    return created.ok() ? created.value() : SamplerHandle{};
  };
  OwnedShader cs(dev(), shader(ShaderStage::Compute, kSampleSource, "sample.comp"));
  ComputePipelineDesc desc{cs.get(), {}, "samplers"};
  for (uint32_t b = 0; b < 5; ++b) desc.bindings.push_back({b, BindingType::SampledTexture});
  desc.bindings.push_back({5, BindingType::StorageBuffer});
  ASSERT_OK_AND_ASSIGN(PipelineHandle pipeline, dev().createComputePipeline(desc));
  BufferHandle results = buffer(64, BufferUsage::Storage | BufferUsage::Readback, poison(64));

  run([&](CommandList& list) {
    list.transition(depth, ResourceState::ShaderRead);
    list.transition(color, ResourceState::ShaderRead);
    list.transition(results, ResourceState::ShaderWrite);
    list.bindPipeline(pipeline);
    list.bindTexture(0, depth, sampler(Filter::Nearest, true, BorderColor::OpaqueWhite));
    list.bindTexture(1, depth, sampler(Filter::Linear, true, BorderColor::OpaqueWhite));
    list.bindTexture(2, color, sampler(Filter::Nearest, false, BorderColor::TransparentBlack));
    list.bindTexture(3, color, sampler(Filter::Nearest, false, BorderColor::OpaqueWhite));
    list.bindTexture(4, color, sampler(Filter::Nearest, false, BorderColor::OpaqueBlack));
    list.bindStorageBuffer(5, results);
    list.dispatch(1);
    list.transition(results, ResourceState::CopySrc);
  });
  ASSERT_OK_AND_ASSIGN(auto bytes, readBuffer(results, 64));
  const auto v = valuesOf<float>(bytes);
  EXPECT_EQ(v[0], 0.0f);           // 0.5 <= 0.25 fails: in shadow
  EXPECT_EQ(v[1], 1.0f);           // 0.5 <= 0.75: lit
  EXPECT_NEAR(v[2], 0.5f, 0.02f);  // filtered between one lit and one shadowed texel
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(v[size_t(4 + c)], 0.0f);
    EXPECT_EQ(v[size_t(8 + c)], 1.0f);
    EXPECT_EQ(v[size_t(12 + c)], c == 3 ? 1.0f : 0.0f);
  }
}

}  // namespace
}  // namespace dermis::test
