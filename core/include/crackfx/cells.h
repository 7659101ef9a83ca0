// Stages 3-4 (paper §4): sites inside each layer's contours, their Voronoi diagram clipped to the
// contours (the cells, future fragments) and the graph of Voronoi edges inside the object (the
// paths cracks run along). All coordinates canonical pixels.
#pragma once

#include <cstdint>
#include <vector>

#include "crackfx/geometry.h"
#include "crackfx/key.h"
#include "crackfx/site_grid.h"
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

// A seed point of the cells and its key on the site grid: the block it was drawn in and which
// of the block's candidates it is, with the layer, hashed; the same site at any resolution or
// render scale has the same key, whatever else changes in the layout. Its cells' piece ids
// are made from it.
struct Site {
  Vec2 position;  // canonical pixels
  std::uint64_t key = 0;
  bool operator==(const Site& o) const { return position == o.position && key == o.key; }
};
// Sites at `points` keyed by their index (for sites not placed by placeSites).
std::vector<Site> sitesAt(const std::vector<Vec2>& points);
std::vector<Vec2> positionsOf(const std::vector<Site>& sites);

// Seeds inside `islands`, deterministic in (seed, layer, position in frame-height units): the
// count shared out among islands by the area each holds of the blocks (largest remainders, at
// least one each, so more islands than the count give one site each). Blue noise by disks kept
// clear around each site, among hashed candidates in the blocks (1/64 of the frame height) in
// and around the island, visited in a hashed order; the sites are those where the cover,
// interpolated between the blocks' centres, reaches one half (the others keep smaller disks
// clear): a site depends on the candidates near it only, and on the edge only for those next to
// it. Central gathers them around `impacts` (the enabled impact
// positions, canonical pixels) with density halving every `falloff` pixels, never below 1/64 of
// the peak. `frameHeight` (canonical pixels) is the unit. With `cover` (blockCover of the matte
// the islands were traced from, before anything resolution-dependent is added to it), the field
// is the matte's: a proxy gets the same sites, scaled, and another resolution too but near an
// edge whose covers differ (a hard matte's, up to a pixel elsewhere), where the few sites that
// close to the moved edge change. Without it, the islands' own areas in the blocks (which follow
// the traced outline's sub-pixel differences). Gives the count while the island has candidates
// enough. Bounded work; an island smaller than a block gets one site, and sites may lie within a
// block of the outline.
std::vector<Site> placeSites(const std::vector<Polygon>& islands, double frameHeight, int layer,
                             const SiteParams& params, const std::vector<Vec2>& impacts,
                             const BlockCover* cover = nullptr);

// One 2D fragment: a Voronoi cell clipped to its island. A cell cut in pieces by a concave
// contour gives one Cell per piece.
// Piece ids (Cell::pieceId) lie in [1, kPieceIdCount): whole numbers a float holds exactly.
constexpr std::uint32_t kPieceIdCount = 1u << 24;

struct Cell {
  int id = -1;  // global over both layers: front cells first; = fragment id
  // What names the piece in the outputs (Fragment ID colour, piece.id, its release's random
  // burst and spin): a hash of its site's key and its rank among that site's pieces, unique in
  // a scene (makePieceIdsUnique), so a site more or less elsewhere renames no other piece.
  std::uint32_t pieceId = 0;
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
  std::vector<Site> sites;
  std::vector<Cell> cells;
  CrackGraph graph;
};

// The Voronoi cells of `sites` clipped to `islands` (a cell cut in pieces by a concave outline
// gives one Cell per piece; holes of the object stay holes of the cells), and the crack graph of
// the Voronoi edges inside the object, split where they cross the outline. Cells and graph come
// from one exact arrangement, so they share every vertex bit for bit. Cell ids start at
// `firstCellId` (the front layer's cell count for the back layer), ordered by site index, then
// piece (lowest first); piece ids from the site's key and that piece rank; graph nodes are
// ordered by (island, y, x), edges by node pair, a < b.
Status buildCells(const std::vector<Polygon>& islands, const std::vector<Site>& sites, int layer,
                  int firstCellId, LayerCells& out);

// Gives each cell of `layers` whose piece id an earlier one has (in the order of piece id,
// layer, cell id) the next free id up, wrapping within [1, kPieceIdCount): a clash renames only
// the pieces that clash.
void makePieceIdsUnique(const std::vector<std::vector<Cell>*>& layers);

// Connected components of the graph: returns their count, component index per node.
int graphComponents(const CrackGraph& graph, std::vector<int>& componentOfNode);

}  // namespace crackfx
