// Stage 3 (paper §4): seed points of the Voronoi cells. Best-candidate sampling (Mitchell): each
// new site is the best of a few random candidates inside the island, "best" being farthest from
// the sites already placed relative to the local spacing. That gives blue noise with exactly the
// requested count, in bounded time, whatever the shape.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "crackfx/cells.h"
#include "crackfx/rng.h"

namespace crackfx {
namespace {

constexpr int kCandidatesPerSite = 12;
constexpr int kAttemptsPerCandidate = 64;    // rejection tries for one candidate inside the island
constexpr double kMinSpacingFraction = 0.5;  // of the local spacing: closer candidates are refused
constexpr double kCentralFloor = 1.0 / 64;   // Central density never drops below this (of its peak)
constexpr double kDomainGrid = 8.0;          // canonical pixels: see samplingBox()

// The box candidates are drawn in: the island's bounds rounded out to a coarse canonical grid.
// The same object traced at another render scale has bounds a fraction of a pixel apart; on the
// grid they are (almost always) the same box, so the candidates and hence the sites are the same
// and a proxy render shows the full render's cracks.
Box2 samplingBox(const Polygon& island) {
  const Box2 b = bounds(island);
  Box2 q;
  q.extend({std::floor(b.min.x / kDomainGrid) * kDomainGrid,
            std::floor(b.min.y / kDomainGrid) * kDomainGrid});
  q.extend({std::ceil(b.max.x / kDomainGrid) * kDomainGrid,
            std::ceil(b.max.y / kDomainGrid) * kDomainGrid});
  return q;
}

// Fast inside test: a coarse grid over the island's bounds whose cells are classified once;
// only cells the outline crosses need the exact even-odd test.
class InsideGrid {
 public:
  explicit InsideGrid(const Polygon& island) : island_(island), box_(samplingBox(island)) {
    const double w = box_.max.x - box_.min.x, h = box_.max.y - box_.min.y;
    // Up to 64 x 64 cells, fewer for a small island (a speck needs no grid).
    const double divisions = std::clamp(std::ceil(std::max(w, h) / 4.0), 1.0, 64.0);
    const double cell = std::max(std::max(w, h) / divisions, 1e-6);
    nx_ = std::max(1, int(std::ceil(w / cell)));
    ny_ = std::max(1, int(std::ceil(h / cell)));
    cell_ = cell;
    state_.assign(std::size_t(nx_) * ny_, kUnknown);
    markRing(island.outer);
    for (const Ring& hole : island.holes) markRing(hole);
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        auto& s = state_[std::size_t(j) * nx_ + i];
        if (s == kUnknown) s = contains(island_, centre(i, j)) ? kIn : kOut;
      }
    }
  }
  const Box2& box() const { return box_; }
  bool inside(Vec2 p) const {
    const int i = std::clamp(int((p.x - box_.min.x) / cell_), 0, nx_ - 1);
    const int j = std::clamp(int((p.y - box_.min.y) / cell_), 0, ny_ - 1);
    const auto s = state_[std::size_t(j) * nx_ + i];
    return s == kBoundary ? contains(island_, p) : s == kIn;
  }

 private:
  enum : unsigned char { kUnknown, kIn, kOut, kBoundary };
  Vec2 centre(int i, int j) const {
    return {box_.min.x + (i + 0.5) * cell_, box_.min.y + (j + 0.5) * cell_};
  }
  // Conservative: every grid cell touched by a segment's bounding box.
  void markRing(const Ring& ring) {
    for (std::size_t k = 0, prev = ring.size() - 1; k < ring.size(); prev = k++) {
      const Vec2 a = ring[prev], b = ring[k];
      const int i0 = std::clamp(int((std::min(a.x, b.x) - box_.min.x) / cell_), 0, nx_ - 1);
      const int i1 = std::clamp(int((std::max(a.x, b.x) - box_.min.x) / cell_), 0, nx_ - 1);
      const int j0 = std::clamp(int((std::min(a.y, b.y) - box_.min.y) / cell_), 0, ny_ - 1);
      const int j1 = std::clamp(int((std::max(a.y, b.y) - box_.min.y) / cell_), 0, ny_ - 1);
      for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) state_[std::size_t(j) * nx_ + i] = kBoundary;
      }
    }
  }
  const Polygon& island_;
  Box2 box_;
  int nx_ = 1, ny_ = 1;
  double cell_ = 1;
  std::vector<unsigned char> state_;
};

