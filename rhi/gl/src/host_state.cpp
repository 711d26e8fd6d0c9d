#include "host_state.h"

#include <algorithm>
#include <variant>

namespace dermis::rhi::gl {
namespace {

void addUnique(std::vector<uint32_t>& indices, uint32_t index) {
  if (std::find(indices.begin(), indices.end(), index) == indices.end()) indices.push_back(index);
}

void setCapability(const GladGLContext& gl, GLenum capability, GLboolean enabled) {
  if (enabled)
    gl.Enable(capability);
  else
    gl.Disable(capability);
}

}  // namespace

TouchedBindings TouchedBindings::of(const RecordedList& list) {
  TouchedBindings touched;
  for (const cmd::Command& command : list.commands) {
    if (const auto* bind = std::get_if<cmd::BindBufferRange>(&command))
      addUnique(bind->type == BindingType::UniformBuffer ? touched.uniformBuffers : touched.storageBuffers,
                bind->binding);
    else if (const auto* push = std::get_if<cmd::PushUniforms>(&command))
      addUnique(touched.uniformBuffers, push->binding);
    else if (const auto* texture = std::get_if<cmd::BindTexture>(&command))
      addUnique(touched.textureUnits, texture->binding);
    else if (const auto* image = std::get_if<cmd::BindStorageTexture>(&command))
      addUnique(touched.imageUnits, image->binding);
  }
  return touched;
}

HostStateScope::HostStateScope(const GladGLContext& gl, const CompatibilityGl* compatibility,
                               uint32_t drawBuffers, TouchedBindings touched)
    : gl_(gl),
      compatibility_(compatibility != nullptr),
      touched_(std::move(touched)),
      neutral_(gl, compatibility, touched_.textureUnits) {
  for (size_t i = 0; i < kExecutorCapabilities.size(); ++i)
    capabilities_[i] = gl_.IsEnabled(kExecutorCapabilities[i]);
  scissorTest_ = gl_.IsEnabledi(GL_SCISSOR_TEST, 0);
  gl_.GetIntegerv(GL_CLIP_ORIGIN, &clipOrigin_);
  gl_.GetIntegerv(GL_CLIP_DEPTH_MODE, &clipDepthMode_);
  gl_.GetIntegerv(GL_POLYGON_MODE, polygonMode_.data());
  gl_.GetIntegerv(GL_PROVOKING_VERTEX, &provokingVertex_);
  gl_.GetIntegerv(GL_CULL_FACE_MODE, &cullFace_);
  gl_.GetIntegerv(GL_FRONT_FACE, &frontFace_);
  gl_.GetFloatv(GL_POLYGON_OFFSET_FACTOR, &polygonOffsetFactor_);
  gl_.GetFloatv(GL_POLYGON_OFFSET_UNITS, &polygonOffsetUnits_);
  gl_.GetIntegerv(GL_DEPTH_FUNC, &depthFunc_);
  gl_.GetBooleanv(GL_DEPTH_WRITEMASK, &depthMask_);
  gl_.GetFloati_v(GL_VIEWPORT, 0, viewport_.data());
  gl_.GetFloati_v(GL_DEPTH_RANGE, 0, depthRange_.data());
  gl_.GetIntegeri_v(GL_SCISSOR_BOX, 0, scissorBox_.data());

  drawBuffers_.resize(drawBuffers);
  for (GLuint i = 0; i < drawBuffers; ++i) {
    DrawBufferState& d = drawBuffers_[i];
    d.blend = gl_.IsEnabledi(GL_BLEND, i);
    gl_.GetIntegeri_v(GL_BLEND_SRC_RGB, i, &d.srcRgb);
    gl_.GetIntegeri_v(GL_BLEND_DST_RGB, i, &d.dstRgb);
    gl_.GetIntegeri_v(GL_BLEND_SRC_ALPHA, i, &d.srcAlpha);
    gl_.GetIntegeri_v(GL_BLEND_DST_ALPHA, i, &d.dstAlpha);
    gl_.GetIntegeri_v(GL_BLEND_EQUATION_RGB, i, &d.equationRgb);
    gl_.GetIntegeri_v(GL_BLEND_EQUATION_ALPHA, i, &d.equationAlpha);
    gl_.GetBooleani_v(GL_COLOR_WRITEMASK, i, d.colorMask.data());
  }

  gl_.GetIntegerv(GL_CURRENT_PROGRAM, &program_);
  gl_.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray_);
  gl_.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFramebuffer_);
  gl_.GetIntegerv(GL_UNIFORM_BUFFER_BINDING, &uniformBuffer_);
  gl_.GetIntegerv(GL_SHADER_STORAGE_BUFFER_BINDING, &storageBuffer_);
  saveBuffers(GL_UNIFORM_BUFFER, touched_.uniformBuffers, uniformBuffers_);
  saveBuffers(GL_SHADER_STORAGE_BUFFER, touched_.storageBuffers, storageBuffers_);

  // Per-unit texture bindings have no indexed query in core GL: select each unit, read, and select the
  // host's unit again.
  gl_.GetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture_);
  textureUnits_.resize(touched_.textureUnits.size());
  for (size_t i = 0; i < textureUnits_.size(); ++i) {
    gl_.ActiveTexture(GL_TEXTURE0 + touched_.textureUnits[i]);
    gl_.GetIntegerv(GL_TEXTURE_BINDING_2D, &textureUnits_[i].texture2D);
    gl_.GetIntegerv(GL_SAMPLER_BINDING, &textureUnits_[i].sampler);
  }
  if (!textureUnits_.empty()) gl_.ActiveTexture(GLenum(activeTexture_));

  imageUnits_.resize(touched_.imageUnits.size());
  for (size_t i = 0; i < imageUnits_.size(); ++i) {
    const GLuint unit = touched_.imageUnits[i];
    ImageUnit& u = imageUnits_[i];
    gl_.GetIntegeri_v(GL_IMAGE_BINDING_NAME, unit, &u.name);
    gl_.GetIntegeri_v(GL_IMAGE_BINDING_LEVEL, unit, &u.level);
    gl_.GetIntegeri_v(GL_IMAGE_BINDING_LAYERED, unit, &u.layered);
    gl_.GetIntegeri_v(GL_IMAGE_BINDING_LAYER, unit, &u.layer);
    gl_.GetIntegeri_v(GL_IMAGE_BINDING_ACCESS, unit, &u.access);
    gl_.GetIntegeri_v(GL_IMAGE_BINDING_FORMAT, unit, &u.format);
  }
}

