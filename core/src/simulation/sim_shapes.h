// Private to the simulation: what Bullet collides and how a body turns, from a fragment's slab.
// A cell cut by a concave or holed outline is not convex: its convex hull would overlap its
// neighbours at rest and push them apart, so it collides as a compound of convex parts (a
// Hertel-Mehlhorn merge of its face triangulation, each part extruded like the slab). Every part
// is inset by a distance (Bullet's margin plus a hair) so that pieces touching at rest start a
// hair apart, never in penetration. Mass properties are the slab's own (exact for the mesh), about
// its principal axes.
#pragma once

#include <array>
#include <vector>

#include "crackfx/fragments.h"
#include "crackfx/simulation.h"

namespace crackfx {

constexpr int kMaxHullPointsPerFace = 24;  // collision cost grows with a hull's vertex count

struct BodyGeometry {
  Quat principal;  // principal frame -> body frame (the fragment's mesh space)
  Vec3 inertia;    // square metres: the inertia tensor per kilogram, about the principal axes
  // Convex collision parts in the principal frame, metres: each the points of one hull.
  std::vector<std::vector<Vec3>> parts;
  // The whole slab's hull in the principal frame, metres, not inset: for the ground contacts,
  // so a piece at rest on the ground touches it with its visible faces.
  std::vector<Vec3> groundPoints;
};

// `points`: the slab's vertices (front [0, n), back [n, 2n), each back vertex on its front
// vertex's camera ray), body space, metres, relative to the centre of mass. `face`: the front
// face's triangles over [0, n), counter-clockwise seen from the front (empty: the slab is taken
// as the hull of its points). `inset`: metres.
BodyGeometry bodyGeometry(const std::vector<Vec3>& points,
                          const std::vector<std::array<int, 3>>& face, CollisionShape kind,
                          double inset);

// Convex polygons (counter-clockwise index loops over the face's vertices) covering the face:
// the triangles merged across every diagonal whose removal keeps both ends convex.
std::vector<std::vector<int>> convexParts(const std::vector<Vec3>& points,
                                          const std::vector<std::array<int, 3>>& face);

}  // namespace crackfx
