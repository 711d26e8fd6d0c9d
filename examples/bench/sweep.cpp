#include "sweep.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "cli.h"
#include "dermis/default_scene.h"
#ifdef DERMIS_BENCH_IMPORT
#include "dermis/import/gltf.h"
#endif
#include "dermis/reference/surface_convolution.h"
#include "dermis/rhi/owned.h"
#include "dermis/skeleton.h"
#include "final_image_compare.h"
#include "headless_device.h"
#include "reference_compare.h"
#include "scene_cache.h"

namespace dermis::bench {
namespace {

namespace fs = std::filesystem;

// The embedded head is about 0.24 units from chin to crown with its neck: read as metres (glTF's unit), a
// small adult head. The Lee Perry-Smith scan: 45 mm per unit (its README under shared/assets).
constexpr double kDefaultHeadMmPerUnit = 1000.0;
constexpr double kLeePerrySmithMmPerUnit = 45.0;

struct SceneSpec {
  std::string name;
  fs::path file;  // empty: the embedded default head
  double mmPerUnit = 1000.0;
  bool flipUv = false;
};

struct Options {
  std::vector<SceneSpec> scenes;
  std::vector<uint32_t> levels{1};
  std::vector<uint32_t> sizes{512, 1024};
  std::vector<uint32_t> taps;        // empty: each kernel's own (compare::kernels())
  std::vector<std::string> kernels;  // empty: all
  double spacingMm = 0.5;
  bool burley = false;
  bool shadows = true;
  uint32_t frames = 10;
  uint32_t image = 1024;
  fs::path cacheDir;
  fs::path csv = "dermis-sweep.csv";
  bool help = false;
  cli::Backend backend = cli::Backend::Gl;
};

const char* kUsage =
    "usage: dermis-bench sweep [--scene default|lps|FILE.glb]... [--mm-per-unit X] [--flip-uv]\n"
    "                          [--levels L,..] [--sizes N,..] [--taps N,..] [--kernels NAME,..]\n"
    "                          [--profile six-gaussian|burley] [--spacing MM] [--no-shadows] [--frames N]\n"
    "                          [--image N] [--reference-cache DIR] [--csv FILE] [--backend gl|vulkan]\n"
    "  default scenes: the embedded head and, when found, ../shared/assets/lee-perry-smith-head (lps)\n"
    "  kernels: poisson-disc (taps 8,16,32,64), separable-sum-of-gaussians and separable-gaussian (taps\n"
    "  3,7,15 per 1D pass); --taps keeps only the listed counts; every kernel follows --profile, as the\n"
    "  reference does\n";

fs::path leePerrySmithPath() {
  const char* env = std::getenv("DERMIS_ASSETS_DIR");
  const fs::path assets = (env && *env) ? fs::path(env) : fs::path("../shared/assets");
  return assets / "lee-perry-smith-head" / "LeePerrySmith.glb";
}

Result<std::vector<uint32_t>> parseList(const std::string& text) {
  std::vector<uint32_t> values;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find(',', start), text.size());
    uint32_t v = 0;
    if (!cli::parseUnsigned(std::string_view(text).substr(start, end - start), v))
      return cli::optionError("'" + text + "' is not a comma-separated list of whole numbers");
    values.push_back(v);
    start = end + 1;
  }
  return values;
}

