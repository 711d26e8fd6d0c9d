#include "dermis/renderer.h"

#include <algorithm>
#include <cmath>

#include "passes/shadow_pass.h"
#include "passes/stretch_pass.h"
#include "renderer/frame_passes.h"
#include "renderer/renderer_impl.h"

namespace dermis {

Error rendererError(MessageId id, std::string message) {
  return makeError(ErrorCode::InvalidArgument, id, std::move(message));
}

Result<Character*> Renderer::Impl::find(CharacterId id) {
  auto it = characters.find(id.value);
  if (it == characters.end())
    return rendererError(MessageId::RendererNoCharacter,
                         "no character with id " + std::to_string(id.value) + " (removed, or never added)");
  return &it->second;
}

Result<const Character*> Renderer::Impl::find(CharacterId id) const {
  DERMIS_ASSIGN_OR_RETURN(Character * character, const_cast<Impl*>(this)->find(id));
  return character;
}

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::create(rhi::Device& device, const RendererDesc& desc) {
  auto impl = std::make_unique<Impl>(device, desc, ShaderCache(device));
  DERMIS_ASSIGN_OR_RETURN(impl->textureLight, TextureLightPass::create(device, impl->shaders));
  DERMIS_ASSIGN_OR_RETURN(impl->skinning, SkinningPass::create(device, impl->shaders));
  DERMIS_ASSIGN_OR_RETURN(impl->refine, RefinePass::create(device, impl->shaders));
  DERMIS_ASSIGN_OR_RETURN(impl->dilation, DilationPass::create(device, impl->shaders));
  DERMIS_ASSIGN_OR_RETURN(impl->passes, makeFramePasses({device, impl->shaders, impl->skinning, impl->refine,
                                                         impl->textureLight, impl->dilation}));
  for (TimingFrame& frame : impl->timing) {
    DERMIS_ASSIGN_OR_RETURN(frame.pool, rhi::own(device, device.createTimestampPool(2 * kMaxTimedPasses)));
  }
  return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

Result<CharacterId> Renderer::addCharacter(const CharacterDesc& desc) {
  rhi::Device& device = *impl_->device;
  const uint32_t maxSize = device.info().maxTextureSize;
  for (uint32_t extent : {desc.lightTextureWidth, desc.lightTextureHeight})
    if (extent == 0 || extent > maxSize)
      return rendererError(MessageId::RendererCharacter,
                           "character '" + desc.name + "': light texture extent " + std::to_string(extent) +
                               " is outside 1.." + std::to_string(maxSize));
  if (desc.minLightTextureExtent > std::max(desc.lightTextureWidth, desc.lightTextureHeight) ||
      !(desc.lightTexelsPerPixel > 0.0f && std::isfinite(desc.lightTexelsPerPixel)))
    return rendererError(MessageId::RendererCharacter,
                         "character '" + desc.name +
                             "': minLightTextureExtent must not exceed the light texture's extent, and "
                             "lightTexelsPerPixel must be > 0");
  DERMIS_TRY(validate(desc.material, device.info()));
  if (!(std::isfinite(desc.millimetresPerUnit) && desc.millimetresPerUnit > 0.0f))
    return makeError(ErrorCode::InvalidArgument, MessageId::KernelMillimetresPerUnit,
                     "character '" + desc.name + "': millimetresPerUnit must be finite and > 0 (glTF: 1000)");
  Character character;
  character.name = desc.name;
  character.modelToWorld = desc.modelToWorld;
  DERMIS_ASSIGN_OR_RETURN(character.geometry, CharacterGeometry::create(device, desc.cage, desc.subdivision,
                                                                        desc.jointCount, desc.name));
  DERMIS_ASSIGN_OR_RETURN(character.material, GpuMaterial::upload(device, desc.material));
  character.millimetresPerUnit = desc.millimetresPerUnit;
  character.finestMmPerTexelModel =
      StretchPass::finestMmPerTexel(character.geometry.restMesh(), desc.millimetresPerUnit,
                                    desc.lightTextureWidth, desc.lightTextureHeight);
  character.cagePositions = desc.cage.positions;
  character.cageJoints = desc.cage.joints;
  character.cageWeights = desc.cage.weights;
  DERMIS_TRY(character.resources.ensure(
      device, lightTextureResource(character, desc.lightTextureWidth, desc.lightTextureHeight)));
  character.lightWidth = character.maxLightWidth = desc.lightTextureWidth;
  character.lightHeight = character.maxLightHeight = desc.lightTextureHeight;
  character.minLightExtent = desc.minLightTextureExtent;
  character.lightTexelsPerPixel = desc.lightTexelsPerPixel;
  const CharacterId id{impl_->nextId++};
  impl_->characters.emplace(id.value, std::move(character));
  return id;
}

Status Renderer::removeCharacter(CharacterId id) {
  DERMIS_TRY(impl_->find(id));
  impl_->characters.erase(id.value);
  return okStatus();
}

Status Renderer::setTransform(CharacterId id, const glm::mat4& modelToWorld) {
  DERMIS_ASSIGN_OR_RETURN(Character * character, impl_->find(id));
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(modelToWorld[c][r]))
        return rendererError(MessageId::RendererCharacter,
                             "character '" + character->name + "': transform is not finite");
  if (modelToWorld != character->modelToWorld) character->stretchStale = true;
  character->modelToWorld = modelToWorld;
  ++character->transformVersion;
  return okStatus();
}

Status Renderer::setJointMatrices(CharacterId id, std::span<const glm::mat4> jointMatrices) {
  DERMIS_ASSIGN_OR_RETURN(Character * character, impl_->find(id));
  if (jointMatrices.size() != character->geometry.jointCount())
    return rendererError(MessageId::RendererCharacter, "character '" + character->name +
                                                           "': " + std::to_string(jointMatrices.size()) +
                                                           " joint matrices for a skin of " +
                                                           std::to_string(character->geometry.jointCount()));
  for (size_t j = 0; j < jointMatrices.size(); ++j)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (!std::isfinite(jointMatrices[j][c][r]))
          return rendererError(
              MessageId::RendererCharacter,
              "character '" + character->name + "': joint matrix " + std::to_string(j) + " is not finite");
  character->jointMatrices.assign(jointMatrices.begin(), jointMatrices.end());
  character->stretchStale = true;  // a new pose stretches the skin differently
  ++character->poseVersion;
  return okStatus();
}

Result<rhi::TextureHandle> Renderer::lightTexture(CharacterId id) const {
  DERMIS_ASSIGN_OR_RETURN(const Character* character, impl_->find(id));
  const rhi::TextureHandle light = character->resources.texture(character->name + ".light");
  if (!light)
    return rendererError(
        MessageId::RendererResource,
        "character '" + character->name + "' has no light texture: the last frame lit it directly (no blur)");
  return light;
}

Result<Renderer::DebugTexture> Renderer::debugTexture(CharacterId id, DebugView view) const {
  DERMIS_ASSIGN_OR_RETURN(const Character* c, impl_->find(id));
  auto missing = [&](const char* what) {
    return rendererError(MessageId::RendererResource,
                         "character '" + c->name + "': the last frame produced no " + what);
  };
  auto lightLike = [&](const char* suffix) {
    return DebugTexture{c->resources.texture(c->name + suffix), TextureLightPass::kLightFormat, c->lightWidth,
                        c->lightHeight};
  };
  const ResourceDecl* shadowMap = impl_->shared.held(ShadowPass::kMapName);
  switch (view) {
    case DebugView::LightTexture:
      if (!c->resources.texture(c->name + ".light"))
        return missing("light texture (lit directly in the final pass: no blur)");
      return lightLike(".light");
    case DebugView::DilatedLight:
      if (!c->frameHadDilation) return missing("dilated light texture (dilation off)");
      // The compute light's texture is dilated in place; the raster chain keeps a dilated copy.
      return lightLike(c->resources.texture(c->name + ".dilated") ? ".dilated" : ".light");
    case DebugView::BlurredLight:
      if (!c->frameHadBlur) return missing("blurred light texture (blur off)");
      return lightLike(".blurred");
    case DebugView::ShadowMap:
      if (!c->frameHadShadow || !shadowMap)
        return missing("shadow map (shadows off, or no light casts shadows)");
      return DebugTexture{impl_->shared.texture(ShadowPass::kMapName), ShadowPass::kDepthFormat,
                          shadowMap->width, shadowMap->height};
    case DebugView::BlurSizeMap:
      return DebugTexture{c->material.blurSize.get(), GpuMaterial::kBlurSizeFormat, c->material.blurSizeWidth,
                          c->material.blurSizeHeight};
  }
  return missing("such view");
}

Result<std::vector<PassTiming>> Renderer::lastTimings() {
  // Newest first: the frame recorded last, else the one before it.
  for (uint32_t age = 0; age < impl_->timing.size(); ++age) {
    const uint32_t slot =
        (impl_->timingSlot + uint32_t(impl_->timing.size()) - 1 - age) % uint32_t(impl_->timing.size());
    TimingFrame& frame = impl_->timing[slot];
    if (!frame.recorded || frame.passes.empty()) continue;
    auto stamps = impl_->device->readTimestamps(frame.pool.get(), 0, uint32_t(2 * frame.passes.size()));
    if (!stamps.ok()) continue;
    std::vector<PassTiming> timings;
    for (size_t p = 0; p < frame.passes.size(); ++p) {
      const double ms = double(stamps.value()[2 * p + 1] - stamps.value()[2 * p]) * 1e-6;
      auto same = std::find_if(timings.begin(), timings.end(),
                               [&](const PassTiming& t) { return t.pass == frame.passes[p]; });
      if (same != timings.end())
        same->milliseconds += ms;
      else
        timings.push_back({frame.passes[p], ms});
    }
    return timings;
  }
  return std::vector<PassTiming>{};
}

}  // namespace dermis
