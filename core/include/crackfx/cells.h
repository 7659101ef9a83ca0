// Stages 3-4 (paper §4): sites inside each layer's contours, their Voronoi diagram clipped to the
// contours (the cells, future fragments) and the graph of Voronoi edges inside the object (the
// paths cracks run along). All coordinates canonical pixels.
#pragma once

#include <cstdint>
#include <vector>

#include "crackfx/geometry.h"
#include "crackfx/key.h"
#include "crackfx/status.h"

namespace crackfx {

enum class SiteDistribution { Even, Central };

struct SiteParams {
  int count = 40;  // sites per layer (all islands together)
  SiteDistribution distribution = SiteDistribution::Even;
  double falloff = 150.0;  // canonical pixels: Central density halves at this distance from impacts
  std::uint64_t seed = 1;
};
SiteParams defaultSiteParams();
Status validate(const SiteParams& params);
inline void hashFields(KeyBuilder& key, const SiteParams& p) {
  key.add(p.count).add(p.distribution).add(p.falloff).add(p.seed);
}
// Sites per layer at most: both layers at the most give 5000 sites, the most pieces measured
// to simulate and render in a time a farm takes (kMaxFragments says how long), and stay under
// the fragments a render takes with a tenth to spare for the pieces a concave outline cuts
// cells into (the demo house at 1080p: 2500 + 2500 sites break into 5002 fragments).
constexpr int kMaxSitesPerLayer = 2500;

// Seeds inside `islands`, deterministic in (seed, layer, position in frame-height units): the
// count shared out among islands by area (largest remainders, at least one each, so more islands
// than the count give one site each). Blue noise by farthest-point selection among hashed
// candidates in the blocks (1/64 of the frame height) the island covers at least half of;
// Central gathers them around `impacts` (the enabled impact positions, canonical pixels) with
// density halving every `falloff` pixels, never below 1/64 of the peak. `frameHeight` (canonical
// pixels) is the unit: the same art at another resolution or render scale gets the same sites,
// scaled, but where a block's cover is within rounding of one half. Bounded work; an island
// smaller than a block gets one site, and sites may lie within a block of the outline.
std::vector<Vec2> placeSites(const std::vector<Polygon>& islands, double frameHeight, int layer,
                             const SiteParams& params, const std::vector<Vec2>& impacts);

// One 2D fragment: a Voronoi cell clipped to its island. A cell cut in pieces by a concave
// contour gives one Cell per piece.
struct Cell {
  int id = -1;     // global over both layers: front cells first; = fragment id
  int layer = 0;   // kFrontLayer / kBackLayer
  int island = 0;  // index into that layer's islands
  int site = 0;    // index into that layer's sites
  Polygon shape;
  double area = 0;  // canonical pixels^2
  Vec2 centroid;
};

struct CrackNode {
  Vec2 position;
  bool onContour = false;  // where a Voronoi edge meets the outline: cracks stop here
  int island = 0;
};

struct CrackEdge {     // a straight piece of a Voronoi edge with the object on both sides
  int a = -1, b = -1;  // node indices, a < b
  double length = 0;   // canonical pixels
  int cellLeft = -1;   // cell ids on either side of a -> b
  int cellRight = -1;
};

struct CrackGraph {
  std::vector<CrackNode> nodes;
  std::vector<CrackEdge> edges;
  std::vector<std::vector<int>> adjacency;  // node -> incident edge indices, ascending
};

struct LayerCells {
  std::vector<Vec2> sites;
  std::vector<Cell> cells;
  CrackGraph graph;
};

// The Voronoi cells of `sites` clipped to `islands` (a cell cut in pieces by a concave outline
// gives one Cell per piece; holes of the object stay holes of the cells), and the crack graph of
// the Voronoi edges inside the object, split where they cross the outline. Cells and graph come
// from one exact arrangement, so they share every vertex bit for bit. Cell ids start at
// `firstCellId` (the front layer's cell count for the back layer), ordered by site index, then
// piece (lowest first); graph nodes are ordered by (island, y, x), edges by node pair, a < b.
Status buildCells(const std::vector<Polygon>& islands, const std::vector<Vec2>& sites, int layer,
                  int firstCellId, LayerCells& out);

// Connected components of the graph: returns their count, component index per node.
int graphComponents(const CrackGraph& graph, std::vector<int>& componentOfNode);

}  // namespace crackfx