Result<Options> parse(int argc, char** argv) {
  Options o;
  double pendingScale = 0.0;
  bool pendingFlip = false;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> Result<std::string> {
      if (i + 1 >= argc) return cli::optionError(arg + " needs a value");
      return std::string(argv[++i]);
    };
    if (arg == "--help" || arg == "-h") {
      o.help = true;
    } else if (arg == "--scene") {
      DERMIS_ASSIGN_OR_RETURN(std::string v, value());
      if (v == "default")
        o.scenes.push_back({"default-head", {}, kDefaultHeadMmPerUnit, false});
      else if (v == "lps")
        o.scenes.push_back({"lee-perry-smith", leePerrySmithPath(), kLeePerrySmithMmPerUnit, true});
      else
        o.scenes.push_back({fs::path(v).stem().string(), v, 1000.0, false});
    } else if (arg == "--mm-per-unit") {
      DERMIS_ASSIGN_OR_RETURN(std::string v, value());
      char* end = nullptr;
      pendingScale = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end || !(pendingScale > 0.0))
        return cli::optionError("--mm-per-unit '" + v + "' is not a positive number");
    } else if (arg == "--flip-uv") {
      pendingFlip = true;
    } else if (arg == "--levels" || arg == "--sizes" || arg == "--taps") {
      DERMIS_ASSIGN_OR_RETURN(std::string v, value());
      DERMIS_ASSIGN_OR_RETURN(std::vector<uint32_t> list, parseList(v));
      (arg == "--levels" ? o.levels : arg == "--sizes" ? o.sizes : o.taps) = list;
    } else if (arg == "--kernels") {
      DERMIS_ASSIGN_OR_RETURN(std::string v, value());
      for (size_t s = 0; s <= v.size();) {
        const size_t e = std::min(v.find(',', s), v.size());
        o.kernels.push_back(v.substr(s, e - s));
        s = e + 1;
      }
    } else if (arg == "--profile") {
      DERMIS_ASSIGN_OR_RETURN(std::string v, value());
      if (v != "six-gaussian" && v != "burley")
        return cli::optionError("--profile is six-gaussian or burley");
      o.burley = v == "burley";
    } else if (arg == "--spacing") {
      DERMIS_ASSIGN_OR_RETURN(std::string v, value());
      char* end = nullptr;
      o.spacingMm = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end || !(o.spacingMm > 0.0))
        return cli::optionError("--spacing '" + v + "' is not a positive number of mm");
    } else if (arg == "--no-shadows") {
      o.shadows = false;
    } else if (arg == "--backend") {
      DERMIS_ASSIGN_OR_RETURN(std::string v, value());
      DERMIS_ASSIGN_OR_RETURN(o.backend, cli::parseBackend(v));
    } else if (arg == "--frames" || arg == "--image") {
      DERMIS_ASSIGN_OR_RETURN(std::string v, value());
      uint32_t n = 0;
      if (!cli::parseUnsigned(v, n) || n == 0 || n > 16384)
        return cli::optionError(arg + " '" + v + "' is not a whole number in 1..16384");
      (arg == "--frames" ? o.frames : o.image) = n;
    } else if (arg == "--reference-cache") {
      DERMIS_ASSIGN_OR_RETURN(std::string v, value());
      o.cacheDir = v;
    } else if (arg == "--csv") {
      DERMIS_ASSIGN_OR_RETURN(std::string v, value());
      o.csv = v;
    } else {
      return cli::optionError("unknown option '" + arg + "'");
    }
  }
  // --mm-per-unit and --flip-uv apply to every --scene FILE given.
  for (SceneSpec& s : o.scenes)
    if (!s.file.empty() && s.name != "lee-perry-smith") {
      if (pendingScale > 0.0) s.mmPerUnit = pendingScale;
      s.flipUv = pendingFlip;
    }
  if (o.scenes.empty()) {
    o.scenes.push_back({"default-head", {}, kDefaultHeadMmPerUnit, false});
    if (fs::exists(leePerrySmithPath()))
      o.scenes.push_back({"lee-perry-smith", leePerrySmithPath(), kLeePerrySmithMmPerUnit, true});
  }
  for (uint32_t level : o.levels)
    if (level > kMaxSubdivLevel)
      return cli::optionError("--levels: at most " + std::to_string(kMaxSubdivLevel));
  for (uint32_t size : o.sizes)
    if (size < 16 || size > 8192) return cli::optionError("--sizes: each in 16..8192");
  return o;
}

struct LoadedScene {
  CharacterDesc character;
  std::vector<glm::mat4> jointMatrices;
  std::vector<Light> lights;
  glm::vec3 center{0.0f};
  float radius = 1.0f;
};

