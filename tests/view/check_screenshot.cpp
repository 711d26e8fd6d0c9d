// Checks dermis-view's smoke-test screenshot: the requested size, a lit skin-coloured head in the centre and
// the background in a corner; with REFERENCE (another backend's screenshot of the same frames), also that the
// two agree right of the panel (whose text, frame times and device name, differs). Usage:
// dermis_view_check_screenshot FILE WIDTH HEIGHT [REFERENCE [--no-head]]; --no-head skips the head checks,
// for debug views. Exit status 0 when it passes.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

#include <glm/glm.hpp>

#include "dermis/image.h"

namespace {

// Mean colour of the box [x0, x1) x [y0, y1) given as fractions of the image, as stored (sRGB-encoded).
glm::vec3 meanColour(const dermis::image::Image& image, float x0, float y0, float x1, float y1) {
  const auto left = uint32_t(x0 * float(image.width)), right = uint32_t(x1 * float(image.width));
  const auto top = uint32_t(y0 * float(image.height)), bottom = uint32_t(y1 * float(image.height));
  glm::dvec3 sum(0.0);
  for (uint32_t y = top; y < bottom; ++y)
    for (uint32_t x = left; x < right; ++x)
      sum += glm::dvec3(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2));
  return glm::vec3(sum / double((right - left) * (bottom - top)));
}

// Where GL (llvmpipe) and Vulkan (lavapipe) screenshots of the same frames may differ: the same shaders on
// the same rasteriser family, but neither API promises bit-exact rounding or filtering. Measured on Mesa
// 22.3 (Debian 12) at 640x360: identical right of the panel (0.0000 mean, no pixel above 0.1, sRGB 0..1);
// the bounds leave room for other Mesa versions without letting a missing or misplaced head (which changes
// most of the region by far more) through.
constexpr float kMaxMeanDifference = 0.02f;
constexpr float kLargeDifference = 0.1f;
constexpr float kMaxLargeFraction = 0.02f;

bool parse(const char* text, uint32_t& out) {
  const std::string s(text);
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

}  // namespace

int main(int argc, char** argv) {
  uint32_t width = 0, height = 0;
  const bool head = !(argc == 6 && std::string(argv[5]) == "--no-head");
  if (argc < 4 || argc > 6 || (argc == 6 && head) || !parse(argv[2], width) || !parse(argv[3], height)) {
    std::fprintf(stderr, "usage: dermis_view_check_screenshot FILE WIDTH HEIGHT [REFERENCE [--no-head]]\n");
    return 2;
  }
  auto image = dermis::image::readImage(argv[1]);
  if (!image.ok()) {
    std::fprintf(stderr, "FAIL: %s\n", image.error().describe().c_str());
    return 1;
  }
  if (image->width != width || image->height != height || image->channels < 3) {
    std::fprintf(stderr, "FAIL: %s is %ux%u with %u channels; expected %ux%u RGB\n", argv[1], image->width,
                 image->height, image->channels, width, height);
    return 1;
  }
  // The camera frames the head, so the middle of the picture is face. The panel sits at the top left, so the
  // background is sampled at the top right.
  const glm::vec3 centre = meanColour(image.value(), 0.45f, 0.40f, 0.55f, 0.60f);
  const glm::vec3 corner = meanColour(image.value(), 0.95f, 0.0f, 1.0f, 0.08f);
  std::printf("centre mean rgb (%.3f, %.3f, %.3f), top-right corner mean rgb (%.3f, %.3f, %.3f)\n", centre.x,
              centre.y, centre.z, corner.x, corner.y, corner.z);
  bool ok = true;
  auto check = [&](bool condition, const char* what) {
    if (!condition) std::fprintf(stderr, "FAIL: %s\n", what);
    ok = ok && condition;
  };
  const float centreLuma = glm::dot(centre, glm::vec3(0.2126f, 0.7152f, 0.0722f));
  const float cornerLuma = glm::dot(corner, glm::vec3(0.2126f, 0.7152f, 0.0722f));
  if (head) {
    check(centreLuma > 0.25f, "the centre is not lit (mean luma <= 0.25)");
    check(centre.x > centre.z + 0.05f, "the centre is not skin-coloured (red not above blue)");
    check(cornerLuma < 0.15f, "the top-right corner is not the dark background");
    check(centreLuma > cornerLuma + 0.15f, "the centre does not stand out from the background");
  }
  if (argc >= 5) {
    auto reference = dermis::image::readImage(argv[4]);
    if (!reference.ok() || reference->width != width || reference->height != height ||
        reference->channels < 3) {
      std::fprintf(stderr, "FAIL: reference %s is not a %ux%u RGB image%s%s\n", argv[4], width, height,
                   reference.ok() ? "" : ": ", reference.ok() ? "" : reference.error().describe().c_str());
      return 1;
    }
    // The panel is 250 pixels wide from x = 8; compare everything to its right.
    const uint32_t left = std::min(width, 270u);
    double sum = 0.0;
    size_t large = 0, count = 0;
    for (uint32_t y = 0; y < height; ++y)
      for (uint32_t x = left; x < width; ++x, ++count) {
        float pixel = 0.0f;
        for (uint32_t c = 0; c < 3; ++c)
          pixel = std::max(pixel, std::abs(image->at(x, y, c) - reference->at(x, y, c)));
        sum += pixel;
        large += pixel > kLargeDifference ? 1 : 0;
      }
    const double mean = count ? sum / double(count) : 0.0;
    const double largeFraction = count ? double(large) / double(count) : 0.0;
    std::printf("against %s right of x=%u: mean max-channel difference %.4f, %.2f%% of pixels above %.2f\n",
                argv[4], left, mean, 100.0 * largeFraction, kLargeDifference);
    check(count > 0, "nothing right of the panel to compare");
    check(mean <= kMaxMeanDifference, "the screenshots differ on average by more than the bound");
    check(largeFraction <= kMaxLargeFraction, "too many pixels differ strongly from the reference");
  }
  if (ok) std::printf("PASS: %s\n", argv[1]);
  return ok ? 0 : 1;
}
