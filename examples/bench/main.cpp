// dermis-bench: GPU time per pass of the embedded default head, across light-texture sizes, blur kernels
// (the Poisson disc in compute and fragment, the separable Gaussian kernels), their tap counts, and the
// stretch map's cost when a pose makes it stale every frame. Times come from GPU timestamps; on llvmpipe they
// are meaningless, so take figures from a real GPU. Links no image library, so it runs where only the GL
// driver is present.
#include <charconv>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "dermis/default_scene.h"
#include "dermis/renderer.h"
#include "dermis/rhi/owned.h"
#include "frame_timing.h"
#include "headless_device.h"
#include "plan_scenarios.h"
#include "record_cpu.h"
#include "sweep.h"

namespace {

using namespace dermis;

struct Options {
  uint32_t frames = 20;  // timed frames per configuration, after warm-up
  std::vector<uint32_t> sizes{512, 1024, 2048};
  std::vector<uint32_t> taps{8, 16, 32, 64};
  std::vector<uint32_t> gaussianTaps{3, 7, 11};
  uint32_t image = 1024;
  bool plan = false;       // the frame-plan scenarios (plan_scenarios.cpp) instead of the per-pass sweep
  bool recordCpu = false;  // recordFrame's CPU time per character (record_cpu.cpp) instead
  cli::Backend backend = cli::Backend::Gl;
};

Result<Options> parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto number = [&](uint32_t& out) -> Status {
      if (i + 1 >= argc)
        return makeError(ErrorCode::InvalidArgument, MessageId::RendererSettings, arg + " needs a value");
      const std::string v = argv[++i];
      auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
      if (ec != std::errc() || p != v.data() + v.size() || out == 0)
        return makeError(ErrorCode::InvalidArgument, MessageId::RendererSettings,
                         arg + " '" + v + "' is not a positive number");
      return okStatus();
    };
    uint32_t value = 0;
    if (arg == "--plan") {
      o.plan = true;
    } else if (arg == "--record-cpu") {
      o.recordCpu = true;
    } else if (arg == "--backend") {
      if (i + 1 >= argc)
        return makeError(ErrorCode::InvalidArgument, MessageId::RendererSettings, "--backend needs a value");
      DERMIS_ASSIGN_OR_RETURN(o.backend, cli::parseBackend(argv[++i]));
    } else if (arg == "--frames") {
      DERMIS_TRY(number(o.frames));
    } else if (arg == "--size") {
      DERMIS_TRY(number(value));
      o.sizes = {value};
    } else if (arg == "--taps") {
      DERMIS_TRY(number(value));
      o.taps = {value};
    } else if (arg == "--image") {
      DERMIS_TRY(number(o.image));
    } else if (arg == "--gaussian-taps") {
      DERMIS_TRY(number(value));
      o.gaussianTaps = {value};
    } else {
      return makeError(
          ErrorCode::InvalidArgument, MessageId::RendererSettings,
          "unknown option '" + arg +
              "' (usage: dermis-bench [--frames N] [--size N] [--taps N] [--gaussian-taps N] [--image N] "
              "[--plan | --record-cpu] [--backend gl|vulkan] | sweep --help)");
    }
  }
  return o;
}

