// dermis-view: an interactive viewer of skin-shaded characters on GLFW, through the GL or the Vulkan backend
// (--backend). Without a file it shows the embedded default head; with --frames and --screenshot it runs
// unattended (the view tests do).
#include <cstdio>
#include <string>
#include <vector>

#include "options.h"
#include "viewer.h"

int main(int argc, char** argv) {
  using namespace dermis;
  auto options = view::parseOptions(std::vector<std::string>(argv + 1, argv + argc));
  if (!options.ok()) {
    std::fprintf(stderr, "dermis-view: %s\n%s", options.error().describe().c_str(), view::usage());
    return 2;
  }
  if (options->help) {
    std::fputs(view::usage(), stdout);
    return 0;
  }
  auto viewer = view::Viewer::create(options.value());
  Result<view::RunSummary> summary =
      viewer.ok() ? viewer.value()->run() : Result<view::RunSummary>(viewer.error());
  if (!summary.ok()) {
    std::fprintf(stderr, "dermis-view: error: %s\n", summary.error().describe().c_str());
    return 1;
  }
  std::printf("dermis-view: %llu frames, %.1f ms per frame after the first\n",
              static_cast<unsigned long long>(summary->frames), summary->meanFrameMilliseconds);
  for (const PassTiming& timing : summary->lastTimings)
    std::printf("  %-16s %8.3f ms GPU\n", timing.pass.c_str(), timing.milliseconds);
  if (!options->screenshot.empty()) std::printf("dermis-view: wrote %s\n", options->screenshot.c_str());
  return 0;
}
