// Stage 3 (paper §4): seed points of the Voronoi cells, as a function of the art rather than of
// its pixels, so that the same drawing at another resolution or render scale gets the same sites
// (scaled). Three parts, each in frame-height units:
//   - the cover field: a grid of kBlocksPerFrameHeight rows of blocks per frame height, anchored
//     at the frame's origin, the matte's cover of each block, interpolated between the blocks'
//     centres (cover_field.h). The object is where the field reaches one half, its edge that
//     level's contour. A soft matte's covers agree between resolutions to ~1e-3; a hard (binary)
//     matte drawn at two sizes is two mattes, its covers a few hundredths apart along its edges,
//     which moves the field's edge by a few hundredths of a block, never a whole block;
//   - candidates: a few per block, at positions hashed from (seed, layer, block, index), as many
//     as the disk radius asks (a hashed threshold for the last: a small change of the number adds
//     or drops a few candidates, never reshuffles them), each with a hashed priority, kept where
//     the field reaches its edge level;
//   - selection: disk passes (random sequential adsorption) over the island and its
//     surroundings alike: in priority order, a candidate is kept unless a kept one lies within
//     the disk radius, pass after pass with smaller disks until the count of candidates inside
//     (where the field reaches its edge level) is kept; those are the sites, the others only
//     blockers, with smaller disks (kOutsideDisk). Farthest-point fills what a narrow island
//     leaves short. The disks do not depend on where the edge runs but for the candidates that
//     an edge a little elsewhere puts on its other side, whose own disk shrinks or grows: a hard
//     matte drawn at another size changes the sites near those only, and the last one counted.
// The disk radius follows the count and the area the island holds of the blocks (the matte's
// cover: the same for a proxy, nearly for another resolution), in steps of 2^(1/8), so that a
// hard matte's area, a percent apart at two sizes, seldom gives two radii.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <string>

#include "cells/cover_field.h"
#include "cells/site_trace.h"
#include "crackfx/cells.h"
#include "crackfx/rng.h"

