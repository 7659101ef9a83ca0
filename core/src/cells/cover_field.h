// The matte's cover as a function of the place, for site placement (sites.cpp): the site grid's
// block covers (site_grid.h) taken at the blocks' centres and interpolated between them. The
// object is where the field reaches kEdgeCover, and its edge is that level's contour. Both move
// continuously with the covers: a hard matte drawn at another size, whose covers differ by a few
// hundredths along its edge, moves that edge by a few hundredths of a block, and only what lies
// that near the edge changes, never a whole block.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "crackfx/geometry.h"
#include "crackfx/site_grid.h"

namespace crackfx::detail {

constexpr double kEdgeCover = 0.5;  // the field's level the object's edge runs along

using Segment = std::array<Vec2, 2>;

class CoverField {
 public:
  // `blockSize`: canonical pixels a block side. Keeps a reference to `cover`.
  CoverField(const BlockCover& cover, double blockSize) : cover_(cover), size_(blockSize) {}
  // The cover at p (canonical pixels): bilinear between the centres of the four blocks around it.
  double at(Vec2 p) const;
  // Whether the field may reach kEdgeCover in block (i, j): one of the blocks around it does.
  bool reaches(int i, int j) const;
  // The contour at kEdgeCover between the centres of blocks i0..i1, j0..j1 (marching squares,
  // linear along the sides; a saddle split by the mean of its four corners).
  std::vector<Segment> edge(int i0, int j0, int i1, int j1) const;

 private:
  const BlockCover& cover_;
  double size_;
};

// Segments on a uniform grid of buckets, for the distance to the nearest one.
class SegmentGrid {
 public:
  SegmentGrid(const Box2& box, double cell);
  void add(const Segment& s);
  // Distance to the nearest segment (infinite when there is none), searching rings of buckets
  // outward until no nearer one can exist.
  double nearest(Vec2 p) const;

 private:
  int cellX(double x) const;
  int cellY(double y) const;
  std::size_t index(int i, int j) const { return std::size_t(j) * std::size_t(nx_) + i; }
  Box2 box_;
  double cell_;
  int nx_ = 1, ny_ = 1;
  std::size_t count_ = 0;
  std::vector<std::vector<Segment>> buckets_;
};

}  // namespace crackfx::detail
