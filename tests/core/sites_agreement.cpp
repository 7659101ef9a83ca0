// sites_agreement: how much of the cell layout two resolutions of the same drawing share, in
// measures that do not depend on how the cells are numbered. The drawings are the demo house
// (demo/src, at its tuned cell counts and seeds) and the vase of tests/art (the effect's
// defaults); each is drawn at every height asked, traced and given sites as the effect does
// (scene_build.cpp), and every height is compared with the first one.
//
//   sites_agreement [HEIGHT...]      (default 1080 540 270 135; the width is 16:9)
//
// and proxies of the first height: its mattes box-filtered by 2 and 4 (the host's proxy filter),
// traced at render scale 0.5 and 0.25 on the same canonical frame.
//
// Per layer and height, against the first height, with positions in frame heights:
//   sites     the share of the sites with a site of the reference within 1e-4 frame heights
//             (the same site, scaled: 0.1 px at 1080 lines);
//   area      the share of the object (a grid of points inside both outlines) whose nearest site
//             and nearest reference site are such a pair: the cells that stay where they were;
//   ids       the share of the object whose nearest site has the same index in both (what a
//             Fragment ID pass shows the same colour on).
// Nearest-site cells ignore the clipping of cells to islands (the drawings here have one island
// a layer, but for specks).
#include <Imath/half.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "crackfx/cells.h"
#include "crackfx/contours.h"
#include "crackfx/effect.h"
#include "crackfx/layers.h"
#include "demo_scenes.h"
#include "plates.h"

