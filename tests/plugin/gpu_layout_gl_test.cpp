// The CPU mirrors of the shaders' blocks (src/gpu/gpu_types.h) against the layout the GL compiler gives the
// embedded shaders: every member's byte offset, every block's size, every std430 array's stride, as
// glGetProgramResourceiv reports them on llvmpipe. gpu_types.h asserts the same offsets at compile time from
// the std140 rules; this proves the GLSL side agrees.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <glad/gl.h>
#include <gtest/gtest.h>

#include "dermis/integrations/egl_context.h"
#include "dermis/shaders/embedded.h"
#include "gpu/gpu_types.h"

namespace dermis {
namespace {

using gpu::Light;

// A block as C++ lays it out: member names as GL reports them (block-name prefix stripped) with their
// offsets.
struct BlockLayout {
  const char* shader;
  std::vector<std::string> defines;
  GLenum interface;  // GL_UNIFORM_BLOCK or GL_SHADER_STORAGE_BLOCK
  const char* block;
  size_t size = 0;         // the block's data size; 0 for a storage block ending in an unsized array
  size_t arrayStride = 0;  // storage blocks: the stride of their one unsized array
  std::map<std::string, size_t> members;
};

void addLights(std::map<std::string, size_t>& members, const std::string& array, size_t offset) {
  for (int i = 0; i < kMaxLights; ++i) {
    const std::string element = array + "[" + std::to_string(i) + "].";
    members[element + "position"] = offset + i * sizeof(Light) + offsetof(Light, position);
    members[element + "radiance"] = offset + i * sizeof(Light) + offsetof(Light, radiance);
  }
}

BlockLayout textureLightParams() {
  using T = gpu::TextureLightUniforms;
  BlockLayout b{"texture_light.frag", {}, GL_UNIFORM_BLOCK, "TextureLightParams", sizeof(T), 0, {}};
  b.members = {{"model", offsetof(T, model)},
               {"normalMatrix", offsetof(T, normalMatrix)},
               {"lightCount", offsetof(T, lightCount)},
               {"shadowViewProjection", offsetof(T, shadowViewProjection)},
               {"cameraPosition", offsetof(T, cameraPosition)},
               {"scatter", offsetof(T, scatter)},
               {"shadow", offsetof(T, shadow)},
               {"shadowFilter", offsetof(T, shadowFilter)},
               {"blurSize", offsetof(T, blurSize)},
               {"options", offsetof(T, options)}};
  addLights(b.members, "lights", offsetof(T, lights));
  return b;
}

BlockLayout finalParams() {
  using T = gpu::FinalUniforms;
  BlockLayout b{"final.frag", {}, GL_UNIFORM_BLOCK, "FinalParams", sizeof(T), 0, {}};
  b.members = {{"model", offsetof(T, model)},
               {"normalMatrix", offsetof(T, normalMatrix)},
               {"viewProjection", offsetof(T, viewProjection)},
               {"camera", offsetof(T, camera)},
               {"baseColorFactor", offsetof(T, baseColorFactor)},
               {"specular", offsetof(T, specular)},
               {"lightInfo", offsetof(T, lightInfo)}};
  addLights(b.members, "lights", offsetof(T, lights));
  return b;
}

BlockLayout finalDirectParams() {
  using T = gpu::FinalDirectUniforms;
  return {"final.frag",
          {"DERMIS_DIRECT_LIGHT 1"},
          GL_UNIFORM_BLOCK,
          "FinalDirectParams",
          sizeof(T),
          0,
          {{"shadowViewProjection", offsetof(T, shadowViewProjection)},
           {"shadow", offsetof(T, shadow)},
           {"shadowFilter", offsetof(T, shadowFilter)},
           {"scatter", offsetof(T, scatter)}}};
}

BlockLayout blurParams() {
  using T = gpu::BlurUniforms;
  return {"blur.comp",
          {},
          GL_UNIFORM_BLOCK,
          "BlurParams",
          sizeof(T),
          0,
          {{"blur.radius", offsetof(T, radius)},
           {"blur.size", offsetof(T, options)},
           {"blur.taps[0]", offsetof(T, taps)}}};
}

BlockLayout gaussianParams() {
  using T = gpu::GaussianBlurUniforms;
  return {"gaussian_blur.comp",
          {},
          GL_UNIFORM_BLOCK,
          "GaussianParams",
          sizeof(T),
          0,
          {{"params.sigmaMm", offsetof(T, sigmaMm)},
           {"params.weight", offsetof(T, weight)},
           {"params.identity", offsetof(T, identity)},
           {"params.size", offsetof(T, size)},
           {"params.mode", offsetof(T, mode)}}};
}

std::vector<BlockLayout> allBlocks() {
  using gpu::DilationUniforms, gpu::ShadowUniforms, gpu::Influence, gpu::RenderVertexInfo;
  return {textureLightParams(),
          finalParams(),
          finalDirectParams(),
          blurParams(),
          gaussianParams(),
          {"shadow.vert",
           {},
           GL_UNIFORM_BLOCK,
           "ShadowParams",
           sizeof(ShadowUniforms),
           0,
           {{"modelViewProjection", offsetof(ShadowUniforms, modelViewProjection)}}},
          {"dilate_seed.comp",
           {},
           GL_UNIFORM_BLOCK,
           "DilationParams",
           sizeof(DilationUniforms),
           0,
           {{"sizeAndStep", offsetof(DilationUniforms, sizeAndStep)}}},
          {"skinning.comp",
           {},
           GL_SHADER_STORAGE_BLOCK,
           "Influences",
           0,
           sizeof(Influence),
           {{"influences[0].joints", offsetof(Influence, joints)},
            {"influences[0].weights", offsetof(Influence, weights)}}},
          {"refine.comp",
           {},
           GL_SHADER_STORAGE_BLOCK,
           "RenderVertices",
           0,
           sizeof(RenderVertexInfo),
           {{"renderVertices[0].tangentCoefficients", offsetof(RenderVertexInfo, tangentCoefficients)},
            {"renderVertices[0].refinedVertex", offsetof(RenderVertexInfo, refinedVertex)}}}};
}

GLenum stageOf(const std::string& shader) {
  if (shader.ends_with(".vert")) return GL_VERTEX_SHADER;
  if (shader.ends_with(".frag")) return GL_FRAGMENT_SHADER;
  return GL_COMPUTE_SHADER;
}

GLADapiproc loadFunction(void*, const char* name) {
  return reinterpret_cast<GLADapiproc>(egl::HeadlessContext::getProcAddress(name));
}

struct GpuLayout : ::testing::Test {
  void SetUp() override {
    auto created = egl::HeadlessContext::create({});
    ASSERT_TRUE(created.ok()) << created.error().describe();
    context = std::move(created).value();
    ASSERT_TRUE(gladLoadGLContextUserPtr(&gl, &loadFunction, nullptr));
  }

