#include "fragments/triangulate.h"

#include <algorithm>
#include <cmath>

namespace crackfx {

namespace {

double orient(Vec2 a, Vec2 b, Vec2 c) {
  return cross(b - a, c - a);
}

// Inside or on the boundary of the counter-clockwise triangle (a, b, c).
bool inTriangle(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
  return orient(a, b, p) >= 0 && orient(b, c, p) >= 0 && orient(c, a, p) >= 0;
}

// Whether direction q - p points into the polygon's interior at vertex p of a counter-clockwise
// ring a -> p -> b (the interior is on the left).
bool inWedge(Vec2 a, Vec2 p, Vec2 b, Vec2 q) {
  const Vec2 pa = a - p, pb = b - p, pq = q - p;
  if (cross(p - a, b - p) >= 0) return cross(pb, pq) > 0 && cross(pq, pa) > 0;
  return !(cross(pa, pq) >= 0 && cross(pq, pb) >= 0);
}

Ring cleanRing(const Ring& in) {
  Ring r = in;
  for (bool changed = true; changed && r.size() >= 3;) {
    changed = false;
    Ring next;
    const std::size_t n = r.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 u = next.empty() ? r[(i + n - 1) % n] : next.back();
      const Vec2 v = r[i], w = r[(i + 1) % n];
      const bool duplicate = v == u;
      const bool spike = orient(u, v, w) == 0 && dot(v - u, w - v) < 0;
      if (duplicate || spike) {
        changed = true;
        continue;
      }
      next.push_back(v);
    }
    if (next.size() >= 2 && next.front() == next.back()) next.pop_back();
    r.swap(next);
  }
  if (r.size() < 3 || signedArea(r) == 0) return {};
  return r;
}

struct Merged {
  std::vector<Vec2> points;  // every ring's vertices, concatenated
  std::vector<int> ring;     // one counter-clockwise ring over `points`, holes bridged in
};

// Finds the ring position to bridge hole vertex m to (Eberly, "Triangulation by ear clipping").
int bridgeTarget(const Merged& g, int m) {
  const Vec2 mp = g.points[m];
  const std::size_t n = g.ring.size();
  double bestX = 1e300;
  int best = -1;  // ring position of the candidate vertex
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = g.points[g.ring[i]], b = g.points[g.ring[(i + 1) % n]];
    if (std::min(a.y, b.y) > mp.y || std::max(a.y, b.y) < mp.y) continue;
    double x;
    int candidate;
    if (a.y == b.y) {
      x = std::min(a.x, b.x);
      candidate = int(a.x <= b.x ? i : (i + 1) % n);
    } else {
      x = a.x + (mp.y - a.y) * (b.x - a.x) / (b.y - a.y);
      candidate = int(a.x >= b.x ? i : (i + 1) % n);
      if (x == a.x && mp.y == a.y) candidate = int(i);
      if (x == b.x && mp.y == b.y) candidate = int((i + 1) % n);
    }
    if (x < mp.x || x >= bestX) continue;
    bestX = x;
    best = candidate;
  }
  if (best < 0) return -1;
  // A reflex vertex inside the triangle (m, hit, candidate) may hide the candidate: take the one
  // at the smallest angle from the ray instead.
  const Vec2 hit{bestX, mp.y}, cp = g.points[g.ring[best]];
  double bestCos = -2, bestDist = 1e300;
  int chosen = best;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = g.points[g.ring[i]];
    if (p == cp) continue;
    const Vec2 prev = g.points[g.ring[(i + n - 1) % n]], next = g.points[g.ring[(i + 1) % n]];
    if (orient(prev, p, next) > 0) continue;  // only reflex vertices can hide
    const bool inside = cp.y >= mp.y ? inTriangle(p, mp, hit, cp) : inTriangle(p, mp, cp, hit);
    if (!inside) continue;
    const Vec2 d = p - mp;
    const double dist = length(d), c = dist > 0 ? d.x / dist : -2;
    if (c > bestCos || (c == bestCos && dist < bestDist)) {
      bestCos = c;
      bestDist = dist;
      chosen = int(i);
    }
  }
  // The chosen vertex may appear twice (an earlier bridge): take the occurrence facing m.
  const Vec2 target = g.points[g.ring[chosen]];
  for (std::size_t i = 0; i < n; ++i) {
    if (g.points[g.ring[i]] != target) continue;
    const Vec2 prev = g.points[g.ring[(i + n - 1) % n]], next = g.points[g.ring[(i + 1) % n]];
    if (inWedge(prev, target, next, mp)) return int(i);
  }
  return chosen;
}