namespace crackfx {
namespace {

constexpr int kBlocksPerFrameHeight = kSiteBlocksPerFrameHeight;
constexpr double kCandidatesPerSite = 10;  // the pool the selection picks from, per site
constexpr double kMaxCandidatesPerBlock = 64;
constexpr double kEdgeWeight = 2.0;  // the edge keeps a site clear by half its disk
// A candidate outside the island (cover below the edge level, or another island's) takes part
// in the disk passes as a blocker, never a site, with a disk this share of an inside one's: the
// disks are laid over the island's surroundings as over the island, so a candidate that an edge
// drawn a little elsewhere puts on the other side changes its own disk only, and the smaller
// outside disks keep the sites next to the edge a little off it (cells there as big as others).
constexpr double kOutsideDisk = 0.25;
constexpr double kCentralFloor = 1.0 / 64;  // Central density never drops below this (of its peak)
// Random disks of diameter r fill a plane at 0.547 of its area (random sequential adsorption's
// jamming limit): about 0.70 / r^2 sites per unit area. A radius for the count at that packing
// leaves the first pass a little short (finite candidates, the edge), the next ones fill it.
constexpr double kDiskPacking = 0.70;
constexpr double kRadiusSteps = 8;           // disk radii per octave
constexpr double kRemainderStep = 1.0 / 32;  // of a site: islands' shares nearer are equal
constexpr std::array<double, 6> kDiskScales = {1.0, 0.9, 0.8, 0.7, 0.6, 0.5};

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

// Where the horizontal line at height y crosses the island's rings, left to right: inside
// between crossings 0 and 1, 2 and 3...
std::vector<double> rowCrossings(const Polygon& island, double y) {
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
  return xs;
}

// A point surely inside the island: the middle of the widest inside span of the horizontal line
// through the middle of its bounds (used when random candidates keep missing a sliver).
Vec2 interiorPoint(const Polygon& island) {
  const Box2 box = bounds(island);
  const double y = 0.5 * (box.min.y + box.max.y);
  const std::vector<double> xs = rowCrossings(island, y);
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

// Sites per island, proportional to its area (largest remainders), at least one each.
std::vector<int> shareByArea(const std::vector<double>& areas, int count) {
  double total = 0;
  for (double a : areas) total += a;
  std::vector<int> share(areas.size(), 0);
  std::vector<std::pair<double, int>> remainders;
  int given = 0;
  for (std::size_t k = 0; k < areas.size(); ++k) {
    const double exact = total > 0 ? count * areas[k] / total : double(count) / areas.size();
    share[k] = int(std::floor(exact));
    given += share[k];
    // Largest remainder first, ties by id; in steps of kRemainderStep, so that islands of one
    // size (three faces of a die) drawn at two resolutions are not told apart by rounding.
    const double remainder = std::floor((exact - share[k]) / kRemainderStep) * kRemainderStep;
    remainders.push_back({-remainder, int(k)});
  }
  std::sort(remainders.begin(), remainders.end());
  for (std::size_t r = 0; given < count && r < remainders.size(); ++r, ++given) {
    ++share[remainders[r].second];
  }
  for (int& s : share) s = std::max(s, 1);
  return share;
}

// The part of `ring` inside `box` (Sutherland-Hodgman: one pass per side of the box), as an
// area, canonical pixels^2.
double clippedArea(const Ring& ring, const Box2& box) {
  std::vector<Vec2> poly(ring.begin(), ring.end()), next;
  auto clip = [&](auto inside, auto cross) {
    next.clear();
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const Vec2 a = poly[k], b = poly[(k + 1) % poly.size()];
      const bool ia = inside(a), ib = inside(b);
      if (ia) next.push_back(a);
      if (ia != ib) next.push_back(cross(a, b));
    }
    poly.swap(next);
  };
  auto atX = [](double x) {
    return [x](Vec2 a, Vec2 b) { return Vec2{x, a.y + (x - a.x) * (b.y - a.y) / (b.x - a.x)}; };
  };
  auto atY = [](double y) {
    return [y](Vec2 a, Vec2 b) { return Vec2{a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y), y}; };
  };
  clip([&](Vec2 p) { return p.x >= box.min.x; }, atX(box.min.x));
  clip([&](Vec2 p) { return p.x <= box.max.x; }, atX(box.max.x));
  clip([&](Vec2 p) { return p.y >= box.min.y; }, atY(box.min.y));
  clip([&](Vec2 p) { return p.y <= box.max.y; }, atY(box.max.y));
  double twice = 0;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Vec2 a = poly[k], b = poly[(k + 1) % poly.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return 0.5 * std::fabs(twice);
}

// The blocks of one island, over its bounds grown by one block: the island's share of each, by
// its centre (one scanline per row) where no outline crosses it, else the exact area of the
// island in it; and what it holds of each (held).
class Blocks {
 public:
  Blocks(const Polygon& island, double frameHeight, const BlockCover* cover)
      : size_(frameHeight / kBlocksPerFrameHeight), cover_(cover) {
    const Box2 b = bounds(island);
    i0_ = int(std::floor(b.min.x / size_)) - 1;
    j0_ = int(std::floor(b.min.y / size_)) - 1;
    nx_ = int(std::floor(b.max.x / size_)) + 2 - i0_;
    ny_ = int(std::floor(b.max.y / size_)) + 2 - j0_;
    share_.assign(std::size_t(nx_) * ny_, 0.0);
    others_.assign(share_.size(), 0.0);
    std::vector<unsigned char> crossed(share_.size(), 0);
    markCrossed(island.outer, crossed);
    for (const Ring& hole : island.holes) markCrossed(hole, crossed);
    for (int j = 0; j < ny_; ++j) classifyRow(island, j, crossed);
  }
  int columns() const { return nx_; }
  int rows() const { return ny_; }
  // Blocks the outline crosses and their covered share (the others are wholly in or out).
  const std::vector<std::pair<std::array<int, 2>, double>>& crossings() const { return crossings_; }
  double share(int i, int j) const { return share_[std::size_t(j) * nx_ + i]; }
  // How much of block (i, j) is the island's, in blocks: the matte's cover, shared out by the
  // traced shares where other islands take part of the block too; without a cover, the
  // island's own share. A sum of these follows the art, not the blocks' inside or outside: a
  // block that flips at another resolution moves it by its rounding only.
  double held(int i, int j) const {
    const std::size_t k = std::size_t(j) * nx_ + i;
    if (cover_ == nullptr) return share_[k];
    if (!(share_[k] > 0)) return 0.0;
    const double matte = cover_->at(globalI(i), globalJ(j));
    return others_[k] > 0 ? matte * share_[k] / (share_[k] + others_[k]) : matte;
  }
  // Other islands' shares of block (i, j), in blocks.
  void setOthers(int i, int j, double share) { others_[std::size_t(j) * nx_ + i] = share; }
  // Global block indices (the grid is anchored at the frame's origin).
  int globalI(int i) const { return i0_ + i; }
  int globalJ(int j) const { return j0_ + j; }
  Vec2 corner(int i, int j) const { return {(i0_ + i) * size_, (j0_ + j) * size_}; }
  Vec2 centre(int i, int j) const { return corner(i, j) + Vec2{0.5 * size_, 0.5 * size_}; }
  Box2 box() const {
    Box2 b;
    b.extend(corner(0, 0));
    b.extend(corner(nx_, ny_));
    return b;
  }
  bool holds(Vec2 p) const {
    const Box2 b = box();
    return p.x >= b.min.x && p.x < b.max.x && p.y >= b.min.y && p.y < b.max.y;
  }
  double size() const { return size_; }

