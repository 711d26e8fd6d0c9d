// Shader and pipeline errors: compile logs mapped to the files of #line-marked parts, link failures, empty
// sources, wrong stages, invalid pipeline descriptions; and the log translation for other drivers' formats.
#include "gl_test_support.h"
#include "shader_log.h"

namespace dermis::test {
namespace {

using namespace rhi;
using rhi::MessageId;  // not dermis::MessageId, the plugin's ids

constexpr const char* kVertex = R"(#version 450
layout(location = 0) out vec4 varying0;
void main() { varying0 = vec4(1.0); gl_Position = vec4(0.0); }
)";

constexpr const char* kFragment = R"(#version 450
layout(location = 0) in vec4 varying0;
layout(location = 0) out vec4 color;
void main() { color = varying0; }
)";

TEST_F(GlBackend, CompileErrorNamesTheIncludedFileAndLine) {
  // What the shader embedder produces for main.frag including inc.glsl; the error is on line 3 of inc.glsl.
  const std::string source = R"(#version 450
#line 2 0
layout(location = 0) out vec4 color;
#line 1 1
float helper() {
  return 1.0;
  float broken = ;
}
#line 4 0
void main() { color = vec4(helper()); }
)";
  auto shader =
      dev().createShader({ShaderStage::Fragment, "main.frag", source, {}, {"main.frag", "inc.glsl"}});
  ASSERT_TRUE(
      failsWith(shader, MessageId::ShaderCompileFailed,
                {"fragment shader main.frag failed to compile", "main.frag: inc.glsl:3: error", "raw log:"}));
  EXPECT_EQ(shader.error().code, ErrorCode::ShaderCompile);
}

TEST_F(GlBackend, CompileErrorWithoutSourceFilesNamesTheShader) {
  auto shader =
      dev().createShader({ShaderStage::Vertex, "plain.vert", "#version 450\nvoid main() { undefined(); }\n"});
  EXPECT_TRUE(failsWith(shader, MessageId::ShaderCompileFailed, {"plain.vert: plain.vert:2: error"}));
}

TEST_F(GlBackend, EmptyShaderIsRefused) {
  EXPECT_TRUE(failsWith(dev().createShader({ShaderStage::Compute, "nothing.comp", ""}),
                        MessageId::ShaderEmpty, {"nothing.comp"}));
}

TEST_F(GlBackend, LinkFailureReturnsTheLog) {
  // The vertex stage writes a vec4, the fragment stage reads a vec3 at the same location.
  const std::string mismatched = R"(#version 450
layout(location = 0) in vec3 varying0;
layout(location = 0) out vec4 color;
void main() { color = vec4(varying0, 1.0); }
)";
  OwnedShader vs(dev(), shader(ShaderStage::Vertex, kVertex, "out4.vert"));
  OwnedShader fs(dev(), shader(ShaderStage::Fragment, mismatched, "in3.frag"));
  GraphicsPipelineDesc desc;
  desc.vertexShader = vs.get();
  desc.fragmentShader = fs.get();
  desc.colorFormats = {Format::RGBA8};
  desc.debugName = "mismatch";
  EXPECT_TRUE(failsWith(dev().createGraphicsPipeline(desc), MessageId::ShaderLinkFailed,
                        {"'mismatch'", "out4.vert + in3.frag", "varying0"}));
}

TEST_F(GlBackend, WrongStageForASlot) {
  OwnedShader vs(dev(), shader(ShaderStage::Vertex, kVertex, "a.vert"));
  OwnedShader fs(dev(), shader(ShaderStage::Fragment, kFragment, "a.frag"));
  GraphicsPipelineDesc desc;
  desc.vertexShader = fs.get();
  desc.fragmentShader = vs.get();
  EXPECT_TRUE(failsWith(dev().createGraphicsPipeline(desc), MessageId::ShaderWrongStage,
                        {"vertexShader is fragment shader a.frag"}));
  EXPECT_TRUE(
      failsWith(dev().createComputePipeline({vs.get()}), MessageId::ShaderWrongStage, {"computeShader"}));
  desc.vertexShader = ShaderHandle{};
  EXPECT_TRUE(failsWith(dev().createGraphicsPipeline(desc), MessageId::HandleNull, {"vertexShader"}));
}

