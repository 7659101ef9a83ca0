#include "scene.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <exception>
#include <functional>
#include <future>
#include <map>
#include <mutex>
#include <sstream>

#include "build_cache.h"
#include "crackfx/contours.h"
#include "crackfx/key.h"
#include "crackfx/parallel.h"
#include "crackfx/profile.h"
#include "crackfx/rng.h"
#include "push_pull.h"
#include "raster.h"

namespace crackfx::scene {
namespace {

// ---- keys -------------------------------------------------------------------------------

// Input image `index` hashed, or its hash as the caller found it.
std::uint64_t imageHash(const EffectInputs& in, InputHashes::Index index, const Image* image,
                        int threads) {
  return in.hashes != nullptr ? in.hashes->image[index] : hashInput(image, threads);
}

// What the mattes layer set depends on: the matte clips, the plate's size, the scale, and the
// outline band's parameters and the plate when it is on.
std::uint64_t mattesKeyOf(const EffectInputs& in, const InkOutlineParams& outline, int threads) {
  KeyBuilder k(0x6d6174746573);
  // The outline band is found in the plate: with it, the mattes depend on the Source too.
  if (outline.mode != OutlineMode::Off) {
    k.add(int(outline.mode)).add(outline.width);
    k.add(imageHash(in, InputHashes::kSource, in.source, threads));
  }
  k.add(imageHash(in, InputHashes::kFrontMatte, in.frontMatte, threads));
  k.add(imageHash(in, InputHashes::kBackMatte, in.backMatte, threads));
  k.add(imageHash(in, InputHashes::kShadowMatte, in.shadowMatte, threads)).add(in.renderScale);
  if (in.source != nullptr) k.add(in.source->width).add(in.source->height).add(in.source->channels);
  return k.value();
}

bool anyCentral(const EffectParams& p) {
  return p.sites[kFrontLayer].distribution == SiteDistribution::Central ||
         p.sites[kBackLayer].distribution == SiteDistribution::Central;
}

std::vector<Vec2> impactPositions(const EffectParams& p) {
  std::vector<Vec2> out;
  for (const ImpactPoint& i : p.impacts) {
    if (i.enabled) out.push_back(i.position);
  }
  return out;
}

// What the cells depend on: the mattes, the contour and site parameters, and (for Central sites)
// the impact positions.
std::uint64_t sceneKeyOf(std::uint64_t mattesKey, const EffectParams& p) {
  KeyBuilder k(0x7363656e65);
  k.add(mattesKey).add(p.contours).add(p.sites);
  if (anyCentral(p)) k.add(impactPositions(p));
  return k.value();
}

// A 1080p layer set is ~40 MB (mattes), with textures ~150 MB; scenes are small besides.
detail::BuildCache<const Layers>& matteCache() {
  static detail::BuildCache<const Layers> cache("the layers", 4);
  return cache;
}
detail::BuildCache<const Layers>& textureCache() {
  static detail::BuildCache<const Layers> cache("the layer textures", 2);
  return cache;
}
detail::BuildCache<const Scene>& sceneCache() {
  static detail::BuildCache<const Scene> cache("the scene", 8);
  return cache;
}

LayerInputs layerInputs(const EffectInputs& in, int threads, bool textures,
                        const InkOutlineParams& outline = {}) {
  LayerInputs l;
  l.outline = outline;
  l.plate = in.source;
  l.frontMatte = in.frontMatte;
  l.backMatte = in.backMatte;
  l.backTexture = in.backTexture;
  l.background = in.background;
  l.shadowMatte = in.shadowMatte;
  l.scale = in.renderScale;
  l.threads = threads;
  l.withTextures = textures;
  return l;
}

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

Status noIsland(int layer, const ContourParams& c) {
  const std::string clip = layer == kFrontLayer ? "FrontMatte" : "BackMatte";
  return Status::error(clip + " has nothing to crack: no part of it above Matte Threshold " +
                       number(c.threshold) + " covers Minimum Island Area (" + number(c.minArea) +
                       " square pixels); lower those or fix the matte");
}

std::atomic<int> builtScenes{0};

// One layer's outline, sites, cells and crack graph, its cell ids from 0.
Status buildLayerGeometry(const Image& matte, double scale, int l, const EffectParams& p,
                          const std::vector<Vec2>& impacts, LayerGeometry& g) {
  g.islands = traceContours(matte, scale, p.contours);
  if (g.islands.empty()) return noIsland(l, p.contours);
  if (g.islands.size() > std::size_t(kMaxSitesPerLayer)) {  // each island needs a cell
    return Status::error(std::string(l == kFrontLayer ? "FrontMatte" : "BackMatte") + " has " +
                         std::to_string(g.islands.size()) +
                         " separate specks: raise Minimum Island Area or clean the matte");
  }
  const double frameHeight = matte.height / scale;  // canonical: the sites' unit
  const std::vector<Vec2> sites = placeSites(g.islands, frameHeight, l, p.sites[l], impacts);
  return buildCells(g.islands, sites, l, 0, g.cells);
}

// Renumbers a layer's cells (and the graph's references to them) to start at `firstId`.
void offsetCellIds(int firstId, LayerCells& cells) {
  for (Cell& c : cells.cells) c.id += firstId;
  for (CrackEdge& e : cells.graph.edges) {
    if (e.cellLeft >= 0) e.cellLeft += firstId;
    if (e.cellRight >= 0) e.cellRight += firstId;
  }
}

Status buildScene(const std::shared_ptr<const Layers>& layers, const EffectParams& p,
                  std::uint64_t key, std::uint64_t mattesKey, int threads,
                  std::shared_ptr<const Scene>& out) {
  ++builtScenes;
  auto s = std::make_shared<Scene>();
  s->layers = layers;
  s->layerCount = layers->hasBack() ? 2 : 1;
  s->scale = layers->scale;
  s->frameWidth = int(std::lround(layers->width / layers->scale));
  s->frameHeight = int(std::lround(layers->height / layers->scale));
  s->key = key;
  s->mattesKey = mattesKey;
  const std::vector<Vec2> impacts = impactPositions(p);
  // The layers are independent (exact geometry, one thread each); the back layer's cell ids
  // follow the front's, and the first failure in layer order is the one reported.
  std::vector<Status> built(std::size_t(s->layerCount), Status::success());
  parallelFor(s->layerCount, threads, [&](int l) {
    built[std::size_t(l)] =
        buildLayerGeometry(layers->matte[l], layers->scale, l, p, impacts, s->layer[l]);
  });
  for (const Status& st : built) {
    if (!st) return st;
  }
  int firstCellId = 0;
  for (int l = 0; l < s->layerCount; ++l) {
    LayerGeometry& g = s->layer[l];
    offsetCellIds(firstCellId, g.cells);
    firstCellId += int(g.cells.cells.size());
    for (const Polygon& island : g.islands) {
      const Box2 b = bounds(island);
      s->objectBounds.extend(b.min);
      s->objectBounds.extend(b.max);
    }
  }
  out = std::move(s);
  return Status::success();
}

// ---- the crack frame -------------------------------------------------------------------------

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

}  // namespace

// Content hash of an image in fixed chunks of rows combined in order: the value does not depend
// on `threads`. Four interleaved lanes per chunk, since one mix chain is latency bound. A null
// image hashes to a marker distinct from any image.
std::uint64_t hashInput(const Image* image, int threads) {
  if (image == nullptr) return 0x6e6f20696d616765ull;
  constexpr int kRows = 32;
  const int chunks = std::max(1, (image->height + kRows - 1) / kRows);
  std::vector<std::uint64_t> part(chunks, 0);
  const std::size_t rowFloats = std::size_t(image->width) * image->channels;
  parallelFor(chunks, threads, [&](int c) {
    std::uint64_t h[4] = {mix64(4 * std::uint64_t(c)), mix64(4 * std::uint64_t(c) + 1),
                          mix64(4 * std::uint64_t(c) + 2), mix64(4 * std::uint64_t(c) + 3)};
    const int end = std::min(image->height, (c + 1) * kRows);
    for (int y = c * kRows; y < end; ++y) {
      const float* row = image->row(y);
      std::size_t i = 0;
      for (; i + 8 <= rowFloats; i += 8) {
        std::uint64_t w[4];
        std::memcpy(w, row + i, sizeof w);
        for (int k = 0; k < 4; ++k) h[k] = mix64(h[k] ^ w[k]);
      }
      for (; i < rowFloats; ++i) {
        std::uint32_t v;
        std::memcpy(&v, row + i, sizeof v);
        h[0] = mix64(h[0] ^ v);
      }
    }
    part[c] = mix64(h[0] ^ mix64(h[1] ^ mix64(h[2] ^ mix64(h[3]))));
  });
  KeyBuilder key(0x696d616765);
  key.add(image->width).add(image->height).add(image->channels);
  for (std::uint64_t p : part) key.add(p);
  return key.value();
}

std::vector<Cell> Scene::allCells() const {
  std::vector<Cell> cells;
  for (int l = 0; l < layerCount; ++l) {
    cells.insert(cells.end(), layer[l].cells.cells.begin(), layer[l].cells.cells.end());
  }
  return cells;
}

Status acquireScene(const EffectInputs& inputs, const EffectParams& params, int threads,
                    std::shared_ptr<const Scene>& scene) {
  std::uint64_t mattesKey = 0;
  {
    const profile::Scope timer("hash mattes");
    mattesKey = mattesKeyOf(inputs, params.outline, threads);
  }
  std::shared_ptr<const Layers> layers;
  Status s = matteCache().get(
      mattesKey,
      [&](std::shared_ptr<const Layers>& out) {
        const profile::Scope timer("mattes (layers)");
        auto l = std::make_shared<Layers>();
        Status st = buildLayers(layerInputs(inputs, threads, false, params.outline), *l);
        out = std::move(l);
        return st;
      },
      layers);
  if (!s) return s;
  const std::uint64_t key = sceneKeyOf(mattesKey, params);
  return sceneCache().get(
      key,
      [&](std::shared_ptr<const Scene>& out) {
        const profile::Scope timer("contours and cells");
        return buildScene(layers, params, key, mattesKey, threads, out);
      },
      scene);
}

namespace {

// What the layers with textures are built from: the mattes (the scene's), the plate, BackTexture
// and Background.
std::uint64_t texturesKeyOf(const Scene& scene, const EffectInputs& inputs, int threads) {
  const profile::Scope timer("hash texture inputs");
  KeyBuilder k(0x7465787475726573);
  k.add(scene.mattesKey).add(imageHash(inputs, InputHashes::kSource, inputs.source, threads));
  k.add(imageHash(inputs, InputHashes::kBackTexture, inputs.backTexture, threads));
  k.add(imageHash(inputs, InputHashes::kBackground, inputs.background, threads));
  return k.value();
}

}  // namespace

Status acquireTextures(const Scene& scene, const EffectInputs& inputs, int threads,
                       std::shared_ptr<const Layers>& layers, std::uint64_t* key) {
  const std::uint64_t texturesKey = texturesKeyOf(scene, inputs, threads);
  if (key != nullptr) *key = texturesKey;
  return textureCache().get(
      texturesKey,
      [&](std::shared_ptr<const Layers>& out) {
        const profile::Scope timer("textures, background");
        // The scene's mattes, read in place (the textured layers keep the scene's alive).
        struct Textured {
          std::shared_ptr<const Layers> mattes;
          Layers layers;
        };
        auto t = std::make_shared<Textured>();
        t->mattes = scene.layers;
        t->layers = borrowMattes(*scene.layers);
        Status st = buildLayerTextures(layerInputs(inputs, threads, true), t->layers);
        out = std::shared_ptr<const Layers>(t, &t->layers);
        return st;
      },
      layers);
}

Status computeCracks(const Scene& scene, const EffectParams& p, Cracks& out,
                     Diagnostics* diagnostics) {
  out = Cracks();
  const LayerGeometry& front = scene.layer[kFrontLayer];
  if (Status s = computeCrackTiming(front.cells.graph, front.islands, p.impacts, 0.0, p.timing,
                                    out.timing[kFrontLayer]);
      !s) {
    return s;
  }
  double firstImpact = kNever;
  for (const ImpactPoint& i : p.impacts) {
    if (i.enabled) firstImpact = std::min(firstImpact, i.startTime);
  }
  out.start = out.timing[kFrontLayer].start;
  out.release = out.timing[kFrontLayer].complete;
  if (scene.layerCount > 1) {
    // AfterFront: the back half starts when the front half has cracked through, keeping the
    // impacts' relative timing; Delay: a fixed delay after each impact.
    const double offset = p.timing.backStart == BackStart::AfterFront
                              ? out.timing[kFrontLayer].complete + p.timing.backDelay - firstImpact
                              : p.timing.backDelay;
    const LayerGeometry& back = scene.layer[kBackLayer];
    if (Status s = computeCrackTiming(back.cells.graph, back.islands, p.impacts, offset, p.timing,
                                      out.timing[kBackLayer]);
        !s) {
      return s;
    }
    out.start = std::min(out.start, out.timing[kBackLayer].start);
    out.release = std::max(out.release, out.timing[kBackLayer].complete);
  }
  for (int l = 0; l < scene.layerCount; ++l) {
    out.paths[l] = buildCrackPaths(scene.layer[l].cells.graph, p.drawing, l);
  }
  if (diagnostics == nullptr) return Status::success();
  for (std::size_t i = 0; i < p.impacts.size(); ++i) {
    if (!p.impacts[i].enabled) continue;
    bool inside = false;
    for (int l = 0; l < scene.layerCount; ++l)
      inside = inside || out.timing[l].impactIsland[i] >= 0;
    if (inside) continue;
    std::string where;
    for (const CrackSeed& seed : out.timing[kFrontLayer].seeds) {
      if (seed.impact == int(i) && seed.from < 0) {
        const Vec2 v = front.cells.graph.nodes[seed.node].position;
        where = " (" + number(std::round(v.x)) + ", " + number(std::round(v.y)) + ")";
        break;
      }
    }
    const Vec2 at = p.impacts[i].position;
    diagnostics->warn("Impact " + std::to_string(i + 1) + " at (" + number(std::round(at.x)) +
                      ", " + number(std::round(at.y)) +
                      ") is outside the object: the crack starts from the nearest crack vertex" +
                      where + "; move the impact onto the object");
  }
  return Status::success();
}

namespace {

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

int sceneBuilds() {
  return builtScenes.load();
}

void purge() {
  sceneCache().clear();
  textureCache().clear();
  matteCache().clear();
}

}  // namespace crackfx::scene
