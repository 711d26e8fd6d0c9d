#include "options.h"

#include "cli.h"
#include "dermis/subdiv.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace dermis::render {
using cli::optionError;
using cli::parseExtent;
using cli::parseUnsigned;

namespace {

// Checked before anything renders, so that a name the frame cannot be written to fails at once.
Status checkOutputPath(const std::string& out) {
  const std::string extension = outputExtension(out);
  if (extension != ".png" && extension != ".exr" && extension != ".jpg" && extension != ".jpeg" &&
      extension != ".tga")
    return optionError("--out '" + out + "' has the unsupported extension '" +
                       std::filesystem::path(out).extension().string() + "' (use .png, .exr, .jpg or .tga)");
  const std::filesystem::path path(out);
  const std::filesystem::path directory = path.has_parent_path() ? path.parent_path() : ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec))
    return optionError("--out '" + out + "': the directory '" + directory.string() + "' does not exist");
  if (::access(directory.c_str(), W_OK) != 0)
    return optionError("--out '" + out + "': the directory '" + directory.string() + "' is not writable");
  if (std::filesystem::is_directory(path, ec)) return optionError("--out '" + out + "' is a directory");
  return okStatus();
}

}  // namespace

const char* usage() {
  return "usage: dermis-render [--out FILE] [--size WxH] [--scene FILE.glb] [--time SECONDS] [--level L]\n"
         "                     [--flip-uv] [--material FILE.json] [--light-texture N] [--stats]\n"
         "                     [--kernel NAME] [--taps N] [--profile skin|burley]\n"
         "                     [--explain] [--no-shadows] [--no-blur] [--backend gl|vulkan]\n"
         "                     [--mm-per-unit X] [--compare-reference [--reference-spacing MM]]\n"
         "  Renders a scene headless and writes the final image.\n"
         "  --backend API      gl (OpenGL 4.5 through EGL, the default) or vulkan (Vulkan 1.3)\n"
         "  --out FILE         .png, .jpg or .tga (tone-mapped, sRGB) or .exr (linear half float), any "
         "case;\n"
         "                     checked before rendering; default dermis-default.png\n"
         "  --size WxH         image size in pixels, 1..16384 each; default 1024x1024\n"
         "  --scene FILE       a .gltf/.glb character; default: the embedded head (no file needed)\n"
         "  --time SECONDS     animation time for skinned scenes; default 0\n"
         "  --level L          subdivision level, 0..6; default 2\n"
         "  --flip-uv          the asset stores UVs with a bottom-left origin (e.g. the Lee Perry-Smith "
         "head)\n"
         "  --material FILE    Dermis material sidecar for the scene (see include/dermis/import/gltf.h)\n"
         "  --light-texture N  light-texture size in texels, 16..8192; default 1024\n"
         "  --kernel NAME      blur kernel: poisson-disc (default), separable-sum-of-gaussians, "
         "separable-gaussian\n"
         "  --taps N           the kernel's taps: 8/16/32/64 (Poisson disc) or odd 3..31 per 1D pass\n"
         "  --profile NAME     diffusion profile: skin (d'Eon's six Gaussians, default) or burley\n"
         "  --stats            print vertex/triangle counts per level 0..L and, for skinned scenes, CPU vs "
         "GPU\n"
         "                     time of skinning + refinement, instead of rendering\n"
         "  --explain          print the frame plan: passes (and why each left-out one is), resources with\n"
         "                     sizes and memory, shader variants\n"
         "  --no-shadows       no shadow map (RenderSettings::shadows off)\n"
         "  --no-blur          no subsurface blur: the final pass lights directly, no light texture\n"
         "  --compare-reference  after rendering, print the light texture's and the image's error against "
         "the\n"
         "                     CPU reference (six-Gaussian skin profile, docs/accuracy.md) and the GPU time "
         "per pass\n"
         "  --mm-per-unit X    millimetres of skin per scene unit, for the blur's stretch map and the\n"
         "                     reference; default 1000 (metres; the Lee Perry-Smith head is 45)\n"
         "  --reference-spacing MM  surface sample spacing of the reference; default 1\n";
}

Result<BlurKernel> parseKernel(const std::string& name) {
  for (uint32_t k = 0; k < kBlurKernelCount; ++k)
    if (name == blurKernelName(BlurKernel(k))) return BlurKernel(k);
  return optionError("--kernel '" + name + "' is not a blur kernel");
}