 private:
  void markCrossed(const Ring& ring, std::vector<unsigned char>& crossed) const {
    for (std::size_t k = 0, prev = ring.size() - 1; k < ring.size(); prev = k++) {
      const Vec2 a = ring[prev], b = ring[k];
      const int ia = column(std::min(a.x, b.x)), ib = column(std::max(a.x, b.x));
      const int ja = row(std::min(a.y, b.y)), jb = row(std::max(a.y, b.y));
      for (int j = ja; j <= jb; ++j) {
        for (int i = ia; i <= ib; ++i) crossed[std::size_t(j) * nx_ + i] = 1;
      }
    }
  }
  int column(double x) const { return std::clamp(int(std::floor(x / size_)) - i0_, 0, nx_ - 1); }
  int row(double y) const { return std::clamp(int(std::floor(y / size_)) - j0_, 0, ny_ - 1); }

  void classifyRow(const Polygon& island, int j, const std::vector<unsigned char>& crossed) {
    const std::vector<double> xs = rowCrossings(island, centre(0, j).y);
    for (int i = 0; i < nx_; ++i) {
      const std::size_t k = std::size_t(j) * nx_ + i;
      double share = 0;
      if (crossed[k] != 0) {
        share = coveredShare(island, i, j);
        crossings_.push_back({{globalI(i), globalJ(j)}, share});
      } else {
        const double x = centre(i, j).x;
        share = (std::upper_bound(xs.begin(), xs.end(), x) - xs.begin()) % 2 == 1 ? 1.0 : 0.0;
      }
      share_[k] = share;
    }
  }
  double coveredShare(const Polygon& island, int i, int j) const {
    Box2 box;
    box.extend(corner(i, j));
    box.extend(corner(i + 1, j + 1));
    double a = clippedArea(island.outer, box);
    for (const Ring& hole : island.holes) a -= clippedArea(hole, box);
    return a / (size_ * size_);
  }