bool bridgeHoles(const Polygon& polygon, Merged& g) {
  for (const Vec2& p : polygon.outer) g.points.push_back(p);
  for (int i = 0; i < int(polygon.outer.size()); ++i) g.ring.push_back(i);
  struct Hole {
    int first, count, rightmost;
  };
  std::vector<Hole> holes;
  for (const Ring& h : polygon.holes) {
    Hole hole{int(g.points.size()), int(h.size()), 0};
    for (int i = 0; i < int(h.size()); ++i) {
      const Vec2 p = h[i], r = h[hole.rightmost];
      if (p.x > r.x || (p.x == r.x && p.y < r.y)) hole.rightmost = i;
      g.points.push_back(p);
    }
    holes.push_back(hole);
  }
  std::stable_sort(holes.begin(), holes.end(), [&](const Hole& a, const Hole& b) {
    return g.points[a.first + a.rightmost].x > g.points[b.first + b.rightmost].x;
  });
  bool ok = true;
  for (const Hole& h : holes) {
    const int m = h.first + h.rightmost;
    const int at = bridgeTarget(g, m);
    if (at < 0) {
      ok = false;  // a hole outside the outer ring: ignore it
      continue;
    }
    std::vector<int> splice;
    for (int k = 0; k <= h.count; ++k) splice.push_back(h.first + (h.rightmost + k) % h.count);
    splice.push_back(g.ring[at]);
    g.ring.insert(g.ring.begin() + at + 1, splice.begin(), splice.end());
  }
  return ok;
}

bool isEar(const Merged& g, const std::vector<int>& prev, const std::vector<int>& next, int v) {
  const int u = prev[v], w = next[v];
  const Vec2 a = g.points[g.ring[u]], b = g.points[g.ring[v]], c = g.points[g.ring[w]];
  if (!(orient(a, b, c) > 0)) return false;
  for (int k = next[w]; k != u; k = next[k]) {
    const Vec2 p = g.points[g.ring[k]];
    if (p == a || p == b || p == c) continue;
    if (orient(g.points[g.ring[prev[k]]], p, g.points[g.ring[next[k]]]) > 0) continue;  // convex
    if (inTriangle(p, a, b, c)) return false;
  }
  return true;
}

}  // namespace

Polygon cleanPolygon(const Polygon& polygon) {
  Polygon out;
  out.outer = cleanRing(polygon.outer);
  if (out.outer.empty()) return out;
  if (signedArea(out.outer) < 0) std::reverse(out.outer.begin(), out.outer.end());
  for (const Ring& h : polygon.holes) {
    Ring r = cleanRing(h);
    if (r.empty()) continue;
    if (signedArea(r) > 0) std::reverse(r.begin(), r.end());
    out.holes.push_back(std::move(r));
  }
  return out;
}

bool triangulatePolygon(const Polygon& polygon, std::vector<std::array<int, 3>>& triangles) {
  triangles.clear();
  if (polygon.outer.size() < 3) return false;
  Merged g;
  bool ok = bridgeHoles(polygon, g);
  const int n = int(g.ring.size());
  std::vector<int> prev(n), next(n);
  for (int i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  int remaining = n, v = 0, sinceEar = 0;
  while (remaining > 3) {
    const bool ear = isEar(g, prev, next, v);
    // No ear in a full turn: the ring is degenerate; clip anyway so the loop always ends.
    if (ear || sinceEar >= remaining) {
      ok = ok && ear;
      triangles.push_back({g.ring[prev[v]], g.ring[v], g.ring[next[v]]});
      next[prev[v]] = next[v];
      prev[next[v]] = prev[v];
      --remaining;
      v = prev[v];
      sinceEar = 0;
      continue;
    }
    v = next[v];
    ++sinceEar;
  }
  triangles.push_back({g.ring[prev[v]], g.ring[v], g.ring[next[v]]});
  return ok;
}

}  // namespace crackfx
