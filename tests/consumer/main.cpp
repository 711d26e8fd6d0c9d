// Renders Dermis's default head into a small frame on a headless GL device (and on a Vulkan device where the
// package has the Vulkan backend) and checks that the skin is in the middle and the clear colour in a corner;
// also that the host-includable GLSL tree is where the package says, and that host code naming glm's colour
// and texture-coordinate members builds and works next to Dermis's headers (host_swizzles.cpp).
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "dermis/default_scene.h"
#include "dermis/integrations/egl_context.h"
#include "dermis/readback.h"
#include "dermis/renderer.h"
#include "dermis/rhi/owned.h"
#include "host_swizzles.h"
#ifdef DERMIS_CONSUMER_VULKAN
#include "dermis/rhi/vulkan/vulkan_device.h"
#endif

#include <glm/gtc/matrix_transform.hpp>

namespace {

using namespace dermis;
constexpr uint32_t kSize = 96;

Result<TexturePixels> render(rhi::Device& device) {
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<Renderer> renderer, Renderer::create(device));
  CharacterDesc head;
  head.cage = makeDefaultHeadCage();
  head.material = makeDefaultHeadMaterial(64);
  head.lightTextureWidth = head.lightTextureHeight = 256;
  DERMIS_ASSIGN_OR_RETURN([[maybe_unused]] CharacterId id, renderer->addCharacter(head));

  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedTexture color,
      rhi::own(device, device.createTexture({kSize, kSize, 1, rhi::Format::RGBA16F,
                                             rhi::TextureUsage::RenderTarget | rhi::TextureUsage::CopySrc,
                                             "consumer.color"})));
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedTexture depth,
      rhi::own(device, device.createTexture({kSize, kSize, 1, rhi::Format::D32F,
                                             rhi::TextureUsage::DepthTarget, "consumer.depth"})));
  // Look at the middle of the head's bounds from the front (+Z), from far enough to see all of it.
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& p : head.cage.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::vec3 center = 0.5f * (lo + hi);
  const float distance = 2.5f * glm::length(hi - lo);
  Camera camera;
  camera.position = center + glm::vec3(0.0f, 0.0f, distance);
  camera.view = glm::lookAt(camera.position, center, glm::vec3(0, 1, 0));
  camera.projection = glm::perspectiveRH_ZO(glm::radians(30.0f), 1.0f, 0.1f * distance, 3.0f * distance);
  const FrameTarget target{
      color.get(), rhi::Format::RGBA16F, depth.get(), kSize, kSize, true, glm::vec4(0.0f, 0.0f, 1.0f, 1.0f)};
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::CommandList> list, device.createCommandList());
  DERMIS_TRY(renderer->recordFrame(*list, camera, makeDefaultLights(), {}, target));
  DERMIS_TRY(device.submit(*list));
  return readTexture(device, color.get(), kSize, kSize, rhi::Format::RGBA16F, rhi::ResourceState::ShaderRead);
}

// 0 when the frame `device` rendered has skin in the middle and the clear colour in a corner.
int check(const char* backend, rhi::Device& device) {
  const Result<TexturePixels> pixels = render(device);
  if (!pixels.ok()) {
    std::fprintf(stderr, "dermis_consumer: error (%s): %s\n", backend, pixels.error().describe().c_str());
    return 1;
  }
  auto at = [&](uint32_t x, uint32_t y, uint32_t c) {
    return pixels->values[(size_t(y) * kSize + x) * 4 + c];
  };
  const uint32_t mid = kSize / 2;
  std::printf("dermis_consumer: %s: centre (%.3f, %.3f, %.3f), corner (%.3f, %.3f, %.3f)\n", backend,
              at(mid, mid, 0), at(mid, mid, 1), at(mid, mid, 2), at(0, 0, 0), at(0, 0, 1), at(0, 0, 2));
  // Skin is red-dominated; the clear colour is blue.
  if (!(std::isfinite(at(mid, mid, 0)) && at(mid, mid, 0) > 0.01f && at(mid, mid, 0) > at(mid, mid, 2))) {
    std::fputs("dermis_consumer: error: no skin at the centre of the frame\n", stderr);
    return 1;
  }
  if (at(0, 0, 0) != 0.0f || at(0, 0, 2) != 1.0f) {
    std::fputs("dermis_consumer: error: the corner is not the clear colour\n", stderr);
    return 1;
  }
  return 0;
}

}  // namespace

int main() {
  if (!consumer::hostSwizzlesWork()) {
    std::fputs("dermis_consumer: error: glm's .r/.g/.b/.a or .s/.t members read back wrong\n", stderr);
    return 1;
  }
  {
    Result<egl::HeadlessGl> gl = egl::createHeadlessGlDevice();
    if (!gl.ok()) {
      std::fprintf(stderr, "dermis_consumer: error: %s\n", gl.error().describe().c_str());
      return 1;
    }
    if (check("gl", *gl->device) != 0) return 1;
  }
#ifdef DERMIS_CONSUMER_VULKAN
  {
    Result<std::unique_ptr<rhi::Device>> vulkan = rhi::vulkan::createDevice({});
    if (!vulkan.ok()) {
      std::fprintf(stderr, "dermis_consumer: error: %s\n", vulkan.error().describe().c_str());
      return 1;
    }
    if (check("vulkan", **vulkan) != 0) return 1;
  }
#endif
  const std::filesystem::path lights =
      std::filesystem::path(DERMIS_CONSUMER_SHADER_DIR) / "include/dermis/lights.glsl";
  if (!std::filesystem::exists(lights)) {
    std::fprintf(stderr, "dermis_consumer: error: no %s\n", lights.c_str());
    return 1;
  }
  std::puts("dermis_consumer: ok");
  return 0;
}
