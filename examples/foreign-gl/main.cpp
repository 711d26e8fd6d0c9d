// dermis-foreign-gl: a host that owns its GL context composites Dermis's skin into its own scene.
//
//   dermis-foreign-gl [--out FILE.png] [--size N] [--compatibility]
//
// --compatibility: the host's context is a compatibility-profile one, and the host leaves fixed-function
// state set that a GLSL program still obeys there (alpha test, polygon stipple, fragment colour clamping).
//
// The host creates its EGL context and loads its own GL function table, draws a sky, a floor and a pillar
// into its own framebuffer (sRGB colour + depth textures), then hands Dermis its context's getProcAddress and
// those two textures. Dermis renders the default head into them without clearing, depth-tested against the
// host's scene, and restores the host's GL state; the host then draws a marker with the state it had left
// bound and writes the PNG. It checks (exit 1 otherwise) that the host's sky, pillar and marker and Dermis's
// skin are all in the image, and that the driver reported no GL error.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "dermis/default_scene.h"
#include "dermis/image.h"
#include "dermis/integrations/gl_host.h"
#include "dermis/renderer.h"
#include "dermis/rhi/gl/gl_device.h"
#include "host_scene.h"
#include "scene_loader.h"

namespace {

using namespace dermis;

struct Options {
  std::string out = "dermis-foreign-gl.png";
  uint32_t size = 384;
  bool compatibility = false;
};

struct Rgb {
  int r, g, b;
};

Status fail(std::string message) {
  return makeError(ErrorCode::InvalidData, gl::MessageId::GlHostTarget, std::move(message));
}

Status run(const Options& options) {
  foreign::HostContext context;
  if (std::string error = context.create(options.compatibility); !error.empty())
    return fail("host context: " + error);
  foreign::HostScene scene;
  if (std::string error = scene.create(options.size); !error.empty()) return fail("host scene: " + error);

  // The character and a camera looking at it from the front, a little from the right and above.
  DERMIS_ASSIGN_OR_RETURN(const examples::Scene character, examples::loadScene({}));
  const CharacterDesc& head = character.character;
  const glm::vec3 lo = character.bounds.min, hi = character.bounds.max;
  const glm::vec3 center = character.bounds.centre();
  const float radius = character.bounds.radius();
  const float fovY = glm::radians(30.0f), distance = radius / std::sin(0.5f * fovY) * 1.2f;
  Camera camera;
  camera.position = center + glm::normalize(glm::vec3(0.3f, 0.25f, 1.0f)) * distance;
  camera.view = glm::lookAt(camera.position, center, glm::vec3(0, 1, 0));
  camera.projection = glm::perspectiveRH_ZO(fovY, 1.0f, distance * 0.05f, distance * 3.0f);
  // The host draws with GL's default clip control (depth -1..1): the _NO projection gives the same window
  // depth as Dermis's _ZO one, so both depth-test against each other.
  const glm::mat4 hostViewProjection =
      glm::perspectiveRH_NO(fovY, 1.0f, distance * 0.05f, distance * 3.0f) * camera.view;

  scene.drawBefore(hostViewProjection, lo, hi);
  if (options.compatibility) scene.setCompatibilityState();

  {
    rhi::gl::GlDeviceDesc desc;
    desc.getProcAddress = &foreign::HostContext::getProcAddress;
    DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::Device> device, rhi::gl::createDevice(desc));
    DERMIS_ASSIGN_OR_RETURN(
        gl::HostFrameTarget target,
        gl::HostFrameTarget::import(*device, {scene.colorTexture(), rhi::Format::RGBA8_SRGB,
                                              scene.depthTexture(), options.size, options.size}));
    DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<Renderer> renderer, Renderer::create(*device));
    DERMIS_ASSIGN_OR_RETURN([[maybe_unused]] CharacterId id, renderer->addCharacter(head));
    RenderSettings settings;
    settings.toneMap = true;  // into the host's sRGB colour texture
    DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::CommandList> list, device->createCommandList());
    DERMIS_TRY(
        renderer->recordFrame(*list, camera, makeDefaultLights(), settings, target.frameTarget(false)));
    DERMIS_TRY(device->submit(*list));
    if (const uint32_t errors = rhi::gl::debugErrorCount(*device))
      return fail("the driver reported " + std::to_string(errors) + " GL errors");
  }

  if (options.compatibility) scene.clearStipple();
  scene.drawAfter();
  const std::vector<uint8_t> pixels = scene.readColor();
  const uint32_t n = options.size;
  auto at = [&](int x, int y) {
    const size_t i = (size_t(y) * n + size_t(x)) * 4;
    return Rgb{pixels[i], pixels[i + 1], pixels[i + 2]};
  };

  image::Image out{n, n, 4, true, {}};
  out.pixels.reserve(pixels.size());
  for (uint8_t v : pixels) out.pixels.push_back(float(v) / 255.0f);
  image::flipVertically(out);
  DERMIS_TRY(image::writeImage(options.out, out));

  // The host's pixels: sky in the top-left corner, the marker (drawn after Dermis, with the host's state as
  // it left it) in the top-right, the pillar in front of the head.
  const Rgb sky = at(2, int(n) - 3);
  const Rgb marker = at(int(n * 0.925f), int(n * 0.925f));
  const glm::ivec2 pillarAt = scene.pillarPixel(hostViewProjection, lo, hi);
  const Rgb pillar = at(pillarAt.x, pillarAt.y);
  // Dermis's pixels: skin is warm (red over green over blue) and unlike any host colour.
  auto isSkin = [](const Rgb& p) { return p.r > 60 && p.r > p.g + 10 && p.g > p.b; };
  size_t skin = 0;
  for (uint32_t y = 0; y < n; ++y)
    for (uint32_t x = 0; x < n; ++x) skin += isSkin(at(int(x), int(y))) ? 1 : 0;
  // Depth-tested against the host's scene: right of the pillar, on its row, the head continues.
  int x = pillarAt.x;
  while (x + 1 < int(n) && at(x, pillarAt.y).g > at(x, pillarAt.y).r + 40) ++x;
  const bool skinBesidePillar = isSkin(at(std::min(x + 1, int(n) - 1), pillarAt.y));
  std::printf(
      "dermis-foreign-gl: sky (%d %d %d), pillar at (%d, %d) (%d %d %d), marker (%d %d %d), %zu skin "
      "pixels\n",
      sky.r, sky.g, sky.b, pillarAt.x, pillarAt.y, pillar.r, pillar.g, pillar.b, marker.r, marker.g, marker.b,
      skin);
  if (!(sky.b > sky.r + 40 && sky.b > sky.g)) return fail("the host's sky is missing");
  if (!(pillar.g > pillar.r + 40 && pillar.g > pillar.b + 40))
    return fail("the host's pillar is not in front");
  if (!(marker.r > 200 && marker.g > 180 && marker.b < 120))
    return fail("the marker drawn after Dermis is missing");
  if (skin < size_t(n) * n / 50) return fail("too little skin in the frame");
  if (!skinBesidePillar) return fail("the pillar does not hide part of the head");
  return okStatus();
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const bool hasValue = i + 1 < argc;
    if (!std::strcmp(argv[i], "--out") && hasValue) {
      options.out = argv[++i];
    } else if (!std::strcmp(argv[i], "--compatibility")) {
      options.compatibility = true;
    } else if (!std::strcmp(argv[i], "--size") && hasValue) {
      options.size = uint32_t(std::strtoul(argv[++i], nullptr, 10));
      if (options.size < 64 || options.size > 4096) {
        std::fputs("dermis-foreign-gl: --size must be 64 to 4096\n", stderr);
        return 2;
      }
    } else {
      std::fputs("usage: dermis-foreign-gl [--out FILE.png] [--size N] [--compatibility]\n", stderr);
      return 2;
    }
  }
  const Status status = run(options);
  if (!status.ok()) {
    std::fprintf(stderr, "dermis-foreign-gl: error: %s\n", status.error().describe().c_str());
    return 1;
  }
  std::printf("dermis-foreign-gl: wrote %s (%ux%u)\n", options.out.c_str(), options.size, options.size);
  return 0;
}
