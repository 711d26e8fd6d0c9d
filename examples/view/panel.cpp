#include "panel.h"

#include <imgui.h>

#include <cfloat>
#include <string>

namespace dermis::view {
namespace {

// Narrow enough to leave the centre of a 640-pixel window to the character.
constexpr float kPanelWidth = 250.0f;

void drawSettings(RenderSettings& settings) {
  ImGui::Checkbox("shadows", &settings.shadows);
  ImGui::SameLine();
  ImGui::Checkbox("specular", &settings.specular);
  ImGui::Checkbox("dilation", &settings.dilation);
  ImGui::SameLine();
  ImGui::Checkbox("blur", &settings.blur);
  // The blur's size comes from the diffusion profile and the mesh's stretch; the kernel is a choice.
  bool burley = settings.profile.kind == ProfileKind::BurleyNormalized;
  if (ImGui::Checkbox("Burley profile", &burley))
    settings.profile = burley ? DiffusionProfile::burleySkin() : DiffusionProfile::sixGaussianSkin();
  int kernel = int(settings.blurKernel);
  if (ImGui::Combo("kernel", &kernel, "poisson-disc\0separable-sum-of-gaussians\0separable-gaussian\0")) {
    settings.blurKernel = BlurKernel(kernel);
    // The separable kernels are compute only.
    if (settings.blurKernel != BlurKernel::PoissonDisc)
      settings.blurImplementation = RenderSettings::BlurImplementation::Compute;
  }
  if (settings.blurKernel == BlurKernel::PoissonDisc) {
    // The blur has Poisson-disc patterns of 8, 16, 32 and 64 taps only, so the slider steps through those.
    int step = 0;
    while (step < 3 && (8u << step) < settings.blurTaps) ++step;
    const std::string taps = std::to_string(8u << step);
    if (ImGui::SliderInt("taps", &step, 0, 3, taps.c_str(), ImGuiSliderFlags_NoInput))
      settings.blurTaps = 8u << step;
  } else {
    // Odd tap counts 3..31 per 1D pass.
    int half = int(settings.gaussianTaps / 2);
    const std::string taps = std::to_string(2 * half + 1);
    if (ImGui::SliderInt("taps/pass", &half, 1, 15, taps.c_str(), ImGuiSliderFlags_NoInput))
      settings.gaussianTaps = uint32_t(2 * half + 1);
  }
}

void drawTimings(const PanelInfo& info) {
  ImGui::Text("frame %.1f ms (%.2f fps)", info.frameMilliseconds,
              info.frameMilliseconds > 0.0 ? 1000.0 / info.frameMilliseconds : 0.0);
  if (info.timings.empty()) {
    ImGui::TextDisabled("GPU times: none available yet");
    return;
  }
  double total = 0.0;
  for (const PassTiming& timing : info.timings) {
    ImGui::Text("%-16s %7.2f ms", timing.pass.c_str(), timing.milliseconds);
    total += timing.milliseconds;
  }
  ImGui::Text("%-16s %7.2f ms", "GPU total", total);
}

}  // namespace

bool drawPanel(Controls& controls, const PanelInfo& info) {
  ImGui::SetNextWindowPos(ImVec2(8.0f, 8.0f), ImGuiCond_FirstUseEver);
  // Fixed width, height fitted to the contents every frame (the timing list grows once times arrive).
  ImGui::SetNextWindowSizeConstraints(ImVec2(kPanelWidth, 0.0f), ImVec2(kPanelWidth, FLT_MAX));
  bool screenshot = false;
  if (ImGui::Begin("Dermis", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushItemWidth(kPanelWidth - 80.0f);
    ImGui::TextWrapped("%.*s", int(info.scene.size()), info.scene.data());
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("%.*s", int(info.device.size()), info.device.data());
    ImGui::PopStyleColor();
    ImGui::Separator();
    drawSettings(controls.settings);
    ImGui::Separator();
    int view = int(controls.view);
    if (ImGui::Combo("view", &view, kViewModeNames, int(std::size(kViewModeNames)))) {
      controls.view = ViewMode(view);
      controls.viewScale = defaultViewScale(controls.view);
    }
    if (controls.view != ViewMode::Final)
      ImGui::SliderFloat("scale", &controls.viewScale, 0.05f, 20.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
    if (!info.viewNote.empty()) ImGui::TextWrapped("%.*s", int(info.viewNote.size()), info.viewNote.data());
    ImGui::Separator();
    drawTimings(info);
    ImGui::Separator();
    screenshot = ImGui::Button("screenshot (F12)");
    if (!info.screenshotNote.empty())
      ImGui::TextWrapped("%.*s", int(info.screenshotNote.size()), info.screenshotNote.data());
    ImGui::TextDisabled("left drag: orbit, wheel: zoom\nright drag: key light");
    ImGui::PopItemWidth();
  }
  ImGui::End();
  return screenshot;
}

}  // namespace dermis::view
