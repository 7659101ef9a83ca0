// Synthetic inputs for the fragment, release and simulation tests and the simulation benchmark:
// cells made by hand (squares, hexagons, a Voronoi-like tiling by half-plane clipping), with no
// dependency on the crack model's own cell code.
#pragma once

#include <cmath>
#include <vector>

#include "crackfx/camera.h"
#include "crackfx/cells.h"
#include "crackfx/fragments.h"
#include "crackfx/layers.h"
#include "crackfx/rng.h"
#include "crackfx/simulation.h"
#include "fragments/release.h"

namespace crackfx::fixtures {

inline Cell makeCell(int id, int layer, Ring outer, std::vector<Ring> holes = {}) {
  Cell c;
  c.id = id;
  c.pieceId = std::uint32_t(id);
  c.layer = layer;
  c.site = id;
  c.shape.outer = std::move(outer);
  c.shape.holes = std::move(holes);
  c.area = area(c.shape);
  c.centroid = centroid(c.shape);
  return c;
}

// cols x rows squares of `size` canonical pixels from (x0, y0), ids from firstId, row-major.
inline std::vector<Cell> squareCells(double x0, double y0, int cols, int rows, double size,
                                     int layer, int firstId) {
  std::vector<Cell> cells;
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < cols; ++i) {
      const double x = x0 + i * size, y = y0 + j * size;
      cells.push_back(makeCell(firstId + int(cells.size()), layer,
                               {{x, y}, {x + size, y}, {x + size, y + size}, {x, y + size}}));
    }
  }
  return cells;
}

// A regular hexagon of circumradius r about c.
inline Ring hexagon(Vec2 c, double r) {
  Ring ring;
  for (int k = 0; k < 6; ++k) {
    const double a = 3.14159265358979323846 / 3.0 * k;
    ring.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  return ring;
}

// Keeps the part of a convex ring on the side of the bisector of (site, other) nearer to site.
inline Ring clipHalfPlane(const Ring& ring, Vec2 site, Vec2 other) {
  const Vec2 n = other - site;
  const double c = 0.5 * (dot(other, other) - dot(site, site));
  Ring out;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
    const double da = dot(n, a) - c, db = dot(n, b) - c;
    if (da <= 0) out.push_back(a);
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

// A Voronoi-like tiling of the rectangle [x0, x0 + w] x [y0, y0 + h]: jittered grid sites, each
// cell the rectangle clipped by every bisector (fine for a few hundred cells).
inline std::vector<Cell> voronoiCells(double x0, double y0, double w, double h, int cols, int rows,
                                      int layer, int firstId, std::uint64_t seed) {
  std::vector<Vec2> sites;
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < cols; ++i) {
      const int k = j * cols + i;
      const double jx = uniform01(seed, kStreamDemo, 2 * k),
                   jy = uniform01(seed, kStreamDemo, 2 * k + 1);
      sites.push_back(
          {x0 + w * (i + 0.15 + 0.7 * jx) / cols, y0 + h * (j + 0.15 + 0.7 * jy) / rows});
    }
  }
  std::vector<Cell> cells;
  for (std::size_t s = 0; s < sites.size(); ++s) {
    Ring ring{{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + h}, {x0, y0 + h}};
    for (std::size_t o = 0; o < sites.size(); ++o) {
      if (o != s && distance(sites[o], sites[s]) < 3.0 * (w / cols + h / rows)) {
        ring = clipHalfPlane(ring, sites[s], sites[o]);
      }
    }
    cells.push_back(makeCell(firstId + int(s), layer, ring));
  }
  return cells;
}

// A 1920 x 1080 frame, horizon at 60%, an object of `objectHeight` metres whose mattes span
// `bounds`.
inline Camera frameCamera(const Box2& bounds, double objectHeight, double fov = 40.0) {
  CameraParams p;
  p.horizonY = 0.6 * 1080;
  p.objectHeight = objectHeight;
  p.fovDegrees = fov;
  Camera c;
  buildCamera(p, 1920, 1080, bounds, c);
  return c;
}

inline Box2 cellBounds(const std::vector<Cell>& cells) {
  Box2 b;
  for (const Cell& c : cells) {
    for (const Vec2& p : c.shape.outer) b.extend(p);
  }
  return b;
}

