#include "viewer.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <utility>

#include "dermis/default_scene.h"
#include "dermis/rhi/gl/gl_device.h"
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
  DERMIS_ASSIGN_OR_RETURN(viewer->gl_, glfw::createWindowGlDevice(windowDesc));
  // Before ImGui's backend, which chains to callbacks already set.
  glfwSetWindowUserPointer(viewer->gl_.window->handle(), viewer.get());
  glfwSetKeyCallback(viewer->gl_.window->handle(), &Viewer::onKey);
  DERMIS_ASSIGN_OR_RETURN(viewer->presenter_, Presenter::create(&glfw::Window::getProcAddress));
  DERMIS_ASSIGN_OR_RETURN(viewer->ui_, UiContext::create(viewer->gl_.window->handle()));
  DERMIS_ASSIGN_OR_RETURN(viewer->renderer_, Renderer::create(*viewer->gl_.device));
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

Status Viewer::renderFrame(uint32_t width, uint32_t height, double seconds) {
  DERMIS_TRY(targets_.resize(*gl_.device, width, height));
  if (scene_.character.cage.isSkinned())
    DERMIS_TRY(renderer_->setJointMatrices(character_, poseAt(scene_, seconds)));
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::CommandList> list, gl_.device->createCommandList());
  const Camera camera = camera_.camera(float(width) / float(height));
  DERMIS_TRY(
      renderer_->recordFrame(*list, camera, lights_, controls_.settings, targets_.target(kClearColor)));
  DERMIS_TRY(gl_.device->submit(*list));
  // The newest frame whose queries have landed, usually a frame or two behind.
  Result<std::vector<PassTiming>> timings = renderer_->lastTimings();
  if (timings.ok() && !timings->empty()) timings_ = std::move(timings.value());
  return okStatus();
}

PresentSource Viewer::presentSource() {
  viewNote_.clear();
  if (controls_.view == ViewMode::Final)
    return {rhi::gl::nativeTexture(*gl_.device, targets_.color()), FrameTargets::kColorFormat,
            targets_.width(), targets_.height(), 1.0f};
  Result<Renderer::DebugTexture> debug = renderer_->debugTexture(character_, debugViewOf(controls_.view));
  if (!debug.ok()) {
    viewNote_ = "not shown: " + debug.error().message;
    return {};
  }
  return {rhi::gl::nativeTexture(*gl_.device, debug->texture), debug->format, debug->width, debug->height,
          controls_.viewScale};
}

Status Viewer::writeWindow(const std::filesystem::path& path, uint32_t width, uint32_t height) {
  const std::vector<uint8_t> pixels = presenter_->readPixels(width, height);
  return writeScreenshot(path, pixels, width, height);
}

Result<RunSummary> Viewer::run() {
  GLFWwindow* window = gl_.window->handle();
  const std::string deviceName = gl_.device->info().name + ", " + gl_.device->info().version;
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

    ui_->newFrame();
    handleInput();
    PanelInfo info;
    info.device = deviceName;
    info.scene = scene_.description;
    info.frameMilliseconds = smoothedMilliseconds;
    info.timings = timings_;
    info.viewNote = viewNote_;
    info.screenshotNote = screenshotNote_;
    const bool screenshot = drawPanel(controls_, info) || std::exchange(screenshotKey_, false);

    DERMIS_TRY(renderFrame(uint32_t(width), uint32_t(height), glfwGetTime() - start));
    presenter_->draw(presentSource(), uint32_t(width), uint32_t(height));
    ui_->render();

    ++summary.frames;
    const bool last =
        (options_.frames != 0 && summary.frames >= options_.frames) || glfwWindowShouldClose(window);
    if (screenshot) {
      const std::filesystem::path path = nextScreenshotPath();
      const Status written = writeWindow(path, uint32_t(width), uint32_t(height));
      screenshotNote_ = written.ok() ? "wrote " + path.string() : written.error().describe();
    }
    if (last && !options_.screenshot.empty())
      DERMIS_TRY(writeWindow(options_.screenshot, uint32_t(width), uint32_t(height)));
    glfwSwapBuffers(window);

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
