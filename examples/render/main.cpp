// dermis-render: renders a scene headless and writes the final image. With no scene it renders the embedded
// default head, so it needs no file.
#include <cstdio>
#include <filesystem>

#include "compare_reference.h"
#include "dermis/image.h"
#include "dermis/readback.h"
#include "dermis/renderer.h"
#include "dermis/rhi/owned.h"
#include "headless_device.h"
#include "options.h"
#include "scene.h"
#include "stats.h"

namespace {

using namespace dermis;

Status run(const render::Options& options) {
  DERMIS_ASSIGN_OR_RETURN(cli::HeadlessDevice headless, cli::createHeadlessDevice(options.backend));
  rhi::Device& device = headless.device();
  std::fprintf(stderr, "dermis-render: %s, %s\n", device.info().name.c_str(), device.info().version.c_str());
  DERMIS_ASSIGN_OR_RETURN(render::Scene scene, render::loadScene(options));
  scene.character.millimetresPerUnit = float(options.millimetresPerUnit);
  if (options.stats) return render::printStats(device, scene, options.level);
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<Renderer> renderer, Renderer::create(device));
  DERMIS_ASSIGN_OR_RETURN(CharacterId id, renderer->addCharacter(scene.character));
  if (!scene.jointMatrices.empty()) DERMIS_TRY(renderer->setJointMatrices(id, scene.jointMatrices));

  // PNG gets the tone-mapped sRGB output; EXR keeps linear HDR radiance.
  const bool png = !render::writesLinear(options);
  RenderSettings settings;
  settings.toneMap = png;
  settings.blurKernel = options.kernel;
  if (options.burley) settings.profile = DiffusionProfile::burleySkin();
  if (options.taps != 0) {
    if (options.kernel == BlurKernel::PoissonDisc)
      settings.blurTaps = options.taps;
    else
      settings.gaussianTaps = options.taps;
  }
  settings.shadows = options.shadows;
  settings.blur = options.blur;
  const rhi::Format colorFormat = png ? rhi::Format::RGBA8_SRGB : rhi::Format::RGBA16F;
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedTexture color,
      rhi::own(device, device.createTexture({options.width, options.height, 1, colorFormat,
                                             rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Sampled |
                                                 rhi::TextureUsage::CopySrc,
                                             "dermis-render.color"})));
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedTexture depth,
      rhi::own(device, device.createTexture({options.width, options.height, 1, rhi::Format::D32F,
                                             rhi::TextureUsage::DepthTarget, "dermis-render.depth"})));
  FrameTarget target{color.get(),
                     colorFormat,
                     depth.get(),
                     options.width,
                     options.height,
                     true,
                     glm::vec4(0.02f, 0.02f, 0.025f, 1.0f)};
  const Camera camera = render::frameCamera(scene, options.width, options.height);
  if (options.explain) {
    DERMIS_ASSIGN_OR_RETURN(FramePlan plan, renderer->plan(camera, scene.lights, settings, target));
    std::fputs(describe(plan).c_str(), stdout);
  }
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::CommandList> list, device.createCommandList());
  DERMIS_TRY(renderer->recordFrame(*list, camera, scene.lights, settings, target));
  DERMIS_TRY(device.submit(*list));
  DERMIS_ASSIGN_OR_RETURN(TexturePixels pixels,
                          readTexture(device, color.get(), options.width, options.height, colorFormat));

  // The final pass renders upright as the backend presents it: on a bottom-left-origin device (GL) the top of
  // the picture is the last row read back, so flip for the file, which stores the top row first.
  image::Image out;
  out.width = pixels.width;
  out.height = pixels.height;
  out.channels = 4;
  out.srgb = png;
  out.pixels = std::move(pixels.values);
  if (!device.info().originTopLeft) image::flipVertically(out);
  DERMIS_TRY(image::writeImage(options.out, out));
  if (options.compareReference)
    DERMIS_TRY(
        render::printReferenceComparison(device, *renderer, id, scene, camera, settings, target, options));
  return okStatus();
}

}  // namespace

int main(int argc, char** argv) {
  auto options = render::parseOptions(std::vector<std::string>(argv + 1, argv + argc));
  if (!options.ok()) {
    std::fprintf(stderr, "dermis-render: %s\n%s", options.error().describe().c_str(), render::usage());
    return 2;
  }
  if (options->help) {
    std::fputs(render::usage(), stdout);
    return 0;
  }
  Status status = run(options.value());
  if (!status.ok()) {
    std::fprintf(stderr, "dermis-render: error: %s\n", status.error().describe().c_str());
    return 1;
  }
  if (options->stats) return 0;
  std::printf("dermis-render: wrote %s (%ux%u)\n", std::filesystem::absolute(options->out).string().c_str(),
              options->width, options->height);
  return 0;
}
