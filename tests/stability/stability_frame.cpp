#include "stability_frame.h"

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "dermis/rhi/owned.h"

namespace dermis::stability {
namespace {

constexpr float kPoison = -7.0f;

Status poison(rhi::Device& device, rhi::TextureHandle texture, rhi::ResourceState leaveIn) {
  DERMIS_ASSIGN_OR_RETURN(auto list, device.createCommandList());
  list->transition(texture, rhi::ResourceState::RenderTarget);
  rhi::RenderPassDesc pass;
  pass.colors.push_back(
      {texture, 0, rhi::LoadOp::Clear, rhi::StoreOp::Store, {kPoison, kPoison, kPoison, kPoison}});
  pass.debugName = "stability.poison";
  list->beginRenderPass(pass);
  list->endRenderPass();
  list->transition(texture, leaveIn);
  return device.submit(*list);
}

Result<TexturePixels> readView(rhi::Device& device, const Renderer& renderer, CharacterId id,
                               DebugView view) {
  DERMIS_ASSIGN_OR_RETURN(Renderer::DebugTexture t, renderer.debugTexture(id, view));
  return readTexture(device, t.texture, t.width, t.height, t.format);
}

}  // namespace

Result<FrameOutputs> renderFrame(rhi::Device& device, const FrameCase& frame) {
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<Renderer> renderer, Renderer::create(device));
  DERMIS_ASSIGN_OR_RETURN(CharacterId id, renderer->addCharacter(frame.character));
  if (!frame.jointMatrices.empty()) DERMIS_TRY(renderer->setJointMatrices(id, frame.jointMatrices));

  const uint32_t size = frame.imageSize;
  const rhi::Format colorFormat = frame.settings.toneMap ? rhi::Format::RGBA8_SRGB : rhi::Format::RGBA16F;
  using Usage = rhi::TextureUsage;
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedTexture color,
      rhi::own(device, device.createTexture({size, size, 1, colorFormat,
                                             Usage::RenderTarget | Usage::Sampled | Usage::CopySrc,
                                             "stability.color"})));
  DERMIS_ASSIGN_OR_RETURN(rhi::OwnedTexture depth,
                          rhi::own(device, device.createTexture({size, size, 1, rhi::Format::D32F,
                                                                 Usage::DepthTarget, "stability.depth"})));
  DERMIS_ASSIGN_OR_RETURN(rhi::TextureHandle light, renderer->lightTexture(id));
  DERMIS_TRY(poison(device, light, rhi::ResourceState::ShaderRead));
  if (!frame.settings.toneMap) DERMIS_TRY(poison(device, color.get(), rhi::ResourceState::ShaderRead));

  FrameTarget target;
  target.color = color.get();
  target.colorFormat = colorFormat;
  target.depth = depth.get();
  target.width = target.height = size;
  DERMIS_ASSIGN_OR_RETURN(auto list, device.createCommandList());
  DERMIS_TRY(renderer->recordFrame(*list, frame.camera, frame.lights, frame.settings, target));
  DERMIS_TRY(device.submit(*list));
  DERMIS_TRY(device.waitIdle());

  if (frame.inspect) DERMIS_TRY(frame.inspect(*renderer, id));
  FrameOutputs out;
  if (frame.readLightTextures) {
    DERMIS_ASSIGN_OR_RETURN(out.light, readView(device, *renderer, id, DebugView::LightTexture));
  }
  if (frame.readLightTextures && frame.settings.dilation) {
    DERMIS_ASSIGN_OR_RETURN(out.dilated, readView(device, *renderer, id, DebugView::DilatedLight));
  }
  if (frame.readLightTextures && frame.settings.blur) {
    DERMIS_ASSIGN_OR_RETURN(out.blurred, readView(device, *renderer, id, DebugView::BlurredLight));
  }
  DERMIS_ASSIGN_OR_RETURN(out.color, readTexture(device, color.get(), size, size, colorFormat));
  return out;
}

Camera lookAtCamera(const glm::vec3& eye, const glm::vec3& target, float verticalFovDegrees) {
  const float distance = glm::length(target - eye);
  const glm::vec3 forward = (target - eye) / distance;
  const glm::vec3 up = std::abs(forward.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
  Camera camera;
  camera.view = glm::lookAtRH(eye, target, up);
  camera.projection =
      glm::perspectiveRH_ZO(glm::radians(verticalFovDegrees), 1.0f, 0.01f * distance, 10.0f * distance);
  camera.position = eye;
  return camera;
}

ControlMesh planeCage(float halfSize, glm::vec2 uvMin, glm::vec2 uvMax) {
  ControlMesh cage;
  cage.positions = {
      {-halfSize, -halfSize, 0}, {halfSize, -halfSize, 0}, {halfSize, halfSize, 0}, {-halfSize, halfSize, 0}};
  cage.faceVertexCounts = {4};
  cage.faceVertexIndices = {0, 1, 2, 3};
  cage.uvs = {uvMin, {uvMax.x, uvMin.y}, uvMax, {uvMin.x, uvMax.y}};
  cage.faceUvIndices = {0, 1, 2, 3};
  return cage;
}

Light directionalAt(double degrees, float intensity, bool castsShadows) {
  const double a = degrees * std::numbers::pi / 180.0;
  Light light;
  light.direction = glm::vec3(float(std::sin(a)), 0.0f, float(std::cos(a)));
  light.intensity = intensity;
  light.castsShadows = castsShadows;
  return light;
}

}  // namespace dermis::stability
