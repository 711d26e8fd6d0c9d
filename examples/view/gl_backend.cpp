// dermis-view on OpenGL: the window's context, the GL device on it, the GL presenter and ImGui's OpenGL 3
// renderer backend. Dermis's frame is submitted on the device; the presenter and ImGui then draw into the
// window's back buffer with their own GL, and the buffers are swapped.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "dermis/rhi/gl/gl_device.h"
#include "presenter.h"
#include "ui_context.h"
#include "view_backend.h"

namespace dermis::view {
namespace {

class GlBackend final : public ViewBackend {
 public:
  explicit GlBackend(glfw::WindowGl gl) : gl_(std::move(gl)) {}
  ~GlBackend() override {
    if (openGl3_) ImGui_ImplOpenGL3_Shutdown();
    ui_.reset();
  }

  Status createPresenter() {
    DERMIS_ASSIGN_OR_RETURN(presenter_, Presenter::create(&glfw::Window::getProcAddress));
    return okStatus();
  }

  glfw::Window& window() override { return *gl_.window; }
  rhi::Device& device() override { return *gl_.device; }

  Status initUi() override {
    DERMIS_ASSIGN_OR_RETURN(ui_, UiContext::create(gl_.window->handle(), UiContext::Api::OpenGl));
    // GLSL 4.50 picks the backend's "410 core" shaders, which a core-profile context accepts.
    openGl3_ = ImGui_ImplOpenGL3_Init("#version 450");
    if (!openGl3_)
      return makeError(ErrorCode::Unsupported, rhi::MessageId::DeviceLoaderFailed,
                       "Dear ImGui's OpenGL 3 backend could not load OpenGL on the window's context");
    return okStatus();
  }

  void newUiFrame() override {
    ImGui_ImplOpenGL3_NewFrame();
    ui_->newFrame();
  }

  Result<std::vector<uint8_t>> drawFrame(const FrameRequest& request) override {
    DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::CommandList> list, gl_.device->createCommandList());
    DERMIS_TRY(request.record(*list));
    DERMIS_TRY(gl_.device->submit(*list));
    const ShownTexture shown = request.shown();
    presenter_->draw({rhi::gl::nativeTexture(*gl_.device, shown.texture), shown.format, shown.width,
                      shown.height, shown.scale},
                     request.width, request.height);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    std::vector<uint8_t> pixels;
    if (request.readBack) pixels = presenter_->readPixels(request.width, request.height);
    glfwSwapBuffers(gl_.window->handle());
    return pixels;
  }

 private:
  // Declaration order is teardown order reversed: the device and GL users go before the window's context.
  glfw::WindowGl gl_;
  std::unique_ptr<Presenter> presenter_;
  std::unique_ptr<UiContext> ui_;
  bool openGl3_ = false;
};

}  // namespace

Result<std::unique_ptr<ViewBackend>> createGlBackend(const glfw::WindowDesc& window) {
  glfw::WindowDesc desc = window;
  desc.api = glfw::WindowApi::OpenGl;
  DERMIS_ASSIGN_OR_RETURN(glfw::WindowGl gl, glfw::createWindowGlDevice(desc));
  auto backend = std::make_unique<GlBackend>(std::move(gl));
  DERMIS_TRY(backend->createPresenter());
  return std::unique_ptr<ViewBackend>(std::move(backend));
}

}  // namespace dermis::view
