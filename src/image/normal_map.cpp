// Tangent-space normal maps as BC5: x and y are stored, z is rebuilt in the shader (reconstructNormal is its
// CPU reference), which gives both stored components the full 8-bit endpoint precision of a BC4 block.
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "dermis/image.h"
#include "image_shape.h"

namespace dermis::image {
namespace {

// The stored direction for one texel: unit length, on the z >= 0 hemisphere. Only x and y survive, and the
// decode always picks z >= 0, so a texel pointing below the surface is projected onto the horizon rather than
// mirrored. Degenerate texels (zero, NaN, as in unpainted regions) become the flat normal.
glm::vec3 storedDirection(glm::vec3 n) {
  n.z = std::max(n.z, 0.f);
  const float length = glm::length(n);
  if (!(length > 1e-6f) || !std::isfinite(length)) return {0.f, 0.f, 1.f};
  return n / length;
}

}  // namespace

Result<std::vector<std::byte>> encodeNormalMapBC5(const Image& tangentSpaceNormals) {
  const Image& in = tangentSpaceNormals;
  DERMIS_TRY(checkImageShape(in, MessageId::ImageSize, "encodeNormalMapBC5"));
  if (in.channels < 3)
    return makeError(
        ErrorCode::InvalidArgument, MessageId::ImageFormat,
        "encodeNormalMapBC5: image has " + std::to_string(in.channels) + " channel(s), needs xyz");

  Image xy;
  xy.width = in.width;
  xy.height = in.height;
  xy.channels = 2;
  xy.pixels.resize(size_t(in.width) * in.height * 2);
  for (uint32_t y = 0; y < in.height; ++y) {
    for (uint32_t x = 0; x < in.width; ++x) {
      const glm::vec3 encoded(in.at(x, y, 0), in.at(x, y, 1), in.at(x, y, 2));
      const glm::vec3 n = storedDirection(encoded * 2.f - 1.f);
      xy.at(x, y, 0) = n.x * 0.5f + 0.5f;
      xy.at(x, y, 1) = n.y * 0.5f + 0.5f;
    }
  }
  return compressBC5(xy);
}

glm::vec3 reconstructNormal(float x, float y) {
  const glm::vec2 xy(x * 2.f - 1.f, y * 2.f - 1.f);
  const float z = std::sqrt(std::max(0.f, 1.f - glm::dot(xy, xy)));
  return glm::normalize(glm::vec3(xy, z));
}

}  // namespace dermis::image