  double size_;
  const BlockCover* cover_;
  int i0_ = 0, j0_ = 0, nx_ = 1, ny_ = 1;
  std::vector<double> share_;   // the island's share of each block
  std::vector<double> others_;  // the other islands' shares of it
  std::vector<std::pair<std::array<int, 2>, double>> crossings_;
};

// Each island learns the others' shares of the blocks it takes part of, to share out the
// matte's cover (Blocks::held). Returns every block's shares summed over the islands: the
// islands' own cover of the grid, for placement without a matte's (blocks left of or below the
// frame's origin left out).
BlockCover settleSharedBlocks(std::vector<Blocks>& islands) {
  std::map<std::pair<int, int>, double> total;  // block -> all islands' shares
  auto visit = [&](auto onBlock) {
    for (Blocks& b : islands) {
      for (int j = 0; j < b.rows(); ++j) {
        for (int i = 0; i < b.columns(); ++i) {
          if (b.share(i, j) > 0) onBlock(b, i, j, std::make_pair(b.globalI(i), b.globalJ(j)));
        }
      }
    }
  };
  visit([&](Blocks& b, int i, int j, std::pair<int, int> key) { total[key] += b.share(i, j); });
  visit([&](Blocks& b, int i, int j, std::pair<int, int> key) {
    b.setOthers(i, j, total[key] - b.share(i, j));
  });
  BlockCover own;
  for (const auto& [block, share] : total) {
    own.columns = std::max(own.columns, block.first + 1);
    own.rows = std::max(own.rows, block.second + 1);
  }
  own.cover.assign(std::size_t(own.columns) * std::size_t(own.rows), 0.0f);
  for (const auto& [block, share] : total) {
    if (block.first >= 0 && block.second >= 0) {
      own.cover[std::size_t(block.second) * own.columns + block.first] = float(share);
    }
  }
  return own;
}

// Which island of a layer a place belongs to: of the islands whose blocks hold it, the one whose
// outline holds it, else the nearest (ties by id). With one island, that one: a place's owner
// then never depends on the traced outline.
class Owners {
 public:
  Owners(const std::vector<Polygon>& islands, const std::vector<Blocks>& blocks)
      : islands_(islands), blocks_(blocks) {}
  int of(Vec2 p) const {
    if (islands_.size() == 1) return 0;
    int near = 0, only = -1;
    for (std::size_t k = 0; k < blocks_.size(); ++k) {
      if (blocks_[k].holds(p)) ++near, only = int(k);
    }
    if (near <= 1) return only;
    for (std::size_t k = 0; k < blocks_.size(); ++k) {
      if (blocks_[k].holds(p) && contains(islands_[k], p)) return int(k);
    }
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < blocks_.size(); ++k) {
      if (!blocks_[k].holds(p)) continue;
      const double d = distanceToBoundary(islands_[k], p);
      if (d < bestDistance) bestDistance = d, best = int(k);
    }
    return best;
  }

