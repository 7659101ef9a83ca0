// The Voronoi diagram of a layer's sites overlaid on its contours, as an exact planar arrangement:
// its bounded faces inside the object are the cells, its Voronoi edges inside the object the crack
// graph, so cells and graph share every vertex bit for bit. CGAL-free interface; the CGAL code
// stays in voronoi_arrangement.cpp.
#pragma once

#include <vector>

#include "crackfx/geometry.h"
#include "crackfx/status.h"

namespace crackfx::detail {

struct ArrangementPiece {  // one face of the arrangement inside the object: a cell or a part of one
  int site = -1;
  int island = -1;
  Polygon shape;  // outer counter-clockwise starting at its lowest-then-leftmost vertex, holes CW
};

struct ArrangementEdge {      // a Voronoi edge (or a part of one) with the object on both sides
  int a = -1, b = -1;         // vertex indices
  int left = -1, right = -1;  // pieces on either side of a -> b
};

struct VoronoiArrangement {
  std::vector<ArrangementPiece> pieces;
  std::vector<Vec2> vertices;         // every vertex used by an edge
  std::vector<bool> vertexOnContour;  // where a Voronoi edge meets the outline
  std::vector<int> vertexIsland;
  std::vector<ArrangementEdge> edges;
};

// `islands`: one layer's polygons with holes; `sites`: its seed points (canonical pixels).
// Pieces and edges come in an order fixed by the input alone.
Status buildVoronoiArrangement(const std::vector<Polygon>& islands, const std::vector<Vec2>& sites,
                               VoronoiArrangement& out);

}  // namespace crackfx::detail
