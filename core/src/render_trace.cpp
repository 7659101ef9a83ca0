// traceCentres: the block mask, then one 16-ray packet per traced block.
#include <algorithm>
#include <cmath>

#include "crackfx/parallel.h"
#include "render_passes.h"

namespace crackfx::render {
namespace {

// Marks the blocks that some fragment's projected bounds (widened by a pixel, so that sub-pixel
// samples stay inside) may touch. A fragment partly behind the camera marks every block.
void markBlocks(const FractureFrame& frame, double scale, CentreSamples& c) {
  c.blockTraced.assign(std::size_t(c.blocksX) * c.blocksY, 0);
  const PixelRect& a = c.apron;
  auto block = [](double v, int lo, int hi) {
    return floorDiv(int(std::clamp(std::floor(v), double(lo), double(hi))), kBlock);
  };
  for (const FragmentState& f : frame.fragments) {
    int x0 = 0, y0 = 0, x1 = c.blocksX - 1, y1 = c.blocksY - 1;
    if (!f.behindCamera) {
      if (f.screen.empty()) continue;
      x0 = std::max(block(f.screen.min.x * scale - 1, a.x1 - 1, a.x2) - c.bx0, 0);
      x1 = std::min(block(f.screen.max.x * scale + 1, a.x1 - 1, a.x2) - c.bx0, c.blocksX - 1);
      y0 = std::max(block(f.screen.min.y * scale - 1, a.y1 - 1, a.y2) - c.by0, 0);
      y1 = std::min(block(f.screen.max.y * scale + 1, a.y1 - 1, a.y2) - c.by0, c.blocksY - 1);
    }
    for (int by = y0; by <= y1; ++by) {
      auto row = c.blockTraced.begin() + std::ptrdiff_t(by) * c.blocksX;
      std::fill(row + x0, row + x1 + 1, 1);
    }
  }
}

// Ground or sky at a pixel centre no fragment can reach (the same test as for traced rays).
int backgroundKey(const PixelRays& rays, int x, int y) {
  bool ground = false;
  rays.groundDistance(rays.direction(x + 0.5, y + 0.5), ground);
  return ground ? kKeyGround : kKeyMiss;
}

void traceBlock(const FractureFrame& frame, const PixelRays& rays, int x0, int y0,
                CentreSamples& c) {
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
  const PixelRect& a = c.apron;
  for (int i = 0; i < kBlock * kBlock; ++i) {
    const int x = x0 + i % kBlock, y = y0 + i / kBlock;
    if (!a.contains(x, y)) continue;
    const int key =
        prim[i] != kNoHit ? frame.triangleGroup[prim[i]] : (ground[i] ? kKeyGround : kKeyMiss);
    c.keys[std::size_t(y - a.y1) * a.width() + (x - a.x1)] = key;
  }
}

void traceBlockRow(const FractureFrame& frame, double scale, int by, CentreSamples& c) {
  const PixelRays rays{frame.camera, scale};
  const PixelRect& a = c.apron;
  const int y0 = (c.by0 + by) * kBlock;
  for (int bx = 0; bx < c.blocksX; ++bx) {
    const int x0 = (c.bx0 + bx) * kBlock;
    if (c.blockTraced[std::size_t(by) * c.blocksX + bx]) {
      traceBlock(frame, rays, x0, y0, c);
      continue;
    }
    for (int y = std::max(y0, a.y1); y < std::min(y0 + kBlock, a.y2); ++y) {
      for (int x = std::max(x0, a.x1); x < std::min(x0 + kBlock, a.x2); ++x) {
        c.keys[std::size_t(y - a.y1) * a.width() + (x - a.x1)] = backgroundKey(rays, x, y);
      }
    }
  }
}

}  // namespace

void traceCentres(const FractureFrame& frame, const PixelRect& window, double scale, int threads,
                  CentreSamples& c) {
  c.apron = {window.x1 - 1, window.y1 - 1, window.x2 + 1, window.y2 + 1};
  c.bx0 = floorDiv(c.apron.x1, kBlock);
  c.by0 = floorDiv(c.apron.y1, kBlock);
  c.blocksX = floorDiv(c.apron.x2 - 1, kBlock) - c.bx0 + 1;
  c.blocksY = floorDiv(c.apron.y2 - 1, kBlock) - c.by0 + 1;
  markBlocks(frame, scale, c);
  c.keys.resize(std::size_t(c.apron.width()) * c.apron.height());
  parallelFor(c.blocksY, threads, [&](int by) { traceBlockRow(frame, scale, by, c); });
}

}  // namespace crackfx::render
