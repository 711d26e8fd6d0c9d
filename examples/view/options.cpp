#include "options.h"

#include "cli.h"

#include <algorithm>
#include <iterator>

#include "dermis/subdiv.h"

namespace dermis::view {
using cli::optionError;
using cli::parseExtent;
using cli::parseUnsigned;

const char* usage() {
  return "usage: dermis-view [FILE.glb|FILE.gltf] [options]\n"
         "  Shows a skin-shaded character in a window (GLFW; OpenGL 4.5 core or Vulkan 1.3). Without FILE "
         "it\n"
         "  shows the embedded default head; an animated glTF plays its first animation.\n"
         "  --backend API      gl (OpenGL 4.5 on the window's context, the default) or vulkan (Vulkan 1.3,\n"
         "                     a swapchain on the window's surface)\n"
         "  --validate         with --backend vulkan: the Khronos validation layer on; any message it\n"
         "                     reports ends the run with an error\n"
         "  --flip-uv          v -> 1 - v, for assets with a bottom-left UV origin (the Lee Perry-Smith "
         "head)\n"
         "  --material FILE    Dermis material description (JSON) replacing the asset's material\n"
         "  --level L          subdivision level of the mesh, 0..6; default 2\n"
         "  --size WxH         window size, 1..16384 each; default 1280x720\n"
         "  --frames N         render N frames, then exit (for scripts and tests)\n"
         "  --screenshot FILE  write the last frame's window contents (PNG, EXR, ...)\n"
         "  --view NAME        what to show first: final, light, dilated-light, blurred-light, shadow-map "
         "or\n"
         "                     blur-size (the renderer's intermediate textures); default final\n"
         "  Mouse: left drag orbits, wheel zooms, right drag turns the key light. F12 writes a screenshot.\n";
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
    } else if (arg == "--flip-uv") {
      options.flipUv = true;
    } else if (arg == "--material") {
      DERMIS_ASSIGN_OR_RETURN(options.material, value());
    } else if (arg == "--level") {
      DERMIS_ASSIGN_OR_RETURN(std::string level, value());
      if (!parseUnsigned(level, options.level) || options.level > kMaxSubdivLevel)
        return optionError("--level '" + level + "' is not a whole number in 0.." +
                           std::to_string(kMaxSubdivLevel));
    } else if (arg == "--size") {
      DERMIS_ASSIGN_OR_RETURN(std::string extent, value());
      if (!parseExtent(extent, options.width, options.height) || options.width == 0 || options.height == 0 ||
          options.width > 16384 || options.height > 16384)
        return optionError("--size '" + extent + "' is not WxH with each side in 1..16384");
    } else if (arg == "--frames") {
      DERMIS_ASSIGN_OR_RETURN(std::string frames, value());
      if (!parseUnsigned(frames, options.frames) || options.frames == 0)
        return optionError("--frames '" + frames + "' is not a whole number of at least 1");
    } else if (arg == "--backend") {
      DERMIS_ASSIGN_OR_RETURN(std::string backend, value());
      if (backend != "gl" && backend != "vulkan")
        return optionError("--backend '" + backend + "' is neither gl nor vulkan");
      options.backend = backend == "vulkan" ? Backend::Vulkan : Backend::Gl;
    } else if (arg == "--validate") {
      options.validate = true;
    } else if (arg == "--screenshot") {
      DERMIS_ASSIGN_OR_RETURN(options.screenshot, value());
    } else if (arg == "--view") {
      DERMIS_ASSIGN_OR_RETURN(std::string name, value());
      const auto* found = std::find(std::begin(kViewModeNames), std::end(kViewModeNames), name);
      if (found == std::end(kViewModeNames))
        return optionError("--view '" + name + "' is not a view (see --help)");
      options.view = ViewMode(found - std::begin(kViewModeNames));
    } else if (arg.starts_with("-")) {
      return optionError("unknown option '" + arg + "'");
    } else if (!options.scene.empty()) {
      return optionError("more than one scene file: '" + options.scene + "' and '" + arg + "'");
    } else {
      options.scene = arg;
    }
  }
  if (options.validate && options.backend != Backend::Vulkan)
    return optionError("--validate applies to --backend vulkan");
  if (!options.material.empty() && options.scene.empty())
    return optionError("--material applies to a glTF scene; the default head has its own material");
  return options;
}

}  // namespace dermis::view
