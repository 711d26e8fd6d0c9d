#include "viewer.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <utility>

#include "dermis/default_scene.h"
#include "screenshot.h"

namespace dermis::view {
namespace {

// Linear, written by the final pass's clear: a dark blue-grey that the skin tones stand out against.
constexpr glm::vec4 kClearColor{0.010f, 0.011f, 0.014f, 1.0f};

// The debug modes follow Final in DebugView's order.
DebugView debugViewOf(ViewMode mode) {
  return DebugView(uint8_t(mode) - 1);
}
static_assert(uint8_t(ViewMode::LightTexture) - 1 == uint8_t(DebugView::LightTexture));
static_assert(uint8_t(ViewMode::DilatedLight) - 1 == uint8_t(DebugView::DilatedLight));
static_assert(uint8_t(ViewMode::BlurredLight) - 1 == uint8_t(DebugView::BlurredLight));
static_assert(uint8_t(ViewMode::ShadowMap) - 1 == uint8_t(DebugView::ShadowMap));
static_assert(uint8_t(ViewMode::BlurSizeMap) - 1 == uint8_t(DebugView::BlurSizeMap));

}  // namespace

Result<std::unique_ptr<Viewer>> Viewer::create(const Options& options) {
  std::unique_ptr<Viewer> viewer(new Viewer());
  viewer->options_ = options;
  // The scene first, so an import error is reported without a window flashing up.
  DERMIS_ASSIGN_OR_RETURN(viewer->scene_, loadScene(options));

  glfw::WindowDesc windowDesc;
  windowDesc.title = "dermis-view: " + viewer->scene_.description;
  windowDesc.width = options.width;
  windowDesc.height = options.height;
  // A fixed frame count is for scripts and tests: as fast as it goes, not at the display's rate.
  windowDesc.vsync = options.frames == 0;
  if (options.backend == Backend::Vulkan) {
    DERMIS_ASSIGN_OR_RETURN(viewer->backend_, createVulkanBackend(windowDesc, options.validate));
  } else {
    DERMIS_ASSIGN_OR_RETURN(viewer->backend_, createGlBackend(windowDesc));
  }
  GLFWwindow* window = viewer->backend_->window().handle();
  // Before ImGui's backend, which chains to callbacks already set.
  glfwSetWindowUserPointer(window, viewer.get());
  glfwSetKeyCallback(window, &Viewer::onKey);
  DERMIS_TRY(viewer->backend_->initUi());
  DERMIS_ASSIGN_OR_RETURN(viewer->renderer_, Renderer::create(viewer->backend_->device()));
  DERMIS_ASSIGN_OR_RETURN(viewer->character_, viewer->renderer_->addCharacter(viewer->scene_.character));

  viewer->camera_.frame(viewer->scene_.bounds, float(options.width) / float(options.height));
  viewer->lights_ = makeDefaultLights();
  const auto key = std::find_if(viewer->lights_.begin(), viewer->lights_.end(),
                                [](const Light& light) { return light.castsShadows; });
  viewer->keyLight_ = key == viewer->lights_.end() ? 0 : size_t(key - viewer->lights_.begin());
  viewer->keyLightAngles_ = OrbitAngles::fromDirection(viewer->lights_[viewer->keyLight_].direction);
  viewer->controls_.view = options.view;
  viewer->controls_.viewScale = defaultViewScale(options.view);
  viewer->controls_.settings.toneMap = true;
  viewer->controls_.settings.timestamps = true;
  return viewer;
}

void Viewer::onKey(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/) {
  if (key == GLFW_KEY_F12 && action == GLFW_PRESS)
    static_cast<Viewer*>(glfwGetWindowUserPointer(window))->screenshotKey_ = true;
}

void Viewer::handleInput() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse) return;
  // Not on the frame of the press: its delta is the cursor's travel since the last frame, button up, which at
  // llvmpipe's frame rates is a leap across the window.
  auto dragging = [&](ImGuiMouseButton button) { return io.MouseDown[button] && !io.MouseClicked[button]; };
  if (dragging(ImGuiMouseButton_Left)) camera_.drag(io.MouseDelta.x, io.MouseDelta.y);
  if (dragging(ImGuiMouseButton_Right)) {
    // Negated: the light follows the mouse (drag right, it moves right), where the camera turns the scene.
    keyLightAngles_.drag(-io.MouseDelta.x, -io.MouseDelta.y);
    lights_[keyLight_].direction = keyLightAngles_.direction();
  }
  if (io.MouseWheel != 0.0f) camera_.zoom(io.MouseWheel);
}

