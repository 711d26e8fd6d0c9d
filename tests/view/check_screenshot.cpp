// Checks dermis-view's smoke-test screenshot: the requested size, a lit skin-coloured head in the centre and
// the background in a corner. Usage: dermis_view_check_screenshot FILE WIDTH HEIGHT. Exit status 0 when it
// passes.
#include <charconv>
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

bool parse(const char* text, uint32_t& out) {
  const std::string s(text);
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

}  // namespace

int main(int argc, char** argv) {
  uint32_t width = 0, height = 0;
  if (argc != 4 || !parse(argv[2], width) || !parse(argv[3], height)) {
    std::fprintf(stderr, "usage: dermis_view_check_screenshot FILE WIDTH HEIGHT\n");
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
  check(centreLuma > 0.25f, "the centre is not lit (mean luma <= 0.25)");
  check(centre.x > centre.z + 0.05f, "the centre is not skin-coloured (red not above blue)");
  check(cornerLuma < 0.15f, "the top-right corner is not the dark background");
  check(centreLuma > cornerLuma + 0.15f, "the centre does not stand out from the background");
  if (ok) std::printf("PASS: %s\n", argv[1]);
  return ok ? 0 : 1;
}
