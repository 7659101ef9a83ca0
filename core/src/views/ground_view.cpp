// ViewMode::Ground: the solved ground plane drawn over the plate, so a user can check that the
// horizon, floor line, field of view and object height give a believable floor.
#include <algorithm>
#include <cmath>

#include "crackfx/camera.h"

namespace crackfx {

namespace {

struct Rgb {
  float r, g, b;
};

constexpr Rgb kGridColour{0.85f, 0.85f, 0.85f};
constexpr Rgb kHorizonColour{0.0f, 0.8f, 1.0f};
constexpr Rgb kFloorColour{1.0f, 0.85f, 0.0f};
constexpr Rgb kTopColour{1.0f, 0.2f, 0.8f};

// Premultiplied "over": a flat colour of coverage `a` over the pixel.
void over(float* px, Rgb c, double a) {
  if (a <= 0) return;
  const float fa = float(std::min(a, 1.0));
  px[0] = c.r * fa + px[0] * (1 - fa);
  px[1] = c.g * fa + px[1] * (1 - fa);
  px[2] = c.b * fa + px[2] * (1 - fa);
  px[3] = fa + px[3] * (1 - fa);
}

// Coverage of a line of `width` output pixels at `distance` output pixels from its centre.
double lineCoverage(double distance, double width) {
  return std::clamp(0.5 * width + 0.5 - distance, 0.0, 1.0);
}

// Coverage of the grid lines of one world axis: `u` the world coordinate (metres) measured from a
// line, `gradient` how many metres one output pixel spans along it, `spacing` metres.
double gridCoverage(double u, double gradient, double spacing, double width) {
  const double pixelsPerCell = spacing / std::max(gradient, 1e-300);
  const double fade = std::clamp((pixelsPerCell - 3.0) / 6.0, 0.0, 1.0);  // too dense: moiré
  if (fade <= 0) return 0;
  const double w = u / spacing;
  const double toLine = std::abs(w - std::round(w)) * spacing;
  return fade * lineCoverage(toLine / std::max(gradient, 1e-300), width);
}

// Grid coverage at canonical point p (rows below the horizon only). Lines are 1 m apart (strong)
// with 0.1 m lines (faint) for small objects, x lines centred on the object, depth lines through
// the floor line.
double groundGrid(const Camera& c, Vec2 p, double scale, double objectX) {
  const Vec3 d = c.forward * c.focal + c.right * (p.x - 0.5 * c.frameWidth) +
                 c.up * (p.y - 0.5 * c.frameHeight);
  if (!(d.y < 0)) return 0;
  const double t = -c.position.y / d.y;  // ground hit = position + d t
  const double x = d.x * t, z = c.position.z + d.z * t;
  // Screen-space derivatives per output pixel: d/dp.x = right t; d/dp.y = up t + d t up.y / -d.y.
  const double dtdy = t * c.up.y / -d.y;
  const double px = 1.0 / scale;
  const double gx = std::hypot(t, d.x * dtdy) * px;                 // |grad x| metres/pixel
  const double gz = std::hypot(0.0, c.up.z * t + d.z * dtdy) * px;  // |grad z| metres/pixel
  const double width = std::max(1.0, 0.75 * scale);
  const double u = x - objectX, v = z + c.floorDepth;
  const double strong = std::max(gridCoverage(u, gx, 1.0, width), gridCoverage(v, gz, 1.0, width));
  const double faint =
      std::max(gridCoverage(u, gx, 0.1, width), gridCoverage(v, gz, 0.1, width)) * 0.35;
  return std::max(0.8 * strong, faint);
}

}  // namespace

void drawGroundView(const Camera& camera, const Image& plate, double scale, const PixelRect& window,
                    const ImageView& out) {
  const PixelRect w = window.intersect(out.bounds);
  const double objectX =
      camera
          .onDepthPlane(
              {0.5 * (camera.objectBounds.min.x + camera.objectBounds.max.x), camera.floorY},
              camera.floorDepth)
          .x;
  const double lineWidth = std::max(1.5, 1.5 * scale);
  for (int iy = w.y1; iy < w.y2; ++iy) {
    const double yImage = iy + 0.5;
    for (int ix = w.x1; ix < w.x2; ++ix) {
      float* px = out.at(ix, iy);
      const bool inPlate =
          plate.channels == 4 && ix >= 0 && iy >= 0 && ix < plate.width && iy < plate.height;
      for (int k = 0; k < 4; ++k) px[k] = inPlate ? plate.at(ix, iy)[k] : 0.0f;
      const Vec2 p{(ix + 0.5) / scale, yImage / scale};
      over(px, kGridColour, groundGrid(camera, p, scale, objectX));
      over(px, kTopColour,
           0.5 *
               lineCoverage(std::abs(yImage - camera.objectBounds.max.y * scale), 0.5 * lineWidth));
      over(px, kFloorColour, lineCoverage(std::abs(yImage - camera.floorY * scale), lineWidth));
      over(px, kHorizonColour, lineCoverage(std::abs(yImage - camera.horizonY * scale), lineWidth));
    }
  }
}

}  // namespace crackfx