Status run(const Options& options) {
  if (options.recordCpu) return bench::runRecordCpu(options.frames, options.sizes.front(), options.image);
  DERMIS_ASSIGN_OR_RETURN(cli::HeadlessDevice headless, cli::createHeadlessDevice(options.backend));
  rhi::Device& device = headless.device();
  std::printf("backend: %s | device: %s | %s\n", rhi::backendName(device.info().backend),
              device.info().name.c_str(), device.info().version.c_str());
  const std::vector<Light> lights = makeDefaultLights();
  const Material material = makeDefaultHeadMaterial();
  const uint32_t w = options.image, h = options.image;
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedTexture color,
      rhi::own(device, device.createTexture({w, h, 1, rhi::Format::RGBA16F,
                                             rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Sampled,
                                             "bench.color"})));
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedTexture depth,
      rhi::own(device, device.createTexture(
                           {w, h, 1, rhi::Format::D32F, rhi::TextureUsage::DepthTarget, "bench.depth"})));
  const FrameTarget target{color.get(), rhi::Format::RGBA16F, depth.get(), w, h, true, glm::vec4(0, 0, 0, 1)};
  if (options.plan) return bench::runPlanScenarios(device, target, options.frames);
  Camera camera;
  camera.position = {0.12f, 0.03f, 0.6f};
  camera.view = glm::lookAt(camera.position, glm::vec3(0.0f, -0.01f, 0.0f), glm::vec3(0, 1, 0));
  camera.projection = glm::perspectiveRH_ZO(glm::radians(30.0f), 1.0f, 0.05f, 5.0f);

  struct Config {
    BlurKernel kernel;
    RenderSettings::BlurImplementation implementation;
    uint32_t taps;
    bool newPoseEachFrame;
    bool blur = true;
  };
  using Impl = RenderSettings::BlurImplementation;
  std::vector<Config> configs;
  for (Impl implementation : {Impl::Compute, Impl::Fragment})
    for (uint32_t taps : options.taps)
      configs.push_back({BlurKernel::PoissonDisc, implementation, taps, false});
  for (BlurKernel kernel : {BlurKernel::SeparableSumOfGaussians, BlurKernel::SeparableGaussian})
    for (uint32_t taps : options.gaussianTaps) configs.push_back({kernel, Impl::Compute, taps, false});
  configs.push_back({BlurKernel::PoissonDisc, Impl::Compute, 16, true});  // the stretch map every frame
  configs.push_back({BlurKernel::PoissonDisc, Impl::Compute, 16, false, false});  // no blur: the baseline

  std::printf("%-6s %-27s %-9s %-5s %-5s %9s %9s %9s %9s %9s %9s %9s %9s\n", "size", "kernel", "impl", "taps",
              "pose", "shadow", "light", "dilation", "stretch", "blur", "final", "total", "wall");
  for (uint32_t size : options.sizes) {
    DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<Renderer> renderer, Renderer::create(device));
    CharacterDesc character;
    character.name = "head";
    character.cage = makeDefaultHeadCage();
    character.material = material;
    character.lightTextureWidth = character.lightTextureHeight = size;
    DERMIS_ASSIGN_OR_RETURN(CharacterId id, renderer->addCharacter(character));
    for (const Config& config : configs) {
      RenderSettings settings;
      settings.blurKernel = config.kernel;
      settings.blurImplementation = config.implementation;
      settings.blur = config.blur;
      settings.reuseUnchangedLighting = false;  // time the whole chain every frame
      if (config.kernel == BlurKernel::PoissonDisc)
        settings.blurTaps = config.taps;
      else
        settings.gaussianTaps = config.taps;
      timing::TimingRun run;
      run.timedFrames = options.frames;
      // A transform that changes every frame makes the stretch map stale, as a skinned character's pose does.
      if (config.newPoseEachFrame)
        run.beforeFrame = [&](uint32_t f) {
          return renderer->setTransform(
              id, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1e-4f * (f % 2), 0.0f)));
        };
      DERMIS_ASSIGN_OR_RETURN(timing::FrameTimes ms,
                              timing::timeFrames(device, *renderer, camera, lights, settings, target, run));
      std::printf("%-6u %-27s %-9s %-5u %-5s %9.4f %9.4f %9.4f %9.4f %9.4f %9.4f %9.4f %9.2f\n", size,
                  config.blur ? blurKernelName(config.kernel) : "none",
                  config.implementation == Impl::Compute ? "compute" : "fragment", config.taps,
                  config.newPoseEachFrame ? "each" : "once", ms.pass("shadow"), ms.pass("texture_light"),
                  ms.pass("dilation"), ms.pass("stretch"), ms.pass("blur"), ms.pass("final"), ms.gpuMs,
                  ms.wallMs);
      std::fflush(stdout);
    }
  }
  std::printf(
      "(milliseconds, median of %u frames, GPU timestamps (total: median of the frame's sum); wall: "
      "record to idle, CPU clock)\n",
      options.frames);
  return okStatus();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "sweep") return dermis::bench::runSweep(argc - 2, argv + 2);
  auto options = parse(argc, argv);
  if (!options.ok()) {
    std::fprintf(stderr, "dermis-bench: %s\n", options.error().describe().c_str());
    return 2;
  }
  Status status = run(options.value());
  if (!status.ok()) {
    std::fprintf(stderr, "dermis-bench: error: %s\n", status.error().describe().c_str());
    return 1;
  }
  return 0;
}
