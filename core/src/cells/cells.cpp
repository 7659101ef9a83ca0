#include "crackfx/cells.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <tuple>

#include "cells/cgal/voronoi_arrangement.h"
#include "crackfx/rng.h"

namespace crackfx {
namespace {

bool lowerLeft(Vec2 p, Vec2 q) {
  return p.y != q.y ? p.y < q.y : p.x < q.x;
}

// Cell order: by site, then the pieces of one site from the lowest.
std::vector<int> pieceOrder(const detail::VoronoiArrangement& arr) {
  std::vector<int> order(arr.pieces.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const auto& pa = arr.pieces[a];
    const auto& pb = arr.pieces[b];
    if (pa.site != pb.site) return pa.site < pb.site;
    const Vec2 va = pa.shape.outer.front(), vb = pb.shape.outer.front();
    if (va != vb) return lowerLeft(va, vb);
    return a < b;
  });
  return order;
}

// A piece's id from its site's key and its rank among the site's pieces, in [1, kPieceIdCount).
std::uint32_t pieceIdOf(std::uint64_t siteKey, int rank) {
  const std::uint64_t h = hashKey(siteKey, 0x7069656365ull, std::uint64_t(rank));  // "piece"
  return std::uint32_t(1 + h % (kPieceIdCount - 1));
}

void emitCells(const detail::VoronoiArrangement& arr, const std::vector<Site>& sites, int layer,
               int firstCellId, std::vector<int>& cellOfPiece, std::vector<Cell>& cells) {
  const std::vector<int> order = pieceOrder(arr);
  cellOfPiece.assign(arr.pieces.size(), -1);
  int rank = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto& p = arr.pieces[order[k]];
    rank = k > 0 && arr.pieces[order[k - 1]].site == p.site ? rank + 1 : 0;
    Cell c;
    c.id = firstCellId + int(cells.size());
    c.pieceId = pieceIdOf(sites[std::size_t(p.site)].key, rank);
    c.layer = layer;
    c.island = p.island;
    c.site = p.site;
    c.shape = p.shape;
    c.area = area(c.shape);
    c.centroid = centroid(c.shape);
    cellOfPiece[order[k]] = c.id;
    cells.push_back(std::move(c));
  }
}

// Nodes ordered by (island, y, x), edges by their node pair: the graph's numbering then depends
// on the geometry alone.
void emitGraph(const detail::VoronoiArrangement& arr, const std::vector<int>& cellOfPiece,
               CrackGraph& g) {
  std::vector<int> order(arr.vertices.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (arr.vertexIsland[a] != arr.vertexIsland[b])
      return arr.vertexIsland[a] < arr.vertexIsland[b];
    if (arr.vertices[a] != arr.vertices[b]) return lowerLeft(arr.vertices[a], arr.vertices[b]);
    return a < b;
  });
  std::vector<int> nodeOf(arr.vertices.size(), -1);
  for (int v : order) {
    // Exact merge: arrangement vertices are distinct exact points, but two may round to the
    // same doubles; they are then one node.
    if (!g.nodes.empty() && g.nodes.back().position == arr.vertices[v] &&
        g.nodes.back().island == arr.vertexIsland[v]) {
      nodeOf[v] = int(g.nodes.size()) - 1;
      g.nodes.back().onContour = g.nodes.back().onContour || arr.vertexOnContour[v];
      continue;
    }
    nodeOf[v] = int(g.nodes.size());
    g.nodes.push_back({arr.vertices[v], bool(arr.vertexOnContour[v]), arr.vertexIsland[v]});
  }
  for (const auto& e : arr.edges) {
    CrackEdge edge;
    edge.a = nodeOf[e.a];
    edge.b = nodeOf[e.b];
    edge.cellLeft = cellOfPiece[e.left];
    edge.cellRight = cellOfPiece[e.right];
    if (edge.a == edge.b) continue;
    if (edge.a > edge.b) {
      std::swap(edge.a, edge.b);
      std::swap(edge.cellLeft, edge.cellRight);
    }
    edge.length = distance(g.nodes[edge.a].position, g.nodes[edge.b].position);
    g.edges.push_back(edge);
  }
  std::sort(g.edges.begin(), g.edges.end(), [](const CrackEdge& x, const CrackEdge& y) {
    return std::tie(x.a, x.b, x.cellLeft) < std::tie(y.a, y.b, y.cellLeft);
  });
  g.adjacency.assign(g.nodes.size(), {});
  for (std::size_t k = 0; k < g.edges.size(); ++k) {
    g.adjacency[g.edges[k].a].push_back(int(k));
    g.adjacency[g.edges[k].b].push_back(int(k));
  }
}

}  // namespace

std::vector<Site> sitesAt(const std::vector<Vec2>& points) {
  std::vector<Site> sites;
  for (std::size_t k = 0; k < points.size(); ++k) {
    sites.push_back({points[k], hashKey(0x68616e64ull, 0, k)});  // "hand"
  }
  return sites;
}

std::vector<Vec2> positionsOf(const std::vector<Site>& sites) {
  std::vector<Vec2> points;
  for (const Site& s : sites) points.push_back(s.position);
  return points;
}

Status buildCells(const std::vector<Polygon>& islands, const std::vector<Site>& sites, int layer,
                  int firstCellId, LayerCells& out) {
  out = LayerCells();
  detail::VoronoiArrangement arr;
  if (Status s = detail::buildVoronoiArrangement(islands, positionsOf(sites), arr); !s) return s;
  out.sites = sites;
  std::vector<int> cellOfPiece;
  emitCells(arr, sites, layer, firstCellId, cellOfPiece, out.cells);
  emitGraph(arr, cellOfPiece, out.graph);
  return Status::success();
}

void makePieceIdsUnique(const std::vector<std::vector<Cell>*>& layers) {
  std::vector<Cell*> cells;
  for (std::vector<Cell>* layer : layers) {
    for (Cell& c : *layer) cells.push_back(&c);
  }
  std::sort(cells.begin(), cells.end(), [](const Cell* a, const Cell* b) {
    return std::tie(a->pieceId, a->layer, a->id) < std::tie(b->pieceId, b->layer, b->id);
  });
  std::set<std::uint32_t> taken;
  for (const Cell* c : cells) taken.insert(c->pieceId);
  std::uint32_t previous = 0;  // the id the cell before had before it was renamed
  for (Cell* c : cells) {
    const bool clash = c->pieceId == previous;
    previous = c->pieceId;
    if (!clash) continue;
    std::uint32_t id = c->pieceId;
    do {
      id = id + 1 < kPieceIdCount ? id + 1 : 1;
    } while (taken.count(id) != 0);
    taken.insert(id);
    c->pieceId = id;
  }
}

int graphComponents(const CrackGraph& graph, std::vector<int>& componentOfNode) {
  componentOfNode.assign(graph.nodes.size(), -1);
  int count = 0;
  std::vector<int> stack;
  for (std::size_t start = 0; start < graph.nodes.size(); ++start) {
    if (componentOfNode[start] >= 0) continue;
    componentOfNode[start] = count;
    stack.assign(1, int(start));
    while (!stack.empty()) {
      const int n = stack.back();
      stack.pop_back();
      for (int e : graph.adjacency[n]) {
        const int m = graph.edges[e].a == n ? graph.edges[e].b : graph.edges[e].a;
        if (componentOfNode[m] < 0) {
          componentOfNode[m] = count;
          stack.push_back(m);
        }
      }
    }
    ++count;
  }
  return count;
}

}  // namespace crackfx
