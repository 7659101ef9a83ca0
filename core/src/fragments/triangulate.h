// Triangulation of a cell's face: a polygon with holes, by ear clipping after bridging each hole
// into the outer ring (holes taken right to left, each joined at its rightmost vertex to a vertex
// it sees). Private to the fragment stage.
#pragma once

#include <array>
#include <vector>

#include "crackfx/geometry.h"

namespace crackfx {

// `polygon`: outer ring counter-clockwise, holes clockwise, no repeated consecutive vertices.
// Triangles index the rings' vertices concatenated (outer, then each hole in order) and are
// counter-clockwise. Returns false (with a best-effort triangulation) when the polygon is
// degenerate (self-intersecting, or fewer than three distinct vertices).
bool triangulatePolygon(const Polygon& polygon, std::vector<std::array<int, 3>>& triangles);

// The polygon with consecutive duplicate vertices and zero-area spikes removed, rings oriented
// as geometry.h says (outer counter-clockwise, holes clockwise), and rings with fewer than three
// vertices dropped. The outline (the set of points covered) is unchanged.
Polygon cleanPolygon(const Polygon& polygon);

}  // namespace crackfx
