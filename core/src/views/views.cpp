#include "views/views.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/raster.h"

namespace crackfx::views {
namespace {

using detail::Stroke;
using detail::TileBuffer;

struct Rgb {
  float r, g, b;
};

void setColour(float* dst, Rgb c) {
  dst[0] = c.r;
  dst[1] = c.g;
  dst[2] = c.b;
}

// A stable, well spread colour per cell id (golden-ratio hues), scene-linear.
Rgb cellColour(int id, float value) {
  const double h = std::fmod(0.13 + 0.6180339887 * id, 1.0) * 6.0;
  const double s = 0.55 + 0.25 * std::fmod(0.37 * id, 1.0);
  const int i = int(h);
  const double f = h - i, p = 1 - s, q = 1 - s * f, u = 1 - s * (1 - f);
  double rgb[3];
  switch (i % 6) {
    case 0:
      rgb[0] = 1, rgb[1] = u, rgb[2] = p;
      break;
    case 1:
      rgb[0] = q, rgb[1] = 1, rgb[2] = p;
      break;
    case 2:
      rgb[0] = p, rgb[1] = 1, rgb[2] = u;
      break;
    case 3:
      rgb[0] = p, rgb[1] = q, rgb[2] = 1;
      break;
    case 4:
      rgb[0] = u, rgb[1] = p, rgb[2] = 1;
      break;
    default:
      rgb[0] = 1, rgb[1] = p, rgb[2] = q;
      break;
  }
  // Display-referred HSV to scene-linear (approximately sRGB decoding).
  return {float(value * rgb[0] * rgb[0]), float(value * rgb[1] * rgb[1]),
          float(value * rgb[2] * rgb[2])};
}

// Arrival time ramp: 0 = first crack (blue) ... 1 = last (red).
Rgb ramp(double u) {
  static const Rgb keys[] = {{0.02f, 0.05f, 0.55f},
                             {0.02f, 0.45f, 0.85f},
                             {0.10f, 0.75f, 0.12f},
                             {0.90f, 0.70f, 0.02f},
                             {0.90f, 0.08f, 0.02f}};
  const double x = std::clamp(u, 0.0, 1.0) * 4.0;
  const int k = std::min(3, int(x));
  const float f = float(x - k);
  return {keys[k].r + (keys[k + 1].r - keys[k].r) * f, keys[k].g + (keys[k + 1].g - keys[k].g) * f,
          keys[k].b + (keys[k + 1].b - keys[k].b) * f};
}

// View line widths are image pixels, a little wider at full resolution.
double lineWidth(double canonical, double scale) {
  return std::max(1.0, canonical * scale);
}

Stroke stroke(Vec2 a, Vec2 b, Rgb ca, Rgb cb, double width, float opacity = 1.0f) {
  Stroke s;
  s.a = a;
  s.b = b;
  setColour(s.colourA, ca);
  setColour(s.colourB, cb);
  s.width = width;
  s.opacity = opacity;
  return s;
}

void addRing(const Ring& ring, double scale, Rgb c, double width, float opacity,
             std::vector<Stroke>& out) {
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    out.push_back(stroke(ring[j] * scale, ring[i] * scale, c, c, width, opacity));
  }
}

void addOutline(const std::vector<Polygon>& islands, double scale, Rgb c, double width,
                float opacity, std::vector<Stroke>& out) {
  for (const Polygon& p : islands) {
    addRing(p.outer, scale, c, width, opacity, out);
    for (const Ring& h : p.holes) addRing(h, scale, c, width, opacity, out);
  }
}

void addDot(Vec2 p, Rgb c, double diameter, std::vector<Stroke>& out) {
  out.push_back(stroke(p, p, c, c, diameter));
}

// A ring-shaped mark around p (an impact), radius in image pixels.
void addCircle(Vec2 p, double radius, Rgb c, double width, std::vector<Stroke>& out) {
  constexpr int kSides = 20;
  for (int k = 0; k < kSides; ++k) {
    const double a0 = 2 * M_PI * k / kSides, a1 = 2 * M_PI * (k + 1) / kSides;
    out.push_back(stroke(p + Vec2{std::cos(a0), std::sin(a0)} * radius,
                         p + Vec2{std::cos(a1), std::sin(a1)} * radius, c, c, width));
  }
}

void addImpactMarks(const EffectParams& p, double scale, std::vector<Stroke>& out) {
  for (const ImpactPoint& i : p.impacts) {
    if (!i.enabled) continue;
    const Vec2 c = i.position * scale;
    addCircle(c, std::max(6.0, 10 * scale), {1, 1, 1}, lineWidth(2, scale), out);
    addDot(c, {0.9f, 0.05f, 0.05f}, lineWidth(4, scale), out);
  }
}

// The plate, dimmed (and greyed by `grey` in [0, 1]), as the base of every view.
void dimmedPlate(const Image& plate, float dim, float grey, TileBuffer& tile) {
  for (int y = tile.rect.y1; y < tile.rect.y2; ++y) {
    for (int x = tile.rect.x1; x < tile.rect.x2; ++x) {
      float* d = tile.at(x, y);
      if (x < 0 || y < 0 || x >= plate.width || y >= plate.height) continue;
      const float* p = plate.at(x, y);
      const float l = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
      for (int k = 0; k < 3; ++k) d[k] = dim * (p[k] + (l - p[k]) * grey);
      d[3] = p[3];
    }
  }
}

// `overlay` composited over `base` with the overlay's coverage scaled by mask(x, y).
template <class Mask>
void compositeMasked(const TileBuffer& overlay, const Mask& mask, TileBuffer& base) {
  for (int y = base.rect.y1; y < base.rect.y2; ++y) {
    for (int x = base.rect.x1; x < base.rect.x2; ++x) {
      const float* o = overlay.at(x, y);
      if (!(o[3] > 0)) continue;
      const float m = mask(x, y);
      if (!(m > 0)) continue;
      float* d = base.at(x, y);
      for (int k = 0; k < 4; ++k) d[k] = o[k] * m + d[k] * (1 - o[3] * m);
    }
  }
}

float matteAt(const Image& m, int x, int y) {
  if (m.empty() || x < 0 || y < 0 || x >= m.width || y >= m.height) return 0.0f;
  return m.at(x, y)[0];
}

void writeTile(const TileBuffer& tile, const ImageView& out) {
  for (int y = tile.rect.y1; y < tile.rect.y2; ++y) {
    for (int x = tile.rect.x1; x < tile.rect.x2; ++x) {
      std::memcpy(out.at(x, y), tile.at(x, y), 4 * sizeof(float));
    }
  }
}

// ---- Cells --------------------------------------------------------------------------------

std::vector<Stroke> cellStrokes(const ViewInputs& in, int layer) {
  const scene::LayerGeometry& g = in.scene->layer[layer];
  const double s = in.scene->scale;
  std::vector<Stroke> strokes;
  const Rgb border = layer == kFrontLayer ? Rgb{0.01f, 0.01f, 0.01f} : Rgb{0.05f, 0.05f, 0.08f};
  for (const CrackEdge& e : g.cells.graph.edges) {
    strokes.push_back(stroke(g.cells.graph.nodes[e.a].position * s,
                             g.cells.graph.nodes[e.b].position * s, border, border,
                             lineWidth(1.6, s)));
  }
  addOutline(g.islands, s, {0.9f, 0.9f, 0.9f}, lineWidth(1.6, s), 1.0f, strokes);
  for (const Site& site : g.cells.sites)
    addDot(site.position * s, {0.02f, 0.02f, 0.02f}, lineWidth(3.5, s), strokes);
  return strokes;
}

void paintCellLayer(const ViewInputs& in, int layer, const std::vector<Stroke>& strokes,
                    TileBuffer& overlay) {
  const scene::LayerGeometry& g = in.scene->layer[layer];
  const double s = in.scene->scale;
  const float value = layer == kFrontLayer ? 0.85f : 0.45f;
  for (const Cell& c : g.cells.cells) {
    if (detail::pixelBounds(c.shape, s).intersect(overlay.rect).empty()) continue;
    const Rgb colour = cellColour(int(c.pieceId), value);
    detail::fillPolygon(c.shape, s, overlay.rect, [&](int x, int y) {
      float* d = overlay.at(x, y);
      setColour(d, {colour.r * 0.7f, colour.g * 0.7f, colour.b * 0.7f});
      d[3] = 0.7f;
    });
  }
  detail::paintStrokes(strokes, overlay);
}

}  // namespace

