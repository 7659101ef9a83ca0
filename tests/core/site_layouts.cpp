#include "site_layouts.h"

#include <Imath/half.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "crackfx/effect.h"
#include "plates.h"
#include "scene/scene.h"
#include "scene/scene_build.h"

namespace crackfx::layouts {
namespace {

constexpr int kGridLines = 400;  // sample rows of the object per frame height

// One layer in frame heights: the islands and the sites.
LayerLayout inFrameHeights(std::vector<Polygon> islands, const std::vector<Site>& placed,
                           double frameHeight) {
  std::vector<Vec2> sites = positionsOf(placed);
  const double unit = 1.0 / frameHeight;
  for (Polygon& p : islands) {
    for (Vec2& v : p.outer) v = v * unit;
    for (Ring& r : p.holes) {
      for (Vec2& v : r) v = v * unit;
    }
  }
  for (Vec2& s : sites) s = s * unit;
  LayerLayout out;
  out.islands = std::move(islands);
  out.sites = std::move(sites);
  for (const Site& site : placed) out.keys.push_back(site.key);
  return out;
}

// A plane as the plate's EXR files carry it (half floats).
Image asHalf(const art::Plane& plane) {
  Image image = imageOf(plane.width, plane.height, plane.channels, plane.samples);
  for (float& v : image.pixels) v = float(Imath::half(v));
  return image;
}

int nearestIndex(const std::vector<Vec2>& sites, Vec2 p) {
  int best = -1;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < sites.size(); ++k) {
    const double d = distance(sites[k], p);
    if (d < bestDistance) {
      bestDistance = d;
      best = int(k);
    }
  }
  return best;
}

bool insideAny(const std::vector<Polygon>& islands, Vec2 p) {
  for (const Polygon& island : islands) {
    if (contains(island, p)) return true;
  }
  return false;
}

// The standard deviation of the cells' areas over their mean.
double spreadOf(const std::vector<long>& areas) {
  if (areas.empty()) return 0;
  double mean = 0, square = 0;
  for (long a : areas) mean += double(a) / areas.size();
  for (long a : areas) square += (a - mean) * (a - mean) / areas.size();
  return mean > 0 ? std::sqrt(square) / mean : 0;
}

}  // namespace

bool layoutOf(const Drawing& d, double scale, std::array<LayerLayout, 2>& out, double& phase) {
  const double frameHeight = d.plate.height / scale;
  EffectParams p =
      defaultEffectParams(int(std::lround(d.plate.width / scale)), int(std::lround(frameHeight)));
  p.sites[0] = d.sites[0];
  p.sites[1] = d.sites[1];
  p.outline = d.outline;
  EffectInputs in;
  in.source = &d.plate;
  in.frontMatte = &d.front;
  in.backMatte = &d.back;
  in.shadowMatte = d.shadow.empty() ? nullptr : &d.shadow;
  in.renderScale = scale;
  std::shared_ptr<const scene::Scene> sc;
  scene::Cracks cracks;
  Status s = scene::acquireScene(in, p, 2, sc);
  if (s) s = scene::computeCracks(*sc, p, cracks, nullptr);
  if (!s) {
    std::fprintf(stderr, "site layout: %s\n", s.message().c_str());
    return false;
  }
  phase = cracks.release - cracks.start;
  for (int l = 0; l < sc->layerCount; ++l) {
    const scene::LayerGeometry& g = sc->layer[l];
    LayerLayout& layout = out[std::size_t(l)];
    layout = inFrameHeights(g.islands, g.cells.sites, frameHeight);
    layout.frameHeight = frameHeight;
    layout.cover = sc->layers->siteCover[l];
    detail::placeSitesTraced(g.islands, frameHeight, l, p.sites[l], scene::impactPositions(p),
                             &layout.cover, &layout.trace);
  }
  return true;
}

Image boxDownscaled(const Image& full, int factor) {
  if (full.empty()) return Image();
  Image small(full.width / factor, full.height / factor, full.channels);
  for (int y = 0; y < small.height; ++y) {
    for (int x = 0; x < small.width; ++x) {
      for (int c = 0; c < full.channels; ++c) {
        double sum = 0;
        for (int dy = 0; dy < factor; ++dy) {
          for (int dx = 0; dx < factor; ++dx) sum += full.at(x * factor + dx, y * factor + dy)[c];
        }
        small.at(x, y)[c] = float(sum / (factor * factor));
      }
    }
  }
  return small;
}

Drawing boxDownscaled(const Drawing& full, int factor) {
  Drawing small = full;
  small.plate = boxDownscaled(full.plate, factor);
  small.front = boxDownscaled(full.front, factor);
  small.back = boxDownscaled(full.back, factor);
  small.shadow = boxDownscaled(full.shadow, factor);
  return small;
}

bool artAt(const std::string& name, int height, Drawing& out) {
  art::Plate plate;
  if (!art::makePlate(name, &plate)) return false;
  art::RenderOptions options;
  options.width = plate.widthAt(height);
  options.threads = 2;
  const art::PlatePlanes planes = art::render(plate.drawing, height, options);
  const EffectParams defaults = defaultEffectParams(planes.front.width, height);
  out.plate = asHalf(planes.plate);
  out.front = asHalf(planes.front);
  out.back = asHalf(planes.back);
  out.shadow = planes.shadow.samples.empty() ? Image() : asHalf(planes.shadow);
  out.sites[0] = defaults.sites[0];
  out.sites[1] = defaults.sites[1];
  out.outline = defaults.outline;
  return true;
}

Agreement compare(const LayerLayout& a, const LayerLayout& reference) {
  Agreement out;
  out.count = int(a.sites.size());
  out.referenceCount = int(reference.sites.size());
  // The reference site each site is (or -1).
  std::vector<int> same(a.sites.size(), -1);
  int matched = 0;
  for (std::size_t k = 0; k < a.sites.size(); ++k) {
    const int n = nearestIndex(reference.sites, a.sites[k]);
    if (n >= 0 && distance(a.sites[k], reference.sites[std::size_t(n)]) < kSameSite) {
      same[k] = n;
      ++matched;
    }
  }
  out.sites = a.sites.empty() ? 0 : double(matched) / a.sites.size();
  Box2 box;
  for (const Polygon& p : a.islands) {
    box.extend(bounds(p).min);
    box.extend(bounds(p).max);
  }
  const double step = 1.0 / kGridLines;
  long inside = 0, sameCell = 0, sameId = 0;
  std::vector<long> cellOf(a.sites.size(), 0), referenceCellOf(reference.sites.size(), 0);
  for (double y = box.min.y + 0.5 * step; y < box.max.y; y += step) {
    for (double x = box.min.x + 0.5 * step; x < box.max.x; x += step) {
      const Vec2 p{x, y};
      if (!insideAny(a.islands, p) || !insideAny(reference.islands, p)) continue;
      ++inside;
      const int mine = nearestIndex(a.sites, p), theirs = nearestIndex(reference.sites, p);
      ++cellOf[std::size_t(mine)];
      ++referenceCellOf[std::size_t(theirs)];
      sameCell += same[std::size_t(mine)] == theirs;
      sameId += a.keys[std::size_t(mine)] == reference.keys[std::size_t(theirs)];
    }
  }
  out.area = inside > 0 ? double(sameCell) / inside : 0;
  out.ids = inside > 0 ? double(sameId) / inside : 0;
  out.spread = spreadOf(cellOf);
  out.referenceSpread = spreadOf(referenceCellOf);
  return out;
}

}  // namespace crackfx::layouts