HostStateScope::~HostStateScope() {
  for (size_t i = 0; i < kExecutorCapabilities.size(); ++i)
    setCapability(gl_, kExecutorCapabilities[i], capabilities_[i]);
  if (scissorTest_)
    gl_.Enablei(GL_SCISSOR_TEST, 0);
  else
    gl_.Disablei(GL_SCISSOR_TEST, 0);
  gl_.ClipControl(GLenum(clipOrigin_), GLenum(clipDepthMode_));
  // Core profiles set both faces at once (both values are equal there); compatibility ones may differ.
  if (compatibility_ && polygonMode_[0] != polygonMode_[1]) {
    gl_.PolygonMode(GL_FRONT, GLenum(polygonMode_[0]));
    gl_.PolygonMode(GL_BACK, GLenum(polygonMode_[1]));
  } else {
    gl_.PolygonMode(GL_FRONT_AND_BACK, GLenum(polygonMode_[0]));
  }
  gl_.ProvokingVertex(GLenum(provokingVertex_));
  gl_.CullFace(GLenum(cullFace_));
  gl_.FrontFace(GLenum(frontFace_));
  gl_.PolygonOffset(polygonOffsetFactor_, polygonOffsetUnits_);
  gl_.DepthFunc(GLenum(depthFunc_));
  gl_.DepthMask(depthMask_);
  gl_.ViewportIndexedfv(0, viewport_.data());
  gl_.DepthRangeIndexed(0, depthRange_[0], depthRange_[1]);
  gl_.ScissorIndexed(0, scissorBox_[0], scissorBox_[1], scissorBox_[2], scissorBox_[3]);

  for (GLuint i = 0; i < drawBuffers_.size(); ++i) {
    const DrawBufferState& d = drawBuffers_[i];
    if (d.blend)
      gl_.Enablei(GL_BLEND, i);
    else
      gl_.Disablei(GL_BLEND, i);
    gl_.BlendFuncSeparatei(i, GLenum(d.srcRgb), GLenum(d.dstRgb), GLenum(d.srcAlpha), GLenum(d.dstAlpha));
    gl_.BlendEquationSeparatei(i, GLenum(d.equationRgb), GLenum(d.equationAlpha));
    gl_.ColorMaski(i, d.colorMask[0], d.colorMask[1], d.colorMask[2], d.colorMask[3]);
  }

  gl_.UseProgram(GLuint(program_));
  gl_.BindVertexArray(GLuint(vertexArray_));
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(drawFramebuffer_));
  restoreBuffers(GL_UNIFORM_BUFFER, touched_.uniformBuffers, uniformBuffers_);
  restoreBuffers(GL_SHADER_STORAGE_BUFFER, touched_.storageBuffers, storageBuffers_);
  // Indexed binds also set the generic binding point: put the host's back last.
  gl_.BindBuffer(GL_UNIFORM_BUFFER, GLuint(uniformBuffer_));
  gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, GLuint(storageBuffer_));

  // glBindTextureUnit(unit, 0) would unbind every target of the unit, so the host's 2D binding goes back
  // through the unit selector, touching no other target.
  for (size_t i = 0; i < textureUnits_.size(); ++i) {
    const GLuint unit = touched_.textureUnits[i];
    gl_.ActiveTexture(GL_TEXTURE0 + unit);
    gl_.BindTexture(GL_TEXTURE_2D, GLuint(textureUnits_[i].texture2D));
    gl_.BindSampler(unit, GLuint(textureUnits_[i].sampler));
  }
  gl_.ActiveTexture(GLenum(activeTexture_));

  for (size_t i = 0; i < imageUnits_.size(); ++i) {
    const ImageUnit& u = imageUnits_[i];
    gl_.BindImageTexture(touched_.imageUnits[i], GLuint(u.name), u.level, GLboolean(u.layered), u.layer,
                         GLenum(u.access), GLenum(u.format));
  }
}

