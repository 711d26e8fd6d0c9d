#include "passes/texel_surface_map.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/gtc/packing.hpp>

namespace dermis {
namespace {

// Sub-texel steps of the snapped UVs: 8 bits, as llvmpipe and lavapipe rasterise.
constexpr int64_t kSubTexel = 256;
// Snapped coordinates are clamped to +-2^29 steps (UVs of about +-128 at the largest side), so edge
// functions (products of differences below 2^30) stay far inside int64.
constexpr double kMaxFixed = double(int64_t(1) << 29);

struct Fixed {
  int64_t x, y;
};

// Twice the signed area of (a, b, p); positive when p lies to the left of a -> b with y along v.
int64_t edge(Fixed a, Fixed b, Fixed p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

double cross(glm::dvec2 a, glm::dvec2 b) {
  return a.x * b.y - a.y * b.x;
}

// The corners of one triangle in texel units (x = u * width, y = v * height), unsnapped and snapped.
struct TexelTriangle {
  glm::dvec2 corner[3];
  Fixed fixed[3];
};

TexelTriangle texelTriangle(std::span<const glm::vec2> uvs, const uint32_t* index, uint32_t width,
                            uint32_t height) {
  TexelTriangle triangle;
  for (int k = 0; k < 3; ++k) {
    const glm::vec2 uv = uvs[index[k]];
    triangle.corner[k] = glm::dvec2(double(uv.x) * width, double(uv.y) * height);
    const glm::dvec2 steps = glm::clamp(triangle.corner[k] * double(kSubTexel), -kMaxFixed, kMaxFixed);
    triangle.fixed[k] = {std::llround(steps.x), std::llround(steps.y)};
  }
  return triangle;
}

// Barycentrics (b0, b1, b2) of texel centre (x, y) in `triangle`, extrapolated outside it.
glm::dvec3 barycentricsAt(const TexelTriangle& triangle, uint32_t x, uint32_t y) {
  const glm::dvec2 p(x + 0.5, y + 0.5);
  const glm::dvec2 e1 = triangle.corner[1] - triangle.corner[0], e2 = triangle.corner[2] - triangle.corner[0];
  const glm::dvec2 d = p - triangle.corner[0];
  const double area = cross(e1, e2);
  const double b1 = cross(d, e2) / area, b2 = cross(e1, d) / area;
  return {1.0 - b1 - b2, b1, b2};
}

uint32_t packBarycentrics(const glm::dvec3& b) {
  return glm::packHalf2x16(glm::vec2(float(b.y), float(b.z)));
}

// floor(a / b) for b > 0.
int64_t floorDiv(int64_t a, int64_t b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

// Vulkan's top-left rule with y along v, for an edge a -> b of a triangle whose interior lies on the edge's
// positive side: a top edge is horizontal with the interior below (larger y), a left edge has the interior
// towards +x. Centres on such edges are covered; on others they are not.
bool isTopLeft(Fixed a, Fixed b) {
  const int64_t dx = b.x - a.x, dy = b.y - a.y;
  return (dy == 0 && dx > 0) || dy < 0;
}

void rasterise(const TexelTriangle& triangle, uint32_t index, TexelSurfaceMap& map) {
  Fixed v[3] = {triangle.fixed[0], triangle.fixed[1], triangle.fixed[2]};
  const int64_t area = edge(v[0], v[1], v[2]);
  if (area == 0 ||
      cross(triangle.corner[1] - triangle.corner[0], triangle.corner[2] - triangle.corner[0]) == 0)
    return;
  if (area < 0) std::swap(v[1], v[2]);  // both windings cover: orient so the interior is positive
  const Fixed edges[3][2] = {{v[1], v[2]}, {v[2], v[0]}, {v[0], v[1]}};
  int64_t bias[3];  // 1 where a centre on the edge counts (E >= 0 becomes E + 1 > 0), else 0
  for (int k = 0; k < 3; ++k) bias[k] = isTopLeft(edges[k][0], edges[k][1]) ? 1 : 0;

  const int64_t half = kSubTexel / 2;
  // Texel centres x S + half within the snapped bounding box, clipped to the map.
  const auto [xLo, xHi] = std::minmax({v[0].x, v[1].x, v[2].x});
  const auto [yLo, yHi] = std::minmax({v[0].y, v[1].y, v[2].y});
  const int64_t x0 = std::max<int64_t>(0, -floorDiv(half - xLo, kSubTexel));
  const int64_t x1 = std::min<int64_t>(map.width - 1, floorDiv(xHi - half, kSubTexel));
  const int64_t y0 = std::max<int64_t>(0, -floorDiv(half - yLo, kSubTexel));
  const int64_t y1 = std::min<int64_t>(map.height - 1, floorDiv(yHi - half, kSubTexel));
  for (int64_t y = y0; y <= y1; ++y) {
    for (int64_t x = x0; x <= x1; ++x) {
      const Fixed centre{x * kSubTexel + half, y * kSubTexel + half};
      bool inside = true;
      for (int k = 0; k < 3 && inside; ++k) inside = edge(edges[k][0], edges[k][1], centre) + bias[k] > 0;
      if (!inside) continue;
      const glm::dvec3 b = barycentricsAt(triangle, uint32_t(x), uint32_t(y));
      map.texels[size_t(y) * map.width + size_t(x)] = {index, packBarycentrics(b)};
    }
  }
}

// Per texel, the nearest covered texel's x in the same row within `band` texels (ties to the left), or -1.
std::vector<int32_t> rowNearest(const TexelSurfaceMap& map, uint32_t band) {
  const int64_t w = map.width;
  std::vector<int32_t> nearest(map.texels.size(), -1);
  for (uint32_t y = 0; y < map.height; ++y) {
    const TexelSurfaceMap::Texel* row = &map.texels[size_t(y) * w];
    int32_t* out = &nearest[size_t(y) * w];
    int64_t left = -1;
    for (int64_t x = 0; x < w; ++x) {
      if (row[x].triangle != TexelSurfaceMap::kEmpty) left = x;
      if (left >= 0 && x - left <= band) out[x] = int32_t(left);
    }
    int64_t right = -1;
    for (int64_t x = w - 1; x >= 0; --x) {
      if (row[x].triangle != TexelSurfaceMap::kEmpty) right = x;
      if (right < 0 || right - x > band) continue;
      if (out[x] < 0 || right - x < x - out[x]) out[x] = int32_t(right);
    }
  }
  return nearest;
}

// Fills the gutter: the nearest covered texel (exact Euclidean distance: the nearest of every row's
// nearest), nearer rows first, then the upper one, taking its triangle with this centre's barycentrics.
void fillGutter(TexelSurfaceMap& map, std::span<const glm::vec2> uvs, std::span<const uint32_t> indices,
                uint32_t band) {
  if (band == 0) return;
  const std::vector<int32_t> nearest = rowNearest(map, band);
  const std::vector<TexelSurfaceMap::Texel> covered = map.texels;
  const int64_t w = map.width, h = map.height, limit = int64_t(band) * band;
  for (int64_t y = 0; y < h; ++y) {
    for (int64_t x = 0; x < w; ++x) {
      if (covered[size_t(y * w + x)].triangle != TexelSurfaceMap::kEmpty) continue;
      int64_t best = limit + 1, source = -1;
      for (int64_t step = 0; step <= 2 * int64_t(band); ++step) {
        const int64_t dy = (step + 1) / 2 * (step % 2 ? -1 : 1), row = y + dy;
        if (dy * dy >= best) break;
        if (row < 0 || row >= h) continue;
        const int32_t nx = nearest[size_t(row * w + x)];
        if (nx < 0) continue;
        const int64_t distance = (nx - x) * (nx - x) + dy * dy;
        if (distance < best) best = distance, source = row * w + nx;
      }
      if (source < 0) continue;
      const uint32_t triangle = covered[size_t(source)].triangle;
      const TexelTriangle corners = texelTriangle(uvs, &indices[size_t(triangle) * 3], map.width, map.height);
      map.texels[size_t(y * w + x)] = {triangle | TexelSurfaceMap::kGutterBit,
                                       packBarycentrics(barycentricsAt(corners, uint32_t(x), uint32_t(y)))};
    }
  }
}

// The tiles that hold a covered or gutter texel, row-major.
std::vector<uint32_t> nonEmptyTiles(const TexelSurfaceMap& map) {
  const uint32_t tile = TexelSurfaceMap::kTile;
  std::vector<uint32_t> tiles;
  for (uint32_t ty = 0; ty < map.tilesY(); ++ty) {
    for (uint32_t tx = 0; tx < map.tilesX(); ++tx) {
      bool filled = false;
      for (uint32_t y = ty * tile; y < std::min(map.height, (ty + 1) * tile) && !filled; ++y)
        for (uint32_t x = tx * tile; x < std::min(map.width, (tx + 1) * tile) && !filled; ++x)
          filled = map.texels[size_t(y) * map.width + x].triangle != TexelSurfaceMap::kEmpty;
      if (filled) tiles.push_back(tx | ty << 16);
    }
  }
  return tiles;
}

Status validate(std::span<const glm::vec2> uvs, std::span<const uint32_t> indices, uint32_t width,
                uint32_t height) {
  if (width == 0 || height == 0 || width > TexelSurfaceMap::kMaxSide || height > TexelSurfaceMap::kMaxSide)
    return makeError(ErrorCode::InvalidArgument, MessageId::RendererSettings,
                     "texel surface map: " + std::to_string(width) + "x" + std::to_string(height) +
                         " texels; sides must be 1.." + std::to_string(TexelSurfaceMap::kMaxSide));
  if (indices.empty())
    return makeError(ErrorCode::InvalidArgument, MessageId::MeshEmpty, "texel surface map: no triangles");
  if (indices.size() % 3 != 0)
    return makeError(ErrorCode::InvalidArgument, MessageId::MeshBadFace,
                     "texel surface map: " + std::to_string(indices.size()) + " indices, not triangles");
  if (indices.size() / 3 > TexelSurfaceMap::kMaxTriangles)
    return makeError(ErrorCode::InvalidArgument, MessageId::MeshTooLarge,
                     "texel surface map: more than 2^31 - 1 triangles");
  for (uint32_t index : indices)
    if (index >= uvs.size())
      return makeError(ErrorCode::InvalidArgument, MessageId::MeshIndexOutOfRange,
                       "texel surface map: index " + std::to_string(index) + " past " +
                           std::to_string(uvs.size()) + " UVs");
  for (const glm::vec2& uv : uvs)
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y))
      return makeError(ErrorCode::InvalidArgument, MessageId::MeshNonFinite,
                       "texel surface map: a UV is not finite");
  return okStatus();
}

}  // namespace

TexelSurfaceMap::Surface TexelSurfaceMap::decode(uint32_t x, uint32_t y) const {
  const Texel& texel = texels[size_t(y) * width + x];
  Surface surface;
  if (texel.triangle == kEmpty) return surface;
  surface.kind = (texel.triangle & kGutterBit) ? Kind::Gutter : Kind::Covered;
  surface.triangle = texel.triangle & ~kGutterBit;
  const glm::vec2 b = glm::unpackHalf2x16(texel.barycentrics);
  surface.barycentrics = glm::vec3(1.0f - b.x - b.y, b.x, b.y);
  return surface;
}

Result<TexelSurfaceMap> buildTexelSurfaceMap(std::span<const glm::vec2> uvs,
                                             std::span<const uint32_t> indices, uint32_t width,
                                             uint32_t height, uint32_t gutterBandTexels) {
  DERMIS_TRY(validate(uvs, indices, width, height));
  TexelSurfaceMap map;
  map.width = width;
  map.height = height;
  map.texels.assign(size_t(width) * height, TexelSurfaceMap::Texel{});
  const uint32_t triangles = uint32_t(indices.size() / 3);
  // In index order, so a later triangle overwrites an earlier one where they overlap.
  for (uint32_t t = 0; t < triangles; ++t)
    rasterise(texelTriangle(uvs, &indices[size_t(t) * 3], width, height), t, map);
  fillGutter(map, uvs, indices, std::min(gutterBandTexels, std::max(width, height)));
  map.tiles = nonEmptyTiles(map);
  return map;
}

void dispatchTiles(rhi::CommandList& list, uint32_t tileCount) {
  if (tileCount == 0) return;
  list.dispatch(std::min(tileCount, kTileGroupsPerRow),
                (tileCount + kTileGroupsPerRow - 1) / kTileGroupsPerRow);
}

std::vector<uint32_t> everyTile(const TexelSurfaceMap& map) {
  std::vector<uint32_t> tiles;
  for (uint32_t ty = 0; ty < map.tilesY(); ++ty)
    for (uint32_t tx = 0; tx < map.tilesX(); ++tx) tiles.push_back(tx | ty << 16);
  return tiles;
}

Status writeTexelSurfaceMap(rhi::Device& device, const TexelSurfaceMap& map,
                            std::span<const uint32_t> indices, std::span<const uint32_t> tiles,
                            const TexelSurfaceMapBuffers& buffers) {
  DERMIS_TRY(device.writeBuffer(buffers.texels, 0, std::as_bytes(std::span(map.texels))));
  DERMIS_TRY(device.writeBuffer(buffers.triangles, 0, std::as_bytes(indices)));
  std::vector<uint32_t> counted(1 + tiles.size(), uint32_t(tiles.size()));
  std::copy(tiles.begin(), tiles.end(), counted.begin() + 1);
  DERMIS_TRY(device.writeBuffer(buffers.tiles, 0, std::as_bytes(std::span(counted))));
  return okStatus();
}

Result<GpuTexelSurfaceMap> GpuTexelSurfaceMap::upload(rhi::Device& device, const TexelSurfaceMap& map,
                                                      std::span<const uint32_t> indices,
                                                      const std::string& name, Tiles tiles) {
  if (indices.empty() || map.texels.size() != size_t(map.width) * map.height || map.texels.empty())
    return makeError(ErrorCode::InvalidArgument, MessageId::MeshEmpty,
                     "texel surface map '" + name + "': no texels or no triangles");
  GpuTexelSurfaceMap out;
  out.width = map.width;
  out.height = map.height;
  const std::vector<uint32_t> listed = tiles == Tiles::Every ? everyTile(map) : map.tiles;
  out.tileCount = uint32_t(listed.size());
  auto storage = [&](uint64_t bytes, const std::string& suffix) {
    return rhi::own(device, device.createBuffer({bytes, rhi::BufferUsage::Storage, name + suffix}));
  };
  DERMIS_ASSIGN_OR_RETURN(out.texels,
                          storage(TexelSurfaceMap::texelBytes(map.width, map.height), ".texel_surface_map"));
  DERMIS_ASSIGN_OR_RETURN(out.triangles,
                          storage(indices.size() * sizeof(uint32_t), ".texel_surface_map.triangles"));
  DERMIS_ASSIGN_OR_RETURN(
      out.tiles, storage(TexelSurfaceMap::tileListBytes(map.width, map.height), ".texel_surface_map.tiles"));
  DERMIS_TRY(writeTexelSurfaceMap(device, map, indices, listed, out.buffers()));
  return out;
}

}  // namespace dermis
