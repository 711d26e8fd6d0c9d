// libFuzzer target: dermis::image::readImageFromMemory, the texture import path (OpenImageIO behind Dermis's
// own PNG stream check). The name hint comes from the data's magic, as a host naming its files would give it;
// anything else is offered as a .tga, the one format without a signature, so the TGA reader sees it (the
// library picks the reader from the signature itself, src/image/image_format.h). Any input must come back
// as an error or an image whose pixel buffer matches its extents; nothing may be printed.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <span>
#include <string_view>

#include "dermis/image.h"

namespace {

std::string_view nameFor(const uint8_t* data, size_t size) {
  const auto startsWith = [&](std::string_view magic) {
    return size >= magic.size() && std::memcmp(data, magic.data(), magic.size()) == 0;
  };
  if (startsWith("\x89PNG")) return "fuzz.png";
  if (startsWith("\x76\x2f\x31\x01")) return "fuzz.exr";
  if (startsWith("\xff\xd8")) return "fuzz.jpg";
  if (startsWith("#?")) return "fuzz.hdr";
  return "fuzz.tga";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto image = dermis::image::readImageFromMemory(std::as_bytes(std::span(data, size)), nameFor(data, size));
  if (!image.ok()) return 0;
  const dermis::image::Image& decoded = image.value();
  const bool consistent = decoded.width > 0 && decoded.height > 0 &&
                          decoded.width <= dermis::image::kMaxImageExtent &&
                          decoded.height <= dermis::image::kMaxImageExtent && decoded.channels >= 1 &&
                          decoded.channels <= dermis::image::kMaxImageChannels &&
                          decoded.pixels.size() == size_t(decoded.width) * decoded.height * decoded.channels;
  if (!consistent) {
    std::fprintf(stderr, "decoded an inconsistent %ux%ux%u image with %zu values\n", decoded.width,
                 decoded.height, decoded.channels, decoded.pixels.size());
    __builtin_trap();
  }
  return 0;
}
