#include "neutral_state.h"

namespace dermis::rhi::gl {
namespace {

void setCapability(const GladGLContext& gl, GLenum capability, GLboolean enabled) {
  if (enabled)
    gl.Enable(capability);
  else
    gl.Disable(capability);
}

}  // namespace

NeutralStateScope::NeutralStateScope(const GladGLContext& gl, const CompatibilityGl* compatibility,
                                     const std::vector<uint32_t>& textureUnits)
    : gl_(gl), compatibility_(compatibility), textureUnits_(textureUnits) {
  for (size_t i = 0; i < kCoreCapabilities.size(); ++i) saveCapability(kCoreCapabilities[i], i);
  // Core contexts only know GL_CLAMP_READ_COLOR (the first clamp).
  const size_t clamps = compatibility_ ? kClamps.size() : 1;
  for (size_t i = 0; i < clamps; ++i) {
    gl_.GetIntegerv(kClamps[i].name, &clamps_[i]);
    if (GLenum(clamps_[i]) != kClamps[i].neutral) gl_.ClampColor(kClamps[i].name, kClamps[i].neutral);
  }
  if (!compatibility_) return;
  for (size_t i = 0; i < kCompatibilityCapabilities.size(); ++i)
    saveCapability(kCompatibilityCapabilities[i], kCoreCapabilities.size() + i);
  saveTextureUnits();
}

NeutralStateScope::~NeutralStateScope() {
  const size_t capabilities =
      kCoreCapabilities.size() + (compatibility_ ? kCompatibilityCapabilities.size() : 0);
  for (size_t i = 0; i < capabilities; ++i) {
    const Capability& c = i < kCoreCapabilities.size()
                              ? kCoreCapabilities[i]
                              : kCompatibilityCapabilities[i - kCoreCapabilities.size()];
    if (capabilities_[i] != c.neutral) setCapability(gl_, c.name, capabilities_[i]);
  }
  const size_t clamps = compatibility_ ? kClamps.size() : 1;
  for (size_t i = 0; i < clamps; ++i)
    if (GLenum(clamps_[i]) != kClamps[i].neutral) gl_.ClampColor(kClamps[i].name, GLenum(clamps_[i]));
  if (compatibility_) restoreTextureUnits();
}

void NeutralStateScope::saveCapability(const Capability& capability, size_t slot) {
  capabilities_[slot] = gl_.IsEnabled(capability.name);
  if (capabilities_[slot] != capability.neutral) setCapability(gl_, capability.name, capability.neutral);
}

// The unit LOD bias has no indexed query: select each unit, and the host's unit again.
void NeutralStateScope::saveTextureUnits() {
  if (textureUnits_.empty()) return;
  GLint active = 0;
  gl_.GetIntegerv(GL_ACTIVE_TEXTURE, &active);
  lodBiases_.resize(textureUnits_.size());
  for (size_t i = 0; i < textureUnits_.size(); ++i) {
    gl_.ActiveTexture(GL_TEXTURE0 + textureUnits_[i]);
    compatibility_->GetTexEnvfv(kGlTextureFilterControl, GL_TEXTURE_LOD_BIAS, &lodBiases_[i]);
    if (lodBiases_[i] != 0.0f) compatibility_->TexEnvf(kGlTextureFilterControl, GL_TEXTURE_LOD_BIAS, 0.0f);
  }
  gl_.ActiveTexture(GLenum(active));
}

void NeutralStateScope::restoreTextureUnits() {
  if (textureUnits_.empty()) return;
  GLint active = 0;
  gl_.GetIntegerv(GL_ACTIVE_TEXTURE, &active);
  for (size_t i = 0; i < textureUnits_.size(); ++i) {
    if (lodBiases_[i] == 0.0f) continue;
    gl_.ActiveTexture(GL_TEXTURE0 + textureUnits_[i]);
    compatibility_->TexEnvf(kGlTextureFilterControl, GL_TEXTURE_LOD_BIAS, lodBiases_[i]);
  }
  gl_.ActiveTexture(GLenum(active));
}

}  // namespace dermis::rhi::gl
