// Stage 7: simulation parameters, the recorded run's poses and the sim-space frame. The live
// Bullet world is in sim_world.cpp, the caches in sim_cache.cpp.
#include "crackfx/simulation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/number_text.h"
#include "simulation/sim_internal.h"

namespace crackfx {

namespace {

Status inRange(const char* name, double v, double lo, double hi, const char* unit) {
  if (v >= lo && v <= hi) return Status::success();
  return Status::error(std::string(name) + " is " + numberText(v) + unit + ": set it between " +
                       numberText(lo) + " and " + numberText(hi) + unit);
}

}  // namespace

SimParams defaultSimParams() {
  return SimParams{};
}

Status validate(const SimParams& p) {
  const Status checks[] = {
      inRange("Gravity", p.gravity, 0, 100, " m/s^2"),
      inRange("Restitution", p.restitution, 0, 1, ""),
      inRange("Friction", p.friction, 0, 5, ""),
      inRange("Density", p.density, 1, 100000, " kg/m^3"),
      inRange("Linear Damping", p.linearDamping, 0, 0.99, ""),
      inRange("Angular Damping", p.angularDamping, 0, 0.99, ""),
      inRange("Rest Speed", p.restSpeed, 1e-6, 10, " object heights/s"),
      inRange("Rest Spin", p.restSpin, 1e-6, 100, " rad/s"),
      inRange("Rest Duration", p.restDuration, 0, 10, " s"),
      inRange("Max Duration", p.maxDuration, 0.1, 600, " s"),
  };
  for (const Status& s : checks) {
    if (!s) return s;
  }
  return Status::success();
}

std::size_t SimRecord::bytes() const {
  std::size_t b = sizeof(*this) + 3 * sizeof(std::int64_t) * releaseStep.size();
  for (const auto& s : samples) b += s.capacity() * sizeof(float);
  return b;
}

Pose SimRecord::pose(int i, std::int64_t k, const Pose& rest) const {
  const std::int64_t r = releaseStep[i];
  if (r < 0 || k < r) return rest;
  const std::vector<float>& s = samples[i];
  const std::int64_t count = std::int64_t(s.size() / kSampleFloats);
  const float* f = s.data() + kSampleFloats * std::min(k - r, count - 1);
  Pose p;
  p.translation = origin + Vec3{f[0], f[1], f[2]} * (1.0 / scale);
  const double x = f[3], y = f[4], z = f[5], w = f[6];
  const double inv = 1.0 / std::sqrt(w * w + x * x + y * y + z * z);
  p.rotation = {w * inv, x * inv, y * inv, z * inv};
  return p;
}

void simFrame(const SimSetup& setup, Vec3& origin, double& scale) {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const SimSetup::Body& b : setup.bodies) {
    for (const Vec3& v : b.points) {
      const Vec3 w = transform(b.rest, v);
      lo = {std::min(lo.x, w.x), std::min(lo.y, w.y), std::min(lo.z, w.z)};
      hi = {std::max(hi.x, w.x), std::max(hi.y, w.y), std::max(hi.z, w.z)};
    }
  }
  if (setup.bodies.empty()) {
    origin = {};
    scale = 1;
    return;
  }
  origin = {0.5 * (lo.x + hi.x), 0.0, 0.5 * (lo.z + hi.z)};
  const double height = std::max({hi.y - lo.y, 1e-3 * (hi.x - lo.x), 1e-9});
  scale = kSimHeight / height;
}

void releaseSteps(const ReleaseSchedule& schedule, double& t0, std::vector<std::int64_t>& steps) {
  t0 = kNever;
  for (double t : schedule.time) t0 = std::min(t0, t);
  steps.assign(schedule.time.size(), -1);
  if (!std::isfinite(t0)) return;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (std::isfinite(schedule.time[i])) {
      // Clamped far beyond any maxDuration, so the conversion is always defined.
      const double k = std::ceil((schedule.time[i] - t0) / kSimStep);
      steps[i] = std::int64_t(std::min(k, 1e15));
    }
  }
}

}  // namespace crackfx