  // A separable program of the one embedded shader, or 0 with the link log as a test failure.
  GLuint compile(const BlockLayout& layout) {
    auto desc = shaders::shaderDesc(layout.shader, layout.defines);
    EXPECT_TRUE(desc.ok()) << layout.shader;
    if (!desc.ok()) return 0;
    const char* source = desc->glsl.c_str();
    const GLuint program = gl.CreateShaderProgramv(stageOf(layout.shader), 1, &source);
    GLint linked = 0;
    gl.GetProgramiv(program, GL_LINK_STATUS, &linked);
    if (linked) return program;
    char log[4096] = {};
    gl.GetProgramInfoLog(program, sizeof(log), nullptr, log);
    ADD_FAILURE() << layout.shader << " does not link: " << log;
    gl.DeleteProgram(program);
    return 0;
  }

  // Member name (without a "Block." prefix) to offset, as GL lays the block out in `program`.
  std::map<std::string, size_t> members(GLuint program, const BlockLayout& layout, GLuint block) {
    const GLenum variables = layout.interface == GL_UNIFORM_BLOCK ? GL_UNIFORM : GL_BUFFER_VARIABLE;
    const GLenum countProperty = GL_NUM_ACTIVE_VARIABLES;
    GLint count = 0;
    gl.GetProgramResourceiv(program, layout.interface, block, 1, &countProperty, 1, nullptr, &count);
    std::vector<GLint> indices(static_cast<size_t>(count));
    const GLenum indexProperty = GL_ACTIVE_VARIABLES;
    gl.GetProgramResourceiv(program, layout.interface, block, 1, &indexProperty, count, nullptr,
                            indices.data());
    const std::string prefix = std::string(layout.block) + ".";
    std::map<std::string, size_t> offsets;
    for (GLint index : indices) {
      char name[256] = {};
      gl.GetProgramResourceName(program, variables, GLuint(index), sizeof(name), nullptr, name);
      const GLenum offsetProperty = GL_OFFSET;
      GLint offset = -1;
      gl.GetProgramResourceiv(program, variables, GLuint(index), 1, &offsetProperty, 1, nullptr, &offset);
      std::string member = name;
      if (member.starts_with(prefix)) member.erase(0, prefix.size());
      offsets[member] = size_t(offset);
      if (layout.arrayStride) {
        const GLenum strideProperty = GL_TOP_LEVEL_ARRAY_STRIDE;
        GLint stride = 0;
        gl.GetProgramResourceiv(program, variables, GLuint(index), 1, &strideProperty, 1, nullptr, &stride);
        EXPECT_EQ(size_t(stride), layout.arrayStride) << layout.block << " " << member << ": array stride";
      }
    }
    return offsets;
  }

  std::unique_ptr<egl::HeadlessContext> context;
  GladGLContext gl{};
};

TEST_F(GpuLayout, EveryBlockMemberIsWhereTheCppMirrorPutsIt) {
  const std::vector<BlockLayout> blocks = allBlocks();
  for (const BlockLayout& layout : blocks) {
    SCOPED_TRACE(std::string(layout.shader) + " " + layout.block);
    const GLuint program = compile(layout);
    if (!program) continue;
    const GLuint block = gl.GetProgramResourceIndex(program, layout.interface, layout.block);
    ASSERT_NE(block, GL_INVALID_INDEX) << "no active block";
    if (layout.size) {
      const GLenum sizeProperty = GL_BUFFER_DATA_SIZE;
      GLint size = 0;
      gl.GetProgramResourceiv(program, layout.interface, block, 1, &sizeProperty, 1, nullptr, &size);
      EXPECT_EQ(size_t(size), layout.size) << "block size";
    }
    // Both ways: no member GL lays out that the mirror lacks, none of the mirror's missing or moved.
    EXPECT_EQ(members(program, layout, block), layout.members);
    gl.DeleteProgram(program);
  }
  EXPECT_EQ(blocks.size(), 9u);
}

}  // namespace
}  // namespace dermis
