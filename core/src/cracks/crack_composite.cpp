// The crack phase's 2D pictures: the plate with each layer's cracks inked where it shows, the
// layers stacked with their cracks, and the cracked textures the fracture renderer samples.
#include <algorithm>
#include <cstring>

#include "common/raster.h"
#include "crackfx/parallel.h"
#include "layers/push_pull.h"
#include "scene/scene.h"

namespace crackfx::scene {
namespace {

struct LayerStrokes {
  CrackStrokes strokes;
  bool any = false;
};

LayerStrokes strokesOf(const Scene& s, const Cracks& c, const CrackDrawParams& style, int layer,
                       double t) {
  LayerStrokes out;
  if (layer >= s.layerCount || t < c.timing[layer].start) return out;
  out.strokes =
      strokeCracks(s.layer[layer].cells.graph, c.paths[layer], c.timing[layer], style, t, s.scale);
  out.any = !out.strokes.segments.empty();
  return out;
}

// The ink's share of a pixel after `inkAtop(px, ink, a)` with `share` before (alpha the pixel's).
float inkShareAfter(float share, float a, float alpha) {
  if (!(a > 0) || !(alpha > 0)) return share;
  a = a < alpha ? a : alpha;
  return share * (1.0f - a / alpha) + a;
}

// Each layer's crack coverage over one tile (zero where a layer has no crack).
struct TileCover {
  Image front, back;
  bool ink = false;
  TileCover(const LayerStrokes& f, const LayerStrokes& b, const PixelRect& tile)
      : front(tile.width(), tile.height(), 1), back(tile.width(), tile.height(), 1) {
    if (f.any) ink = rasterizeStrokes(f.strokes, tile, front) || ink;
    if (b.any) ink = rasterizeStrokes(b.strokes, tile, back) || ink;
  }
};

}  // namespace

void renderCrackFrame(const Scene& s, const Cracks& c, const CrackDrawParams& style,
                      const Image& plate, double t, const PixelRect& window, int threads,
                      const ImageView& out, const ImageView& crackMatte) {
  const LayerStrokes front = strokesOf(s, c, style, kFrontLayer, t);
  const LayerStrokes back = strokesOf(s, c, style, kBackLayer, t);
  const Layers& layers = *s.layers;
  const float opacity = float(style.opacity);
  const bool beauty = out.data != nullptr, matte = crackMatte.data != nullptr;
  detail::forTiles(window, threads, [&](const PixelRect& tile) {
    const TileCover cover(front, back, tile);
    const PixelRect inPlate = tile.intersect(plate.rect());
    if (!cover.ink && inPlate == tile) {  // no crack here: the plate's rows as they are
      for (int y = tile.y1; y < tile.y2; ++y) {
        if (beauty) {
          std::memcpy(out.at(tile.x1, y), plate.at(tile.x1, y), 4 * sizeof(float) * tile.width());
        }
        if (matte) std::fill(crackMatte.at(tile.x1, y), crackMatte.at(tile.x2, y), 0.0f);
      }
      return;
    }
    for (int y = tile.y1; y < tile.y2; ++y) {
      for (int x = tile.x1; x < tile.x2; ++x) {
        float px[4] = {0, 0, 0, 0};
        float share = 0.0f;
        if (x >= 0 && y >= 0 && x < plate.width && y < plate.height) {
          std::memcpy(px, plate.at(x, y), sizeof px);
          const float cb = cover.back.at(x - tile.x1, y - tile.y1)[0];
          const float cf = cover.front.at(x - tile.x1, y - tile.y1)[0];
          if (cb > 0) {
            const float a = cb * opacity * layers.backVisible.at(x, y)[0];
            share = inkShareAfter(share, a, px[3]);
            inkAtop(px, style.ink, a);
          }
          if (cf > 0) {
            const float a = cf * opacity * layers.matte[kFrontLayer].at(x, y)[0];
            share = inkShareAfter(share, a, px[3]);
            inkAtop(px, style.ink, a);
          }
        }
        if (beauty) std::memcpy(out.at(x, y), px, sizeof px);
        if (matte) std::fill(crackMatte.at(x, y), crackMatte.at(x, y) + 4, share);
      }
    }
  });
}

void renderLayerStack(const Scene& s, const Cracks& c, const Layers& textures,
                      const CrackDrawParams& style, double t, const PixelRect& window, int threads,
                      const ImageView& out) {
  const LayerStrokes front = strokesOf(s, c, style, kFrontLayer, t);
  const LayerStrokes back = strokesOf(s, c, style, kBackLayer, t);
  const float opacity = float(style.opacity);
  const bool hasBack = s.layerCount > 1;
  detail::forTiles(window, threads, [&](const PixelRect& tile) {
    const TileCover cover(front, back, tile);
    for (int y = tile.y1; y < tile.y2; ++y) {
      for (int x = tile.x1; x < tile.x2; ++x) {
        float* dst = out.at(x, y);
        std::fill(dst, dst + 4, 0.0f);
        if (x < 0 || y < 0 || x >= textures.width || y >= textures.height) continue;
        float f[4] = {0, 0, 0, 0}, b[4] = {0, 0, 0, 0};
        if (const float* px = textures.texel(kFrontLayer, x, y)) std::memcpy(f, px, sizeof f);
        const float cf = cover.front.at(x - tile.x1, y - tile.y1)[0];
        if (cf > 0) inkAtop(f, style.ink, cf * opacity * f[3]);
        if (hasBack) {
          if (const float* px = textures.texel(kBackLayer, x, y)) std::memcpy(b, px, sizeof b);
          const float cb = cover.back.at(x - tile.x1, y - tile.y1)[0];
          if (cb > 0) inkAtop(b, style.ink, cb * opacity * b[3]);
        }
        for (int k = 0; k < 4; ++k) dst[k] = f[k] + (1.0f - f[3]) * b[k];
      }
    }
  });
}

namespace {

// Draws `layer`'s cracks at t atop `out` in `ink`, within each pixel's alpha, over the rectangle
// of the frame `out` covers.
void inkLayer(const Scene& s, const Cracks& c, const CrackDrawParams& style, int layer, double t,
              const float ink[3], int threads, Image& out) {
  const LayerStrokes strokes = strokesOf(s, c, style, layer, t);
  if (!strokes.any) return;
  const float opacity = float(style.opacity);
  detail::forTiles(out.rect(), threads, [&](const PixelRect& tile) {
    Image cover(tile.width(), tile.height(), 1);
    if (!rasterizeStrokes(strokes.strokes, tile, cover)) return;
    for (int y = tile.y1; y < tile.y2; ++y) {
      for (int x = tile.x1; x < tile.x2; ++x) {
        const float cv = cover.at(x - tile.x1, y - tile.y1)[0];
        float* p = out.atFrame(x, y);
        if (cv > 0) inkAtop(p, ink, cv * opacity * p[3]);
      }
    }
  });
}

// Makes `out` RGBA over `rect`, keeping its buffer (and samples) when it has the size.
void fitRgba(const PixelRect& rect, Image& out) {
  if (out.width != rect.width() || out.height != rect.height() || out.channels != 4) {
    out = Image(rect, 4);
  }
  out.x0 = rect.x1;
  out.y0 = rect.y1;
}

}  // namespace

void crackedTexture(const Scene& s, const Cracks& c, const Layers& textures,
                    const CrackDrawParams& style, int layer, double t, int threads, Image& out) {
  // The ink lies within the texture's alpha, so within its rectangle.
  const Image& texture = textures.texture[layer];
  fitRgba(texture.rect(), out);
  detail::forRows(texture.height, threads, [&](int y) {
    std::memcpy(out.row(y), texture.row(y), std::size_t(texture.width) * 4 * sizeof(float));
  });
  inkLayer(s, c, style, layer, t, style.ink, threads, out);
}

void crackCoverageTexture(const Scene& s, const Cracks& c, const Layers& textures,
                          const CrackDrawParams& style, int layer, double t, int threads,
                          Image& out) {
  const Image& texture = textures.texture[layer];
  fitRgba(texture.rect(), out);
  detail::forRows(out.height, threads, [&](int y) {
    const float* in = texture.row(y);
    float* o = out.row(y);
    for (int x = 0; x < texture.width; ++x) {
      o[4 * x] = o[4 * x + 1] = o[4 * x + 2] = 0.0f;
      o[4 * x + 3] = in[4 * x + 3];
    }
  });
  const float white[3] = {1.0f, 1.0f, 1.0f};
  inkLayer(s, c, style, layer, t, white, threads, out);
}

}  // namespace crackfx::scene
