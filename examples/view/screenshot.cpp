#include "screenshot.h"

#include <cmath>
#include <cstdio>

#include "dermis/image.h"

namespace dermis::view {
namespace {

float srgbToLinear(float encoded) {
  return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

}  // namespace

Status writeScreenshot(const std::filesystem::path& path, std::span<const uint8_t> rgba, uint32_t width,
                       uint32_t height) {
  if (rgba.size() != size_t(width) * height * 4)
    return makeError(ErrorCode::InvalidArgument, dermis::image::MessageId::ImageSize,
                     "screenshot: " + std::to_string(rgba.size()) + " bytes for " + std::to_string(width) +
                         "x" + std::to_string(height) + " RGBA pixels");
  const bool linear = path.extension() == ".exr";
  image::Image out;
  out.width = width;
  out.height = height;
  out.channels = 3;
  out.srgb = !linear;
  out.pixels.resize(size_t(width) * height * 3);
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x)
      for (uint32_t c = 0; c < 3; ++c) {
        const float encoded = float(rgba[(size_t(height - 1 - y) * width + x) * 4 + c]) / 255.0f;
        out.at(x, y, c) = linear ? srgbToLinear(encoded) : encoded;
      }
  return image::writeImage(path, out);
}

std::filesystem::path nextScreenshotPath() {
  for (int n = 1;; ++n) {
    char name[32];
    std::snprintf(name, sizeof name, "dermis-view-%03d.png", n);
    if (!std::filesystem::exists(name)) return name;
  }
}

}  // namespace dermis::view
