// The texel -> surface map's CPU build (passes/texel_surface_map.h) against a brute-force search: every texel
// centre tested against every triangle in double precision, coverage, the overlap and tie rules, the gutter's
// nearest-texel choice and extrapolated barycentrics, and the errors.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "dermis/default_scene.h"
#include "dermis/subdiv.h"
#include "passes/texel_surface_map.h"

namespace dermis {
namespace {

using Kind = TexelSurfaceMap::Kind;

RenderMesh refinedHead(uint32_t level) {
  const ControlMesh cage = makeDefaultHeadCage();
  SubdivOptions options;
  options.level = level;
  auto topology = refine(cage, options);
  EXPECT_TRUE(topology.ok()) << topology.error().describe();
  if (!topology.ok()) return {};
  auto mesh = evaluate(topology.value(), cage.positions, cage.uvs);
  EXPECT_TRUE(mesh.ok()) << mesh.error().describe();
  return mesh.ok() ? mesh.value() : RenderMesh{};
}

struct TexelCorners {
  glm::dvec2 c[3];
};

TexelCorners cornersOf(const RenderMesh& mesh, uint32_t triangle, uint32_t width, uint32_t height) {
  TexelCorners out;
  for (int k = 0; k < 3; ++k) {
    const glm::vec2 uv = mesh.uvs[mesh.indices[size_t(triangle) * 3 + k]];
    out.c[k] = glm::dvec2(double(uv.x) * width, double(uv.y) * height);
  }
  return out;
}

glm::dvec3 barycentrics(const TexelCorners& t, glm::dvec2 p) {
  const glm::dvec2 e1 = t.c[1] - t.c[0], e2 = t.c[2] - t.c[0], d = p - t.c[0];
  const double area = e1.x * e2.y - e1.y * e2.x;
  const double b1 = (d.x * e2.y - d.y * e2.x) / area, b2 = (e1.x * d.y - e1.y * d.x) / area;
  return {1.0 - b1 - b2, b1, b2};
}

// Distance in texels from p to the nearest edge of the triangle, negative outside it.
double signedEdgeDistance(const TexelCorners& t, glm::dvec2 p) {
  const glm::dvec2 e1 = t.c[1] - t.c[0], e2 = t.c[2] - t.c[0];
  const double orientation = (e1.x * e2.y - e1.y * e2.x) > 0 ? 1.0 : -1.0;
  double nearest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const glm::dvec2 a = t.c[k], b = t.c[(k + 1) % 3], e = b - a, d = p - a;
    nearest = std::min(nearest, orientation * (e.x * d.y - e.y * d.x) / glm::length(e));
  }
  return nearest;
}

struct BruteForce {
  bool ambiguous = false;  // the centre lies within the snapping's reach of an edge of some triangle
  int64_t triangle = -1;   // the last triangle in index order that holds the centre
};

BruteForce bruteForce(const RenderMesh& mesh, uint32_t width, uint32_t height, uint32_t x, uint32_t y) {
  // Snapping moves a corner by at most half of 1/256 texel; a margin of 1/64 texel is well clear of it.
  constexpr double kMargin = 1.0 / 64.0;
  const glm::dvec2 p(x + 0.5, y + 0.5);
  BruteForce out;
  for (uint32_t t = 0; t < mesh.triangleCount(); ++t) {
    const TexelCorners corners = cornersOf(mesh, t, width, height);
    const glm::dvec2 e1 = corners.c[1] - corners.c[0], e2 = corners.c[2] - corners.c[0];
    if (e1.x * e2.y - e1.y * e2.x == 0.0) continue;
    const double distance = signedEdgeDistance(corners, p);
    if (std::abs(distance) < kMargin) out.ambiguous = true;
    if (distance > 0.0) out.triangle = t;
  }
  return out;
}

TEST(TexelSurfaceMap, CoveredTexelsMatchABruteForcePointInTriangleSearch) {
  const RenderMesh mesh = refinedHead(1);
  constexpr uint32_t kWidth = 160, kHeight = 112;  // non-square catches swapped axes
  auto built = buildTexelSurfaceMap(mesh.uvs, mesh.indices, kWidth, kHeight, 0);
  ASSERT_TRUE(built.ok()) << built.error().describe();
  const TexelSurfaceMap& map = built.value();
  ASSERT_EQ(map.texels.size(), size_t(kWidth) * kHeight);
  size_t covered = 0, ambiguous = 0, wrong = 0;
  double worstBarycentric = 0.0;
  for (uint32_t y = 0; y < kHeight; ++y) {
    for (uint32_t x = 0; x < kWidth; ++x) {
      const BruteForce expected = bruteForce(mesh, kWidth, kHeight, x, y);
      const TexelSurfaceMap::Surface surface = map.decode(x, y);
      if (expected.ambiguous) {
        ++ambiguous;
        continue;
      }
      EXPECT_NE(surface.kind, Kind::Gutter) << "no gutter with a band of 0";
      if (expected.triangle < 0) {
        wrong += surface.kind != Kind::Empty;
        continue;
      }
      ++covered;
      if (surface.kind != Kind::Covered || surface.triangle != uint32_t(expected.triangle)) {
        ++wrong;
        continue;
      }
      const glm::dvec3 b =
          barycentrics(cornersOf(mesh, surface.triangle, kWidth, kHeight), {x + 0.5, y + 0.5});
      for (int k = 0; k < 3; ++k)
        worstBarycentric = std::max(worstBarycentric, std::abs(double(surface.barycentrics[k]) - b[k]));
    }
  }
  EXPECT_EQ(wrong, 0u);
  EXPECT_GT(covered, size_t(kWidth) * kHeight / 3);
  EXPECT_LT(ambiguous, covered / 20) << "the margin should leave most texels decided";
  // Halves keep 11 significant bits: b1 and b2 are within 2^-11 of exact, b0 = 1 - b1 - b2 within twice that.
  EXPECT_LE(worstBarycentric, 2.0 / 2048.0);
}

// Every uncovered texel against the exact nearest covered texel, found by scanning the whole map.
TEST(TexelSurfaceMap, GutterTexelsTakeTheNearestCoveredTexelsTriangleExtrapolated) {
  const RenderMesh mesh = refinedHead(1);
  constexpr uint32_t kWidth = 128, kHeight = 96, kBand = 5;
  auto banded = buildTexelSurfaceMap(mesh.uvs, mesh.indices, kWidth, kHeight, kBand);
  auto plain = buildTexelSurfaceMap(mesh.uvs, mesh.indices, kWidth, kHeight, 0);
  ASSERT_TRUE(banded.ok() && plain.ok());
  size_t gutter = 0, wrong = 0;
  double worstBarycentric = 0.0;
  for (uint32_t y = 0; y < kHeight; ++y) {
    for (uint32_t x = 0; x < kWidth; ++x) {
      const TexelSurfaceMap::Surface chart = plain->decode(x, y), surface = banded->decode(x, y);
      if (chart.kind == Kind::Covered) {
        wrong += surface.kind != Kind::Covered || surface.triangle != chart.triangle ||
                 banded->texels[size_t(y) * kWidth + x].barycentrics !=
                     plain->texels[size_t(y) * kWidth + x].barycentrics;
        continue;
      }
      int64_t nearest = std::numeric_limits<int64_t>::max();
      std::vector<uint32_t> nearestTriangles;
      for (uint32_t sy = 0; sy < kHeight; ++sy)
        for (uint32_t sx = 0; sx < kWidth; ++sx) {
          const TexelSurfaceMap::Surface source = plain->decode(sx, sy);
          if (source.kind != Kind::Covered) continue;
          const int64_t dx = int64_t(sx) - x, dy = int64_t(sy) - y, d = dx * dx + dy * dy;
          if (d < nearest) nearest = d, nearestTriangles.clear();
          if (d == nearest) nearestTriangles.push_back(source.triangle);
        }
      if (nearest > int64_t(kBand) * kBand) {
        wrong += surface.kind != Kind::Empty;
        continue;
      }
      ++gutter;
      if (surface.kind != Kind::Gutter || std::find(nearestTriangles.begin(), nearestTriangles.end(),
                                                    surface.triangle) == nearestTriangles.end()) {
        ++wrong;
        continue;
      }
      const glm::dvec3 b =
          barycentrics(cornersOf(mesh, surface.triangle, kWidth, kHeight), {x + 0.5, y + 0.5});
      // Halves round b1 and b2 to 11 significant bits, so b0 = 1 - b1 - b2 is within 2^-10 of the larger.
      const double scale = std::max({1.0, std::abs(b[0]), std::abs(b[1]), std::abs(b[2])});
      for (int k = 0; k < 3; ++k)
        worstBarycentric =
            std::max(worstBarycentric, std::abs(double(surface.barycentrics[k]) - b[k]) / scale);
    }
  }
  EXPECT_EQ(wrong, 0u);
  EXPECT_GT(gutter, 500u);
  EXPECT_LE(worstBarycentric, 2.0 / 2048.0);
}

// Two triangles covering the same texels: the later in index order wins, whatever their winding, and the
// build is deterministic.
TEST(TexelSurfaceMap, OverlappingTrianglesResolveToTheLaterOneDeterministically) {
  const std::vector<glm::vec2> uvs = {{0.1f, 0.1f},  {0.9f, 0.15f}, {0.5f, 0.9f},
                                      {0.05f, 0.2f}, {0.95f, 0.3f}, {0.4f, 0.95f}};
  const std::vector<uint32_t> forward = {0, 1, 2, 3, 5, 4}, backward = {3, 5, 4, 0, 1, 2};
  auto a = buildTexelSurfaceMap(uvs, forward, 64, 64, 3);
  auto again = buildTexelSurfaceMap(uvs, forward, 64, 64, 3);
  auto b = buildTexelSurfaceMap(uvs, backward, 64, 64, 3);
  ASSERT_TRUE(a.ok() && again.ok() && b.ok());
  size_t overlap = 0;
  for (uint32_t y = 0; y < 64; ++y)
    for (uint32_t x = 0; x < 64; ++x) {
      EXPECT_EQ(a->texels[y * 64 + x].triangle, again->texels[y * 64 + x].triangle);
      EXPECT_EQ(a->texels[y * 64 + x].barycentrics, again->texels[y * 64 + x].barycentrics);
      const TexelSurfaceMap::Surface first = a->decode(x, y), second = b->decode(x, y);
      if (first.kind != Kind::Covered || second.kind != Kind::Covered) continue;
      // Geometric triangle (0, 1, 2) is index 0 forward and 1 backward, (3, 5, 4) the other way round: texels
      // only one of them holds have indices 0 and 1, texels both hold index 1 (the later) in both orders.
      if (first.triangle == 1u && second.triangle == 1u)
        ++overlap;
      else
        EXPECT_EQ(first.triangle + second.triangle, 1u) << x << ", " << y;
    }
  EXPECT_GT(overlap, 500u);
}

// A quad split along its diagonal, with its corners on texel corners: every centre on the shared diagonal is
// covered by exactly one triangle (no holes), and the axis-aligned outer edges through texel centres follow
// the top-left rule.
TEST(TexelSurfaceMap, SharedEdgesThroughTexelCentresLeaveNoHoles) {
  constexpr uint32_t kSize = 16;
  // Corners at texel centres 2 and 13 along both axes: the outer edges run through centres.
  const float lo = 2.5f / kSize, hi = 13.5f / kSize;
  const std::vector<glm::vec2> uvs = {{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}};
  for (const std::vector<uint32_t>& indices :
       {std::vector<uint32_t>{0, 1, 2, 0, 2, 3}, std::vector<uint32_t>{0, 2, 1, 0, 3, 2}}) {
    auto built = buildTexelSurfaceMap(uvs, indices, kSize, kSize, 0);
    ASSERT_TRUE(built.ok());
    for (uint32_t y = 0; y < kSize; ++y)
      for (uint32_t x = 0; x < kSize; ++x) {
        // Top (y = 2) and left (x = 2) edges are in, bottom (y = 13) and right (x = 13) out.
        const bool inside = x >= 2 && x < 13 && y >= 2 && y < 13;
        EXPECT_EQ(built->decode(x, y).kind, inside ? Kind::Covered : Kind::Empty) << x << ", " << y;
      }
  }
}

// The tile list is exactly the 8 x 8 tiles (partial ones at the right and bottom edges included) holding a
// covered or gutter texel, row-major; everyTile lists them all.
TEST(TexelSurfaceMap, TilesListExactlyTheBlocksWithACoveredOrGutterTexel) {
  const RenderMesh mesh = refinedHead(1);
  constexpr uint32_t kWidth = 404, kHeight = 300, kBand = 2;  // not multiples of the tile
  auto map = buildTexelSurfaceMap(mesh.uvs, mesh.indices, kWidth, kHeight, kBand);
  ASSERT_TRUE(map.ok()) << map.error().describe();
  constexpr uint32_t kTile = TexelSurfaceMap::kTile;
  ASSERT_EQ(map->tilesX(), (kWidth + kTile - 1) / kTile);
  ASSERT_EQ(map->tilesY(), (kHeight + kTile - 1) / kTile);
  std::vector<uint32_t> expected;
  for (uint32_t ty = 0; ty < map->tilesY(); ++ty)
    for (uint32_t tx = 0; tx < map->tilesX(); ++tx) {
      bool filled = false;
      for (uint32_t y = ty * kTile; y < (ty + 1) * kTile && y < kHeight; ++y)
        for (uint32_t x = tx * kTile; x < (tx + 1) * kTile && x < kWidth; ++x)
          filled = filled || map->decode(x, y).kind != Kind::Empty;
      if (filled) expected.push_back(tx | ty << 16);
    }
  EXPECT_EQ(map->tiles, expected);
  EXPECT_LT(map->tiles.size(), size_t(map->tilesX()) * map->tilesY()) << "the layout leaves tiles empty";
  EXPECT_GT(map->tiles.size(), 0u);
  EXPECT_EQ(everyTile(*map).size(), size_t(map->tilesX()) * map->tilesY());
  EXPECT_EQ(TexelSurfaceMap::tileListBytes(kWidth, kHeight), (1 + uint64_t(51) * 38) * 4);
}

TEST(TexelSurfaceMap, InvalidInputIsAnError) {
  const std::vector<glm::vec2> uvs = {{0, 0}, {1, 0}, {0, 1}};
  const std::vector<uint32_t> triangle = {0, 1, 2};
  auto code = [](const Result<TexelSurfaceMap>& r) {
    return r.ok() ? MessageId(0) : MessageId(r.error().id);
  };
  EXPECT_EQ(code(buildTexelSurfaceMap(uvs, triangle, 0, 4, 0)), MessageId::RendererSettings);
  EXPECT_EQ(code(buildTexelSurfaceMap(uvs, triangle, 4, TexelSurfaceMap::kMaxSide + 1, 0)),
            MessageId::RendererSettings);
  EXPECT_EQ(code(buildTexelSurfaceMap(uvs, {}, 4, 4, 0)), MessageId::MeshEmpty);
  EXPECT_EQ(code(buildTexelSurfaceMap(uvs, std::vector<uint32_t>{0, 1}, 4, 4, 0)), MessageId::MeshBadFace);
  EXPECT_EQ(code(buildTexelSurfaceMap(uvs, std::vector<uint32_t>{0, 1, 3}, 4, 4, 0)),
            MessageId::MeshIndexOutOfRange);
  const std::vector<glm::vec2> nan = {{0, 0}, {std::numeric_limits<float>::quiet_NaN(), 0}, {0, 1}};
  EXPECT_EQ(code(buildTexelSurfaceMap(nan, triangle, 4, 4, 0)), MessageId::MeshNonFinite);
  EXPECT_TRUE(buildTexelSurfaceMap(uvs, triangle, 4, 4, 0).ok());
}

}  // namespace
}  // namespace dermis