namespace crackfx {
namespace {

constexpr double kSameSite = 1e-4;  // frame heights
constexpr int kGridLines = 400;     // sample rows of the object per frame height

struct LayerLayout {
  std::vector<Polygon> islands;  // frame heights
  std::vector<Vec2> sites;       // frame heights
};

// A drawing as the effect is given it (images rows bottom to top) and its parameters.
struct Drawing {
  Image plate, front, back, shadow;  // shadow empty when there is none
  SiteParams sites[2];
  InkOutlineParams outline;
};

// One layer in frame heights: the islands and the sites.
LayerLayout inFrameHeights(std::vector<Polygon> islands, std::vector<Vec2> sites,
                           double frameHeight) {
  const double unit = 1.0 / frameHeight;
  for (Polygon& p : islands) {
    for (Vec2& v : p.outer) v = v * unit;
    for (Ring& r : p.holes) {
      for (Vec2& v : r) v = v * unit;
    }
  }
  for (Vec2& s : sites) s = s * unit;
  return {std::move(islands), std::move(sites)};
}

// Both layers as the effect builds them (layers.cpp, then scene_build.cpp): the mattes with the
// ink outline band, traced at `scale` image pixels per canonical pixel, sites by the canonical
// frame height.
bool layoutOf(const Drawing& d, double scale, std::array<LayerLayout, 2>& out) {
  LayerInputs in;
  in.plate = &d.plate;
  in.frontMatte = &d.front;
  in.backMatte = &d.back;
  in.shadowMatte = d.shadow.empty() ? nullptr : &d.shadow;
  in.scale = scale;
  in.threads = 2;
  in.withTextures = false;
  in.outline = d.outline;
  Layers layers;
  if (Status s = buildLayers(in, layers); !s) {
    std::fprintf(stderr, "sites_agreement: %s\n", s.message().c_str());
    return false;
  }
  const double frameHeight = d.plate.height / scale;
  ContourParams contours = defaultContourParams();
  contours.minArea *= (frameHeight / 1080.0) * (frameHeight / 1080.0);  // as defaultEffectParams
  for (int l = 0; l < 2; ++l) {
    std::vector<Polygon> islands = traceContours(layers.matte[l], scale, contours);
    std::vector<Vec2> sites = placeSites(islands, frameHeight, l, d.sites[l], {});
    out[std::size_t(l)] = inFrameHeights(std::move(islands), std::move(sites), frameHeight);
  }
  return true;
}

// A proxy's image: each pixel the mean of the `factor` x `factor` pixels under it (the host's
// box filter, for sizes `factor` divides).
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

SiteParams siteParams(int count, std::uint64_t seed) {
  SiteParams p = defaultSiteParams();
  p.count = count;
  p.seed = seed;
  return p;
}

template <typename Samples>
Image imageOf(int w, int h, int c, const Samples& samples) {
  Image image(w, h, c);
  std::copy(samples.begin(), samples.end(), image.pixels.begin());
  return image;
}

bool houseAt(int height, Drawing& out) {
  demo::DemoScene scene;
  std::string error;
  const int width = int(std::lround(height * 16.0 / 9.0));
  if (!demo::makeDemoScene("house", width, height, scene, error)) {
    std::fprintf(stderr, "sites_agreement: %s\n", error.c_str());
    return false;
  }
  auto image = [](const demo::DemoImage& i) {
    return imageOf(i.width, i.height, i.channels, i.pixels);
  };
  out.plate = image(scene.plate);
  out.front = image(scene.frontMatte);
  out.back = image(scene.backMatte);
  out.shadow = image(scene.shadowMatte);
  auto number = [&](const char* name) { return std::atoi(scene.param(name).c_str()); };
  out.sites[0] = siteParams(number("frontCellCount"), std::uint64_t(number("frontSeed")));
  out.sites[1] = siteParams(number("backCellCount"), std::uint64_t(number("backSeed")));
  out.outline = defaultEffectParams(width, height).outline;
  return true;
}

// A plane as the plate's EXR files carry it (half floats).
Image asHalf(const art::Plane& plane) {
  Image image = imageOf(plane.width, plane.height, plane.channels, plane.samples);
  for (float& v : image.pixels) v = float(Imath::half(v));
  return image;
}

bool vaseAt(int height, Drawing& out) {
  art::Plate plate;
  if (!art::makePlate("vase", &plate)) return false;
  art::RenderOptions options;
  options.threads = 2;
  const art::PlatePlanes planes = art::render(plate.drawing, height, options);
  const EffectParams defaults = defaultEffectParams(planes.front.width, height);
  out.plate = asHalf(planes.plate);
  out.front = asHalf(planes.front);
  out.back = asHalf(planes.back);
  out.shadow = Image();
  out.sites[0] = defaults.sites[0];
  out.sites[1] = defaults.sites[1];
  out.outline = defaults.outline;
  return true;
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

struct Agreement {
  double sites = 0, area = 0, ids = 0;
  int count = 0, referenceCount = 0;
};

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
  for (double y = box.min.y + 0.5 * step; y < box.max.y; y += step) {
    for (double x = box.min.x + 0.5 * step; x < box.max.x; x += step) {
      const Vec2 p{x, y};
      if (!insideAny(a.islands, p) || !insideAny(reference.islands, p)) continue;
      ++inside;
      const int mine = nearestIndex(a.sites, p), theirs = nearestIndex(reference.sites, p);
      sameCell += same[std::size_t(mine)] == theirs;
      sameId += mine == theirs;
    }
  }
  out.area = inside > 0 ? double(sameCell) / inside : 0;
  out.ids = inside > 0 ? double(sameId) / inside : 0;
  return out;
}

void printRow(const char* drawing, int layer, const std::string& what, const Agreement& g) {
  std::printf("| %s | %s | %s | %d (%d) | %.3f | %.3f | %.3f |\n", drawing,
              layer == 0 ? "front" : "back", what.c_str(), g.count, g.referenceCount, g.sites,
              g.area, g.ids);
}

// Every height against the first, drawn at that height; then proxies of the first height (its
// images box-filtered by 2 and 4, at render scale 0.5 and 0.25).
int run(const std::vector<int>& heights) {
  std::printf(
      "| drawing | layer | against %d lines | sites (ref) | same sites | same cells (area) | "
      "same ids (area) |\n| --- | --- | --- | --- | --- | --- | --- |\n",
      heights[0]);
  for (const char* name : {"house", "vase"}) {
    std::vector<std::string> what;
    std::vector<std::array<LayerLayout, 2>> layouts;
    Drawing reference;
    for (std::size_t k = 0; k < heights.size(); ++k) {
      Drawing d;
      const bool drawn =
          std::string(name) == "house" ? houseAt(heights[k], d) : vaseAt(heights[k], d);
      layouts.emplace_back();
      if (!drawn || !layoutOf(d, 1.0, layouts.back())) return 1;
      what.push_back("drawn at " + std::to_string(heights[k]));
      if (k == 0) reference = std::move(d);
    }
    for (int factor : {2, 4}) {
      layouts.emplace_back();
      if (!layoutOf(boxDownscaled(reference, factor), 1.0 / factor, layouts.back())) return 1;
      what.push_back("proxy 1/" + std::to_string(factor));
    }
    for (int l = 0; l < 2; ++l) {
      for (std::size_t k = 1; k < layouts.size(); ++k) {
        printRow(name, l, what[k], compare(layouts[k][std::size_t(l)], layouts[0][std::size_t(l)]));
      }
    }
  }
  return 0;
}

}  // namespace
}  // namespace crackfx

int main(int argc, char** argv) {
  std::vector<int> heights;
  for (int k = 1; k < argc; ++k) {
    const int h = std::atoi(argv[k]);
    if (h < 16 || h > 8192) {
      std::fprintf(stderr,
                   "sites_agreement: height '%s' is not a number of lines from 16 to 8192\n"
                   "usage: sites_agreement [HEIGHT...] (default 1080 540 270 135)\n",
                   argv[k]);
      return 2;
    }
    heights.push_back(h);
  }
  if (heights.empty()) heights = {1080, 540, 270, 135};
  if (heights.size() < 2) {
    std::fprintf(stderr,
                 "sites_agreement: give two heights or more (the first is the reference)\n");
    return 2;
  }
  return crackfx::run(heights);
}
