#include "simulation/sim_shapes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace crackfx {

namespace {

constexpr double kConvexTolerance = 1e-4;  // sine of the reflex turn still taken as convex
constexpr int kJacobiSweeps = 24;

// Counter-clockwise 2D convex hull (x, y) of points[ids], as indices; ties by index.
std::vector<int> hull2d(const std::vector<Vec3>& p, std::vector<int> idx) {
  std::sort(idx.begin(), idx.end(), [&](int a, int b) {
    if (p[a].x != p[b].x) return p[a].x < p[b].x;
    return p[a].y != p[b].y ? p[a].y < p[b].y : a < b;
  });
  auto turn = [&](int o, int a, int b) {
    return (p[a].x - p[o].x) * (p[b].y - p[o].y) - (p[a].y - p[o].y) * (p[b].x - p[o].x);
  };
  const int n = int(idx.size());
  std::vector<int> h(2 * std::size_t(n) + 1);
  int k = 0;
  for (int i = 0; i < n; ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], idx[i]) <= 0) --k;
    h[k++] = idx[i];
  }
  for (int i = n - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && turn(h[k - 2], h[k - 1], idx[i]) <= 0) --k;
    h[k++] = idx[i];
  }
  h.resize(std::size_t(std::max(0, k - 1)));
  return h;
}

std::vector<int> firstN(int n) {
  std::vector<int> idx(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) idx[std::size_t(i)] = i;
  return idx;
}

// Drops the hull vertices that add the least area until at most `limit` remain (the hull only
// shrinks).
void decimate(const std::vector<Vec3>& p, std::vector<int>& h, std::size_t limit) {
  while (h.size() > limit && h.size() > 3) {
    std::size_t best = 0;
    double bestArea = 1e300;
    for (std::size_t i = 0; i < h.size(); ++i) {
      const Vec3 a = p[h[(i + h.size() - 1) % h.size()]], b = p[h[i]], c = p[h[(i + 1) % h.size()]];
      const double area = std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
      if (area < bestArea) {
        bestArea = area;
        best = i;
      }
    }
    h.erase(h.begin() + std::ptrdiff_t(best));
  }
}

// The front loop's points and their back counterparts.
std::vector<Vec3> extrude(const std::vector<Vec3>& v, const std::vector<int>& loop) {
  const int n = int(v.size() / 2);
  std::vector<Vec3> out;
  for (int side = 0; side < 2; ++side) {
    for (int i : loop) out.push_back(v[i + side * n]);
  }
  return out;
}

// The paper's box: the smallest-area rectangle around the face (rotating calipers over its hull)
// times the slab's depth, as its eight corners (body space, metres). `h`: the face's hull.
std::vector<Vec3> slabBox(const std::vector<Vec3>& v, const std::vector<int>& h) {
  double bestArea = 1e300, bestC = 1, bestS = 0;
  Vec3 bestLo, bestHi;
  for (std::size_t e = 0; e < h.size(); ++e) {
    const Vec3 a = v[h[e]], c = v[h[(e + 1) % h.size()]];
    const double len = std::hypot(c.x - a.x, c.y - a.y);
    if (!(len > 0)) continue;
    const double cs = (c.x - a.x) / len, sn = (c.y - a.y) / len;
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const Vec3& p : v) {
      const Vec3 q{cs * p.x + sn * p.y, -sn * p.x + cs * p.y, p.z};
      lo = {std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)};
      hi = {std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
    }
    const double area = (hi.x - lo.x) * (hi.y - lo.y);
    if (area < bestArea) {
      bestArea = area;
      bestLo = lo;
      bestHi = hi;
      bestC = cs;
      bestS = sn;
    }
  }
  std::vector<Vec3> corners;
  for (int k = 0; k < 8; ++k) {
    const Vec3 q{k & 1 ? bestHi.x : bestLo.x, k & 2 ? bestHi.y : bestLo.y,
                 k & 4 ? bestHi.z : bestLo.z};
    corners.push_back({bestC * q.x - bestS * q.y, bestS * q.x + bestC * q.y, q.z});
  }
  return corners;
}

struct Plane {
  Vec3 n;  // outward unit normal
  double d = 0;
};

// The plane of a planar loop (Newell's normal), facing away from `inside`.
Plane planeOf(const std::vector<Vec3>& loop, Vec3 inside) {
  Vec3 n, mean;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec3 a = loop[i], b = loop[(i + 1) % loop.size()];
    n = n + Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
    mean = mean + a;
  }
  n = normalize(n);
  mean = mean * (1.0 / double(loop.size()));
  Plane p{n, dot(n, mean)};
  if (dot(n, inside) > p.d) p = {n * -1.0, -p.d};
  return p;
}