// A falling object: cols x rows Voronoi-like cells over a 600 x 700 px object in a 1080p frame,
// every cell's crack complete at `cracked` seconds, one impact near the top, default release.
struct FallingScene {
  Camera camera;
  std::vector<Fragment> fragments;
  ReleaseSchedule schedule;
};

// The scene of these cells in a 1080p frame: every cell's crack complete at `cracked` seconds,
// one impact near the top.
inline FallingScene sceneOfCells(const std::vector<Cell>& cells, double objectHeight,
                                 double cracked = 1.0,
                                 ReleaseParams release = defaultReleaseParams()) {
  FallingScene s;
  s.camera = frameCamera(cellBounds(cells), objectHeight);
  const Image* textures[2] = {nullptr, nullptr};
  buildFragments(cells, s.camera, defaultFragmentParams(), textures, 1.0, s.fragments);
  CrackGraph graph;
  LayerEdgeTimes layers[2];
  for (const Fragment& f : s.fragments) {
    CrackEdge e;
    e.cellLeft = f.id;
    graph.edges.push_back(e);
    layers[kFrontLayer].complete.push_back(cracked);
  }
  layers[kFrontLayer].graph = &graph;
  std::vector<ImpactPoint> impacts(1);
  impacts[0].enabled = true;
  impacts[0].position = {960, 700};
  scheduleFromEdgeTimes(s.fragments, layers, s.camera, impacts, release, s.schedule);
  return s;
}

inline FallingScene fallingScene(int cols, int rows, double objectHeight, double cracked = 1.0,
                                 ReleaseParams release = defaultReleaseParams(),
                                 std::uint64_t seed = 3) {
  return sceneOfCells(voronoiCells(660, 150, 600, 700, cols, rows, kFrontLayer, 0, seed),
                      objectHeight, cracked, release);
}

// Cells that are not convex, each touching its neighbours along whole edges, over a 600 x 700 px
// object of 100 px squares: at the bottom two 3 x 3 blocks, each a square ring (a cell with a
// hole) around its centre square; above them six 2 x 2 blocks, each an L of three squares and
// the square in its notch. The convex hull of every ring and L covers a neighbour.
inline std::vector<Cell> concaveCells() {
  const double s = 100, x0 = 660, y0 = 150;
  std::vector<Cell> cells;
  auto add = [&](Ring outer, std::vector<Ring> holes = {}) {
    cells.push_back(makeCell(int(cells.size()), kFrontLayer, std::move(outer), std::move(holes)));
  };
  for (int b = 0; b < 2; ++b) {
    const double x = x0 + 3 * s * b, y = y0;
    const Ring centre{
        {x + s, y + s}, {x + 2 * s, y + s}, {x + 2 * s, y + 2 * s}, {x + s, y + 2 * s}};
    add({{x, y}, {x + 3 * s, y}, {x + 3 * s, y + 3 * s}, {x, y + 3 * s}},
        {Ring(centre.rbegin(), centre.rend())});
    add(centre);
  }
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 3; ++i) {
      const double x = x0 + 2 * s * i, y = y0 + 3 * s + 2 * s * j;
      add({{x, y},
           {x + 2 * s, y},
           {x + 2 * s, y + s},
           {x + s, y + s},
           {x + s, y + 2 * s},
           {x, y + 2 * s}});
      add({{x + s, y + s}, {x + 2 * s, y + s}, {x + 2 * s, y + 2 * s}, {x + s, y + 2 * s}});
    }
  }
  return cells;
}

// A pile with compound pieces and many contacts: the concave cells (rings and Ls, each piece a
// compound of convex parts) and, touching their right side, cols x rows Voronoi-like cells over a
// 600 x 700 px rectangle, ids following on.
inline std::vector<Cell> concaveAndVoronoiCells(int cols, int rows) {
  std::vector<Cell> cells = concaveCells();
  const std::vector<Cell> convex =
      voronoiCells(1260, 150, 600, 700, cols, rows, kFrontLayer, int(cells.size()), 5);
  cells.insert(cells.end(), convex.begin(), convex.end());
  return cells;
}

}  // namespace crackfx::fixtures