Status Viewer::recordFrame(rhi::CommandList& list, uint32_t width, uint32_t height, double seconds) {
  DERMIS_TRY(targets_.resize(backend_->device(), width, height));
  if (scene_.character.cage.isSkinned())
    DERMIS_TRY(renderer_->setJointMatrices(character_, poseAt(scene_, seconds)));
  const Camera camera = camera_.camera(float(width) / float(height));
  return renderer_->recordFrame(list, camera, lights_, controls_.settings, targets_.target(kClearColor));
}

ShownTexture Viewer::shownTexture() {
  viewNote_.clear();
  if (controls_.view == ViewMode::Final)
    return {targets_.color(),
            FrameTargets::kColorFormat,
            targets_.width(),
            targets_.height(),
            1.0f,
            backend_->device().info().originTopLeft};
  Result<Renderer::DebugTexture> debug = renderer_->debugTexture(character_, debugViewOf(controls_.view));
  if (!debug.ok()) {
    viewNote_ = "not shown: " + debug.error().message;
    return {};
  }
  return {debug->texture, debug->format, debug->width, debug->height, controls_.viewScale};
}

Result<RunSummary> Viewer::run() {
  GLFWwindow* window = backend_->window().handle();
  const rhi::DeviceInfo& deviceInfo = backend_->device().info();
  const std::string deviceName = deviceInfo.name + ", " + deviceInfo.version;
  RunSummary summary;
  const double start = glfwGetTime();
  double previous = start;
  double smoothedMilliseconds = 0.0;
  double measuredMilliseconds = 0.0;
  for (;;) {
    glfwPollEvents();
    // Frames on llvmpipe take seconds: close at once, unless the last frame is to be written.
    if (glfwWindowShouldClose(window) && options_.screenshot.empty()) break;
    int width = 0, height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    if (width == 0 || height == 0) {
      // Minimised: nothing to draw into until the window comes back.
      if (glfwWindowShouldClose(window)) break;
      glfwWaitEvents();
      continue;
    }

    backend_->newUiFrame();
    handleInput();
    PanelInfo info;
    info.device = deviceName;
    info.scene = scene_.description;
    info.frameMilliseconds = smoothedMilliseconds;
    info.timings = timings_;
    info.viewNote = viewNote_;
    info.screenshotNote = screenshotNote_;
    const bool screenshot = drawPanel(controls_, info) || std::exchange(screenshotKey_, false);

    ImGui::Render();

    const bool last =
        (options_.frames != 0 && summary.frames + 1 >= options_.frames) || glfwWindowShouldClose(window);
    const bool writeLast = last && !options_.screenshot.empty();
    FrameRequest request;
    request.width = uint32_t(width);
    request.height = uint32_t(height);
    const double seconds = glfwGetTime() - start;
    request.record = [&](rhi::CommandList& list) {
      return recordFrame(list, request.width, request.height, seconds);
    };
    request.shown = [&] { return shownTexture(); };
    request.readBack = screenshot || writeLast;
    DERMIS_ASSIGN_OR_RETURN(const std::vector<uint8_t> pixels, backend_->drawFrame(request));
    // The newest frame whose queries have landed, usually a frame or two behind.
    Result<std::vector<PassTiming>> timings = renderer_->lastTimings();
    if (timings.ok() && !timings->empty()) timings_ = std::move(timings.value());

    ++summary.frames;
    if (screenshot) {
      const std::filesystem::path path = nextScreenshotPath();
      const Status written = writeScreenshot(path, pixels, request.width, request.height);
      screenshotNote_ = written.ok() ? "wrote " + path.string() : written.error().describe();
    }
    if (writeLast) DERMIS_TRY(writeScreenshot(options_.screenshot, pixels, request.width, request.height));

    const double now = glfwGetTime();
    const double milliseconds = 1000.0 * (now - previous);
    previous = now;
    smoothedMilliseconds =
        summary.frames == 1 ? milliseconds : 0.9 * smoothedMilliseconds + 0.1 * milliseconds;
    // The first frame compiles the renderer's pipelines: not what a frame costs.
    if (summary.frames > 1) measuredMilliseconds += milliseconds;
    if (last) break;
  }
  if (summary.frames > 1) summary.meanFrameMilliseconds = measuredMilliseconds / double(summary.frames - 1);
  summary.lastTimings = timings_;
  return summary;
}

}  // namespace dermis::view