bool intersect(const Plane& a, const Plane& b, const Plane& c, Vec3& out) {
  const Vec3 bc = cross(b.n, c.n), ca = cross(c.n, a.n), ab = cross(a.n, b.n);
  const double det = dot(a.n, bc);
  if (!(std::abs(det) > 1e-9)) return false;
  out = (bc * a.d + ca * b.d + ab * c.d) * (1.0 / det);
  return true;
}

Vec3 centreOf(const std::vector<Vec3>& part) {
  Vec3 centre;
  for (const Vec3& p : part) centre = centre + p;
  return centre * (1.0 / double(part.size()));
}

// The planes of a slab part (front loop, then the back loop): front, back, then one per side
// quad, each facing away from `centre`.
std::vector<Plane> slabPlanes(const std::vector<Vec3>& part, Vec3 centre) {
  const std::size_t k = part.size() / 2;
  std::vector<Plane> planes;
  planes.push_back(planeOf({part.begin(), part.begin() + std::ptrdiff_t(k)}, centre));
  planes.push_back(planeOf({part.begin() + std::ptrdiff_t(k), part.end()}, centre));
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t j = (i + 1) % k;
    planes.push_back(planeOf({part[i], part[j], part[j + k], part[i + k]}, centre));
  }
  return planes;
}

// A slab part (front loop counter-clockwise, then the back loop) with every face plane moved
// `inset` inwards: each new vertex where its three shifted planes meet. False when an edge is
// too short to survive the inset (the caller drops a vertex and tries again).
bool insetSlab(const std::vector<Vec3>& part, double inset, std::vector<Vec3>& out) {
  const std::size_t k = part.size() / 2;
  const Vec3 centre = centreOf(part);
  std::vector<Plane> planes = slabPlanes(part, centre);
  double size = 0;
  for (const Vec3& p : part) size = std::max(size, length(p - centre));
  for (Plane& p : planes) p.d -= inset;
  out.resize(part.size());
  for (std::size_t side = 0; side < 2; ++side) {
    for (std::size_t i = 0; i < k; ++i) {
      const Plane& before = planes[2 + (i + k - 1) % k];
      if (!intersect(planes[side], before, planes[2 + i], out[i + side * k])) return false;
    }
  }
  for (const Vec3& q : out) {
    for (const Plane& p : planes) {
      if (dot(p.n, q) > p.d + 1e-9 * size) return false;
    }
  }
  return true;
}

// The part scaled about its centre until every face is at least `inset` inside: the fallback
// for slivers thinner than a few insets.
std::vector<Vec3> shrinkSlab(const std::vector<Vec3>& part, double inset) {
  const Vec3 centre = centreOf(part);
  double nearest = 1e300;
  for (const Plane& p : slabPlanes(part, centre))
    nearest = std::min(nearest, p.d - dot(p.n, centre));
  const double s = nearest > 0 ? std::max(0.05, 1.0 - inset / nearest) : 0.05;
  std::vector<Vec3> out;
  for (const Vec3& p : part) out.push_back(centre + (p - centre) * s);
  return out;
}

// One convex part of the face: its hull, decimated, extruded and inset.
std::vector<Vec3> partHull(const std::vector<Vec3>& v, const std::vector<int>& loop, double inset) {
  std::vector<int> h = hull2d(v, loop);
  decimate(v, h, kMaxHullPointsPerFace);
  std::vector<Vec3> out;
  while (h.size() >= 3) {
    if (insetSlab(extrude(v, h), inset, out)) return out;
    if (h.size() == 3) break;
    decimate(v, h, h.size() - 1);
  }
  return shrinkSlab(extrude(v, h), inset);
}

// Whether the turn a -> b -> c (x, y) is convex or straight, within the tolerance.
bool convexTurn(Vec3 a, Vec3 b, Vec3 c) {
  const double ux = b.x - a.x, uy = b.y - a.y, wx = c.x - b.x, wy = c.y - b.y;
  const double turn = ux * wy - uy * wx;
  return turn >= -kConvexTolerance * std::hypot(ux, uy) * std::hypot(wx, wy);
}

// --- Mass properties: the slab as three tetrahedra per face triangle (its side quads are planar:
// they hold the camera rays), and the principal axes by cyclic Jacobi rotations.

using Mat3 = std::array<std::array<double, 3>, 3>;

