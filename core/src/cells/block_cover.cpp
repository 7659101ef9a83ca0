// The site grid's block covers (cells.h): an exact box integral of the matte's pixels over each
// block, in double, so that where blocks fall on pixel boundaries (a frame height a multiple of
// 64 pixels) two resolutions of the same box-filtered art give the same sums to the last bit
// of their own samples. And the field between the blocks' centres (cover_field.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "cells/cover_field.h"
#include "crackfx/site_grid.h"

namespace crackfx {
namespace {

// Splits the pixel [p, p + 1) among the blocks of `size` pixels it overlaps: calls
// add(block, share of the pixel).
template <typename Add>
void splitPixel(int p, double size, int blocks, Add add) {
  double from = p;
  const double to = p + 1.0;
  while (from < to) {
    const int b = int(std::floor(from / size));
    const double end = std::min(to, (b + 1) * size);
    if (b >= 0 && b < blocks) add(b, end - from);
    if (!(end > from)) break;  // a block boundary within rounding of `from`
    from = end;
  }
}

}  // namespace

BlockCover blockCover(const Image& matte) {
  return blockCover(matte, double(matte.height));
}

BlockCover blockCover(const Image& matte, double frameRows) {
  BlockCover out;
  if (matte.empty() || matte.channels < 1 || !(frameRows > 0)) return out;
  const double size = frameRows / kSiteBlocksPerFrameHeight;  // pixels a block side
  out.rows = kSiteBlocksPerFrameHeight;
  out.columns = int(std::ceil((matte.x0 + matte.width) / size));
  std::vector<double> sums(std::size_t(out.columns) * out.rows, 0.0);
  std::vector<double> row(std::size_t(out.columns), 0.0);
  for (int y = 0; y < matte.height; ++y) {
    std::fill(row.begin(), row.end(), 0.0);
    const float* in = matte.row(y);
    for (int x = 0; x < matte.width; ++x) {
      const double v = in[std::size_t(x) * matte.channels];
      if (v == 0.0) continue;
      splitPixel(matte.x0 + x, size, out.columns, [&](int i, double w) { row[i] += w * v; });
    }
    splitPixel(matte.y0 + y, size, out.rows, [&](int j, double w) {
      double* dst = sums.data() + std::size_t(j) * out.columns;
      for (int i = 0; i < out.columns; ++i) dst[i] += w * row[i];
    });
  }
  out.cover.resize(sums.size());
  for (std::size_t k = 0; k < sums.size(); ++k) out.cover[k] = float(sums[k] / (size * size));
  return out;
}

namespace detail {

double CoverField::at(Vec2 p) const {
  const double u = p.x / size_ - 0.5, v = p.y / size_ - 0.5;
  const int i = int(std::floor(u)), j = int(std::floor(v));
  const double fu = u - i, fv = v - j;
  const double below = (1 - fu) * cover_.at(i, j) + fu * cover_.at(i + 1, j);
  const double above = (1 - fu) * cover_.at(i, j + 1) + fu * cover_.at(i + 1, j + 1);
  return (1 - fv) * below + fv * above;
}

bool CoverField::reaches(int i, int j) const {
  for (int dj = -1; dj <= 1; ++dj) {
    for (int di = -1; di <= 1; ++di) {
      if (cover_.at(i + di, j + dj) >= kEdgeCover) return true;
    }
  }
  return false;
}

std::vector<Segment> CoverField::edge(int i0, int j0, int i1, int j1) const {
  std::vector<Segment> out;
  auto centre = [&](int i, int j) { return Vec2{(i + 0.5) * size_, (j + 0.5) * size_}; };
  for (int j = j0; j < j1; ++j) {
    for (int i = i0; i < i1; ++i) {
      // Corners counter-clockwise from the bottom left, and the sides after each.
      const std::array<std::array<int, 2>, 4> corner = {
          {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
      std::array<double, 4> v{};
      for (int k = 0; k < 4; ++k) v[k] = cover_.at(corner[k][0], corner[k][1]);
      std::array<Vec2, 4> cross{};
      std::array<bool, 4> crossed{};
      int crossings = 0;
      for (int k = 0; k < 4; ++k) {
        const int n = (k + 1) % 4;
        crossed[k] = (v[k] >= kEdgeCover) != (v[n] >= kEdgeCover);
        if (!crossed[k]) continue;
        const double t = (kEdgeCover - v[k]) / (v[n] - v[k]);
        const Vec2 a = centre(corner[k][0], corner[k][1]), b = centre(corner[n][0], corner[n][1]);
        cross[k] = a + (b - a) * t;
        ++crossings;
      }
      if (crossings == 2) {
        Segment s{};
        int found = 0;
        for (int k = 0; k < 4; ++k) {
          if (crossed[k]) s[std::size_t(found++)] = cross[k];
        }
        out.push_back(s);
      } else if (crossings == 4) {
        // A saddle: the sides meet around the corners on the other side of the mean from it.
        const bool centreIn = 0.25 * (v[0] + v[1] + v[2] + v[3]) >= kEdgeCover;
        if (centreIn == (v[0] >= kEdgeCover)) {
          out.push_back({cross[0], cross[1]});  // around the bottom-right corner
          out.push_back({cross[2], cross[3]});  // around the top-left one
        } else {
          out.push_back({cross[3], cross[0]});  // around the bottom-left corner
          out.push_back({cross[1], cross[2]});  // around the top-right one
        }
      }
    }
  }
  return out;
}

namespace {

double distanceToSegment(Vec2 p, const Segment& s) {
  const Vec2 d = s[1] - s[0];
  const double len2 = dot(d, d);
  const double t = len2 > 0 ? std::clamp(dot(p - s[0], d) / len2, 0.0, 1.0) : 0.0;
  return distance(p, s[0] + d * t);
}

}  // namespace

SegmentGrid::SegmentGrid(const Box2& box, double cell) : box_(box), cell_(cell) {
  nx_ = std::max(1, int(std::ceil((box.max.x - box.min.x) / cell)) + 1);
  ny_ = std::max(1, int(std::ceil((box.max.y - box.min.y) / cell)) + 1);
  buckets_.resize(std::size_t(nx_) * std::size_t(ny_));
}

int SegmentGrid::cellX(double x) const {
  return std::clamp(int((x - box_.min.x) / cell_), 0, nx_ - 1);
}
int SegmentGrid::cellY(double y) const {
  return std::clamp(int((y - box_.min.y) / cell_), 0, ny_ - 1);
}

void SegmentGrid::add(const Segment& s) {
  const int i0 = cellX(std::min(s[0].x, s[1].x)), i1 = cellX(std::max(s[0].x, s[1].x));
  const int j0 = cellY(std::min(s[0].y, s[1].y)), j1 = cellY(std::max(s[0].y, s[1].y));
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) buckets_[index(i, j)].push_back(s);
  }
  ++count_;
}

double SegmentGrid::nearest(Vec2 p) const {
  double best = std::numeric_limits<double>::infinity();
  if (count_ == 0) return best;
  const int ci = cellX(p.x), cj = cellY(p.y);
  for (int r = 0; r <= std::max(nx_, ny_); ++r) {
    if (best < (r - 1) * cell_) break;
    for (int j = cj - r; j <= cj + r; ++j) {
      if (j < 0 || j >= ny_) continue;
      // The ring's cells of this row: all of it on its top and bottom, its two ends between.
      const bool edgeRow = j == cj - r || j == cj + r;
      for (int i = ci - r; i <= ci + r; i += edgeRow || r == 0 ? 1 : 2 * r) {
        if (i < 0 || i >= nx_) continue;
        for (const Segment& s : buckets_[index(i, j)])
          best = std::min(best, distanceToSegment(p, s));
      }
    }
  }
  return best;
}

}  // namespace detail
}  // namespace crackfx