Result<LoadedScene> loadScene(const SceneSpec& spec, const fs::path& cacheDir) {
  LoadedScene s;
  s.lights = makeDefaultLights();
  s.character.name = spec.name;
  s.character.millimetresPerUnit = float(spec.mmPerUnit);  // the stretch map's scale, as the reference's
  // White, with no blur-size map: the sweep measures the kernels against the profile, and the artist's map
  // would scale them away from it on purpose.
  s.character.material = Material{};
  std::vector<glm::vec3> bounds;
  if (spec.file.empty()) {
    s.character.cage = makeDefaultHeadCage();
    bounds = s.character.cage.positions;
  } else {
    // The scene cache first (the GPU machine's build cannot read glTF), else the file itself, cached for it.
    const fs::path sceneFile = cacheDir.empty() ? fs::path() : cacheDir / (spec.name + ".cage");
    Result<CachedScene> cached = sceneFile.empty() || !fs::exists(sceneFile)
                                     ? Result<CachedScene>(cli::optionError("no scene cache"))
                                     : readSceneCache(sceneFile);
    if (!cached.ok()) {
#ifdef DERMIS_BENCH_IMPORT
      import::ImportOptions importOptions;
      importOptions.flipUvOrigin = spec.flipUv;
      importOptions.loadTextures = false;
      importOptions.log = [](const rhi::LogMessage&) {};
      DERMIS_ASSIGN_OR_RETURN(import::ImportedCharacter imported,
                              import::importGltf(spec.file, importOptions));
      CachedScene fresh;
      fresh.cage = std::move(imported.cage);
      fresh.modelToWorld = imported.meshToWorld;
      fresh.jointCount = uint32_t(imported.skeleton.skin.joints.size());
      if (fresh.jointCount > 0)
        fresh.jointMatrices =
            jointMatrices(imported.skeleton,
                          evaluatePose(imported.skeleton,
                                       imported.animations.empty() ? nullptr : &imported.animations[0], 0.0));
      if (!sceneFile.empty()) DERMIS_TRY(writeSceneCache(sceneFile, fresh));
      cached = std::move(fresh);
#else
      return cli::optionError(spec.file.string() +
                              ": this dermis-bench reads no glTF; run dermis-bench-import sweep "
                              "with the same --reference-cache first (" +
                              cached.error().message + ")");
#endif
    }
    s.character.cage = std::move(cached->cage);
    s.character.modelToWorld = cached->modelToWorld;
    s.character.jointCount = cached->jointCount;
    s.jointMatrices = std::move(cached->jointMatrices);
    if (s.character.jointCount > 0) {
      DERMIS_ASSIGN_OR_RETURN(SkinnedVertices posed,
                              skinVertices(s.character.cage.positions, {}, s.character.cage.joints,
                                           s.character.cage.weights, s.jointMatrices));
      bounds = posed.positions;
    } else {
      bounds = s.character.cage.positions;
    }
  }
  auto sphere = [&](const std::vector<glm::vec3>& points, const glm::mat4& transform, glm::vec3& center,
                    float& radius) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : points) {
      const glm::vec3 w = glm::vec3(transform * glm::vec4(p, 1.0f));
      lo = glm::min(lo, w);
      hi = glm::max(hi, w);
    }
    center = 0.5f * (lo + hi);
    radius = std::max(0.5f * glm::length(hi - lo), 1e-6f);
  };
  sphere(bounds, s.character.modelToWorld, s.center, s.radius);
  if (!spec.file.empty()) {
    // The default lights are placed around the embedded head: move and scale point lights with the asset's
    // bounds (keeping their irradiance) so every asset is lit alike.
    glm::vec3 headCenter;
    float headRadius = 1.0f;
    sphere(makeDefaultHeadCage().positions, glm::mat4(1.0f), headCenter, headRadius);
    const float scale = s.radius / headRadius;
    for (Light& light : s.lights)
      if (light.type == LightType::Point) {
        light.position = s.center + (light.position - headCenter) * scale;
        light.intensity *= scale * scale;
      }
  }
  return s;
}

Camera frameCamera(const LoadedScene& s) {
  const float fovY = glm::radians(30.0f);
  const float distance = s.radius / std::sin(0.5f * fovY) * 1.05f;
  Camera camera;
  camera.position = s.center + glm::normalize(glm::vec3(0.3f, 0.12f, 1.0f)) * distance;
  camera.view = glm::lookAt(camera.position, s.center, glm::vec3(0, 1, 0));
  camera.projection = glm::perspectiveRH_ZO(fovY, 1.0f, distance * 0.05f, distance * 3.0f);
  return camera;
}

void progressBar(size_t done, size_t total, const std::string& what, double fraction) {
  const int width = 30;
  const double f = (double(done) + fraction) / double(std::max<size_t>(total, 1));
  const int filled = int(f * width);
  // Redrawn only when the percentage or the label changes.
  static int shownPercent = -1;
  static std::string shownWhat;
  if (int(f * 100.0) == shownPercent && what == shownWhat) return;
  shownPercent = int(f * 100.0);
  shownWhat = what;
  std::fprintf(stderr, "\r[%s%s] %3d%% %-48.48s", std::string(size_t(filled), '#').c_str(),
               std::string(size_t(width - filled), '.').c_str(), int(f * 100.0), what.c_str());
  std::fflush(stderr);
}

double passMs(const compare::FrameMeasurement& m, const char* pass) {
  for (const PassTiming& t : m.timings)
    if (t.pass == pass) return t.milliseconds;
  return 0.0;
}