void addTetrahedron(Vec3 a, Vec3 b, Vec3 c, Vec3 d, double& volume, Vec3& first, Mat3& second) {
  const double v = dot(b - a, cross(c - a, d - a)) / 6.0;
  const Vec3 s = a + b + c + d;
  volume += v;
  first = first + s * (v / 4.0);
  const double x[4][3] = {{a.x, a.y, a.z}, {b.x, b.y, b.z}, {c.x, c.y, c.z}, {d.x, d.y, d.z}};
  const double sum[3] = {s.x, s.y, s.z};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double acc = sum[i] * sum[j];
      for (const auto& p : x) acc += p[i] * p[j];
      second[i][j] += v / 20.0 * acc;
    }
  }
}

// The inertia tensor per kilogram about the centre of mass.
Mat3 inertiaPerMass(const std::vector<Vec3>& v, const std::vector<std::array<int, 3>>& face) {
  const int n = int(v.size() / 2);
  double volume = 0;
  Vec3 first;
  Mat3 second{};
  for (const auto& t : face) {
    const Vec3 a = v[t[0]], b = v[t[1]], c = v[t[2]];
    const Vec3 a2 = v[t[0] + n], b2 = v[t[1] + n], c2 = v[t[2] + n];
    addTetrahedron(a, b, c, a2, volume, first, second);
    addTetrahedron(b, c, a2, b2, volume, first, second);
    addTetrahedron(c, a2, b2, c2, volume, first, second);
  }
  Mat3 inertia{};
  if (!(std::abs(volume) > 0)) return inertia;
  const Vec3 com = first * (1.0 / volume);
  const double c[3] = {com.x, com.y, com.z};
  Mat3 cov{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) cov[i][j] = second[i][j] / volume - c[i] * c[j];
  }
  const double trace = cov[0][0] + cov[1][1] + cov[2][2];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) inertia[i][j] = (i == j ? trace : 0.0) - cov[i][j];
  }
  return inertia;
}

// Eigenvectors (columns of `axes`, right-handed) and eigenvalues of a symmetric matrix.
void jacobi(Mat3 a, Mat3& axes, double values[3]) {
  axes = Mat3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  for (int sweep = 0; sweep < kJacobiSweeps; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (!(off > 1e-30 * diag)) break;
    for (int p = 0; p < 2; ++p) {
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const double t =
            (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < 3; ++k) {  // a = a J
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {  // a = J^T a
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {
          const double vkp = axes[k][p], vkq = axes[k][q];
          axes[k][p] = c * vkp - s * vkq;
          axes[k][q] = s * vkp + c * vkq;
        }
      }
    }
  }
  for (int i = 0; i < 3; ++i) values[i] = a[i][i];
  const Vec3 x{axes[0][0], axes[1][0], axes[2][0]}, y{axes[0][1], axes[1][1], axes[2][1]},
      z{axes[0][2], axes[1][2], axes[2][2]};
  if (dot(cross(x, y), z) < 0) {
    for (int k = 0; k < 3; ++k) axes[k][2] = -axes[k][2];
  }
}

// The unit quaternion of a rotation matrix (Shepperd's method: the largest component first).
Quat quatOf(const Mat3& m) {
  const double t = m[0][0] + m[1][1] + m[2][2];
  Quat q;
  if (t >= m[0][0] && t >= m[1][1] && t >= m[2][2]) {
    const double r = std::sqrt(1 + t), s = 0.5 / r;
    q = {0.5 * r, (m[2][1] - m[1][2]) * s, (m[0][2] - m[2][0]) * s, (m[1][0] - m[0][1]) * s};
  } else if (m[0][0] >= m[1][1] && m[0][0] >= m[2][2]) {
    const double r = std::sqrt(1 + m[0][0] - m[1][1] - m[2][2]), s = 0.5 / r;
    q = {(m[2][1] - m[1][2]) * s, 0.5 * r, (m[0][1] + m[1][0]) * s, (m[0][2] + m[2][0]) * s};
  } else if (m[1][1] >= m[2][2]) {
    const double r = std::sqrt(1 + m[1][1] - m[0][0] - m[2][2]), s = 0.5 / r;
    q = {(m[0][2] - m[2][0]) * s, (m[0][1] + m[1][0]) * s, 0.5 * r, (m[1][2] + m[2][1]) * s};
  } else {
    const double r = std::sqrt(1 + m[2][2] - m[0][0] - m[1][1]), s = 0.5 / r;
    q = {(m[1][0] - m[0][1]) * s, (m[0][2] + m[2][0]) * s, (m[1][2] + m[2][1]) * s, 0.5 * r};
  }
  const double inv = 1 / std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w * inv, q.x * inv, q.y * inv, q.z * inv};
}