 private:
  const std::vector<Polygon>& islands_;
  const std::vector<Blocks>& blocks_;
};

struct Candidate {
  int blockI = 0, blockJ = 0, index = 0;  // its identity: global block, index in the block
  std::uint64_t key = 0;                  // the same, hashed with the layer (Site::key)
  std::uint64_t priority = 0;             // hashed: the order the disk passes visit it in
  Vec2 position;
  double weight = 1;   // sqrt of the density there
  double edge = 0;     // kEdgeWeight x distance to the island's edge (edgesOf)
  double radius = 0;   // the disk a site here keeps clear of other sites, canonical pixels
  bool inside = true;  // a place of the island's (else a blocker only: see candidates)
};

std::uint64_t blockKey(int layer, int i, int j) {
  return hashKey(std::uint64_t(layer), std::uint64_t(std::int64_t(i)),
                 std::uint64_t(std::int64_t(j)));
}

// A site's key from its block's and its index among the block's candidates (kNoCandidate for
// the one site of an island too small for any).
constexpr int kNoCandidate = -1;
std::uint64_t siteKey(std::uint64_t block, int index) {
  return hashKey(block, 0x73697465ull, std::uint64_t(std::int64_t(index)));  // "site"
}

// The island's area weighted by the density, in blocks: the sum of what it holds of each block
// (Blocks::held) times the density at the block's centre.
double heldDensity(const Blocks& blocks, const Density& density) {
  double total = 0;
  for (int j = 0; j < blocks.rows(); ++j) {
    for (int i = 0; i < blocks.columns(); ++i) {
      const double held = blocks.held(i, j);
      if (held > 0) total += held * density(blocks.centre(i, j));
    }
  }
  return total;
}

// The disk at density 1, in blocks, that random disks fill `held` blocks (heldDensity) with
// `count` sites at; in steps of 2^(1/kRadiusSteps), so that the rounding of the held area at
// two resolutions seldom gives two radii (and when it does, one step).
double diskRadius(double held, int count) {
  const double exact = std::sqrt(kDiskPacking * std::max(held, 1e-12) / count);
  return std::exp2(std::round(std::log2(exact) * kRadiusSteps) / kRadiusSteps);
}

// Blocks a disk of `radius` blocks reaches across, and one more.
int reachOf(double radius) {
  return int(std::ceil(radius)) + 1;
}

// The candidates of island `island` and its surroundings, block by block (rows, then columns,
// then index): about kCandidatesPerSite per site the disks of `radius` (blocks) hold, at hashed
// places in each block within reach of the island's blocks the cover reaches kEdgeCover in;
// inside where the cover field reaches kEdgeCover and the place is the island's. A cover a
// little different moves the candidates near the edge only from one side to the other.
std::vector<Candidate> candidates(const Blocks& blocks, const detail::CoverField& field,
                                  const BlockCover& cover, const Owners& owners, int island,
                                  int layer, double radius, const SiteParams& params,
                                  const Density& density) {
  std::vector<Candidate> out;
  const double perDensity = kCandidatesPerSite * kDiskPacking / (radius * radius);
  // Blocks within `reach` blocks of one of the island's blocks the cover reaches the edge level
  // in (a prefix count of those): places a site's disk may reach. Decided by the covers alone.
  const int reach = reachOf(radius);
  const int w = blocks.columns() + 4 * reach, h = blocks.rows() + 4 * reach;
  const int gi0 = blocks.globalI(0) - 2 * reach, gj0 = blocks.globalJ(0) - 2 * reach;
  std::vector<int> counts(std::size_t(w + 1) * std::size_t(h + 1), 0);
  auto at = [&](int i, int j) -> int& { return counts[std::size_t(j) * (w + 1) + i]; };
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const bool ownBlock =
          i >= 2 * reach && j >= 2 * reach && i < w - 2 * reach && j < h - 2 * reach;
      const bool in = ownBlock && cover.at(gi0 + i, gj0 + j) >= detail::kEdgeCover;
      at(i + 1, j + 1) = int(in) + at(i, j + 1) + at(i + 1, j) - at(i, j);
    }
  }
  const double size = blocks.size();
  for (int j = reach; j < h - reach; ++j) {
    for (int i = reach; i < w - reach; ++i) {
      if (at(i + reach + 1, j + reach + 1) - at(i - reach, j + reach + 1) -
              at(i + reach + 1, j - reach) + at(i - reach, j - reach) ==
          0) {
        continue;
      }
      const int bi = gi0 + i, bj = gj0 + j;
      const Vec2 corner{bi * size, bj * size};
      const double expectedCandidates = std::min(
          kMaxCandidatesPerBlock, perDensity * density(corner + Vec2{0.5 * size, 0.5 * size}));
      const std::uint64_t block = blockKey(layer, bi, bj);
      for (int k = 0; k < int(std::ceil(expectedCandidates)); ++k) {
        Rng rng(params.seed, kStreamSites, hashKey(block, 0x63616e64, std::uint64_t(k)));
        const double presence = rng.next01();
        const double u = rng.next01(), v = rng.next01();
        const double priority = rng.next01();
        if (k + presence >= expectedCandidates) continue;  // the last one by its fraction
        Candidate c;
        c.blockI = bi;
        c.blockJ = bj;
        c.index = k;
        c.key = siteKey(block, k);
        c.priority = std::uint64_t(priority * 9007199254740992.0);
        c.position = corner + Vec2{u * size, v * size};
        c.weight = std::sqrt(density(c.position));
        c.inside = field.at(c.position) >= detail::kEdgeCover && owners.of(c.position) == island;
        out.push_back(c);
      }
    }
  }
  return out;
}