// Relative site density: 1 for Even; for Central, halving every `falloff` pixels away from the
// nearest impact, with a floor so the far side of the object still gets (large) cells.
struct Density {
  SiteDistribution distribution;
  double falloff;
  std::vector<Vec2> impacts;
  double operator()(Vec2 p) const {
    if (distribution == SiteDistribution::Even || impacts.empty()) return 1.0;
    double d = std::numeric_limits<double>::infinity();
    for (Vec2 c : impacts) d = std::min(d, distance(p, c));
    return std::max(kCentralFloor, std::exp2(-d / falloff));
  }
};

// A uniform grid of placed sites for nearest-distance queries.
class SiteGrid {
 public:
  SiteGrid(const Box2& box, double cell) : box_(box), cell_(cell) {
    nx_ = std::max(1, int(std::ceil((box.max.x - box.min.x) / cell)) + 1);
    ny_ = std::max(1, int(std::ceil((box.max.y - box.min.y) / cell)) + 1);
    buckets_.resize(std::size_t(nx_) * ny_);
  }
  void add(Vec2 p) {
    buckets_[index(cellX(p), cellY(p))].push_back(p);
    ++count_;
  }
  // Distance to the nearest site, searching rings of cells outward until no nearer one can exist.
  double nearest(Vec2 p) const {
    if (count_ == 0) return std::numeric_limits<double>::infinity();
    const int ci = cellX(p), cj = cellY(p);
    double best = std::numeric_limits<double>::infinity();
    for (int r = 0; r <= std::max(nx_, ny_); ++r) {
      if (best < (r - 1) * cell_) break;
      for (int j = cj - r; j <= cj + r; ++j) {
        for (int i = ci - r; i <= ci + r; ++i) {
          if (std::max(std::abs(i - ci), std::abs(j - cj)) != r) continue;
          if (i < 0 || j < 0 || i >= nx_ || j >= ny_) continue;
          for (Vec2 q : buckets_[index(i, j)]) best = std::min(best, distance(p, q));
        }
      }
    }
    return best;
  }

 private:
  int cellX(Vec2 p) const { return std::clamp(int((p.x - box_.min.x) / cell_), 0, nx_ - 1); }
  int cellY(Vec2 p) const { return std::clamp(int((p.y - box_.min.y) / cell_), 0, ny_ - 1); }
  std::size_t index(int i, int j) const { return std::size_t(j) * nx_ + i; }
  Box2 box_;
  double cell_;
  int nx_ = 1, ny_ = 1;
  std::size_t count_ = 0;
  std::vector<std::vector<Vec2>> buckets_;
};

// A point surely inside the island: the middle of the widest inside span of the horizontal line
// through the middle of its bounds (used when random candidates keep missing a sliver).
Vec2 interiorPoint(const Polygon& island) {
  const Box2 box = bounds(island);
  const double y = 0.5 * (box.min.y + box.max.y);
  std::vector<double> xs;
  auto collect = [&](const Ring& ring) {
    for (std::size_t k = 0, prev = ring.size() - 1; k < ring.size(); prev = k++) {
      const Vec2 a = ring[prev], b = ring[k];
      if ((a.y > y) != (b.y > y)) xs.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
    }
  };
  collect(island.outer);
  for (const Ring& hole : island.holes) collect(hole);
  std::sort(xs.begin(), xs.end());
  Vec2 best = centroid(island);
  double widest = -1;
  for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
    if (xs[k + 1] - xs[k] > widest) {
      widest = xs[k + 1] - xs[k];
      best = {0.5 * (xs[k] + xs[k + 1]), y};
    }
  }
  return best;
}

// Sites per island, proportional to area (largest remainders), at least one each.
std::vector<int> shareByArea(const std::vector<Polygon>& islands, int count) {
  std::vector<double> areas;
  double total = 0;
  for (const Polygon& p : islands) {
    areas.push_back(std::max(0.0, area(p)));
    total += areas.back();
  }
  std::vector<int> share(islands.size(), 0);
  std::vector<std::pair<double, int>> remainders;
  int given = 0;
  for (std::size_t k = 0; k < islands.size(); ++k) {
    const double exact = total > 0 ? count * areas[k] / total : double(count) / islands.size();
    share[k] = int(std::floor(exact));
    given += share[k];
    remainders.push_back({-(exact - share[k]), int(k)});  // largest remainder first, ties by id
  }
  std::sort(remainders.begin(), remainders.end());
  for (std::size_t r = 0; given < count && r < remainders.size(); ++r, ++given) {
    ++share[remainders[r].second];
  }
  for (int& s : share) s = std::max(s, 1);
  return share;
}