void renderCells(const ViewInputs& in, const PixelRect& window, int threads, const ImageView& out) {
  const scene::Scene& sc = *in.scene;
  std::vector<Stroke> strokes[kLayerCount];
  for (int l = 0; l < sc.layerCount; ++l) strokes[l] = cellStrokes(in, l);
  std::vector<Stroke> marks;
  addImpactMarks(*in.params, sc.scale, marks);
  const Layers& layers = *sc.layers;
  detail::forTiles(window, threads, [&](const PixelRect& r) {
    TileBuffer tile(r);
    dimmedPlate(*in.plate, 0.35f, 0.5f, tile);
    if (sc.layerCount > 1) {
      TileBuffer back(r);
      paintCellLayer(in, kBackLayer, strokes[kBackLayer], back);
      compositeMasked(
          back, [&](int x, int y) { return matteAt(layers.backVisible, x, y); }, tile);
    }
    TileBuffer front(r);
    paintCellLayer(in, kFrontLayer, strokes[kFrontLayer], front);
    compositeMasked(
        front, [&](int x, int y) { return matteAt(layers.matte[kFrontLayer], x, y); }, tile);
    detail::paintStrokes(marks, tile);
    writeTile(tile, out);
  });
}

// ---- Crack graph ----------------------------------------------------------------------------

