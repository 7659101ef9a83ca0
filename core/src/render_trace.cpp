// traceCentres: the block masks, then per block one 16-ray packet where fragments may be seen,
// and one 16-ray shadow packet per light direction where some pixel casts shadow rays.
#include <algorithm>
#include <cmath>

#include "crackfx/parallel.h"
#include "render_passes.h"
#include "render_shadow.h"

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

// The blocks some fragment's projected bounds may touch (a fragment partly behind the camera
// marks every block), and those its ground shadow may touch.
void markBlocks(const PosedScene& frame, double scale, CentreSamples& c) {
  const std::size_t blocks = std::size_t(c.blocksX) * c.blocksY;
  c.blockTraced.assign(blocks, 0);
  c.blockGroundShadow.assign(blocks, 0);
  for (const FragmentState& f : frame.fragments) {
    markBox(f.screen, f.behindCamera, scale, c, c.blockTraced);
    if (c.shadows) markBox(f.groundShadow, false, scale, c, c.blockGroundShadow);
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
// window).
void shadeBlock(const PosedScene& frame, const PixelRays& rays, const CentreSamples& c, int x0,
                int y0, const int* keys, RayMask* blocked) {
  ShadowOrigin origins[kBlock * kBlock];
  RayMask todo[kBlock * kBlock];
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
    RayMask blocked[kBlock * kBlock] = {};
    if (c.shadows) shadeBlock(frame, rays, c, x0, y0, keys, blocked);
    for (int i = 0; i < kBlock * kBlock; ++i) {
      const int x = x0 + i % kBlock, y = y0 + i / kBlock;
      if (!a.contains(x, y)) continue;
      c.keys[c.index(x, y)] = keys[i];
      c.blocked[c.index(x, y)] = blocked[i];
      const RayMask cast = c.shadows ? shadowRaysOf(frame, c, keys[i], x, y) : 0;
      c.bands[c.index(x, y)] = cast != 0 ? bandOf(frame.shadow, cast, blocked[i]) : 0;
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
  c.keys.resize(std::size_t(c.apron.width()) * c.apron.height());
  c.bands.assign(c.keys.size(), 0);
  c.blocked.assign(c.keys.size(), 0);
  parallelFor(c.blocksY, threads, [&](int by) { traceBlockRow(frame, scale, by, c); });
}

}  // namespace crackfx::render