TEST_F(GlBackend, InvalidPipelineDescriptions) {
  OwnedShader vs(dev(), shader(ShaderStage::Vertex, kVertex, "a.vert"));
  OwnedShader fs(dev(), shader(ShaderStage::Fragment, kFragment, "a.frag"));
  GraphicsPipelineDesc desc;
  desc.vertexShader = vs.get();
  desc.fragmentShader = fs.get();
  desc.colorFormats = {Format::RGBA8};
  desc.debugName = "bad";

  GraphicsPipelineDesc conflict = desc;
  conflict.bindings = {{3, BindingType::UniformBuffer}, {3, BindingType::SampledTexture}};
  EXPECT_TRUE(failsWith(dev().createGraphicsPipeline(conflict), MessageId::PipelineBindingConflict,
                        {"binding 3 is declared twice"}));
  GraphicsPipelineDesc slot = desc;
  slot.vertexAttributes = {{0, 1, VertexFormat::Float3, 0}};
  slot.vertexBuffers = {{12}};
  EXPECT_TRUE(failsWith(dev().createGraphicsPipeline(slot), MessageId::PipelineInvalid, {"buffer slot 1"}));
  GraphicsPipelineDesc format = desc;
  format.colorFormats = {Format::BC5};
  EXPECT_TRUE(failsWith(dev().createGraphicsPipeline(format), MessageId::PipelineInvalid, {"BC5"}));
  GraphicsPipelineDesc depth = desc;
  depth.depthFormat = Format::RGBA8;
  EXPECT_TRUE(
      failsWith(dev().createGraphicsPipeline(depth), MessageId::PipelineInvalid, {"not a depth format"}));
  GraphicsPipelineDesc far = desc;
  far.bindings = {{100000, BindingType::StorageTexture}};
  EXPECT_TRUE(failsWith(dev().createGraphicsPipeline(far), MessageId::PipelineInvalid, {"binding 100000"}));
}

TEST_F(GlBackend, VertexFormatsOfEveryKindLink) {
  const std::string source = R"(#version 450
layout(location = 0) in float a;
layout(location = 1) in vec2 b;
layout(location = 2) in vec3 c;
layout(location = 3) in vec4 d;
layout(location = 4) in uvec4 joints;
layout(location = 5) in uvec4 shorts;
layout(location = 6) in vec4 weights;
void main() { gl_Position = vec4(a + b.x + c.x + d.x + float(joints.x + shorts.y) + weights.x); }
)";
  OwnedShader vs(dev(), shader(ShaderStage::Vertex, source, "attributes.vert"));
  GraphicsPipelineDesc desc;
  desc.vertexShader = vs.get();  // depth-only: no fragment shader
  desc.vertexBuffers = {{64}, {16, true}};
  desc.vertexAttributes = {{0, 0, VertexFormat::Float1, 0},    {1, 0, VertexFormat::Float2, 4},
                           {2, 0, VertexFormat::Float3, 12},   {3, 0, VertexFormat::Float4, 24},
                           {4, 0, VertexFormat::UInt4, 40},    {5, 0, VertexFormat::UShort4, 56},
                           {6, 1, VertexFormat::UByte4Norm, 0}};
  desc.depthFormat = Format::D32F;
  desc.depth = {true, true, CompareOp::LessEqual};
  EXPECT_TRUE(dev().createGraphicsPipeline(desc).ok());
}

// ---- log translation for drivers this machine does not have -----------------------------------------------

TEST(GlShaderLog, TranslatesMesaNvidiaAndAmdLocations) {
  const std::vector<std::string> files = {"texture_light.frag", "include/dermis/lights.glsl"};
  EXPECT_EQ(gl::translateShaderLog("1:17(5): error: `x' undeclared\n", files, "s"),
            "include/dermis/lights.glsl:17: error: `x' undeclared");
  EXPECT_EQ(
      gl::translateShaderLog("1(17) : error C1008: undefined variable \"x\"\n0(3) : warning C7050: unused",
                             files, "s"),
      "include/dermis/lights.glsl:17: error C1008: undefined variable \"x\"\ntexture_light.frag:3: warning "
      "C7050: unused");
  EXPECT_EQ(gl::translateShaderLog("ERROR: 1:17: 'x' : undeclared identifier\r\n", files, "s"),
            "include/dermis/lights.glsl:17: error: 'x' : undeclared identifier");
  // Source strings without a name fall back to the shader; unrecognised lines are kept.
  EXPECT_EQ(gl::translateShaderLog("7:2(1): error: bad\nLink summary", files, "fallback.frag"),
            "fallback.frag:2: error: bad\nLink summary");
  EXPECT_EQ(gl::translateShaderLog("", files, "s"), "");
}

}  // namespace
}  // namespace dermis::test
