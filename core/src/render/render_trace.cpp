// traceCentres: the block masks, then per block one 16-ray packet where fragments may be seen,
// and one 16-ray shadow packet per light direction where some pixel casts shadow rays.
#include <algorithm>
#include <cmath>

#include "crackfx/parallel.h"
#include "render/render_passes.h"
#include "render/render_shadow.h"

namespace crackfx::render {
namespace {

// Marks the blocks that a canonical box (widened by a pixel, so that sub-pixel samples stay
// inside) may touch, or every block when `everywhere`.
void markBox(const Box2& box, bool everywhere, double scale, const CentreSamples& c,
             std::vector<std::uint8_t>& mask) {
  const PixelRect& a = c.apron;
  auto block = [](double v, int lo, int hi) {
    return floorDiv(int(std::clamp(std::floor(v), double(lo), double(hi))), kBlock);
  };
  int x0 = 0, y0 = 0, x1 = c.blocksX - 1, y1 = c.blocksY - 1;
  if (!everywhere) {
    if (box.empty()) return;
    x0 = std::max(block(box.min.x * scale - 1, a.x1 - 1, a.x2) - c.bx0, 0);
    x1 = std::min(block(box.max.x * scale + 1, a.x1 - 1, a.x2) - c.bx0, c.blocksX - 1);
    y0 = std::max(block(box.min.y * scale - 1, a.y1 - 1, a.y2) - c.by0, 0);
    y1 = std::min(block(box.max.y * scale + 1, a.y1 - 1, a.y2) - c.by0, c.blocksY - 1);
  }
  for (int by = y0; by <= y1; ++by) {
    auto row = mask.begin() + std::ptrdiff_t(by) * c.blocksX;
    std::fill(row + x0, row + x1 + 1, 1);
  }
}

// The x range of the convex polygon `outline` between heights y0 and y1, or false if it does
// not reach there.
bool xRangeBetween(const std::vector<Vec2>& outline, double y0, double y1, double& x0, double& x1) {
  x0 = 1e300, x1 = -1e300;
  const std::size_t n = outline.size();
  for (std::size_t i = 0; i < n; ++i) {  // each edge clipped to the band
    Vec2 a = outline[i], b = outline[(i + 1) % n];
    if (a.y > b.y) std::swap(a, b);
    if (b.y < y0 || a.y > y1) continue;
    const double dy = b.y - a.y;
    const Vec2 lo = dy > 0 && a.y < y0 ? a + (b - a) * ((y0 - a.y) / dy) : a;
    const Vec2 hi = dy > 0 && b.y > y1 ? a + (b - a) * ((y1 - a.y) / dy) : b;
    x0 = std::min({x0, lo.x, hi.x});
    x1 = std::max({x1, lo.x, hi.x});
  }
  return x0 <= x1;
}

// Marks the blocks whose pixels (widened by a pixel, for safety) the convex outline (canonical
// pixels) may touch, block row by block row.
void markOutline(const std::vector<Vec2>& outline, double scale, const CentreSamples& c,
                 std::vector<std::uint8_t>& mask) {
  if (outline.empty()) return;
  const PixelRect& a = c.apron;
  for (int by = 0; by < c.blocksY; ++by) {
    const double y0 = (c.by0 + by) * kBlock - 1.0, y1 = y0 + kBlock + 2.0;  // image pixels
    double x0 = 0, x1 = 0;
    if (!xRangeBetween(outline, y0 / scale, y1 / scale, x0, x1)) continue;
    auto block = [&](double v) {
      return floorDiv(int(std::clamp(std::floor(v), double(a.x1 - 1), double(a.x2))), kBlock);
    };
    const int bx0 = std::max(block(x0 * scale - 1) - c.bx0, 0);
    const int bx1 = std::min(block(x1 * scale + 1) - c.bx0, c.blocksX - 1);
    auto row = mask.begin() + std::ptrdiff_t(by) * c.blocksX;
    if (bx0 <= bx1) std::fill(row + bx0, row + bx1 + 1, 1);
  }
}

// The blocks some fragment's projected bounds may touch (a fragment partly behind the camera
// marks every block), and those its ground shadow may touch.
void markBlocks(const PosedScene& frame, double scale, CentreSamples& c) {
  const std::size_t blocks = std::size_t(c.blocksX) * c.blocksY;
  c.blockTraced.assign(blocks, 0);
  c.blockGroundShadow.assign(blocks, 0);
  for (const FragmentState& f : frame.fragments) {
    markBox(f.screen, f.behindCamera, scale, c, c.blockTraced);
    if (c.shadows) markOutline(f.groundShadow, scale, c, c.blockGroundShadow);
  }
}

// Ground or sky at a pixel centre no fragment can reach (the same test as for traced rays).
int backgroundKey(const PixelRays& rays, int x, int y) {
  bool ground = false;
  rays.groundDistance(rays.direction(x + 0.5, y + 0.5), ground);
  return ground ? kKeyGround : kKeyMiss;
}

// The keys of the 16 pixels of the block at (x0, y0), all traced as one packet.
void traceBlock(const PosedScene& frame, const PixelRays& rays, int x0, int y0, int* keys) {
  RayPacket packet;
  packet.count = kBlock * kBlock;
  packet.origin[0] = float(frame.camera.position.x);
  packet.origin[1] = float(frame.camera.position.y);
  packet.origin[2] = float(frame.camera.position.z);
  bool ground[kBlock * kBlock];
  for (int i = 0; i < kBlock * kBlock; ++i) {
    const Vec3 d = rays.direction(x0 + i % kBlock + 0.5, y0 + i / kBlock + 0.5);
    packet.tfar[i] = float(rays.groundDistance(d, ground[i]));
    packet.dx[i] = float(d.x), packet.dy[i] = float(d.y), packet.dz[i] = float(d.z);
  }
  int prim[kBlock * kBlock];
  frame.bvh.intersect(packet, true, prim);
  for (int i = 0; i < kBlock * kBlock; ++i) keys[i] = keyOfHit(frame, prim[i], ground[i]);
}

// The blocked directions of the 16 pixels of a block whose keys are known: one packet per
// light direction over the pixels that cast shadow rays (always the whole block, whatever the
// window); `todo` gets the rays each pixel casts.
void shadeBlock(const PosedScene& frame, const PixelRays& rays, const CentreSamples& c, int x0,
                int y0, const int* keys, RayMask* todo, RayMask* blocked) {
  ShadowOrigin origins[kBlock * kBlock];
  bool any = false;
  for (int i = 0; i < kBlock * kBlock; ++i) {
    const int x = x0 + i % kBlock, y = y0 + i / kBlock;
    todo[i] = shadowRaysOf(frame, c, keys[i], x, y);
    if (todo[i] != 0) origins[i] = surfaceOrigin(frame, keys[i], rays.direction(x + 0.5, y + 0.5));
    any = any || todo[i] != 0;
  }
  if (any) traceBlocked(frame, origins, todo, kBlock * kBlock, blocked);
}

void traceBlockRow(const PosedScene& frame, double scale, int by, CentreSamples& c) {
  const PixelRays rays{frame.camera, scale};
  const PixelRect& a = c.apron;
  const int y0 = (c.by0 + by) * kBlock;
  for (int bx = 0; bx < c.blocksX; ++bx) {
    const int x0 = (c.bx0 + bx) * kBlock;
    int keys[kBlock * kBlock];
    if (c.blockTraced[std::size_t(by) * c.blocksX + bx]) {
      traceBlock(frame, rays, x0, y0, keys);
    } else {
      for (int i = 0; i < kBlock * kBlock; ++i) {
        keys[i] = backgroundKey(rays, x0 + i % kBlock, y0 + i / kBlock);
      }
    }
    RayMask cast[kBlock * kBlock] = {}, blocked[kBlock * kBlock] = {};
    if (c.shadows) shadeBlock(frame, rays, c, x0, y0, keys, cast, blocked);
    for (int i = 0; i < kBlock * kBlock; ++i) {
      const int x = x0 + i % kBlock, y = y0 + i / kBlock;
      if (!a.contains(x, y)) continue;
      c.keys[c.index(x, y)] = keys[i];
      if (!c.shadows) continue;
      const int band = cast[i] != 0 ? bandOf(frame.shadow, cast[i], blocked[i]) : 0;
      c.shade[c.index(x, y)] = std::uint16_t(band << CentreSamples::kBandShift | blocked[i]);
    }
  }
}

}  // namespace

void traceCentres(const PosedScene& frame, const PixelRect& window, double scale, int threads,
                  bool shadows, CentreSamples& c) {
  c.apron = {window.x1 - 1, window.y1 - 1, window.x2 + 1, window.y2 + 1};
  c.bx0 = floorDiv(c.apron.x1, kBlock);
  c.by0 = floorDiv(c.apron.y1, kBlock);
  c.blocksX = floorDiv(c.apron.x2 - 1, kBlock) - c.bx0 + 1;
  c.blocksY = floorDiv(c.apron.y2 - 1, kBlock) - c.by0 + 1;
  c.shadows = shadows && frame.shadow.enabled;
  markBlocks(frame, scale, c);
  const std::size_t pixels = std::size_t(c.apron.width()) * c.apron.height();
  if (c.capacity < pixels) {
    c.keys.reset(new int[pixels]);
    c.shade.reset(new std::uint16_t[pixels]);
    c.capacity = pixels;
  }
  parallelFor(c.blocksY, threads, [&](int by) { traceBlockRow(frame, scale, by, c); });
}

}  // namespace crackfx::render