Status sweep(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  DERMIS_ASSIGN_OR_RETURN(cli::HeadlessDevice headless, cli::createHeadlessDevice(o.backend));
  rhi::Device& device = headless.device();
  std::printf("backend: %s | device: %s | %s\n", rhi::backendName(device.info().backend),
              device.info().name.c_str(), device.info().version.c_str());
  const DiffusionProfile profile =
      o.burley ? DiffusionProfile::burleySkin() : DiffusionProfile::sixGaussianSkin();

  std::vector<const compare::Kernel*> kernels;
  for (const compare::Kernel& k : compare::kernels())
    if (o.kernels.empty() || std::find(o.kernels.begin(), o.kernels.end(), k.name()) != o.kernels.end())
      kernels.push_back(&k);
  if (kernels.empty()) return cli::optionError("--kernels names no known kernel");
  // --taps picks among each kernel's tap counts; without it every kernel runs at all of its own.
  auto measured = [&](uint32_t taps) {
    return o.taps.empty() || std::find(o.taps.begin(), o.taps.end(), taps) != o.taps.end();
  };
  size_t settingsPerTexture = 0;
  for (const compare::Kernel* k : kernels)
    for (uint32_t t : k->taps) settingsPerTexture += measured(t) ? 1 : 0;
  const size_t total = o.scenes.size() * o.levels.size() * o.sizes.size() * (settingsPerTexture + 1);
  size_t done = 0;
  size_t computed = 0, reused = 0;

  std::ofstream csv(o.csv);
  if (!csv) return cli::optionError("cannot write " + o.csv.string());
  csv << "scene,level,size,kernel,taps,mm_per_texel,interior_r,interior_g,interior_b,seam_r,seam_g,seam_b,"
         "image_r,image_g,image_b,energy_r,energy_g,energy_b,reference_energy_r,reference_energy_g,reference_"
         "energy_b,shadow_ms,"
         "texture_light_ms,dilation_ms,blur_ms,final_ms,total_ms\n";
  std::vector<std::string> table;
  char line[512];

  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedTexture color,
      rhi::own(device, device.createTexture({o.image, o.image, 1, rhi::Format::RGBA16F,
                                             rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Sampled,
                                             "sweep.color"})));
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedTexture depth,
      rhi::own(device, device.createTexture({o.image, o.image, 1, rhi::Format::D32F,
                                             rhi::TextureUsage::DepthTarget, "sweep.depth"})));
  const FrameTarget target{color.get(), rhi::Format::RGBA16F, depth.get(), o.image, o.image,
                           true,        glm::vec4(0)};

  for (const SceneSpec& spec : o.scenes) {
    DERMIS_ASSIGN_OR_RETURN(LoadedScene scene, loadScene(spec, o.cacheDir));
    const Camera camera = frameCamera(scene);
    for (uint32_t level : o.levels) {
      scene.character.subdivision.level = level;
      DERMIS_ASSIGN_OR_RETURN(RenderMesh mesh,
                              compare::posedRenderMesh(scene.character, scene.jointMatrices));
      for (uint32_t size : o.sizes) {
        const std::string what = spec.name + " L" + std::to_string(level) + " " + std::to_string(size);
        // The reference: from the cache when it holds this exact setting, else computed (and cached).
        char keyText[256];
        std::snprintf(keyText, sizeof keyText,
                      "%s|%s|L%u|%u|%s|spacing %.6g|cutoff 0.999|shadows %d|mm/unit %.6g|rule %d",
                      spec.name.c_str(), spec.file.string().c_str(), level, size, profile.name(), o.spacingMm,
                      int(o.shadows), spec.mmPerUnit, reference::kSurfaceConvolutionRevision);
        const std::string key = keyText;
        const fs::path cacheFile =
            o.cacheDir.empty()
                ? fs::path()
                : o.cacheDir / (spec.name + "-L" + std::to_string(level) + "-" + std::to_string(size) + "-" +
                                profile.name() + "-" +
                                std::to_string(std::hash<std::string>{}(key) % 1000000007u) + ".ref");
        reference::ReferenceLight ref;
        Result<reference::ReferenceLight> cached =
            cacheFile.empty() ? Result<reference::ReferenceLight>(cli::optionError("no cache"))
                              : reference::readReferenceCache(cacheFile, key);
        if (cached.ok()) {
          ref = std::move(cached.value());
          ++reused;
        } else {
          ++computed;
          reference::ReferenceScene rs{&mesh, scene.character.modelToWorld, scene.lights, spec.mmPerUnit};
          reference::ReferenceOptions ro;
          ro.profile = profile;
          ro.spacingMm = o.spacingMm;
          ro.irradiance.shadows = o.shadows;
          ro.progress = [&](double f) { progressBar(done, total, "reference " + what, f); };
          DERMIS_ASSIGN_OR_RETURN(ref, reference::computeReferenceLight(rs, ro, size, size));
          if (!cacheFile.empty()) DERMIS_TRY(reference::writeReferenceCache(cacheFile, key, ref));
        }
        ++done;
        const double mmPerTexel = compare::millimetresPerTexel(ref);

        scene.character.lightTextureWidth = scene.character.lightTextureHeight = size;
        DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<Renderer> renderer, Renderer::create(device));
        DERMIS_ASSIGN_OR_RETURN(CharacterId id, renderer->addCharacter(scene.character));
        if (!scene.jointMatrices.empty()) DERMIS_TRY(renderer->setJointMatrices(id, scene.jointMatrices));
        for (const compare::Kernel* kernel : kernels)
          for (uint32_t taps : kernel->taps) {
            if (!measured(taps)) continue;
            progressBar(done, total, what + " " + kernel->name() + " " + std::to_string(taps), 0.0);
            RenderSettings settings;
            settings.shadows = o.shadows;
            settings.specular = false;
            compare::applyKernel(settings, profile, kernel->kernel, taps);
            DERMIS_ASSIGN_OR_RETURN(compare::FrameMeasurement m,
                                    compare::measureFrame(device, *renderer, id, camera, scene.lights,
                                                          settings, target, ref, o.frames));
            DERMIS_ASSIGN_OR_RETURN(const glm::dvec3 image,
                                    compare::finalImageError(device, *renderer, id, scene.character, mesh,
                                                             camera, scene.lights, ref, o.image, o.image));
            ++done;
            const reference::LightTextureError& e = m.error;
            csv << spec.name << ',' << level << ',' << size << ',' << kernel->name() << ',' << taps << ','
                << mmPerTexel << ',' << e.interior.x << ',' << e.interior.y << ',' << e.interior.z << ','
                << e.seam.x << ',' << e.seam.y << ',' << e.seam.z << ',' << image.x << ',' << image.y << ','
                << image.z << ',' << e.energyRatio.x << ',' << e.energyRatio.y << ',' << e.energyRatio.z
                << ',' << e.referenceEnergyRatio.x << ',' << e.referenceEnergyRatio.y << ','
                << e.referenceEnergyRatio.z << ',' << passMs(m, "shadow") << ',' << passMs(m, "texture_light")
                << ',' << passMs(m, "dilation") << ',' << passMs(m, "blur") << ',' << passMs(m, "final")
                << ',' << m.totalMs << '\n';
            std::snprintf(line, sizeof line,
                          "%-16s %2u %5u %-26s %3u | %7.4f %7.4f %7.4f | %7.4f %7.4f %7.4f | %7.4f %7.4f "
                          "%7.4f | %6.4f | "
                          "%8.3f %8.3f",
                          spec.name.c_str(), level, size, kernel->name(), taps, e.interior.x, e.interior.y,
                          e.interior.z, e.seam.x, e.seam.y, e.seam.z, image.x, image.y, image.z,
                          (e.energyRatio.x + e.energyRatio.y + e.energyRatio.z) / 3.0, passMs(m, "blur"),
                          m.totalMs);
            table.push_back(line);
          }
      }
    }
  }
  csv.close();
  std::fprintf(stderr, "\n");
  std::printf("%-16s %2s %5s %-26s %3s | %-23s | %-23s | %-23s | %6s | %8s %8s\n", "scene", "L", "size",
              "kernel", "taps", "interior rel. RMSE rgb", "seam band rel. RMSE rgb", "final image rel. RMSE",
              "energy", "blur ms", "total ms");
  for (const std::string& row : table) std::printf("%s\n", row.c_str());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "profile %s, sample spacing %.3g mm, shadows %s; GPU timestamps, median of %u frames; wrote %s\n",
      profile.name(), o.spacingMm, o.shadows ? "on" : "off", o.frames, o.csv.string().c_str());
  std::printf("total wall time %.1f s (references computed here: %zu, read from the cache: %zu)\n", wall,
              computed, reused);
  return okStatus();
}

}  // namespace

int runSweep(int argc, char** argv) {
  auto options = parse(argc, argv);
  if (!options.ok()) {
    std::fprintf(stderr, "dermis-bench sweep: %s\n%s", options.error().describe().c_str(), kUsage);
    return 2;
  }
  if (options->help) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  Status status = sweep(options.value());
  if (!status.ok()) {
    std::fprintf(stderr, "\ndermis-bench sweep: error: %s\n", status.error().describe().c_str());
    return 1;
  }
  return 0;
}

}  // namespace dermis::bench
