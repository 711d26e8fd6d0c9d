#include "model/poisson_disc.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace dermis {
namespace {

// Points live on an integer grid with the disc's radius at kUnit, so distances are exact int64 arithmetic and
// no floating-point rounding (contraction, library sqrt) can change which candidate wins.
constexpr int64_t kUnit = 32767;
// Mitchell's rule: the k-th new point is the best of kCandidatesPerPoint * k uniform candidates.
constexpr int64_t kCandidatesPerPoint = 32;

struct GridPoint {
  int64_t x, y;
};

uint64_t splitMix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// floor(sqrt(v)) exactly: the double estimate is corrected by integer comparisons.
int64_t integerSqrt(int64_t v) {
  auto r = int64_t(std::sqrt(double(v)));
  while (r * r > v) --r;
  while ((r + 1) * (r + 1) <= v) ++r;
  return r;
}

// A uniform point of the disc, by rejection from the square of 16-bit coordinates.
GridPoint candidate(uint64_t& state) {
  for (;;) {
    const uint64_t bits = splitMix64(state);
    const GridPoint p{int64_t(bits & 0xFFFF) - 32768, int64_t((bits >> 16) & 0xFFFF) - 32768};
    if (p.x * p.x + p.y * p.y <= kUnit * kUnit) return p;
  }
}

// Squared distance to the nearest point, or to the candidate's mirror image behind the rim: the rim counts as
// a neighbour at twice the distance to it, which keeps the rim from collecting points it has no neighbours
// beyond.
int64_t score(const GridPoint& c, const std::vector<GridPoint>& points) {
  const int64_t rim = 2 * (kUnit - integerSqrt(c.x * c.x + c.y * c.y));
  int64_t best = rim * rim;
  for (const GridPoint& p : points)
    best = std::min(best, (c.x - p.x) * (c.x - p.x) + (c.y - p.y) * (c.y - p.y));
  return best;
}

std::vector<PoissonTap> generate(uint32_t count) {
  uint64_t state = 0x5EEDB10Eull ^ count;  // a fixed seed per table: the same taps on every run
  std::vector<GridPoint> points{{0, 0}};   // the centre tap
  while (points.size() < count) {
    GridPoint best{};
    int64_t bestScore = -1;
    for (int64_t i = 0; i < kCandidatesPerPoint * int64_t(points.size()); ++i) {
      const GridPoint c = candidate(state);
      // Strictly greater: the first of equal candidates wins, deterministically.
      if (const int64_t s = score(c, points); s > bestScore) bestScore = s, best = c;
    }
    points.push_back(best);
  }
  std::vector<PoissonTap> taps;
  for (const GridPoint& p : points) {
    const glm::dvec2 offset(double(p.x) / double(kUnit), double(p.y) / double(kUnit));
    const double weight =
        std::exp(-glm::dot(offset, offset) / (2.0 * kPoissonFalloffSigma * kPoissonFalloffSigma));
    taps.push_back({glm::vec2(offset), float(weight)});
  }
  return taps;
}

}  // namespace

bool isPoissonTapCount(uint32_t taps) {
  return std::find(std::begin(kPoissonTapCounts), std::end(kPoissonTapCounts), taps) !=
         std::end(kPoissonTapCounts);
}

std::span<const PoissonTap> poissonDisc(uint32_t taps) {
  // Built on first use (thread-safe static initialisation); about three million integer distance tests in
  // all.
  static const std::array<std::vector<PoissonTap>, std::size(kPoissonTapCounts)> kTables = [] {
    std::array<std::vector<PoissonTap>, std::size(kPoissonTapCounts)> tables;
    for (size_t i = 0; i < tables.size(); ++i) tables[i] = generate(kPoissonTapCounts[i]);
    return tables;
  }();
  for (size_t i = 0; i < kTables.size(); ++i)
    if (kPoissonTapCounts[i] == taps) return kTables[i];
  return {};
}

}  // namespace dermis
