#include "layers/painted_shadow.h"

#include <algorithm>
#include <cmath>

namespace crackfx::shadow {
namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

double luminance(const float* rgb) {
  return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
}

float objectCoverage(const Layers& l, int x, int y) {
  float v = l.matte[kFrontLayer].at(x, y)[0];
  if (l.hasBack()) v = std::max(v, l.matte[kBackLayer].at(x, y)[0]);
  return v;
}

// The object's coverage grown by a pixel: its antialiased rim mixes in the object's colours.
float grownCoverage(const Layers& l, int x, int y) {
  float v = 0;
  for (int j = std::max(0, y - 1); j <= std::min(l.height - 1, y + 1); ++j) {
    for (int i = std::max(0, x - 1); i <= std::min(l.width - 1, x + 1); ++i) {
      v = std::max(v, objectCoverage(l, i, j));
    }
  }
  return v;
}

Vec2 canonicalCentre(const Layers& l, int x, int y) {
  return {(x + 0.5) / l.scale, (y + 0.5) / l.scale};
}

// Sums over the painted shadow, in row-major order.
struct ShadowSums {
  double total = 0, onGround = 0;   // matte values, all and on the ground
  double weight = 0, x = 0, z = 0;  // ground points weighted by matte x ground area
  double fitNumerator = 0, fitDenominator = 0, fitWeight = 0;  // the darkness fit
};

// A pixel's area on the ground is proportional to its depth cubed (a ray of unit forward
// component d meets the ground at depth s: dA = s^3 du dv / camera height).
void addGround(const Camera& camera, Vec2 canonical, double s, ShadowSums& sums) {
  const Ray ray = camera.ray(canonical);
  if (!(camera.position.y > 0 && ray.direction.y < 0)) return;
  const Vec3 p = ray.origin + ray.direction * (-camera.position.y / ray.direction.y);
  const double depth = camera.depth(p);
  const double w = s * depth * depth * depth;
  sums.onGround += s;
  sums.weight += w;
  sums.x += w * p.x;
  sums.z += w * p.z;
}

ShadowSums sumShadow(const Camera& camera, const Layers& l, const Image& plate,
                     const Image& cleanBase) {
  ShadowSums sums;
  for (int y = 0; y < l.height; ++y) {
    for (int x = 0; x < l.width; ++x) {
      const double s = l.shadowMatte.at(x, y)[0];
      if (!(s > 0)) continue;
      sums.total += s;
      addGround(camera, canonicalCentre(l, x, y), s, sums);
      // plate = clean x (1 - d s): least squares on luminance, outside the object and its rim.
      const double q = s * (1.0 - grownCoverage(l, x, y));
      const double clean = luminance(l.backgroundAt(cleanBase, x, y));
      const double painted = luminance(plate.at(x, y));
      sums.fitNumerator += q * s * clean * (clean - painted);
      sums.fitDenominator += q * (s * clean) * (s * clean);
      sums.fitWeight += q;
    }
  }
  return sums;
}

// The object's centroid on screen (canonical pixels), from its mattes.
bool objectCentroid(const Layers& l, Vec2& centroid) {
  double w = 0, x = 0, y = 0;
  for (int j = 0; j < l.height; ++j) {
    for (int i = 0; i < l.width; ++i) {
      const double o = objectCoverage(l, i, j);
      if (!(o > 0)) continue;
      const Vec2 c = canonicalCentre(l, i, j);
      w += o, x += o * c.x, y += o * c.y;
    }
  }
  if (!(w > 0)) return false;
  centroid = {x / w, y / w};
  return true;
}

void estimateDirection(const Camera& camera, const Layers& l, const ShadowSums& sums,
                       PaintedLight& out) {
  Vec2 centre;
  if (!objectCentroid(l, centre)) return;
  const Vec3 c = camera.onDepthPlane(centre, camera.floorDepth);
  const double height = c.y;
  if (!(height > 0) || !std::isfinite(height)) return;
  const double dx = sums.x / sums.weight - c.x, dz = sums.z / sums.weight - c.z;
  const double reach = std::sqrt(dx * dx + dz * dz);
  out.hasDirection = true;
  if (!(reach > 1e-3 * height)) {  // the shadow right under the object: any azimuth
    out.azimuthDegrees = std::nan("");
    out.elevationDegrees = kMaxElevation;
    return;
  }
  // The light is the other way from the shadow: towardLight's horizontal part is
  // (sin azimuth, cos azimuth) in (x, z).
  out.azimuthDegrees = std::atan2(-dx, -dz) * kDegrees;
  out.elevationDegrees =
      std::clamp(std::atan2(height, reach) * kDegrees, kMinElevation, kMaxElevation);
}

}  // namespace

PaintedLight estimateLight(const Camera& camera, const Layers& l, const Image& plate,
                           const Image* background) {
  PaintedLight out;
  if (l.shadowMatte.empty()) return out;
  const ShadowSums sums = sumShadow(camera, l, plate, backgroundBase(plate, background));
  if (!(sums.total > 0)) {
    out.warning =
        "ShadowMatte is empty, so the light cannot be taken from the painted shadow: the Light "
        "parameters are used; paint the shadow into the matte or untick Light From Painted "
        "Shadow";
    return out;
  }
  if (sums.onGround < 0.5 * sums.total || !(sums.weight > 0)) {
    out.warning =
        "ShadowMatte does not touch the ground (most of it is above the Horizon, where there is "
        "no ground), so the light cannot be taken from it: the Light parameters are used; move "
        "the Horizon handle above the painted shadow or untick Light From Painted Shadow";
    return out;
  }
  estimateDirection(camera, l, sums, out);
  if (sums.fitWeight >= 1.0 && sums.fitDenominator > 0) {
    out.hasDarkness = true;
    out.darkness = std::clamp(sums.fitNumerator / sums.fitDenominator, 0.0, 1.0);
  }
  return out;
}

}  // namespace crackfx::shadow
