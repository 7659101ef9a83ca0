// The two passes of renderFractureFrame, separate so that the benchmark can time each:
// traceCentres (what every pixel centre of the window and its apron sees, and its shadow band)
// and shadeWindow (edge samples, shading, outputs).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "render/render_frame.h"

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
inline int keyOfHit(const PosedScene& frame, int prim, bool ground) {
  if (prim != kNoHit) return frame.triangleGroup[prim];
  return ground ? kKeyGround : kKeyMiss;
}

// Depth (metres along the view axis) where the camera ray `d` (PixelRays::direction) meets the
// surface of `key`: a face group's plane or the ground; +infinity for the sky.
inline double keyDepth(const PosedScene& frame, int key, const Vec3& d) {
  const Vec3 o = frame.camera.position;
  if (key == kKeyMiss) return std::numeric_limits<double>::infinity();
  if (key == kKeyGround) return -o.y / d.y;
  const FaceGroup& g = frame.groups[key];
  return (g.offset - dot(g.normal, o)) / dot(g.normal, d);
}

// What each pixel centre of a window and of the 1-pixel apron around it sees: a face group, or
// kKeyGround / kKeyMiss; and, when shadows are traced, its shadow band.
struct CentreSamples {
  PixelRect apron;
  int bx0 = 0, by0 = 0, blocksX = 0, blocksY = 0;  // the blocks covering the apron
  std::vector<std::uint8_t> blockTraced;           // 1 where some fragment's screen bounds reach
  std::vector<std::uint8_t> blockGroundShadow;     // 1 where some fragment's ground shadow may
  bool shadows = false;                            // bands were traced
  // Per apron pixel, every one written by traceCentres (so never zero-filled: fresh memory is
  // slow to touch twice); bands and blocked only when shadows are traced. The buffers are kept
  // for the next window (`capacity` pixels each) when the samples are reused.
  std::unique_ptr<int[]> keys;
  // The shadow: the light directions blocked (a RayMask, 9 bits) and, above them, the band
  // (0 = lit .. ShadowSetup::bands = umbra).
  std::unique_ptr<std::uint16_t[]> shade;
  std::size_t capacity = 0;

  std::size_t block(int x, int y) const {
    return std::size_t(floorDiv(y, kBlock) - by0) * blocksX + (floorDiv(x, kBlock) - bx0);
  }
  bool traced(int x, int y) const { return blockTraced[block(x, y)] != 0; }
  bool groundShadow(int x, int y) const { return shadows && blockGroundShadow[block(x, y)] != 0; }
  std::size_t index(int x, int y) const {
    return std::size_t(y - apron.y1) * apron.width() + (x - apron.x1);
  }
  int key(int x, int y) const { return keys[index(x, y)]; }
  static constexpr int kBandShift = 12;
  int band(int x, int y) const { return shadows ? shade[index(x, y)] >> kBandShift : 0; }
  std::uint16_t blockedAt(int x, int y) const {
    return shadows ? shade[index(x, y)] & ((1u << kBandShift) - 1) : 0;
  }
};

// The shadow rays (a ShadowSetup ray mask) a sample with `key` at pixel (x, y) casts: none,
// the ground's or a face's.
inline std::uint16_t shadowRaysOf(const PosedScene& frame, const CentreSamples& c, int key, int x,
                                  int y) {
  if (key >= 0) return c.shadows && frame.groups[key].receivesShadow ? frame.shadow.faceRays : 0;
  return key == kKeyGround && c.groundShadow(x, y) ? frame.shadow.groundRays : 0;
}

// `shadows`: trace the bands too (only the shaded outputs need them).
void traceCentres(const PosedScene& frame, const PixelRect& window, double scale, int threads,
                  bool shadows, CentreSamples& out);

// Which outputs a window computes, and the frame-wide data they need beyond one pose set.
struct Outputs {
  RenderTargets targets;
  const std::vector<FragmentMotion>* motion = nullptr;  // for targets.motion
  double motionFrames = 1.0;

  bool shaded() const {
    return targets.beauty.data != nullptr || targets.fragments.data != nullptr ||
           targets.shadow.data != nullptr;
  }
};

void shadeWindow(const PosedScene& frame, const CentreSamples& centres, const PixelRect& window,
                 double scale, int threads, const Outputs& outputs);

}  // namespace crackfx::render