namespace {

// Edges cut into short pieces coloured by arrival: bright and wide where cracked at t.
void graphStrokes(const ViewInputs& in, int layer, std::vector<Stroke>& out) {
  const scene::LayerGeometry& g = in.scene->layer[layer];
  const CrackTiming& timing = in.cracks->timing[layer];
  const double s = in.scene->scale;
  const double span = std::max(1e-6, timing.complete - timing.start);
  const float opacity = layer == kFrontLayer ? 1.0f : 0.6f;
  for (std::size_t e = 0; e < g.cells.graph.edges.size(); ++e) {
    const CrackEdge& edge = g.cells.graph.edges[e];
    const Vec2 a = g.cells.graph.nodes[edge.a].position, b = g.cells.graph.nodes[edge.b].position;
    const int pieces = std::max(1, int(std::ceil(edge.length / 6.0)));
    for (int k = 0; k < pieces; ++k) {
      const double u0 = edge.length * k / pieces, u1 = edge.length * (k + 1) / pieces;
      const double t0 = timing.arrival(g.cells.graph, int(e), u0);
      const double t1 = timing.arrival(g.cells.graph, int(e), u1);
      const bool cracked = timing.arrival(g.cells.graph, int(e), 0.5 * (u0 + u1)) <= in.t;
      Rgb c0 = ramp((t0 - timing.start) / span), c1 = ramp((t1 - timing.start) / span);
      if (!cracked) {
        c0 = {c0.r * 0.3f, c0.g * 0.3f, c0.b * 0.3f};
        c1 = {c1.r * 0.3f, c1.g * 0.3f, c1.b * 0.3f};
      }
      const Vec2 p0 = a + (b - a) * (u0 / edge.length), p1 = a + (b - a) * (u1 / edge.length);
      out.push_back(stroke(p0 * s, p1 * s, c0, c1, lineWidth(cracked ? 3.0 : 1.4, s), opacity));
    }
  }
}

void seedStrokes(const ViewInputs& in, int layer, std::vector<Stroke>& out) {
  const scene::LayerGeometry& g = in.scene->layer[layer];
  const double s = in.scene->scale;
  for (const CrackSeed& seed : in.cracks->timing[layer].seeds) {
    const Vec2 p = g.cells.graph.nodes[seed.node].position * s;
    if (seed.from >= 0) {  // lit by a crack running on along the outline
      addDot(p, {0.95f, 0.85f, 0.1f}, lineWidth(6, s), out);
      continue;
    }
    const Vec2 impact = in.params->impacts[seed.impact].position * s;
    out.push_back(stroke(impact, p, {1, 1, 1}, {1, 1, 1}, lineWidth(1.2, s), 0.8f));
    addDot(p, {1, 1, 1}, lineWidth(12, s), out);
    addDot(p, {0.9f, 0.05f, 0.05f}, lineWidth(8, s), out);
  }
}

}  // namespace

