// dermis-view's control panel (Dear ImGui): render settings, the debug view, per-pass GPU times.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "dermis/frame.h"
#include "view_mode.h"

namespace dermis::view {

struct Controls {
  RenderSettings settings;
  ViewMode view = ViewMode::Final;
  float viewScale = 1.0f;  // multiplies the shown values of debug views; defaultViewScale(view) at first
};

struct PanelInfo {
  std::string_view device;
  std::string_view scene;
  double frameMilliseconds = 0.0;  // wall time per frame, smoothed
  std::span<const PassTiming> timings;
  std::string_view viewNote;        // why the chosen view is not shown, if it is not
  std::string_view screenshotNote;  // the last screenshot written, or why it failed
};

// Draws the panel at the window's top left; returns true when its screenshot button was pressed.
bool drawPanel(Controls& controls, const PanelInfo& info);

}  // namespace dermis::view