// The island's edge near its blocks, for the farthest-point fill's scores: the cover field's
// contour and, with other islands, their outlines.
detail::SegmentGrid edgesOf(const Blocks& blocks, const detail::CoverField& field,
                            const std::vector<Polygon>& islands, int island) {
  const Box2 box = blocks.box();
  detail::SegmentGrid grid(box, 2 * blocks.size());
  const int i0 = blocks.globalI(0) - 1, j0 = blocks.globalJ(0) - 1;
  const int i1 = blocks.globalI(blocks.columns() - 1) + 1;
  const int j1 = blocks.globalJ(blocks.rows() - 1) + 1;
  for (const detail::Segment& s : field.edge(i0, j0, i1, j1)) grid.add(s);
  auto addRing = [&](const Ring& ring) {
    for (std::size_t k = 0, prev = ring.size() - 1; k < ring.size(); prev = k++) {
      const Vec2 a = ring[prev], b = ring[k];
      if (std::max(a.x, b.x) < box.min.x || std::min(a.x, b.x) > box.max.x ||
          std::max(a.y, b.y) < box.min.y || std::min(a.y, b.y) > box.max.y) {
        continue;
      }
      grid.add({a, b});
    }
  };
  for (std::size_t k = 0; k < islands.size(); ++k) {
    if (int(k) == island) continue;
    addRing(islands[k].outer);
    for (const Ring& hole : islands[k].holes) addRing(hole);
  }
  return grid;
}

void measureEdges(const detail::SegmentGrid& edges, std::vector<Candidate>& pool) {
  for (Candidate& c : pool) c.edge = kEdgeWeight * edges.nearest(c.position);
}

// Sites placed so far with the disks they keep clear, for the disk passes' test.
class DiskGrid {
 public:
  DiskGrid(const Box2& box, double cell, double largest)
      : box_(box), cell_(cell), largest_(largest) {
    nx_ = std::max(1, int(std::ceil((box.max.x - box.min.x) / cell)) + 1);
    ny_ = std::max(1, int(std::ceil((box.max.y - box.min.y) / cell)) + 1);
    buckets_.resize(std::size_t(nx_) * ny_);
  }
  void add(Vec2 p, double radius) {
    buckets_[index(cellX(p.x), cellY(p.y))].push_back({p, radius});
  }
  // Whether a site at p with disk `radius` lies within `scale` x the mean of its radius and a
  // placed site's of that site.
  bool crowded(Vec2 p, double radius, double scale) const {
    const double reach = 0.5 * scale * (radius + largest_);
    for (int j = cellY(p.y - reach); j <= cellY(p.y + reach); ++j) {
      for (int i = cellX(p.x - reach); i <= cellX(p.x + reach); ++i) {
        for (const auto& [q, r] : buckets_[index(i, j)]) {
          if (distance(p, q) < 0.5 * scale * (radius + r)) return true;
        }
      }
    }
    return false;
  }

 private:
  int cellX(double x) const { return std::clamp(int((x - box_.min.x) / cell_), 0, nx_ - 1); }
  int cellY(double y) const { return std::clamp(int((y - box_.min.y) / cell_), 0, ny_ - 1); }
  std::size_t index(int i, int j) const { return std::size_t(j) * nx_ + i; }
  Box2 box_;
  double cell_, largest_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<std::pair<Vec2, double>>> buckets_;
};

