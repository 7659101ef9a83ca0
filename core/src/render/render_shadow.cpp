#include "render/render_shadow.h"

#include <algorithm>
#include <cmath>

#include "render/render_shade.h"

namespace crackfx::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGoldenAngle = 2.39996322972865332;  // radians
constexpr double kNudge = 2e-5;      // shadow ray origins leave the surface by this x depth, metres
constexpr double kNearDepth = 1e-3;  // metres: ground shadow nearer than this is not on screen

// `count` fixed directions spread evenly over the light's disc: 4 on a ring (symmetric, so the
// penumbra is alike on every side), more on a sunflower spiral.
std::vector<Vec3> rayDirections(const LightParams& light, int count) {
  const Vec3 toLight = towardLight(light);
  if (count <= 1 || !(light.softnessDegrees > 0)) return {toLight};
  Vec3 across = cross(toLight, {0, 1, 0});
  across = length(across) > 1e-9 ? normalize(across) : Vec3{1, 0, 0};
  const Vec3 along = cross(across, toLight);
  const double spread = std::tan(0.5 * light.softnessDegrees * kPi / 180.0);
  std::vector<Vec3> rays;
  for (int j = 0; j < count; ++j) {
    // The ring's radius halves the disc's area.
    const double r = (count == 4 ? std::sqrt(0.5) : std::sqrt((j + 0.5) / count)) * spread;
    const double a = count == 4 ? (0.25 + 0.5 * j) * kPi : j * kGoldenAngle;
    rays.push_back(normalize(toLight + across * (r * std::cos(a)) + along * (r * std::sin(a))));
  }
  return rays;
}

// Counter-clockwise convex hull of points in the plane (Andrew's monotone chain).
std::vector<Vec2> convexHull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Vec2> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], p[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 1] - hull[k - 2], p[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);
  return hull;
}

// The outline on screen (canonical pixels) of the part in front of the camera of a fragment's
// shadow on the ground: the hull of its vertices dropped straight down and along every ray
// direction, clipped to the camera's near plane and projected (still convex).
std::vector<Vec2> groundShadowOutline(const std::vector<Vec3>& posed, const std::vector<Vec3>& rays,
                                      const Camera& camera) {
  std::vector<Vec2> xz;  // ground points (x, z)
  for (const Vec3& w : posed) {
    xz.push_back({w.x, w.z});
    if (!(w.y > 0)) continue;
    for (const Vec3& d : rays) xz.push_back({w.x - d.x * (w.y / d.y), w.z - d.z * (w.y / d.y)});
  }
  const std::vector<Vec2> hull = convexHull(xz);
  auto depth = [&](Vec2 p) { return camera.depth({p.x, 0, p.y}) - kNearDepth; };
  std::vector<Vec2> outline;
  for (std::size_t i = 0; i < hull.size(); ++i) {  // the hull clipped to depth >= kNearDepth
    const Vec2 a = hull[i], b = hull[(i + 1) % hull.size()];
    const double da = depth(a), db = depth(b);
    if (da >= 0) outline.push_back(camera.project({a.x, 0, a.y}));
    if ((da < 0) != (db < 0)) {
      const Vec2 c = a + (b - a) * (da / (da - db));
      outline.push_back(camera.project({c.x, 0, c.y}));
    }
  }
  return outline;
}

// How far along a ray from `a` fragment `b` can be.
double reachOf(const FragmentState& a, const FragmentState& b) {
  return length(b.centre - a.centre) + a.radius + b.radius;
}

// Whether fragment `b` may stand between some point of fragment `a` and the light: its bounding
// sphere meets the cylinder swept from a's sphere towards the light, widened by the light's
// spread.
bool mayShadow(const FragmentState& a, const FragmentState& b, const Vec3& toLight, double spread) {
  const Vec3 v = b.centre - a.centre;
  const double along = dot(v, toLight);
  if (along < -(a.radius + b.radius)) return false;
  const double across = length(v - toLight * along);
  return across <= (a.radius + b.radius) * 1.001 + std::max(along, 0.0) * spread + 1e-9;
}

// Whether every centre and radius is a finite number (the grid's precondition).
bool allFinite(const std::vector<FragmentState>& fragments) {
  return std::all_of(fragments.begin(), fragments.end(), [](const FragmentState& f) {
    return std::isfinite(f.centre.x + f.centre.y + f.centre.z + f.radius);
  });
}

