#include "ui_context.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <string>

namespace dermis::view {

Result<std::unique_ptr<UiContext>> UiContext::create(GLFWwindow* window) {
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
  ui->glfwBackend_ = ImGui_ImplGlfw_InitForOpenGL(window, true);
  // GLSL 4.50 picks the backend's "410 core" shaders, which a core-profile context accepts.
  ui->openGlBackend_ = ui->glfwBackend_ && ImGui_ImplOpenGL3_Init("#version 450");
  if (!ui->openGlBackend_)
    return makeError(ErrorCode::Unsupported, rhi::MessageId::DeviceLoaderFailed,
                     "Dear ImGui's OpenGL 3 backend could not load OpenGL on the window's context");
  return ui;
}

UiContext::~UiContext() {
  if (openGlBackend_) ImGui_ImplOpenGL3_Shutdown();
  if (glfwBackend_) ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void UiContext::newFrame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void UiContext::render() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace dermis::view