// Disk passes: the candidates in their hashed priority order, each kept unless one kept before
// it lies within (scale x) the mean of their radii; pass after pass with a smaller scale
// (kDiskScales) until `count` inside ones are kept (the picks; the outside ones kept only
// block). Whether a candidate is kept depends on the candidates near it only.
std::vector<int> selectByDisks(const std::vector<Candidate>& pool, int count, const Box2& box) {
  std::vector<int> order(pool.size());
  double largest = 0;
  for (std::size_t k = 0; k < pool.size(); ++k) {
    order[k] = int(k);
    largest = std::max(largest, pool[k].radius);
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const Candidate &ca = pool[std::size_t(a)], &cb = pool[std::size_t(b)];
    return ca.priority != cb.priority ? ca.priority < cb.priority : ca.key < cb.key;
  });
  std::vector<int> picks;
  if (pool.empty()) return picks;
  // Buckets a largest disk wide, never finer than 1/256 of the box (a bounded grid).
  const double extent = std::max(box.max.x - box.min.x, box.max.y - box.min.y);
  DiskGrid kept(box, std::max(largest, extent / 256), largest);
  std::vector<unsigned char> taken(pool.size(), 0);
  for (double scale : kDiskScales) {
    for (int k : order) {
      if (int(picks.size()) >= count) return picks;
      const Candidate& c = pool[std::size_t(k)];
      if (taken[std::size_t(k)] != 0) continue;
      if (kept.crowded(c.position, c.radius, scale)) continue;
      taken[std::size_t(k)] = 1;
      if (c.inside) picks.push_back(k);
      kept.add(c.position, c.radius);
    }
  }
  return picks;
}

// Farthest-point selection of candidates after `picks` up to `count`, lazily: a candidate's
// score only falls as sites are added, so a popped candidate whose fresh score still beats the
// best stale one is the true best (ties by index). For the islands the disk passes leave short
// (too narrow for the disks).
void fillFarthest(const std::vector<Candidate>& pool, int count, const Box2& box, double spacing,
                  std::vector<int>& picks) {
  using Entry = std::pair<double, int>;  // (score, -index): the greatest is the best
  SiteGrid placed(box, std::max(spacing, 1e-3));
  std::vector<unsigned char> taken(pool.size(), 0);
  for (int k : picks) {
    placed.add(pool[std::size_t(k)].position);
    taken[std::size_t(k)] = 1;
  }
  std::priority_queue<Entry> queue;
  for (std::size_t k = 0; k < pool.size(); ++k) {
    if (taken[k] == 0 && pool[k].inside) queue.push({pool[k].edge * pool[k].weight, -int(k)});
  }
  while (int(picks.size()) < count && !queue.empty()) {
    const Entry top = queue.top();
    queue.pop();
    const Candidate& c = pool[std::size_t(-top.second)];
    const Entry fresh{std::min(c.edge, placed.nearest(c.position)) * c.weight, top.second};
    if (!queue.empty() && fresh < queue.top()) {
      queue.push(fresh);
      continue;
    }
    picks.push_back(-top.second);
    placed.add(c.position);
  }
}

void traceIsland(const Polygon& island, int count, const Blocks& blocks, const BlockCover& cover,
                 const std::vector<Candidate>& pool, const std::vector<int>& picks,
                 detail::IslandSiteTrace& t) {
  t.count = count;
  t.area = area(island);
  const Density even{SiteDistribution::Even, 1.0, {}};
  t.heldArea = heldDensity(blocks, even) * blocks.size() * blocks.size();
  t.blockSize = blocks.size();
  for (int j = 0; j < blocks.rows(); ++j) {
    for (int i = 0; i < blocks.columns(); ++i) {
      const int gi = blocks.globalI(i), gj = blocks.globalJ(j);
      if (blocks.share(i, j) > 0 && cover.at(gi, gj) >= detail::kEdgeCover) {
        t.insideBlocks.push_back({gi, gj});
      }
    }
  }
  for (const auto& [block, share] : blocks.crossings()) {
    t.crossedBlocks.push_back(block);
    t.cover.push_back(share);
  }
  for (const Candidate& c : pool) {
    t.candidates.push_back({c.blockI, c.blockJ, c.index, c.key, c.position, c.edge});
  }
  t.picks = picks;
}

