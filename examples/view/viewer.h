// dermis-view's frame loop: input, posing, the renderer's frame, presentation, the UI and screenshots.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "dermis/lights.h"
#include "dermis/renderer.h"
#include "frame_targets.h"
#include "options.h"
#include "orbit_camera.h"
#include "panel.h"
#include "view_backend.h"
#include "view_scene.h"

namespace dermis::view {

struct RunSummary {
  uint64_t frames = 0;
  double meanFrameMilliseconds = 0.0;   // wall time, first frame (shader compilation) excluded
  std::vector<PassTiming> lastTimings;  // GPU times of the latest frame that had them
};

class Viewer {
 public:
  // Opens the window, creates the device (options.backend), renderer and UI, and adds the scene's character.
  static Result<std::unique_ptr<Viewer>> create(const Options& options);

  // Runs until the window is closed or options.frames frames have been shown.
  Result<RunSummary> run();

 private:
  Viewer() = default;

  // F12 is latched here rather than read from ImGui: 1.86 samples keys once per frame, so a press and release
  // within one slow llvmpipe frame would never be seen.
  static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
  void handleInput();
  // Dermis's frame: the pose at `seconds` and Renderer::recordFrame into the window-sized targets.
  Status recordFrame(rhi::CommandList& list, uint32_t width, uint32_t height, double seconds);
  // The texture the window shows this frame: the final image or the chosen debug view.
  ShownTexture shownTexture();

  // Declaration order is teardown order reversed: everything on the device goes before the backend, which
  // holds the device, the UI's renderer and the window.
  Options options_;
  std::unique_ptr<ViewBackend> backend_;
  std::unique_ptr<Renderer> renderer_;
  FrameTargets targets_;
  Scene scene_;
  CharacterId character_;

  OrbitCamera camera_;
  std::vector<Light> lights_;
  size_t keyLight_ = 0;
  OrbitAngles keyLightAngles_;
  Controls controls_;
  std::vector<PassTiming> timings_;
  std::string viewNote_;
  std::string screenshotNote_;
  bool screenshotKey_ = false;  // F12 pressed since the last frame
};

}  // namespace dermis::view
