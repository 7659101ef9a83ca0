// The cell layouts of drawings at several sizes, as the effect lays them out, and how much two
// of them share (sites_agreement, test_sites_agreement): the drawings as the effect is given
// them, their proxies, their sites and islands in frame heights.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "cells/site_trace.h"
#include "crackfx/cells.h"
#include "crackfx/layers.h"

namespace crackfx::layouts {

constexpr double kSameSite = 1e-4;  // frame heights: two sites this near are the same site

struct LayerLayout {
  std::vector<Polygon> islands;                // frame heights
  std::vector<Vec2> sites;                     // frame heights
  std::vector<std::uint64_t> keys;             // Site::key of each
  std::vector<detail::IslandSiteTrace> trace;  // canonical pixels
  double frameHeight = 1;                      // canonical pixels
  BlockCover cover;                            // the matte's, before the outline band
};

// A drawing as the effect is given it (images rows bottom to top) and its parameters.
struct Drawing {
  Image plate, front, back, shadow;  // shadow empty when there is none
  SiteParams sites[2];
  InkOutlineParams outline;
};

// Both layers as the effect builds them (its scene: layers.cpp, then scene_build.cpp) at the
// effect's defaults but for the drawing's site counts and seeds, traced at `scale` image pixels
// per canonical pixel; and the crack phase (first crack to release, seconds) of its timing.
bool layoutOf(const Drawing& d, double scale, std::array<LayerLayout, 2>& out, double& phase);

// A proxy of an image: each pixel the mean of the `factor` x `factor` pixels under it (the
// host's box filter, for sizes `factor` divides); of a drawing: each of its images.
Image boxDownscaled(const Image& full, int factor);
Drawing boxDownscaled(const Drawing& full, int factor);

template <typename Samples>
Image imageOf(int w, int h, int c, const Samples& samples) {
  Image image(w, h, c);
  std::copy(samples.begin(), samples.end(), image.pixels.begin());
  return image;
}

// A plate of tests/art at `height` lines, as its files carry it, at the effect's defaults.
bool artAt(const std::string& name, int height, Drawing& out);

struct Agreement {
  double sites = 0, area = 0, ids = 0;
  int count = 0, referenceCount = 0;
  // How even the cells are: the standard deviation of their areas over their mean (nearest-site
  // cells over the object), of `a`'s and of the reference's.
  double spread = 0, referenceSpread = 0;
};
// How much of `reference`'s layout `a` shares (both in frame heights).
Agreement compare(const LayerLayout& a, const LayerLayout& reference);

}  // namespace crackfx::layouts
