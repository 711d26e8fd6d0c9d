#include "ui_context.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>

#include <string>

#include "dermis/rhi/message_id.h"

namespace dermis::view {

Result<std::unique_ptr<UiContext>> UiContext::create(GLFWwindow* window, Api api) {
  // Headers and libimgui.a from different ImGui versions would disagree on struct layouts and corrupt memory.
  if (!IMGUI_CHECKVERSION())
    return makeError(ErrorCode::Unsupported, rhi::MessageId::DeviceLoaderFailed,
                     std::string("Dear ImGui's headers (") + IMGUI_VERSION + ") do not match libimgui.a (" +
                         ImGui::GetVersion() + ")");
  std::unique_ptr<UiContext> ui(new UiContext());
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  // No imgui.ini: window positions are not worth a file in whatever directory the viewer runs from.
  io.IniFilename = nullptr;
  ImGui::StyleColorsDark();
  ui->glfwBackend_ = api == Api::OpenGl ? ImGui_ImplGlfw_InitForOpenGL(window, true)
                                        : ImGui_ImplGlfw_InitForVulkan(window, true);
  if (!ui->glfwBackend_)
    return makeError(ErrorCode::Unsupported, rhi::MessageId::DeviceLoaderFailed,
                     "Dear ImGui's GLFW backend could not be initialised on the window");
  return ui;
}

UiContext::~UiContext() {
  if (glfwBackend_) ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void UiContext::newFrame() {
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

}  // namespace dermis::view
