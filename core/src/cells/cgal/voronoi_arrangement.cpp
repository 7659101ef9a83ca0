// Cells and crack graph from one exact arrangement (CGAL Arrangement_2 over an exact kernel) of
// the contour segments and the Voronoi edges, so that every cell border and every crack edge is
// built from the same vertices. The Voronoi diagram comes from a Delaunay triangulation in doubles;
// its vertices are then exact inputs of the arrangement, and the intersections with the outline
// are computed exactly.
#include "voronoi_arrangement.h"

// GCC 12 with -fsanitize reports maybe-uninitialized deep inside CGAL's templates (a std::pair
// of Line_2 and bool built by CGAL); those instantiations happen in this file, so the warning
// cannot be silenced at the includes alone.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <utility>

namespace crackfx::detail {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using DelaunayVertex = CGAL::Triangulation_vertex_base_with_info_2<int, Epick>;
using DelaunayTds =
    CGAL::Triangulation_data_structure_2<DelaunayVertex, CGAL::Triangulation_face_base_2<Epick>>;
using Delaunay = CGAL::Delaunay_triangulation_2<Epick, DelaunayTds>;

using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactPoint = Epeck::Point_2;
using SegmentTraits = CGAL::Arr_segment_traits_2<Epeck>;
// Each curve carries its id; where curves overlap (a Voronoi edge along the outline) the ids of
// both are kept on the shared edge.
using Traits = CGAL::Arr_consolidated_curve_data_traits_2<SegmentTraits, int>;
using Dcel = CGAL::Arr_extended_dcel<Traits, int, int, int>;  // vertex / halfedge / face index
using Arrangement = CGAL::Arrangement_2<Traits, Dcel>;
using Halfedge = Arrangement::Halfedge_const_handle;
using Face = Arrangement::Face_const_handle;

// Input segments. Ids below kVoronoiBase are contour segments, the others Voronoi edges.
constexpr int kVoronoiBase = 1 << 30;

struct ContourSegment {
  Vec2 a, b;  // the object on the left of a -> b
  int island;
};
struct VoronoiSegment {
  Vec2 a, b;
  int site0, site1;  // the two sites the edge separates
};

struct Box {
  double x0, y0, x1, y1;
};

// Liang-Barsky clip of p + t (q - p), t in [0, 1]; endpoints inside stay bit-identical.
bool clipToBox(Vec2& p, Vec2& q, const Box& box) {
  const Vec2 d = q - p;
  double t0 = 0, t1 = 1;
  const double den[4] = {-d.x, d.x, -d.y, d.y};
  const double num[4] = {p.x - box.x0, box.x1 - p.x, p.y - box.y0, box.y1 - p.y};
  for (int k = 0; k < 4; ++k) {
    if (den[k] == 0) {
      if (num[k] < 0) return false;
      continue;
    }
    const double t = num[k] / den[k];
    if (den[k] < 0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
  }
  if (t0 >= t1) return false;
  const Vec2 start = t0 > 0 ? p + d * t0 : p;
  const Vec2 end = t1 < 1 ? p + d * t1 : q;
  p = start;
  q = end;
  return p != q;
}

Box boxAround(const std::vector<Polygon>& islands) {
  Box2 b;
  for (const Polygon& p : islands) {
    for (Vec2 v : p.outer) b.extend(v);
  }
  const double margin = 8 + 0.05 * std::max(b.max.x - b.min.x, b.max.y - b.min.y);
  return {b.min.x - margin, b.min.y - margin, b.max.x + margin, b.max.y + margin};
}

Vec2 toVec(const Epick::Point_2& p) {
  return {p.x(), p.y()};
}

// A face's circumcentre from its sites in index order: the face's own vertex order follows the
// insertion order, which the range insert's spatial sort shuffles with a random state that
// advances from call to call, and the rounded centre depends on the order of its three points.
template <typename Face>
Vec2 circumcentre(const Face& f) {
  std::array<std::pair<int, Epick::Point_2>, 3> v;
  for (int k = 0; k < 3; ++k) v[std::size_t(k)] = {f->vertex(k)->info(), f->vertex(k)->point()};
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return toVec(CGAL::circumcenter(v[0].second, v[1].second, v[2].second));
}

void addVoronoi(Vec2 a, Vec2 b, int s0, int s1, const Box& box, std::vector<VoronoiSegment>& out) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) {
    return;
  }
  // Clipped from its lower-left end: the edge's direction follows the triangulation's face
  // order, and clipping rounds differently from either end.
  if (b.x < a.x || (b.x == a.x && b.y < a.y)) std::swap(a, b);
  if (clipToBox(a, b, box)) out.push_back({a, b, s0, s1});
}

