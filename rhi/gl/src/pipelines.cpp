// Pipelines: programs are linked here (not per shader), graphics pipelines own a vertex array object that
// records attribute formats; the buffers themselves are attached at draw time.
#include <algorithm>
#include <initializer_list>
#include <string>

#include "gl_device_impl.h"
#include "gl_util.h"

namespace dermis::rhi::gl {
namespace {

Error invalid(const std::string& name, const std::string& problem) {
  return makeError(ErrorCode::InvalidArgument, MessageId::PipelineInvalid, name + ": " + problem);
}

uint32_t bindingLimit(const Limits& limits, BindingType type) {
  switch (type) {
    case BindingType::UniformBuffer:
      return limits.maxUniformBindings;
    case BindingType::StorageBuffer:
      return limits.maxStorageBindings;
    case BindingType::SampledTexture:
      return limits.maxTextureUnits;
    case BindingType::StorageTexture:
      return limits.maxImageUnits;
  }
  return 0;
}

// Binding numbers are the shaders' `layout(binding = N)`; each type maps onto its own GL binding points
// (texture units, image units, uniform and storage buffer bindings), which must exist.
Status checkBindings(const std::vector<BindingSlot>& bindings, const Limits& limits,
                     const std::string& name) {
  for (size_t i = 0; i < bindings.size(); ++i) {
    const BindingSlot& slot = bindings[i];
    for (size_t j = 0; j < i; ++j)
      if (bindings[j].binding == slot.binding)
        return makeError(ErrorCode::InvalidArgument, MessageId::PipelineBindingConflict,
                         name + ": binding " + std::to_string(slot.binding) + " is declared twice (" +
                             bindingTypeName(bindings[j].type) + " and " + bindingTypeName(slot.type) + ")");
    const uint32_t limit = bindingLimit(limits, slot.type);
    if (slot.binding >= limit)
      return invalid(name, std::string(bindingTypeName(slot.type)) + " binding " +
                               std::to_string(slot.binding) + " is beyond the context's " +
                               std::to_string(limit) + " binding points");
  }
  return okStatus();
}

Result<const GlShader*> stageShader(GlDevice& device, ShaderHandle handle, ShaderStage stage,
                                    const char* slot, const std::string& name) {
  DERMIS_ASSIGN_OR_RETURN(const GlShader* shader, findObject(device, handle, "shader", name + " " + slot));
  if (shader->stage != stage)
    return makeError(ErrorCode::InvalidArgument, MessageId::ShaderWrongStage,
                     name + ": " + slot + " is " + shaderStageName(shader->stage) + " shader " +
                         shader->debugName + ", expected a " + shaderStageName(stage) + " shader");
  return shader;
}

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

Status checkVertexInput(const GraphicsPipelineDesc& desc, const Limits& limits, const std::string& name) {
  if (desc.vertexBuffers.size() > limits.maxVertexBindings)
    return invalid(name, std::to_string(desc.vertexBuffers.size()) + " vertex buffers, the context has " +
                             std::to_string(limits.maxVertexBindings) + " binding slots");
  for (const VertexBufferLayout& layout : desc.vertexBuffers)
    if (layout.stride > limits.maxVertexStride)
      return invalid(
          name, "vertex stride " + std::to_string(layout.stride) + " exceeds GL_MAX_VERTEX_ATTRIB_STRIDE");
  for (size_t i = 0; i < desc.vertexAttributes.size(); ++i) {
    const VertexAttribute& a = desc.vertexAttributes[i];
    const std::string which = "vertex attribute at location " + std::to_string(a.location);
    if (a.location >= limits.maxVertexAttribs)
      return invalid(name, which + " is beyond GL_MAX_VERTEX_ATTRIBS");
    if (a.bufferSlot >= desc.vertexBuffers.size())
      return invalid(name, which + " reads buffer slot " + std::to_string(a.bufferSlot) + ", but only " +
                               std::to_string(desc.vertexBuffers.size()) + " vertex buffers are declared");
    if (a.offset > limits.maxVertexOffset)
      return invalid(name,
                     which + " has offset " + std::to_string(a.offset) + ", beyond the context's limit");
    for (size_t j = 0; j < i; ++j)
      if (desc.vertexAttributes[j].location == a.location) return invalid(name, which + " is declared twice");
  }
  return okStatus();
}

Status checkAttachmentFormats(const GraphicsPipelineDesc& desc, const Limits& limits,
                              const std::string& name) {
  if (desc.colorFormats.size() > limits.maxDrawBuffers)
    return invalid(name, std::to_string(desc.colorFormats.size()) + " colour targets, the context draws to " +
                             std::to_string(limits.maxDrawBuffers));
  for (Format format : desc.colorFormats) {
    const FormatInfo& info = formatInfo(format);
    if (!info.canRender || info.isDepth)
      return invalid(name, std::string("colour format ") + info.name + " cannot be rendered to");
  }
  if (desc.depthFormat != Format::Undefined && !formatInfo(desc.depthFormat).isDepth)
    return invalid(name,
                   std::string("depth format ") + formatName(desc.depthFormat) + " is not a depth format");
  return okStatus();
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
  DERMIS_ASSIGN_OR_RETURN(const GlShader* vertex,
                          stageShader(*this, desc.vertexShader, ShaderStage::Vertex, "vertexShader", name));
  // A null fragment shader makes a depth-only pipeline (shadow maps).
  const GlShader* fragment = nullptr;
  if (!desc.fragmentShader.isNull()) {
    DERMIS_ASSIGN_OR_RETURN(
        fragment, stageShader(*this, desc.fragmentShader, ShaderStage::Fragment, "fragmentShader", name));
  }
  DERMIS_TRY(checkBindings(desc.bindings, limits_, name));
  DERMIS_TRY(checkVertexInput(desc, limits_, name));
  DERMIS_TRY(checkAttachmentFormats(desc, limits_, name));
  DERMIS_ASSIGN_OR_RETURN(const GLuint program, linkProgram({vertex, fragment}, desc.debugName));

  GlPipeline pipeline;
  pipeline.program = program;
  pipeline.vao = createVertexArray(gl_, desc);
  labelObject(gl_, GL_VERTEX_ARRAY, pipeline.vao, desc.debugName);
  pipeline.topology = topology(desc.topology);
  pipeline.raster = desc.raster;
  pipeline.depth = desc.depth;
  pipeline.blend = desc.blend;
  pipeline.vertexBuffers = desc.vertexBuffers;
  pipeline.colorFormats = desc.colorFormats;
  pipeline.depthFormat = desc.depthFormat;
  pipeline.bindings = desc.bindings;
  pipeline.debugName = desc.debugName;
  return pipelines_.insert(std::move(pipeline));
}

Result<PipelineHandle> GlDevice::createComputePipeline(const ComputePipelineDesc& desc) {
  DERMIS_TRY(checkLost());
  const std::string name = "createComputePipeline " + describe("pipeline", desc.debugName);
  DERMIS_ASSIGN_OR_RETURN(const GlShader* compute, stageShader(*this, desc.computeShader,
                                                               ShaderStage::Compute, "computeShader", name));
  DERMIS_TRY(checkBindings(desc.bindings, limits_, name));
  DERMIS_ASSIGN_OR_RETURN(const GLuint program, linkProgram({compute}, desc.debugName));
  GlPipeline pipeline;
  pipeline.compute = true;
  pipeline.program = program;
  pipeline.bindings = desc.bindings;
  pipeline.debugName = desc.debugName;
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