// The fragments' centres on the plane across the light, in a uniform grid of about one
// fragment per cell, so that the fragments that may shadow one are looked for among its
// neighbours on that plane instead of among all (25 million pairs a frame at 5000 pieces).
// Only a filter: mayShadow decides, so the answers are those of testing every pair.
class CasterGrid {
 public:
  CasterGrid(const std::vector<FragmentState>& fragments, const Vec3& toLight, double spread)
      : fragments_(fragments), toLight_(toLight), spread_(spread) {
    Vec3 across = cross(toLight, {0, 1, 0});
    axisU_ = length(across) > 1e-9 ? normalize(across) : Vec3{1, 0, 0};
    axisV_ = normalize(cross(axisU_, toLight));
    for (const FragmentState& f : fragments) {
      place_.push_back({dot(f.centre, axisU_), dot(f.centre, axisV_)});
      height_.push_back(dot(f.centre, toLight));
      maxRadius_ = std::max(maxRadius_, f.radius);
      maxHeight_ = std::max(maxHeight_, height_.back());
      extent_ = std::max({extent_, std::abs(place_.back().x), std::abs(place_.back().y),
                          std::abs(height_.back())});
    }
    fill();
  }

  // Calls visit(b) for every b != a that may shadow a (and for some that may not).
  template <class Visit>
  void forEachCandidate(std::size_t a, Visit visit) const {
    const Vec2 p = place_[a];
    const double r = reach(a);
    const int i0 = column(p.x - r), i1 = column(p.x + r), j0 = row(p.y - r), j1 = row(p.y + r);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const std::size_t c = std::size_t(j) * columns_ + std::size_t(i);
        for (std::size_t k = first_[c]; k < first_[c + 1]; ++k) {
          if (members_[k] != a) visit(members_[k]);
        }
      }
    }
  }

 private:
  // Distance across the light beyond which no fragment can shadow `a` (mayShadow's bound with
  // the largest radius and the highest fragment), widened well past floating-point rounding.
  double reach(std::size_t a) const {
    const double rise = std::max(maxHeight_ - height_[a], 0.0) + fragments_[a].radius + maxRadius_;
    const double bound = (fragments_[a].radius + maxRadius_) * 1.001 + rise * spread_ + 1e-9;
    return bound * (1 + 1e-6) + 1e-9 * (extent_ + maxRadius_);
  }

  int column(double u) const { return cellOf(u, low_.x, cellSize_.x, columns_); }
  int row(double v) const { return cellOf(v, low_.y, cellSize_.y, rows_); }
  static int cellOf(double x, double low, double size, std::size_t count) {
    const double k = std::floor((x - low) / size);
    return int(std::clamp(k, 0.0, double(count - 1)));
  }

  // Counting sort of the fragments into cells, each cell's members in index order.
  void fill() {
    const std::size_t n = place_.size();
    Vec2 high = place_.empty() ? Vec2{0, 0} : place_[0];
    low_ = high;
    for (const Vec2& p : place_) {
      low_ = {std::min(low_.x, p.x), std::min(low_.y, p.y)};
      high = {std::max(high.x, p.x), std::max(high.y, p.y)};
    }
    const std::size_t side = std::size_t(std::ceil(std::sqrt(double(std::max<std::size_t>(n, 1)))));
    columns_ = rows_ = side;
    cellSize_ = {std::max((high.x - low_.x) / double(side), 1e-300),
                 std::max((high.y - low_.y) / double(side), 1e-300)};
    first_.assign(columns_ * rows_ + 1, 0);
    std::vector<std::size_t> cellOfFragment(n);
    for (std::size_t a = 0; a < n; ++a) {
      cellOfFragment[a] =
          std::size_t(row(place_[a].y)) * columns_ + std::size_t(column(place_[a].x));
      ++first_[cellOfFragment[a] + 1];
    }
    for (std::size_t c = 0; c + 1 < first_.size(); ++c) first_[c + 1] += first_[c];
    members_.resize(n);
    std::vector<std::size_t> next(first_.begin(), first_.end() - 1);
    for (std::size_t a = 0; a < n; ++a) members_[next[cellOfFragment[a]]++] = a;
  }

  const std::vector<FragmentState>& fragments_;
  Vec3 toLight_, axisU_, axisV_;
  double spread_;
  std::vector<Vec2> place_;     // metres across the light
  std::vector<double> height_;  // metres along the light
  double maxRadius_ = 0, maxHeight_ = -1e300, extent_ = 0;
  Vec2 low_, cellSize_;
  std::size_t columns_ = 1, rows_ = 1;
  std::vector<std::size_t> first_, members_;
};

}  // namespace

void findShadowCasters(std::vector<FragmentState>& fragments, const Vec3& toLight, double spread,
                       std::vector<std::uint8_t>& receives, bool everyPair) {
  receives.assign(fragments.size(), 0);
  auto consider = [&](std::size_t a, std::size_t b) {
    FragmentState& f = fragments[a];
    if (!mayShadow(f, fragments[b], toLight, spread)) return;
    receives[a] = 1;
    f.shadowReach = std::max(f.shadowReach, reachOf(f, fragments[b]));
  };
  if (everyPair || !allFinite(fragments)) {
    for (std::size_t a = 0; a < fragments.size(); ++a) {
      for (std::size_t b = 0; b < fragments.size(); ++b) {
        if (b != a) consider(a, b);
      }
    }
    return;
  }
  const CasterGrid grid(fragments, toLight, spread);
  for (std::size_t a = 0; a < fragments.size(); ++a) {
    grid.forEachCandidate(a, [&](std::size_t b) { consider(a, b); });
  }
}