// Voronoi edges of the sites as segments clipped to `box`: bounded edges between circumcentres,
// rays and (for collinear sites) whole bisectors cut at a length that surely leaves the box.
std::vector<VoronoiSegment> voronoiSegments(const Delaunay& dt, const Box& box) {
  std::vector<VoronoiSegment> out;
  const double reach = 4 * (box.x1 - box.x0 + box.y1 - box.y0);
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const auto f = e->first;
    const int i = e->second;
    const auto vp = f->vertex(Delaunay::cw(i)), vq = f->vertex(Delaunay::ccw(i));
    const Vec2 p = toVec(vp->point()), q = toVec(vq->point());
    const int sp = vp->info(), sq = vq->info();
    if (dt.dimension() == 1) {
      const Vec2 m = (p + q) * 0.5, d = q - p;
      const Vec2 n = Vec2{-d.y, d.x} * (reach / length(d));
      addVoronoi(m - n, m + n, sp, sq, box, out);
      continue;
    }
    const auto g = f->neighbor(i);
    const bool fInf = dt.is_infinite(f), gInf = dt.is_infinite(g);
    if (!fInf && !gInf) {
      addVoronoi(circumcentre(f), circumcentre(g), sp, sq, box, out);
      continue;
    }
    // A hull edge: the ray leaves the finite face's circumcentre away from that face. In face f,
    // counter-clockwise, the edge runs q -> p with the face on its left.
    const auto finite = fInf ? g : f;
    const Vec2 from = fInf ? p : q, to = fInf ? q : p;  // the finite face is left of from -> to
    const Vec2 d = to - from;
    const Vec2 outward = Vec2{d.y, -d.x} * (reach / length(d));
    const Vec2 c = circumcentre(finite);
    addVoronoi(c, c + outward, sp, sq, box, out);
  }
  return out;
}

// Ids on an arrangement edge, split by kind.
struct EdgeKinds {
  std::vector<int> contour, voronoi;
};
EdgeKinds kindsOf(Halfedge h) {
  EdgeKinds k;
  for (auto it = h->curve().data().begin(); it != h->curve().data().end(); ++it) {
    (*it >= kVoronoiBase ? k.voronoi : k.contour)
        .push_back(*it >= kVoronoiBase ? *it - kVoronoiBase : *it);
  }
  return k;
}

// +1 when h runs the same way as contour segment c (the object is then on h's left).
bool sameDirection(Halfedge h, const ContourSegment& c) {
  const bool hLeftToRight = h->direction() == CGAL::ARR_LEFT_TO_RIGHT;
  const bool cLeftToRight = c.a.x < c.b.x || (c.a.x == c.b.x && c.a.y < c.b.y);
  return hLeftToRight == cLeftToRight;
}

template <class Fn>
void forEachBoundaryHalfedge(Face f, Fn&& fn) {
  for (auto ccb = f->outer_ccbs_begin(); ccb != f->outer_ccbs_end(); ++ccb) {
    auto h = *ccb;
    do fn(Halfedge(h));
    while (++h != *ccb);
  }
  for (auto ccb = f->inner_ccbs_begin(); ccb != f->inner_ccbs_end(); ++ccb) {
    auto h = *ccb;
    do fn(Halfedge(h));
    while (++h != *ccb);
  }
}

class Builder {
 public:
  Builder(const std::vector<Polygon>& islands, const std::vector<Vec2>& sites)
      : islands_(islands), sites_(sites) {}

  Status run(VoronoiArrangement& out) {
    collectContours();
    buildVoronoi();
    insertCurves();
    indexFeatures();
    classifyFaces();
    assignIslands();
    assignSites();
    emitPieces(out);
    emitEdges(out);
    return Status::success();
  }