std::vector<Vec3> toPrincipal(const Quat& principal, const std::vector<Vec3>& points) {
  const Quat back = conjugate(principal);
  std::vector<Vec3> out;
  out.reserve(points.size());
  for (const Vec3& p : points) out.push_back(rotate(back, p));
  return out;
}

}  // namespace

std::vector<std::vector<int>> convexParts(const std::vector<Vec3>& points,
                                          const std::vector<std::array<int, 3>>& face) {
  std::vector<std::vector<int>> loops;
  std::vector<int> owner;  // union-find over the triangles: the loop a triangle now belongs to
  std::map<std::pair<int, int>, int> edgeTriangle;  // directed edge -> triangle
  for (const auto& t : face) {
    owner.push_back(int(loops.size()));
    loops.push_back({t[0], t[1], t[2]});
    for (int k = 0; k < 3; ++k) edgeTriangle[{t[k], t[(k + 1) % 3]}] = int(loops.size()) - 1;
  }
  auto find = [&](int i) {
    while (owner[i] != i) i = owner[i] = owner[owner[i]];
    return i;
  };
  for (std::size_t t = 0; t < face.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = face[t][k], b = face[t][(k + 1) % 3];
      const auto twin = edgeTriangle.find({b, a});
      if (twin == edgeTriangle.end() || twin->second <= int(t)) continue;
      const int p = find(int(t)), q = find(twin->second);
      if (p == q) continue;
      const std::vector<int>&lp = loops[p], &lq = loops[q];
      const auto ia = std::find(lp.begin(), lp.end(), a) - lp.begin();
      const auto ib = std::find(lq.begin(), lq.end(), b) - lq.begin();
      // p runs ... a -> b ..., q runs ... b -> a ...: the merged loop is p from b round to a, then
      // q after a round to before b.
      std::vector<int> merged;
      const std::size_t np = lp.size(), nq = lq.size();
      for (std::size_t s = 0; s < np; ++s) merged.push_back(lp[(std::size_t(ia) + 1 + s) % np]);
      for (std::size_t s = 2; s < nq; ++s) merged.push_back(lq[(std::size_t(ib) + s) % nq]);
      const std::size_t m = merged.size(), at = np - 1;  // merged[at] = a, merged[0] = b
      const bool ok =
          convexTurn(points[merged[at - 1]], points[merged[at]], points[merged[(at + 1) % m]]) &&
          convexTurn(points[merged[m - 1]], points[merged[0]], points[merged[1]]);
      if (!ok) continue;
      loops[p] = std::move(merged);
      loops[q].clear();
      owner[q] = p;
    }
  }
  std::vector<std::vector<int>> out;
  for (std::size_t i = 0; i < loops.size(); ++i) {
    if (owner[i] == int(i) && loops[i].size() >= 3) out.push_back(loops[i]);
  }
  return out;
}

BodyGeometry bodyGeometry(const std::vector<Vec3>& points,
                          const std::vector<std::array<int, 3>>& face, CollisionShape kind,
                          double inset) {
  BodyGeometry g;
  std::vector<int> whole = hull2d(points, firstN(int(points.size() / 2)));
  std::vector<std::array<int, 3>> fan;  // no face given: the hull's
  for (std::size_t i = 2; face.empty() && i < whole.size(); ++i) {
    fan.push_back({whole[0], whole[i - 1], whole[i]});
  }
  Mat3 axes;
  double values[3];
  jacobi(inertiaPerMass(points, face.empty() ? fan : face), axes, values);
  g.principal = quatOf(axes);
  g.inertia = {std::max(values[0], 0.0), std::max(values[1], 0.0), std::max(values[2], 0.0)};

  std::vector<std::vector<Vec3>> parts;
  if (kind == CollisionShape::Box) {
    const std::vector<Vec3> box = slabBox(points, whole);
    g.groundPoints = toPrincipal(g.principal, box);
    // The box's corners in slab order (front loop, back loop) for the inset.
    const std::vector<Vec3> slab{box[0], box[1], box[3], box[2], box[4], box[5], box[7], box[6]};
    std::vector<Vec3> inner;
    parts.push_back(insetSlab(slab, inset, inner) ? inner : shrinkSlab(slab, inset));
  } else {
    decimate(points, whole, kMaxHullPointsPerFace);
    g.groundPoints = toPrincipal(g.principal, extrude(points, whole));
    for (const std::vector<int>& loop : convexParts(points, face)) {
      parts.push_back(partHull(points, loop, inset));
    }
    if (parts.empty()) parts.push_back(partHull(points, whole, inset));
  }
  for (const std::vector<Vec3>& p : parts) g.parts.push_back(toPrincipal(g.principal, p));
  return g;
}

}  // namespace crackfx