void prepareShadows(const std::vector<std::vector<Vec3>>& posed, PosedScene& scene) {
  const LightParams& light = scene.settings.light;
  ShadowSetup& shadow = scene.shadow;
  shadow.enabled = light.shadowDarkness > 0;
  shadow.bands = light.shadowBands;
  shadow.darkness = float(light.shadowDarkness);
  if (!shadow.enabled) return;
  shadow.rays = rayDirections(light, scene.settings.shadowSamples);
  shadow.groundRays = RayMask((1u << shadow.rays.size()) - 1u);
  if (shadow.rays.size() > 1) shadow.rays.push_back(towardLight(light));
  shadow.faceRays = RayMask(1u << (shadow.rays.size() - 1));

  const Vec3 toLight = towardLight(light);
  const double spread = std::tan(0.5 * light.softnessDegrees * kPi / 180.0) * 1.01;
  shadow.top = 0;
  for (const auto& vertices : posed) {
    for (const Vec3& v : vertices) shadow.top = std::max(shadow.top, v.y);
  }
  shadow.lowestRise = 1;
  for (const Vec3& d : shadow.rays) shadow.lowestRise = std::min(shadow.lowestRise, d.y);
  for (std::size_t a = 0; a < scene.fragments.size(); ++a) {
    scene.fragments[a].groundShadow = groundShadowOutline(posed[a], shadow.rays, scene.camera);
  }
  std::vector<std::uint8_t> receives;
  findShadowCasters(scene.fragments, toLight, spread, receives);
  for (FaceGroup& g : scene.groups) {
    const FragmentState& f = scene.fragments[g.fragment];
    const bool faces = g.kind == kFaceFront ? f.moved : dot(g.normal, toLight) > 0;
    g.receivesShadow = receives[g.fragment] && faces;
  }
}

ShadowOrigin surfaceOrigin(const PosedScene& scene, int key, const Vec3& direction) {
  const Vec3 o = scene.camera.position;
  ShadowOrigin origin;
  if (key < 0) {  // the ground: lifted off it
    const double t = -o.y / direction.y;
    origin.point = o + direction * t;
    origin.point.y = kNudge * t;
    origin.reach = scene.shadow.top / scene.shadow.lowestRise * 1.001 + 1e-3;
    return origin;
  }
  const FaceGroup& g = scene.groups[key];
  const double nd = dot(g.normal, direction);
  const double t = (g.offset - dot(g.normal, o)) / nd;
  origin.point = o + direction * t + g.normal * (nd > 0 ? -kNudge * t : kNudge * t);
  origin.own = g.fragment;
  origin.reach = scene.fragments[g.fragment].shadowReach * 1.001 + 1e-3;
  return origin;
}

void traceBlocked(const PosedScene& scene, const ShadowOrigin* origins, const RayMask* todo,
                  int count, RayMask* blocked) {
  const auto& rays = scene.shadow.rays;
  ShadowPacket packet;
  int point[kMaxPacket], ray[kMaxPacket];
  auto trace = [&] {
    bool hit[kMaxPacket];
    scene.shadowBvh.occluded(packet, hit);
    for (int i = 0; i < packet.count; ++i) {
      if (hit[i]) blocked[point[i]] |= RayMask(1u << ray[i]);
    }
    packet.count = 0;
  };
  // Direction by direction, point by point: neighbouring lanes run alike.
  packet.count = 0;
  for (std::size_t j = 0; j < rays.size(); ++j) {
    for (int i = 0; i < count; ++i) {
      if (!(todo[i] & (1u << j))) continue;
      const int k = packet.count++;
      point[k] = i, ray[k] = int(j);
      packet.ox[k] = float(origins[i].point.x);
      packet.oy[k] = float(origins[i].point.y);
      packet.oz[k] = float(origins[i].point.z);
      packet.dx[k] = float(rays[j].x), packet.dy[k] = float(rays[j].y);
      packet.dz[k] = float(rays[j].z);
      packet.tfar[k] = float(origins[i].reach);
      packet.own[k] = origins[i].own;
      if (packet.count == kMaxPacket) trace();
    }
  }
  if (packet.count > 0) trace();
}

std::uint8_t shadowBandAt(const PosedScene& scene, const ShadowOrigin& origin, RayMask rays) {
  RayMask blocked = 0;
  traceBlocked(scene, &origin, &rays, 1, &blocked);
  return bandOf(scene.shadow, rays, blocked);
}

}  // namespace crackfx::render