void HostStateScope::saveBuffers(GLenum target, const std::vector<uint32_t>& indices,
                                 std::vector<BufferBinding>& out) {
  const bool uniform = target == GL_UNIFORM_BUFFER;
  out.resize(indices.size());
  for (size_t i = 0; i < indices.size(); ++i) {
    gl_.GetIntegeri_v(uniform ? GL_UNIFORM_BUFFER_BINDING : GL_SHADER_STORAGE_BUFFER_BINDING, indices[i],
                      &out[i].name);
    gl_.GetInteger64i_v(uniform ? GL_UNIFORM_BUFFER_START : GL_SHADER_STORAGE_BUFFER_START, indices[i],
                        &out[i].start);
    gl_.GetInteger64i_v(uniform ? GL_UNIFORM_BUFFER_SIZE : GL_SHADER_STORAGE_BUFFER_SIZE, indices[i],
                        &out[i].size);
  }
}

void HostStateScope::restoreBuffers(GLenum target, const std::vector<uint32_t>& indices,
                                    const std::vector<BufferBinding>& saved) {
  for (size_t i = 0; i < indices.size(); ++i) {
    const BufferBinding& b = saved[i];
    if (b.name == 0 || b.size == 0)
      gl_.BindBufferBase(target, indices[i], GLuint(b.name));
    else
      gl_.BindBufferRange(target, indices[i], GLuint(b.name), GLintptr(b.start), GLsizeiptr(b.size));
  }
}

}  // namespace dermis::rhi::gl
