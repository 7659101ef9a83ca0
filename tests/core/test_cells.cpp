#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "crack_scenes.h"
#include "crackfx/cells.h"
#include "crackfx/contours.h"

namespace crackfx {
namespace {

struct Built {
  Image matte;
  std::vector<Polygon> islands;
  LayerCells cells;
};

Built build(const test::Shape& shape, int w, int h, int count, std::uint64_t seed = 1) {
  Built b;
  b.matte = test::matteOf(shape, w, h);
  b.islands = traceContours(b.matte, 1.0, defaultContourParams());
  SiteParams p;
  p.count = count;
  p.seed = seed;
  const auto sites = placeSites(b.islands, h, 0, p, {});
  EXPECT_TRUE(buildCells(b.islands, sites, 0, 0, b.cells).ok());
  return b;
}

double cellAreaSum(const Built& b) {
  double s = 0;
  for (const Cell& c : b.cells.cells) s += c.area;
  return s;
}

// Every vertex of every cell is inside its island or on its outline.
void expectCellsInsideIslands(const Built& b) {
  for (const Cell& c : b.cells.cells) {
    const Polygon& island = b.islands[c.island];
    for (Vec2 v : c.shape.outer) {
      ASSERT_TRUE(contains(island, v) || distanceToBoundary(island, v) < 1e-9)
          << "cell " << c.id << " vertex (" << v.x << ", " << v.y << ")";
    }
    EXPECT_GT(signedArea(c.shape.outer), 0);
    for (const Ring& hole : c.shape.holes) EXPECT_LT(signedArea(hole), 0);
  }
}

void expectConnectedPerIsland(const CrackGraph& g, std::size_t islands) {
  std::vector<int> comp;
  graphComponents(g, comp);
  std::map<int, std::set<int>> componentsOfIsland;
  for (std::size_t n = 0; n < g.nodes.size(); ++n)
    componentsOfIsland[g.nodes[n].island].insert(comp[n]);
  EXPECT_EQ(componentsOfIsland.size(), islands);
  for (const auto& [island, comps] : componentsOfIsland) EXPECT_EQ(comps.size(), 1u) << island;
}

TEST(Cells, DiscCellsTileTheMatte) {
  const Built b = build(test::disc({150, 150}, 120), 300, 300, 60);
  EXPECT_EQ(b.cells.cells.size(), 60u);  // a convex object: one piece per site
  EXPECT_NEAR(cellAreaSum(b), area(b.islands[0]), 1e-6 * area(b.islands[0]));
  EXPECT_NEAR(cellAreaSum(b), test::matteArea(b.matte), 0.005 * test::matteArea(b.matte));
  expectCellsInsideIslands(b);
  expectConnectedPerIsland(b.cells.graph, 1);
  for (std::size_t k = 0; k < b.cells.cells.size(); ++k) {
    EXPECT_EQ(b.cells.cells[k].id, int(k));
    EXPECT_EQ(b.cells.cells[k].site, int(k));  // sorted by site
    EXPECT_TRUE(
        contains(b.cells.cells[k].shape, b.cells.sites[k].position));  // each site in its own cell
  }
}

TEST(Cells, GraphEdgesSeparateTheirTwoCellsAndNodesAreShared) {
  const Built b = build(test::disc({150, 150}, 120), 300, 300, 60);
  const CrackGraph& g = b.cells.graph;
  ASSERT_FALSE(g.edges.empty());
  std::set<std::pair<double, double>> cellVertices;
  for (const Cell& c : b.cells.cells) {
    for (Vec2 v : c.shape.outer) cellVertices.insert({v.x, v.y});
  }
  int contourNodes = 0;
  for (const CrackNode& n : g.nodes) {
    // Exactly a cell vertex: the graph and the cells come from the same vertices.
    EXPECT_TRUE(cellVertices.count({n.position.x, n.position.y})) << n.position.x;
    contourNodes += n.onContour;
    if (n.onContour) {
      EXPECT_LT(distanceToBoundary(b.islands[0], n.position), 1e-9);
    }
  }
  EXPECT_GT(contourNodes, 10);
  for (std::size_t k = 0; k < g.edges.size(); ++k) {
    const CrackEdge& e = g.edges[k];
    EXPECT_LT(e.a, e.b);
    const Vec2 a = g.nodes[e.a].position, b2 = g.nodes[e.b].position;
    EXPECT_DOUBLE_EQ(e.length, distance(a, b2));
    const Vec2 mid = (a + b2) * 0.5, d = (b2 - a) * (1.0 / e.length), n{-d.y, d.x};
    ASSERT_GE(e.cellLeft, 0);
    ASSERT_GE(e.cellRight, 0);
    EXPECT_TRUE(contains(b.cells.cells[e.cellLeft].shape, mid + n * 1e-3));
    EXPECT_TRUE(contains(b.cells.cells[e.cellRight].shape, mid - n * 1e-3));
    // The edge lies on the bisector of the two sites.
    const Vec2 s0 = b.cells.sites[b.cells.cells[e.cellLeft].site].position;
    const Vec2 s1 = b.cells.sites[b.cells.cells[e.cellRight].site].position;
    EXPECT_NEAR(distance(mid, s0), distance(mid, s1), 1e-6);
  }
  for (std::size_t n = 0; n < g.nodes.size(); ++n) {
    EXPECT_TRUE(std::is_sorted(g.adjacency[n].begin(), g.adjacency[n].end()));
    EXPECT_EQ(g.adjacency[n].size() == 1, g.nodes[n].onContour)
        << n;  // dead ends only at the outline
  }
}

TEST(Cells, RingCellsKeepTheHoleOutside) {
  const Built b = build(test::ring({100, 100}, 30, 80), 200, 200, 25);
  EXPECT_NEAR(cellAreaSum(b), test::matteArea(b.matte), 0.005 * test::matteArea(b.matte));
  expectCellsInsideIslands(b);
  for (const Cell& c : b.cells.cells) EXPECT_FALSE(contains(c.shape, {100, 100}));
}

TEST(Cells, OneSiteInARingIsOneCellWithTheHole) {
  const Built b = build(test::ring({100, 100}, 30, 80), 200, 200, 1);
  ASSERT_EQ(b.cells.cells.size(), 1u);
  EXPECT_EQ(b.cells.cells[0].shape.holes.size(), 1u);
  EXPECT_NEAR(b.cells.cells[0].area, area(b.islands[0]), 1e-6 * area(b.islands[0]));
  EXPECT_TRUE(b.cells.graph.edges.empty());
}

// Over 16 seeds: the sites come near the star's points, so a cell reaching across two of them
// takes a few seeds to find.
TEST(Cells, ConcaveStarCutsCellsIntoPieces) {
  int pieces = 0;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    const Built b = build(test::star({150, 150}, 45, 135), 300, 300, 12, seed);
    EXPECT_NEAR(cellAreaSum(b), test::matteArea(b.matte), 0.005 * test::matteArea(b.matte));
    expectCellsInsideIslands(b);
    pieces += int(b.cells.cells.size()) - 12;
    std::set<int> sites;
    for (const Cell& c : b.cells.cells) sites.insert(c.site);
    EXPECT_EQ(sites.size(), 12u);
  }
  // A Voronoi cell spanning two points of the star comes out as two pieces.
  EXPECT_GT(pieces, 0);
}

TEST(Cells, TwoObjectsHaveTheirOwnCellsAndGraphs) {
  const auto shape = test::unite(test::disc({70, 80}, 55), test::disc({220, 80}, 55));
  const Built b = build(shape, 300, 160, 30);
  ASSERT_EQ(b.islands.size(), 2u);
  EXPECT_NEAR(cellAreaSum(b), test::matteArea(b.matte), 0.005 * test::matteArea(b.matte));
  expectCellsInsideIslands(b);
  expectConnectedPerIsland(b.cells.graph, 2);
  for (const CrackEdge& e : b.cells.graph.edges) {
    EXPECT_EQ(b.cells.graph.nodes[e.a].island, b.cells.graph.nodes[e.b].island);
  }
}

TEST(Cells, CollinearSitesGiveParallelCuts) {
  Polygon square;
  square.outer = {{0, 0}, {100, 0}, {100, 50}, {0, 50}};
  LayerCells out;
  ASSERT_TRUE(buildCells({square}, sitesAt({{20, 25}, {50, 25}, {80, 25}}), 1, 7, out).ok());
  ASSERT_EQ(out.cells.size(), 3u);
  EXPECT_EQ(out.cells[0].id, 7);
  EXPECT_EQ(out.cells[0].layer, 1);
  EXPECT_NEAR(out.cells[0].area, 35 * 50, 1e-9);
  EXPECT_NEAR(out.cells[1].area, 30 * 50, 1e-9);
  EXPECT_EQ(out.graph.edges.size(), 2u);
  for (const CrackNode& n : out.graph.nodes) EXPECT_TRUE(n.onContour);
}

// A piece's id comes from its site's key, not from its place in the list: a site more
// elsewhere (sorted first, so every other index shifts) renames no other piece.
TEST(Cells, ASiteMoreElsewhereRenamesNoOtherPiece) {
  Polygon square;
  square.outer = {{0, 0}, {100, 0}, {100, 50}, {0, 50}};
  const std::vector<Site> sites = {{{50, 25}, 11}, {{80, 25}, 12}, {{80, 45}, 13}};
  std::vector<Site> more = sites;
  more.insert(more.begin(), Site{{5, 5}, 10});
  LayerCells a, b;
  ASSERT_TRUE(buildCells({square}, sites, 0, 0, a).ok());
  ASSERT_TRUE(buildCells({square}, more, 0, 0, b).ok());
  ASSERT_EQ(a.cells.size(), 3u);
  ASSERT_EQ(b.cells.size(), 4u);
  std::set<std::uint32_t> ids;
  for (const Cell& c : b.cells) {
    EXPECT_GE(c.pieceId, 1u);
    EXPECT_LT(c.pieceId, kPieceIdCount);
    ids.insert(c.pieceId);
  }
  EXPECT_EQ(ids.size(), 4u);
  for (std::size_t k = 0; k < a.cells.size(); ++k) {
    EXPECT_EQ(b.cells[k + 1].id, a.cells[k].id + 1);             // the index shifts
    EXPECT_EQ(b.cells[k + 1].pieceId, a.cells[k].pieceId) << k;  // the name does not
  }
}

// Pieces whose ids clash are renamed to the next free ids up, in (id, layer, cell id) order,
// wrapping past the last id to 1; the others keep theirs.
TEST(Cells, ClashingPieceIdsAreRenamedToTheNextFreeOnes) {
  const std::uint32_t last = kPieceIdCount - 1;
  const std::uint32_t ids[] = {7, 7, last, 7, last};  // cells 0-2 in front, 3-4 at the back
  std::vector<Cell> front(3), back(2);
  for (int k = 0; k < 5; ++k) {
    Cell& c = k < 3 ? front[std::size_t(k)] : back[std::size_t(k - 3)];
    c.id = k;
    c.layer = k < 3 ? 0 : 1;
    c.pieceId = ids[k];
  }
  makePieceIdsUnique({&front, &back});
  EXPECT_EQ(front[0].pieceId, 7u);
  EXPECT_EQ(front[1].pieceId, 8u);
  EXPECT_EQ(front[2].pieceId, last);
  EXPECT_EQ(back[0].pieceId, 9u);
  EXPECT_EQ(back[1].pieceId, 1u);
}

TEST(Cells, DeterministicAndBadInputsFail) {
  const Built a = build(test::disc({100, 100}, 80), 200, 200, 40);
  const Built b = build(test::disc({100, 100}, 80), 200, 200, 40);
  ASSERT_EQ(a.cells.graph.nodes.size(), b.cells.graph.nodes.size());
  for (std::size_t n = 0; n < a.cells.graph.nodes.size(); ++n) {
    EXPECT_EQ(a.cells.graph.nodes[n].position, b.cells.graph.nodes[n].position);
  }
  LayerCells out;
  EXPECT_FALSE(buildCells({}, sitesAt({{1, 1}}), 0, 0, out).ok());
  EXPECT_FALSE(buildCells(a.islands, {}, 0, 0, out).ok());
}

}  // namespace
}  // namespace crackfx