// The sites of island `k` of `islands`.
std::vector<Site> placeInIsland(const std::vector<Polygon>& islands, int k,
                                const std::vector<Blocks>& allBlocks, const BlockCover& cover,
                                int layer, int count, const SiteParams& params,
                                const Density& density, detail::IslandSiteTrace* trace) {
  const Polygon& island = islands[std::size_t(k)];
  const Blocks& blocks = allBlocks[std::size_t(k)];
  const detail::CoverField field(cover, blocks.size());
  const double radiusInBlocks = diskRadius(heldDensity(blocks, density), count);
  std::vector<Candidate> pool = candidates(blocks, field, cover, Owners(islands, allBlocks), k,
                                           layer, radiusInBlocks, params, density);
  measureEdges(edgesOf(blocks, field, islands, k), pool);  // for fillFarthest
  const double radius = radiusInBlocks * blocks.size();
  for (Candidate& c : pool) c.radius = radius / c.weight * (c.inside ? 1.0 : kOutsideDisk);
  Box2 box = blocks.box();
  const double grow = 2 * reachOf(radiusInBlocks) * blocks.size();
  box.extend(box.min - Vec2{grow, grow});
  box.extend(box.max + Vec2{grow, grow});
  std::vector<int> picks = selectByDisks(pool, count, box);
  const double spacing = std::sqrt(std::max(area(island), 1e-9) / count);
  fillFarthest(pool, count, box, 0.7 * spacing, picks);
  if (trace != nullptr) {
    traceIsland(island, count, blocks, cover, pool, picks, *trace);
    trace->radius = radius;
  }
  std::vector<Site> sites;
  for (int p : picks) sites.push_back({pool[std::size_t(p)].position, pool[std::size_t(p)].key});
  if (sites.empty()) {  // smaller than a block
    const Vec2 p = interiorPoint(island);
    const int i = int(std::floor(p.x / blocks.size())), j = int(std::floor(p.y / blocks.size()));
    sites.push_back({p, siteKey(blockKey(layer, i, j), kNoCandidate)});
  }
  // Numbered by place (bottom to top, then left to right), not by the order of the picks: two
  // picks of near-equal score may come in either order at another scale, the same two sites.
  std::sort(sites.begin(), sites.end(), [](const Site& a, const Site& b) {
    return a.position.y != b.position.y ? a.position.y < b.position.y : a.position.x < b.position.x;
  });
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

std::vector<Site> placeSites(const std::vector<Polygon>& islands, double frameHeight, int layer,
                             const SiteParams& params, const std::vector<Vec2>& impacts,
                             const BlockCover* cover) {
  return detail::placeSitesTraced(islands, frameHeight, layer, params, impacts, cover, nullptr);
}

std::vector<Site> detail::placeSitesTraced(const std::vector<Polygon>& islands, double frameHeight,
                                           int layer, const SiteParams& params,
                                           const std::vector<Vec2>& impacts,
                                           const BlockCover* cover,
                                           std::vector<IslandSiteTrace>* trace) {
  const Density density{params.distribution, params.falloff, impacts};
  if (trace != nullptr) trace->assign(islands.size(), {});
  if (cover != nullptr && cover->empty()) cover = nullptr;
  std::vector<Blocks> blocks;
  for (const Polygon& island : islands) blocks.emplace_back(island, frameHeight, cover);
  const BlockCover own = settleSharedBlocks(blocks);
  // Shared by the area each island holds of the blocks (the matte's cover where it has one),
  // not by its traced outline, whose sub-pixel shape follows the resolution.
  std::vector<double> areas;
  const Density even{SiteDistribution::Even, 1.0, {}};
  for (const Blocks& b : blocks) areas.push_back(heldDensity(b, even));
  const std::vector<int> share = shareByArea(areas, std::clamp(params.count, 1, kMaxSitesPerLayer));
  std::vector<Site> sites;
  for (std::size_t k = 0; k < islands.size(); ++k) {
    const auto island =
        placeInIsland(islands, int(k), blocks, cover != nullptr ? *cover : own, layer, share[k],
                      params, density, trace != nullptr ? &(*trace)[k] : nullptr);
    sites.insert(sites.end(), island.begin(), island.end());
  }
  return sites;
}

}  // namespace crackfx
