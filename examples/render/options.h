// Command-line options of dermis-render.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dermis/frame.h"
#include "dermis/result.h"
#include "headless_device.h"

namespace dermis::render {

struct Options {
  std::string out = "dermis-default.png";
  uint32_t width = 1024;
  uint32_t height = 1024;
  uint32_t level = 2;    // subdivision level
  std::string scene;     // empty: the embedded default head
  double time = 0.0;     // animation time, seconds
  bool flipUv = false;   // the asset's UVs have a bottom-left origin
  std::string material;  // a Dermis material sidecar (JSON); empty: "<scene stem>.dermis.json" if present
  uint32_t lightTexture = 1024;  // light-texture texels per side
  BlurKernel kernel = BlurKernel::PoissonDisc;
  bool burley = false;  // Burley's profile (burleySkin) instead of the six-Gaussian skin fit
  uint32_t taps = 0;    // the kernel's taps (Poisson disc, or per 1D pass); 0: the settings' default
  bool stats = false;   // print mesh sizes per level and skin + refine timings instead of rendering
  bool compareReference = false;  // print the error against the CPU reference and the GPU time per pass
  double millimetresPerUnit = 1000.0;
  double referenceSpacingMm = 1.0;
  bool explain = false;  // print the frame plan (passes, resources, shader variants) before rendering
  bool shadows = true;   // RenderSettings::shadows
  bool blur = true;      // RenderSettings::blur (off: direct lighting in the final pass)
  cli::Backend backend = cli::Backend::Gl;  // --backend: OpenGL through EGL, or Vulkan with its own instance
  bool help = false;
};

// Also checks --out before anything renders: a supported extension (any case) in a writable directory.
Result<Options> parseOptions(const std::vector<std::string>& args);
const char* usage();

// The lower-case extension of an --out name, ".png" for "x.PNG".
std::string outputExtension(const std::string& out);
// EXR keeps linear HDR radiance; every other format gets the tone-mapped sRGB output.
bool writesLinear(const Options& options);

}  // namespace dermis::render