void renderCrackGraph(const ViewInputs& in, const PixelRect& window, int threads,
                      const ImageView& out) {
  const scene::Scene& sc = *in.scene;
  std::vector<Stroke> layerStrokes[kLayerCount];
  for (int l = 0; l < sc.layerCount; ++l) {
    addOutline(sc.layer[l].islands, sc.scale, {0.6f, 0.6f, 0.6f}, lineWidth(1.2, sc.scale),
               l == kFrontLayer ? 1.0f : 0.5f, layerStrokes[l]);
    graphStrokes(in, l, layerStrokes[l]);
  }
  std::vector<Stroke> seeds;
  for (int l = sc.layerCount - 1; l >= 0; --l) seedStrokes(in, l, seeds);
  addImpactMarks(*in.params, sc.scale, seeds);
  detail::forTiles(window, threads, [&](const PixelRect& r) {
    TileBuffer tile(r);
    dimmedPlate(*in.plate, 0.3f, 0.8f, tile);
    for (int l = sc.layerCount - 1; l >= 0; --l) detail::paintStrokes(layerStrokes[l], tile);
    detail::paintStrokes(seeds, tile);
    writeTile(tile, out);
  });
}

// ---- Mattes ---------------------------------------------------------------------------------

void renderMattes(const ViewInputs& in, const PixelRect& window, int threads,
                  const ImageView& out) {
  const scene::Scene& sc = *in.scene;
  const Layers& layers = *sc.layers;
  const double s = sc.scale;
  std::vector<Stroke> lines;
  if (sc.layerCount > 1) {
    addOutline(sc.layer[kBackLayer].islands, s, {0.5f, 1.0f, 0.5f}, lineWidth(1.5, s), 1.0f, lines);
  }
  addOutline(sc.layer[kFrontLayer].islands, s, {1, 1, 1}, lineWidth(1.5, s), 1.0f, lines);
  addImpactMarks(*in.params, s, lines);
  const float red[3] = {0.95f, 0.12f, 0.08f}, green[3] = {0.15f, 0.8f, 0.2f},
              blue[3] = {0.15f, 0.35f, 1.0f}, yellow[3] = {1.0f, 0.85f, 0.05f};
  detail::forTiles(window, threads, [&](const PixelRect& r) {
    TileBuffer tile(r);
    dimmedPlate(*in.plate, 0.25f, 0.6f, tile);
    for (int y = r.y1; y < r.y2; ++y) {
      for (int x = r.x1; x < r.x2; ++x) {
        float* d = tile.at(x, y);
        const float fh = matteAt(layers.matte[kFrontLayer], x, y);
        const float bh = matteAt(layers.matte[kBackLayer], x, y);
        const float shadow = matteAt(layers.shadowMatte, x, y);
        // Hidden back half: thin diagonal hatching, every 8 canonical pixels.
        const bool stripe = int(std::floor(((x + 0.5) + (y + 0.5)) / (2 * s))) % 4 == 0;
        detail::over(d, blue, 0.55f * shadow);
        detail::over(d, green, 0.55f * matteAt(layers.backVisible, x, y));
        detail::over(d, red, 0.5f * fh);
        if (stripe) detail::over(d, green, 0.6f * bh * fh);
        // The ink outline band added to the mattes, over them in its own colour.
        detail::over(d, yellow, 0.85f * matteAt(layers.outline, x, y));
      }
    }
    detail::paintStrokes(lines, tile);
    writeTile(tile, out);
  });
}

}  // namespace crackfx::views
