// Pipelines: programs are linked here (not per shader), graphics pipelines own a vertex array object that
// records attribute formats; the buffers themselves are attached at draw time.
#include <algorithm>
#include <initializer_list>
#include <string>

#include "dermis/rhi/common/description_checks.h"
#include "gl_device_impl.h"
#include "gl_util.h"

namespace dermis::rhi::gl {
namespace {

GLenum topology(Topology t) {
  switch (t) {
    case Topology::Triangles:
      return GL_TRIANGLES;
    case Topology::Lines:
      return GL_LINES;
    case Topology::Points:
      return GL_POINTS;
  }
  return GL_TRIANGLES;
}

// The vertex array keeps formats and binding-slot divisors; glVertexArrayVertexBuffer supplies buffers and
// strides when a draw runs.
GLuint createVertexArray(const GladGLContext& gl, const GraphicsPipelineDesc& desc) {
  GLuint vao = 0;
  gl.CreateVertexArrays(1, &vao);
  for (const VertexAttribute& a : desc.vertexAttributes) {
    gl.EnableVertexArrayAttrib(vao, a.location);
    switch (a.format) {
      case VertexFormat::Float1:
      case VertexFormat::Float2:
      case VertexFormat::Float3:
      case VertexFormat::Float4:
        gl.VertexArrayAttribFormat(vao, a.location, GLint(vertexFormatBytes(a.format) / 4), GL_FLOAT,
                                   GL_FALSE, a.offset);
        break;
      // Joint indices and the like stay integers in the shader (ivec4/uvec4 inputs).
      case VertexFormat::UInt4:
        gl.VertexArrayAttribIFormat(vao, a.location, 4, GL_UNSIGNED_INT, a.offset);
        break;
      case VertexFormat::UShort4:
        gl.VertexArrayAttribIFormat(vao, a.location, 4, GL_UNSIGNED_SHORT, a.offset);
        break;
      case VertexFormat::UByte4Norm:
        gl.VertexArrayAttribFormat(vao, a.location, 4, GL_UNSIGNED_BYTE, GL_TRUE, a.offset);
        break;
    }
    gl.VertexArrayAttribBinding(vao, a.location, a.bufferSlot);
  }
  for (size_t slot = 0; slot < desc.vertexBuffers.size(); ++slot)
    gl.VertexArrayBindingDivisor(vao, GLuint(slot), desc.vertexBuffers[slot].perInstance ? 1 : 0);
  return vao;
}

std::string programLog(const GladGLContext& gl, GLuint program) {
  GLint length = 0;
  gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(size_t(std::max(length, 1)), '\0');
  GLsizei written = 0;
  gl.GetProgramInfoLog(program, GLsizei(log.size()), &written, log.data());
  log.resize(size_t(written));
  return log;
}

}  // namespace

Result<GLuint> GlDevice::linkProgram(std::initializer_list<const GlShader*> shaders,
                                     const std::string& debugName) {
  const GLuint program = gl_.CreateProgram();
  std::string names;
  for (const GlShader* shader : shaders) {
    if (!shader) continue;
    gl_.AttachShader(program, shader->name);
    names.append(names.empty() ? "" : " + ").append(shader->debugName);
  }
  gl_.LinkProgram(program);
  // Detached shaders can be destroyed independently of the pipeline.
  for (const GlShader* shader : shaders)
    if (shader) gl_.DetachShader(program, shader->name);
  GLint linked = GL_FALSE;
  gl_.GetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked) {
    const std::string log = programLog(gl_, program);
    gl_.DeleteProgram(program);
    return makeError(ErrorCode::ShaderCompile, MessageId::ShaderLinkFailed,
                     describe("pipeline", debugName) + ": linking " + names + " failed:\n" + log);
  }
  labelObject(gl_, GL_PROGRAM, program, debugName);
  return program;
}

Result<PipelineHandle> GlDevice::createGraphicsPipeline(const GraphicsPipelineDesc& desc) {
  DERMIS_TRY(checkLost());
  const std::string name = "createGraphicsPipeline " + describe("pipeline", desc.debugName);
  DERMIS_ASSIGN_OR_RETURN(const auto shaders, common::checkGraphicsPipelineDesc(*this, desc, name));
  DERMIS_ASSIGN_OR_RETURN(const GLuint program,
                          linkProgram({shaders.vertex, shaders.fragment}, desc.debugName));

  GlPipeline pipeline;
  pipeline.program = program;
  pipeline.vao = createVertexArray(gl_, desc);
  labelObject(gl_, GL_VERTEX_ARRAY, pipeline.vao, desc.debugName);
  pipeline.topology = topology(desc.topology);
  pipeline.raster = desc.raster;
  pipeline.depth = desc.depth;
  pipeline.blend = desc.blend;
  static_cast<common::PipelineInterface&>(pipeline) = common::interfaceOf(desc);
  return pipelines_.insert(std::move(pipeline));
}

Result<PipelineHandle> GlDevice::createComputePipeline(const ComputePipelineDesc& desc) {
  DERMIS_TRY(checkLost());
  const std::string name = "createComputePipeline " + describe("pipeline", desc.debugName);
  DERMIS_ASSIGN_OR_RETURN(const GlShader* compute, common::checkComputePipelineDesc(*this, desc, name));
  DERMIS_ASSIGN_OR_RETURN(const GLuint program, linkProgram({compute}, desc.debugName));
  GlPipeline pipeline;
  static_cast<common::PipelineInterface&>(pipeline) = common::interfaceOf(desc);
  pipeline.program = program;
  return pipelines_.insert(std::move(pipeline));
}

void GlDevice::destroy(PipelineHandle handle) {
  if (handle.isNull() || lost_) return;
  GlPipeline pipeline;
  if (!pipelines_.erase(handle, &pipeline)) return reportStale("pipeline", pipelines_.wasIssued(handle));
  gl_.DeleteProgram(pipeline.program);
  if (pipeline.vao) gl_.DeleteVertexArrays(1, &pipeline.vao);
}

}  // namespace dermis::rhi::gl
