// When each fragment lets go, and how it leaves: release times from the crack timing, an outward
// burst from the impacts and a spin, random factors keyed by (seed, stream, fragment id).
#include "fragments/release.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/number_text.h"
#include "crackfx/rng.h"

namespace crackfx {

namespace {

constexpr double kBurstGravity = 9.81;   // the speed scale's gravity (not the sim's: g may be 0)
constexpr double kVerticalShare = 0.35;  // how much of the in-plane offset's height is kept
constexpr double kLift = 0.3;            // the "little up" added to every burst direction
constexpr double kDepthJitter = 0.25;    // random toward/away from the camera

// A random unit vector from the fragment's own stream (rejection sampling: no trigonometry, so
// the same bits wherever the libm differs). `flat`: in the horizontal plane.
Vec3 randomDirection(Rng& rng, bool flat) {
  for (int tries = 0; tries < 64; ++tries) {
    const Vec3 v{rng.range(-1, 1), flat ? 0.0 : rng.range(-1, 1), rng.range(-1, 1)};
    const double l2 = dot(v, v);
    if (l2 > 1e-4 && l2 <= 1) return v * (1.0 / std::sqrt(l2));
  }
  return {0, 1, 0};
}

// Per fragment: the latest completion of the crack edges on its boundary, and whether it has any.
void boundaryTimes(const std::vector<Fragment>& fragments, const LayerEdgeTimes layers[2],
                   std::vector<double>& latest, std::vector<char>& hasEdges, double& whole) {
  int maxId = -1;
  for (const Fragment& f : fragments) maxId = std::max(maxId, f.id);
  std::vector<int> index(std::size_t(maxId + 1), -1);
  for (std::size_t i = 0; i < fragments.size(); ++i) {
    if (fragments[i].id >= 0) index[fragments[i].id] = int(i);
  }
  latest.assign(fragments.size(), -kNever);
  hasEdges.assign(fragments.size(), 0);
  whole = -kNever;
  for (int l = 0; l < 2; ++l) {
    if (layers[l].graph == nullptr) continue;
    const std::vector<CrackEdge>& edges = layers[l].graph->edges;
    for (std::size_t e = 0; e < edges.size() && e < layers[l].complete.size(); ++e) {
      const double t = layers[l].complete[e];
      if (std::isfinite(t)) whole = std::max(whole, t);
      for (int cell : {edges[e].cellLeft, edges[e].cellRight}) {
        if (cell < 0 || cell > maxId || index[cell] < 0) continue;
        latest[index[cell]] = std::max(latest[index[cell]], t);
        hasEdges[index[cell]] = 1;
      }
    }
  }
}

// The nearest enabled impact on the image (ties: the first), or null.
const ImpactPoint* nearestImpact(const std::vector<ImpactPoint>& impacts, Vec2 p) {
  const ImpactPoint* best = nullptr;
  double bestD = 1e300;
  for (const ImpactPoint& i : impacts) {
    if (!i.enabled || !std::isfinite(i.position.x) || !std::isfinite(i.position.y)) continue;
    const double d = distance(i.position, p);
    if (d < bestD) {
      bestD = d;
      best = &i;
    }
  }
  return best;
}

Vec3 burstVelocity(const Fragment& f, const Camera& camera, const std::vector<ImpactPoint>& impacts,
                   Vec3 objectCentre, const ReleaseParams& params) {
  Rng rng(params.seed, kStreamBurst, f.pieceId);
  const Vec3 centre = f.rest.translation;
  const ImpactPoint* impact = nearestImpact(impacts, camera.project(centre));
  const Vec3 from = impact ? camera.onDepthPlane(impact->position, f.planeDepth) : objectCentre;
  Vec3 out = centre - from;
  out.y *= kVerticalShare;  // mostly horizontal
  const double l = length(out);
  out = l > 1e-6 * camera.objectHeight ? out * (1.0 / l) : randomDirection(rng, true);
  out.y += kLift;
  out.z += rng.range(-kDepthJitter, kDepthJitter);
  const double speed =
      params.burst * std::sqrt(kBurstGravity * camera.objectHeight) * rng.range(0.5, 1.5);
  return normalize(out) * speed;
}

Vec3 spinVelocity(const Fragment& f, const Camera& camera, const ReleaseParams& params) {
  Rng rng(params.seed, kStreamSpin, f.pieceId);
  const Vec3 axis = randomDirection(rng, false);
  return axis *
         (params.spin * std::sqrt(kBurstGravity / camera.objectHeight) * rng.range(0.5, 1.5));
}

}  // namespace

ReleaseParams defaultReleaseParams() {
  return ReleaseParams{};
}

Status validate(const ReleaseParams& p) {
  if (!(p.delay >= 0 && p.delay <= 3600)) {
    return Status::error("Release Delay is " + numberText(p.delay) +
                         " s: set it between 0 and 3600 s");
  }
  if (!(p.burst >= 0 && p.burst <= 10)) {
    return Status::error("Burst is " + numberText(p.burst) + ": set it between 0 and 10");
  }
  if (!(p.spin >= 0 && p.spin <= 20)) {
    return Status::error("Spin is " + numberText(p.spin) + ": set it between 0 and 20");
  }
  return Status::success();
}

Status scheduleFromEdgeTimes(const std::vector<Fragment>& fragments, const LayerEdgeTimes layers[2],
                             const Camera& camera, const std::vector<ImpactPoint>& impacts,
                             const ReleaseParams& params, ReleaseSchedule& out) {
  out = ReleaseSchedule{};
  if (Status s = validate(params); !s) return s;
  if (!(camera.objectHeight > 0)) {
    return Status::error(
        "the camera is not set up: check the Horizon, Floor Line and Object Height");
  }
  std::vector<double> latest;
  std::vector<char> hasEdges;
  double whole;
  boundaryTimes(fragments, layers, latest, hasEdges, whole);
  Vec3 objectCentre;
  for (const Fragment& f : fragments) objectCentre = objectCentre + f.rest.translation;
  if (!fragments.empty()) objectCentre = objectCentre * (1.0 / double(fragments.size()));

  const bool cracked = std::isfinite(whole);
  for (std::size_t i = 0; i < fragments.size(); ++i) {
    double t = kNever;
    if (!hasEdges[i]) {
      t = cracked ? whole : kNever;  // no crack of its own: goes with the object
    } else if (std::isfinite(latest[i])) {
      t = params.mode == ReleaseMode::PerFragment ? latest[i] : whole;
    }
    out.time.push_back(std::isfinite(t) ? t + params.delay : kNever);
    out.linearVelocity.push_back(
        burstVelocity(fragments[i], camera, impacts, objectCentre, params));
    out.angularVelocity.push_back(spinVelocity(fragments[i], camera, params));
  }
  return Status::success();
}

}  // namespace crackfx
