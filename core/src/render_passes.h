// The two passes of renderFractureFrame, separate so that the benchmark can time each:
// traceCentres (what every pixel centre of the window and its apron sees) and shadeWindow
// (edge samples, shading, output).
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "render_frame.h"

namespace crackfx::render {

constexpr int kBlock = 4;  // packet blocks: 4x4 image pixels, aligned on the image pixel grid

inline int floorDiv(int a, int b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

// Camera rays through image-pixel positions, and where they end.
struct PixelRays {
  const Camera& camera;
  double scale;  // image pixels per canonical pixel

  // Direction of the ray through image-pixel position (px, py), scaled to a unit component
  // along the view axis (so distances along it are depths): no square root per ray.
  Vec3 direction(double px, double py) const {
    const double k = 1.0 / (scale * camera.focal);
    const double u = (px - 0.5 * camera.frameWidth * scale) * k;
    const double v = (py - 0.5 * camera.frameHeight * scale) * k;
    return camera.forward + camera.right * u + camera.up * v;
  }
  // Distance to the ground plane (setting `ground`), or infinity for rays that never meet it.
  double groundDistance(const Vec3& d, bool& ground) const {
    ground = camera.position.y > 0 && d.y < 0;
    return ground ? -camera.position.y / d.y : std::numeric_limits<double>::infinity();
  }
};

// The key of a traced sample: the face group of the primitive hit, else ground or sky.
inline int keyOfHit(const FractureFrame& frame, int prim, bool ground) {
  if (prim != kNoHit) return frame.triangleGroup[prim];
  return ground ? kKeyGround : kKeyMiss;
}

// What each pixel centre of a window and of the 1-pixel apron around it sees: a face group, or
// kKeyGround / kKeyMiss.
struct CentreSamples {
  PixelRect apron;
  int bx0 = 0, by0 = 0, blocksX = 0, blocksY = 0;  // the blocks covering the apron
  std::vector<std::uint8_t> blockTraced;           // 1 where some fragment's screen bounds reach
  std::vector<int> keys;

  bool traced(int x, int y) const {
    return blockTraced[std::size_t(floorDiv(y, kBlock) - by0) * blocksX +
                       (floorDiv(x, kBlock) - bx0)] != 0;
  }
  int key(int x, int y) const {
    return keys[std::size_t(y - apron.y1) * apron.width() + (x - apron.x1)];
  }
};

void traceCentres(const FractureFrame& frame, const PixelRect& window, double scale, int threads,
                  CentreSamples& out);

void shadeWindow(const FractureFrame& frame, const CentreSamples& centres, const PixelRect& window,
                 double scale, int threads, const ImageView& out);

}  // namespace crackfx::render