Result<bool> parseProfileIsBurley(const std::string& name) {
  if (name == "skin" || name == "burley") return name == "burley";
  return optionError("--profile '" + name + "' is not skin or burley");
}

Result<Options> parseOptions(const std::vector<std::string>& args) {
  Options options;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    auto value = [&]() -> Result<std::string> {
      if (i + 1 >= args.size()) return optionError(arg + " needs a value");
      return args[++i];
    };
    if (arg == "--help" || arg == "-h") {
      options.help = true;
    } else if (arg == "--out") {
      DERMIS_ASSIGN_OR_RETURN(options.out, value());
    } else if (arg == "--scene") {
      DERMIS_ASSIGN_OR_RETURN(options.scene, value());
    } else if (arg == "--material") {
      DERMIS_ASSIGN_OR_RETURN(options.material, value());
    } else if (arg == "--backend") {
      DERMIS_ASSIGN_OR_RETURN(std::string backend, value());
      DERMIS_ASSIGN_OR_RETURN(options.backend, cli::parseBackend(backend));
    } else if (arg == "--stats") {
      options.stats = true;
    } else if (arg == "--compare-reference") {
      options.compareReference = true;
    } else if (arg == "--mm-per-unit" || arg == "--reference-spacing") {
      DERMIS_ASSIGN_OR_RETURN(std::string text, value());
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end || !(v > 0.0) || !std::isfinite(v))
        return optionError(arg + " '" + text + "' is not a positive number");
      (arg == "--mm-per-unit" ? options.millimetresPerUnit : options.referenceSpacingMm) = v;
    } else if (arg == "--explain") {
      options.explain = true;
    } else if (arg == "--no-shadows") {
      options.shadows = false;
    } else if (arg == "--no-blur") {
      options.blur = false;
    } else if (arg == "--flip-uv") {
      options.flipUv = true;
    } else if (arg == "--size") {
      DERMIS_ASSIGN_OR_RETURN(std::string extent, value());
      if (!parseExtent(extent, options.width, options.height) || options.width == 0 || options.height == 0 ||
          options.width > 16384 || options.height > 16384)
        return optionError("--size '" + extent + "' is not WxH with each side in 1..16384");
    } else if (arg == "--level") {
      DERMIS_ASSIGN_OR_RETURN(std::string level, value());
      if (!parseUnsigned(level, options.level) || options.level > kMaxSubdivLevel)
        return optionError("--level '" + level + "' is not a whole number in 0.." +
                           std::to_string(kMaxSubdivLevel));
    } else if (arg == "--light-texture") {
      DERMIS_ASSIGN_OR_RETURN(std::string size, value());
      if (!parseUnsigned(size, options.lightTexture) || options.lightTexture < 16 ||
          options.lightTexture > 8192)
        return optionError("--light-texture '" + size + "' is not a whole number in 16..8192");
    } else if (arg == "--kernel") {
      // Read in place: a std::string copy out of value() trips GCC 12's maybe-uninitialized here.
      if (i + 1 >= args.size()) return optionError(arg + " needs a value");
      DERMIS_ASSIGN_OR_RETURN(options.kernel, parseKernel(args[++i]));
    } else if (arg == "--taps") {
      DERMIS_ASSIGN_OR_RETURN(std::string taps, value());
      if (!parseUnsigned(taps, options.taps) || options.taps == 0)
        return optionError("--taps '" + taps + "' is not a whole number > 0");
    } else if (arg == "--profile") {
      // Read in place, as --kernel (GCC 12's maybe-uninitialized).
      if (i + 1 >= args.size()) return optionError(arg + " needs a value");
      DERMIS_ASSIGN_OR_RETURN(options.burley, parseProfileIsBurley(args[++i]));
    } else if (arg == "--time") {
      DERMIS_ASSIGN_OR_RETURN(std::string time, value());
      auto [ptr, ec] = std::from_chars(time.data(), time.data() + time.size(), options.time);
      if (ec != std::errc() || ptr != time.data() + time.size() || !std::isfinite(options.time) ||
          options.time < 0)
        return optionError("--time '" + time + "' is not a number of seconds >= 0");
    } else {
      return optionError("unknown option '" + arg + "'");
    }
  }
  DERMIS_TRY(checkOutputPath(options.out));
  return options;
}

std::string outputExtension(const std::string& out) {
  std::string extension = std::filesystem::path(out).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return extension;
}

bool writesLinear(const Options& options) {
  return outputExtension(options.out) == ".exr";
}

}  // namespace dermis::render
