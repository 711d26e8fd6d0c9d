// The static texel -> surface map of a UV layout at one light-texture size: for every texel, the triangle
// whose surface point it lights and that point's barycentrics. Built once on the CPU per layout, size and
// subdivision level (the UVs never move when the mesh is posed), it lets TextureLightComputePass light the
// texture with one thread a texel instead of rasterising the mesh in UV space.
//
// Coverage follows the raster pass (TextureLightPass): texel (x, y) is centred at uv ((x + 0.5) / width,
// (y + 0.5) / height), row 0 at v = 0; both windings cover; a triangle covers the texels whose centres lie
// inside it after its UVs are snapped to 1/256 texel (the sub-texel precision of llvmpipe and lavapipe), a
// centre exactly on an edge counting for top and left edges only, as Vulkan's rule does with y along v
// (GL leaves the tie rule to the driver). Where triangles overlap in UV space the last in index order wins,
// as the raster pass's primitive-ordered writes do; triangles of zero area cover nothing. Barycentrics are
// those of the unsnapped UVs. (UVs more than about 128 map sides from the origin are clamped before
// snapping.)
//
// Gutter: a texel no triangle covers but within `gutterBandTexels` (Euclidean, texel centre to texel centre)
// of a covered one takes the nearest covered texel's triangle, with its own centre's barycentrics in that
// triangle (outside [0, 1]: the surface extrapolated past the chart), so lighting continues smoothly into
// the gutter and needs no dilation. Ties go to the nearer row, then the upper (smaller y) row, then the left
// texel. Texels farther out are empty.
//
// GPU layout: one uvec2 a texel in a storage buffer, row 0 first (the RHI has no integer texture formats, and
// a buffer indexes without a sampler): x is the triangle index, with kGutterBit set for gutter texels, or
// kEmpty; y packs barycentrics (b1, b2) of the triangle's second and third vertices as two IEEE halves
// (packHalf2x16; b0 = 1 - b1 - b2). Halves keep extrapolated gutter values and 11 significant bits, a
// position error of 1/2048 of a triangle's extent, against 12 bytes a texel for float barycentrics.
//
// Tiles: the kTile x kTile blocks of the map (the compute passes' group size) that hold a covered or gutter
// texel, in row-major order, each packed as tile x | tile y << 16. The passes dispatch one group per listed
// tile, so blocks of the layout that hold neither (most of a UV atlas's empty space) cost nothing. On the GPU
// the list follows its length: uint count, then count tiles (a dispatch grid of whole rows of groups may
// hold a few groups past the list, which read the count and return).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/result.h"
#include "dermis/rhi/owned.h"

namespace dermis {

struct TexelSurfaceMap {
  static constexpr uint32_t kEmpty = 0xFFFFFFFFu;
  static constexpr uint32_t kGutterBit = 0x80000000u;
  static constexpr uint32_t kMaxTriangles = kGutterBit - 1;  // triangle indices must stay below kGutterBit
  static constexpr uint32_t kMaxSide = 16384;
  static constexpr uint32_t kTile = 8;  // local_size_x and _y of the passes that read the map

  struct Texel {
    uint32_t triangle = kEmpty;  // index, | kGutterBit for gutter texels; kEmpty
    uint32_t barycentrics = 0;   // packHalf2x16(b1, b2)
  };
  static_assert(sizeof(Texel) == 8);

  enum class Kind : uint8_t { Covered, Gutter, Empty };
  struct Surface {
    Kind kind = Kind::Empty;
    uint32_t triangle = 0;
    glm::vec3 barycentrics{0.0f};  // (b0, b1, b2) as the shader decodes them
  };

  uint32_t width = 0, height = 0;
  std::vector<Texel> texels;    // width * height, row 0 first
  std::vector<uint32_t> tiles;  // the non-empty tiles, x | y << 16, row-major

  Surface decode(uint32_t x, uint32_t y) const;
  uint32_t tilesX() const { return (width + kTile - 1) / kTile; }
  uint32_t tilesY() const { return (height + kTile - 1) / kTile; }
  // Bytes of the GPU buffers for a map of that size (tileListBytes: every tile listed, the most a map holds).
  static uint64_t texelBytes(uint32_t width, uint32_t height) {
    return uint64_t(width) * height * sizeof(Texel);
  }
  static uint64_t tileListBytes(uint32_t width, uint32_t height) {
    return (1 + uint64_t((width + kTile - 1) / kTile) * ((height + kTile - 1) / kTile)) * sizeof(uint32_t);
  }
};

// Builds the map of the triangles `indices` (three a triangle) over `uvs`. Errors: a size of 0 or above
// kMaxSide (RendererSettings), an index past `uvs` or an index count not a multiple of 3
// (MeshIndexOutOfRange, MeshBadFace), more than kMaxTriangles triangles (MeshTooLarge), a non-finite UV
// (MeshNonFinite).
Result<TexelSurfaceMap> buildTexelSurfaceMap(std::span<const glm::vec2> uvs,
                                             std::span<const uint32_t> indices, uint32_t width,
                                             uint32_t height, uint32_t gutterBandTexels);

// What the compute passes bind of a map on the GPU (Storage buffers, read-only), wherever they live.
struct TexelSurfaceMapBuffers {
  rhi::BufferHandle texels;     // TexelSurfaceMap::Texel per texel
  rhi::BufferHandle triangles;  // three uint32 vertex indices a triangle
  rhi::BufferHandle tiles;      // the tile count, then TexelSurfaceMap::tiles
  uint32_t tileCount = 0;
};

// One group per listed tile, as texel_tiles.glsl counts them: rows of up to kGroupsPerRow groups (a grid's
// side is limited, the list may hold 2^22 tiles). dispatchTiles records it, nothing for an empty list.
inline constexpr uint32_t kTileGroupsPerRow = 256;
void dispatchTiles(rhi::CommandList& list, uint32_t tileCount);

// Writes `map`, the triangles' `indices` and the counted tile list into buffers of at least texelBytes,
// indices.size() * 4 and tileListBytes (device.writeBuffer: in queue order after earlier work).
// `tiles` is the list to write: map.tiles, or everyTile(map) to light every texel (a reference to compare
// the skipping against).
Status writeTexelSurfaceMap(rhi::Device& device, const TexelSurfaceMap& map,
                            std::span<const uint32_t> indices, std::span<const uint32_t> tiles,
                            const TexelSurfaceMapBuffers& buffers);
std::vector<uint32_t> everyTile(const TexelSurfaceMap& map);

// The map on the GPU in buffers of its own, with the triangles' vertex indices it refers to.
struct GpuTexelSurfaceMap {
  rhi::OwnedBuffer texels;
  rhi::OwnedBuffer triangles;
  rhi::OwnedBuffer tiles;
  uint32_t width = 0, height = 0;
  uint32_t tileCount = 0;

  // Lists map.tiles, or every tile with Tiles::Every. Errors: no texels or no triangles (MeshEmpty), and
  // the device's.
  enum class Tiles : uint8_t { NonEmpty, Every };
  static Result<GpuTexelSurfaceMap> upload(rhi::Device& device, const TexelSurfaceMap& map,
                                           std::span<const uint32_t> indices, const std::string& name,
                                           Tiles tiles = Tiles::NonEmpty);
  TexelSurfaceMapBuffers buffers() const { return {texels.get(), triangles.get(), tiles.get(), tileCount}; }
};

}  // namespace dermis
