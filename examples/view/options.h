// Command-line options of dermis-view.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dermis/result.h"
#include "view_mode.h"

namespace dermis::view {

// The graphics API behind the window: OpenGL 4.5 (the window's context) or Vulkan 1.3 (a swapchain).
enum class Backend : uint8_t { Gl, Vulkan };

struct Options {
  std::string scene;     // .gltf/.glb to show; empty: the embedded default head
  std::string material;  // Dermis material description (sidecar JSON) replacing the asset's; empty: none
  bool flipUv = false;   // v -> 1 - v, for bottom-left-origin assets
  uint32_t level = 2;    // subdivision level
  uint32_t width = 1280;
  uint32_t height = 720;
  uint32_t frames = 0;     // render this many frames, then exit; 0: until the window is closed
  std::string screenshot;  // write the last frame here; empty: none
  ViewMode view = ViewMode::Final;
  Backend backend = Backend::Gl;
  bool validate = false;  // Vulkan: the Khronos validation layer on, any message fails the run
  bool help = false;
};

Result<Options> parseOptions(const std::vector<std::string>& args);
const char* usage();

}  // namespace dermis::view