// Mean density over the island, estimated on a fixed lattice (deterministic, cheap).
double meanDensity(const InsideGrid& inside, const Density& density) {
  if (density.distribution == SiteDistribution::Even || density.impacts.empty()) return 1.0;
  const Box2& b = inside.box();
  double sum = 0;
  int n = 0;
  for (int j = 0; j < 48; ++j) {
    for (int i = 0; i < 48; ++i) {
      const Vec2 p{b.min.x + (i + 0.5) / 48 * (b.max.x - b.min.x),
                   b.min.y + (j + 0.5) / 48 * (b.max.y - b.min.y)};
      if (!inside.inside(p)) continue;
      sum += density(p);
      ++n;
    }
  }
  return n > 0 ? sum / n : 1.0;
}

std::vector<Vec2> placeInIsland(const Polygon& island, int islandIndex, int layer, int count,
                                const SiteParams& params, const Density& density) {
  const InsideGrid inside(island);
  const Box2& box = inside.box();
  const double islandArea = std::max(area(island), 1e-9);
  // Spacing where the density is 1: area per site at the mean density.
  const double spacing1 = std::sqrt(islandArea * meanDensity(inside, density) / count);
  SiteGrid grid(box, std::max(0.7 * spacing1, 1e-3));  // the spacing at peak density
  std::vector<Vec2> sites;
  for (int s = 0; s < count; ++s) {
    Rng rng(params.seed, kStreamSites,
            hashKey(std::uint64_t(layer), std::uint64_t(islandIndex), std::uint64_t(s)));
    Vec2 best;
    double bestScore = -1;
    for (int c = 0;
         c < kCandidatesPerSite || (bestScore < kMinSpacingFraction && c < 4 * kCandidatesPerSite);
         ++c) {
      for (int attempt = 0; attempt < kAttemptsPerCandidate; ++attempt) {
        const Vec2 p{rng.range(box.min.x, box.max.x), rng.range(box.min.y, box.max.y)};
        if (!inside.inside(p)) continue;
        // Central: thin out candidates where the density is low, so sites gather at impacts.
        const double rho = density(p);
        if (rng.next01() >= rho) continue;
        const double score = grid.nearest(p) * std::sqrt(rho) / spacing1;
        if (score > bestScore) {
          bestScore = score;
          best = p;
        }
        break;
      }
    }
    if (bestScore < 0) {
      if (s > 0) break;  // a sliver the candidates cannot hit: fewer sites, never a hang
      best = interiorPoint(island);
    }
    sites.push_back(best);
    grid.add(best);
  }
  return sites;
}

}  // namespace

SiteParams defaultSiteParams() {
  return SiteParams();
}

Status validate(const SiteParams& p) {
  if (p.count < 1) {
    return Status::error("Cell Count is " + std::to_string(p.count) +
                         ": it must be at least 1 (the number of cells, hence pieces, per layer)");
  }
  if (p.count > kMaxSitesPerLayer) {
    return Status::error("Cell Count is " + std::to_string(p.count) + ": at most " +
                         std::to_string(kMaxSitesPerLayer) +
                         " cells per layer are supported; lower Cell Count");
  }
  if (!std::isfinite(p.falloff) || p.falloff <= 0) {
    return Status::error("Central Falloff must be a positive number of pixels");
  }
  return Status::success();
}

std::vector<Vec2> placeSites(const std::vector<Polygon>& islands, int layer,
                             const SiteParams& params, const std::vector<Vec2>& impacts) {
  const Density density{params.distribution, params.falloff, impacts};
  const std::vector<int> share =
      shareByArea(islands, std::clamp(params.count, 1, kMaxSitesPerLayer));
  std::vector<Vec2> sites;
  for (std::size_t k = 0; k < islands.size(); ++k) {
    const auto island = placeInIsland(islands[k], int(k), layer, share[k], params, density);
    sites.insert(sites.end(), island.begin(), island.end());
  }
  return sites;
}

}  // namespace crackfx