 private:
  void collectContours() {
    for (std::size_t k = 0; k < islands_.size(); ++k) {
      auto addRing = [&](const Ring& ring, bool hole) {
        // Outer rings are counter-clockwise and holes clockwise, so the object is always on the
        // left; enforce it in case a caller hands rings the other way round.
        const bool ccw = signedAreaOf(ring) > 0;
        const bool flip = hole ? ccw : !ccw;
        for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
          Vec2 a = ring[j], b = ring[i];
          if (flip) std::swap(a, b);
          if (a != b) contours_.push_back({a, b, int(k)});
        }
      };
      addRing(islands_[k].outer, false);
      for (const Ring& hole : islands_[k].holes) addRing(hole, true);
    }
  }

  static double signedAreaOf(const Ring& ring) {
    double a = 0;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
      a += cross(ring[j], ring[i]);
    return 0.5 * a;
  }

  void buildVoronoi() {
    std::vector<std::pair<Epick::Point_2, int>> points;
    for (std::size_t k = 0; k < sites_.size(); ++k)
      points.push_back({{sites_[k].x, sites_[k].y}, int(k)});
    dt_.insert(points.begin(), points.end());
    voronoi_ = voronoiSegments(dt_, boxAround(islands_));
  }

  void insertCurves() {
    std::vector<Traits::Curve_2> curves;
    curves.reserve(contours_.size() + voronoi_.size());
    for (std::size_t k = 0; k < contours_.size(); ++k) {
      const auto& c = contours_[k];
      curves.emplace_back(
          SegmentTraits::Curve_2(ExactPoint(c.a.x, c.a.y), ExactPoint(c.b.x, c.b.y)), int(k));
    }
    for (std::size_t k = 0; k < voronoi_.size(); ++k) {
      const auto& v = voronoi_[k];
      curves.emplace_back(
          SegmentTraits::Curve_2(ExactPoint(v.a.x, v.a.y), ExactPoint(v.b.x, v.b.y)),
          kVoronoiBase + int(k));
    }
    CGAL::insert(arr_, curves.begin(), curves.end());
  }

  // Dense indices in the arrangement's own (input-determined) order.
  void indexFeatures() {
    int n = 0;
    for (auto f = arr_.faces_begin(); f != arr_.faces_end(); ++f) f->set_data(n++);
    faces_.resize(n);
    n = 0;
    for (auto v = arr_.vertices_begin(); v != arr_.vertices_end(); ++v) {
      v->set_data(n++);
      // From the exact value: a lazy number's approximation depends on what was evaluated
      // before (it is refined on demand), so it is not a function of the input alone.
      vertexPos_.push_back({CGAL::to_double(CGAL::exact(v->point().x())),
                            CGAL::to_double(CGAL::exact(v->point().y()))});
    }
  }

  // Winding number of the outline around each face, by a walk from the unbounded face: crossing a
  // contour edge from the object's side to the other lowers it by one. Nonzero = inside.
  void classifyFaces() {
    std::vector<bool> seen(faces_.size(), false);
    std::deque<Face> queue{arr_.unbounded_face()};
    seen[arr_.unbounded_face()->data()] = true;
    while (!queue.empty()) {
      const Face f = queue.front();
      queue.pop_front();
      const int w = faces_[f->data()].winding;
      forEachBoundaryHalfedge(f, [&](Halfedge h) {
        const Face g = h->twin()->face();
        if (seen[g->data()]) return;
        int change = 0;
        for (int c : kindsOf(h).contour) change += sameDirection(h, contours_[c]) ? -1 : 1;
        faces_[g->data()].winding = w + change;
        seen[g->data()] = true;
        queue.push_back(g);
      });
    }
  }

  bool inside(Face f) const { return faces_[f->data()].winding != 0; }

  // Island of each inside face: from an outline edge on its boundary, else from a neighbour
  // across a Voronoi edge (a cell wholly inside the object).
  void assignIslands() {
    std::deque<Face> queue;
    for (auto f = arr_.faces_begin(); f != arr_.faces_end(); ++f) {
      if (!inside(f)) continue;
      forEachBoundaryHalfedge(f, [&](Halfedge h) {
        if (faces_[f->data()].island >= 0) return;
        const auto kinds = kindsOf(h);
        if (!kinds.contour.empty())
          faces_[f->data()].island = contours_[kinds.contour.front()].island;
      });
      if (faces_[f->data()].island >= 0) queue.push_back(f);
    }
    while (!queue.empty()) {
      const Face f = queue.front();
      queue.pop_front();
      forEachBoundaryHalfedge(f, [&](Halfedge h) {
        const Face g = h->twin()->face();
        if (!inside(g) || faces_[g->data()].island >= 0) return;
        faces_[g->data()].island = faces_[f->data()].island;
        queue.push_back(g);
      });
    }
  }

  // The site of each inside face: the one of the two sites of a bounding Voronoi edge that lies on
  // the face's side; a face bounded by the outline alone takes the site nearest to its border.
  void assignSites() {
    for (auto f = arr_.faces_begin(); f != arr_.faces_end(); ++f) {
      if (!inside(f)) continue;
      int site = -1;
      Halfedge anyEdge;
      forEachBoundaryHalfedge(f, [&](Halfedge h) {
        anyEdge = h;
        if (site >= 0) return;
        const auto kinds = kindsOf(h);
        if (!kinds.contour.empty() || kinds.voronoi.empty()) return;
        const VoronoiSegment& v = voronoi_[kinds.voronoi.front()];
        const ExactPoint s0(sites_[v.site0].x, sites_[v.site0].y);
        site = CGAL::orientation(h->source()->point(), h->target()->point(), s0) == CGAL::LEFT_TURN
                   ? v.site0
                   : v.site1;
      });
      if (site < 0) {
        const Vec2 a = vertexPos_[anyEdge->source()->data()],
                   b = vertexPos_[anyEdge->target()->data()];
        const Vec2 m = (a + b) * 0.5;
        site = dt_.nearest_vertex(Epick::Point_2(m.x, m.y))->info();
      }
      faces_[f->data()].site = site;
    }
  }

  // The vertices of a boundary cycle, skipping antennas (edges with this face on both sides).
  Ring ringOf(Arrangement::Ccb_halfedge_const_circulator first) const {
    Ring ring;
    auto h = first;
    do {
      if (h->twin()->face() != h->face()) ring.push_back(vertexPos_[h->source()->data()]);
    } while (++h != first);
    // Start at the lowest, then leftmost vertex: an order fixed by the geometry alone.
    const auto lowest = std::min_element(ring.begin(), ring.end(), [](Vec2 p, Vec2 q) {
      return p.y != q.y ? p.y < q.y : p.x < q.x;
    });
    std::rotate(ring.begin(), lowest, ring.end());
    return ring;
  }

  void emitPieces(VoronoiArrangement& out) {
    pieceOfFace_.assign(faces_.size(), -1);
    for (auto f = arr_.faces_begin(); f != arr_.faces_end(); ++f) {
      if (!inside(f) || f->is_unbounded()) continue;
      ArrangementPiece piece;
      piece.site = faces_[f->data()].site;
      piece.island = faces_[f->data()].island;
      piece.shape.outer = ringOf(*f->outer_ccbs_begin());
      for (auto ccb = f->inner_ccbs_begin(); ccb != f->inner_ccbs_end(); ++ccb) {
        Ring hole = ringOf(*ccb);
        if (hole.size() >= 3) piece.shape.holes.push_back(std::move(hole));
      }
      if (piece.shape.outer.size() < 3) continue;
      pieceOfFace_[f->data()] = int(out.pieces.size());
      out.pieces.push_back(std::move(piece));
    }
  }

  // Crack edges: Voronoi-only arrangement edges with the object on both sides.
  void emitEdges(VoronoiArrangement& out) {
    std::vector<int> vertexOut(vertexPos_.size(), -1);
    auto useVertex = [&](Arrangement::Vertex_const_handle v, int island) {
      int& id = vertexOut[v->data()];
      if (id < 0) {
        id = int(out.vertices.size());
        out.vertices.push_back(vertexPos_[v->data()]);
        out.vertexIsland.push_back(island);
        bool onContour = false;
        auto h = v->incident_halfedges();
        const auto first = h;
        do onContour = onContour || !kindsOf(Halfedge(h)).contour.empty();
        while (++h != first);
        out.vertexOnContour.push_back(onContour);
      }
      return id;
    };
    for (auto e = arr_.edges_begin(); e != arr_.edges_end(); ++e) {
      const Halfedge h = e;
      const auto kinds = kindsOf(h);
      if (!kinds.contour.empty() || kinds.voronoi.empty()) continue;
      const int left = pieceOfFace_[h->face()->data()],
                right = pieceOfFace_[h->twin()->face()->data()];
      if (left < 0 || right < 0) continue;
      const int island = faces_[h->face()->data()].island;
      ArrangementEdge edge;
      edge.a = useVertex(h->source(), island);
      edge.b = useVertex(h->target(), island);
      edge.left = left;
      edge.right = right;
      out.edges.push_back(edge);
    }
  }

  struct FaceInfo {
    int winding = 0;
    int island = -1;
    int site = -1;
  };

  const std::vector<Polygon>& islands_;
  const std::vector<Vec2>& sites_;
  std::vector<ContourSegment> contours_;
  std::vector<VoronoiSegment> voronoi_;
  Delaunay dt_;
  Arrangement arr_;
  std::vector<FaceInfo> faces_;
  std::vector<Vec2> vertexPos_;
  std::vector<int> pieceOfFace_;
};

}  // namespace

Status buildVoronoiArrangement(const std::vector<Polygon>& islands, const std::vector<Vec2>& sites,
                               VoronoiArrangement& out) {
  out = VoronoiArrangement();
  if (islands.empty()) return Status::error("the layer has no outline to cut into cells");
  if (sites.empty()) return Status::error("the layer has no sites to grow cells from");
  for (Vec2 s : sites) {
    if (!std::isfinite(s.x) || !std::isfinite(s.y)) {
      return Status::error("a cell site is not a finite point");
    }
  }
  Builder builder(islands, sites);
  return builder.run(out);
}

}  // namespace crackfx::detail
