// sites_agreement: how much of the cell layout two resolutions of the same drawing share, in
// measures that do not depend on how the cells are numbered. The drawings are the demo house
// (demo/src, at its tuned cell counts and seeds) and the plates of tests/art (the effect's
// defaults, with the plate's ShadowMatte where it has one); each is drawn at every height
// asked, given the ink outline band, traced and given sites as the effect does (layers.cpp,
// scene_build.cpp), and every height is compared with the first one.
//
//   sites_agreement [--why] [HEIGHT...] [DRAWING...]   (default 1024 512, every drawing)
//
// and proxies of the first height: its images box-filtered by 2 and 4 (the host's proxy
// filter), at render scale 0.5 and 0.25 on the same canonical frame.
//
// Per layer and height, against the first height, with positions in frame heights:
//   sites     the share of the sites with a site of the reference within 1e-4 frame heights
//             (the same site, scaled: 0.1 px at 1080 lines);
//   area      the share of the object (a grid of points inside both outlines) whose nearest site
//             and nearest reference site are such a pair: the cells that stay where they were;
//   ids       the share of the object whose nearest site has the same key (Site::key, which
//             the piece ids the Fragment ID and Depth outputs show are made from) in both;
//   spread    how even the cells are: the standard deviation of the nearest-site cells' areas
//             over the object, over their mean;
//   phase     the crack phase, first crack to release, in frames at 24 fps, from the effect's
//             crack timing (scene::computeCracks) at the effect's default impact and speed.
// Nearest-site cells ignore the clipping of cells to islands.
//
// --why: after each row whose sites differ, per island, what the placement was given
// differently: the sites asked, the island's area, the blocks inside at one size only (with
// the matte's cover and the island's traced share of each), the candidates of one only, the
// candidates' edge scores, and the first pick that differs.
#include <Imath/half.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "cells/site_trace.h"
#include "crackfx/effect.h"
#include "demo_scenes.h"
#include "plates.h"
#include "site_layouts.h"

namespace crackfx {
namespace {

using layouts::Agreement;
using layouts::artAt;
using layouts::boxDownscaled;
using layouts::compare;
using layouts::Drawing;
using layouts::imageOf;
using layouts::LayerLayout;
using layouts::layoutOf;

constexpr double kFps = 24;  // the crack phase's frames: the effect's default rate

SiteParams siteParams(int count, std::uint64_t seed) {
  SiteParams p = defaultSiteParams();
  p.count = count;
  p.seed = seed;
  return p;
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

bool drawingAt(const std::string& name, int height, Drawing& out) {
  return name == "house" ? houseAt(height, out) : artAt(name, height, out);
}

// Why two layouts' sites differ, island by island: the inputs of the placement that differ.
using BlockKey = std::array<int, 2>;
using CandidateKey = std::array<int, 3>;

CandidateKey keyOf(const detail::CandidateTrace& c) {
  return {c.blockI, c.blockJ, c.index};
}

double coverOf(const detail::IslandSiteTrace& t, BlockKey b) {
  for (std::size_t k = 0; k < t.crossedBlocks.size(); ++k) {
    if (t.crossedBlocks[k] == b) return t.cover[k];
  }
  return -1;  // not crossed by the outline
}

template <typename Key>
std::vector<Key> onlyIn(std::vector<Key> a, std::vector<Key> b) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  std::vector<Key> out;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

std::vector<CandidateKey> keysOf(const detail::IslandSiteTrace& t) {
  std::vector<CandidateKey> keys;
  for (const auto& c : t.candidates) keys.push_back(keyOf(c));
  return keys;
}

void explainIsland(const detail::IslandSiteTrace& a, const LayerLayout& la,
                   const detail::IslandSiteTrace& r, const LayerLayout& lr) {
  const double ha = la.frameHeight, hr = lr.frameHeight;
  auto flipped = [&](const BlockKey& b, const char* where) {
    std::printf(
        "    block (%d,%d) inside %s only: matte cover %.4f (%.4f), island's share %.4f (%.4f)\n",
        b[0], b[1], where, la.cover.at(b[0], b[1]), lr.cover.at(b[0], b[1]), coverOf(a, b),
        coverOf(r, b));
  };
  std::printf(
      "    count %d (%d), area %.6f (%.6f), held %.6f (%.6f) frame heights^2, disk radius %.5f "
      "(%.5f) frame heights\n",
      a.count, r.count, a.area / (ha * ha), r.area / (hr * hr), a.heldArea / (ha * ha),
      r.heldArea / (hr * hr), a.radius / ha, r.radius / hr);
  for (const BlockKey& b : onlyIn(a.insideBlocks, r.insideBlocks)) flipped(b, "here");
  for (const BlockKey& b : onlyIn(r.insideBlocks, a.insideBlocks)) flipped(b, "in the reference");
  const auto extra = onlyIn(keysOf(a), keysOf(r)), missing = onlyIn(keysOf(r), keysOf(a));
  std::printf("    candidates %zu (%zu): %zu here only, %zu in the reference only\n",
              a.candidates.size(), r.candidates.size(), extra.size(), missing.size());
  int edges = 0;
  double worst = 0;
  for (const auto& c : a.candidates) {
    for (const auto& d : r.candidates) {
      if (keyOf(c) != keyOf(d)) continue;
      const double diff = std::fabs(c.edge / ha - d.edge / hr);
      if (diff > 1e-9) ++edges, worst = std::max(worst, diff);
    }
  }
  std::printf("    edge scores that differ: %d (most %.2e frame heights)\n", edges, worst);
  std::size_t p = 0;
  while (p < a.picks.size() && p < r.picks.size() &&
         keyOf(a.candidates[std::size_t(a.picks[p])]) ==
             keyOf(r.candidates[std::size_t(r.picks[p])])) {
    ++p;
  }
  if (p < a.picks.size() || p < r.picks.size()) {
    std::printf("    picks the same up to pick %zu of %zu\n", p, a.picks.size());
  }
}

void explain(const char* drawing, int layer, const std::string& what, const LayerLayout& a,
             const LayerLayout& r) {
  std::printf("  %s %s %s: %zu islands (%zu)\n", drawing, layer == 0 ? "front" : "back",
              what.c_str(), a.trace.size(), r.trace.size());
  for (std::size_t k = 0; k < a.trace.size() && k < r.trace.size(); ++k) {
    std::printf("   island %zu\n", k);
    explainIsland(a.trace[k], a, r.trace[k], r);
  }
  if (a.trace.size() != r.trace.size()) {
    for (std::size_t k = 0; k < std::max(a.trace.size(), r.trace.size()); ++k) {
      const double h = k < a.trace.size() ? a.trace[k].area / (a.frameHeight * a.frameHeight) : -1;
      const double g = k < r.trace.size() ? r.trace[k].area / (r.frameHeight * r.frameHeight) : -1;
      std::printf("   island %zu area %.6f (%.6f)\n", k, h, g);
    }
  }
}

void printRow(const char* drawing, int layer, const std::string& what, const Agreement& g,
              double phase, double referencePhase) {
  std::printf("| %s | %s | %s | %d (%d) | %.3f | %.3f | %.3f | %.3f (%.3f) | %.2f (%.2f) |\n",
              drawing, layer == 0 ? "front" : "back", what.c_str(), g.count, g.referenceCount,
              g.sites, g.area, g.ids, g.spread, g.referenceSpread, phase, referencePhase);
}

// Every height against the first, drawn at that height; then proxies of the first height (its
// images box-filtered by 2 and 4, at render scale 0.5 and 0.25).
int run(const std::vector<int>& heights, const std::vector<std::string>& names, bool why) {
  std::printf(
      "| drawing | layer | against %d lines | sites (ref) | same sites | same cells (area) | "
      "same ids (area) | cell area std/mean (ref) | crack phase, frames (ref) |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n",
      heights[0]);
  for (const std::string& name : names) {
    std::vector<std::string> what;
    std::vector<std::array<LayerLayout, 2>> layouts;
    std::vector<double> phases;
    Drawing reference;
    for (std::size_t k = 0; k < heights.size(); ++k) {
      Drawing d;
      layouts.emplace_back();
      phases.emplace_back();
      if (!drawingAt(name, heights[k], d) || !layoutOf(d, 1.0, layouts.back(), phases.back())) {
        return 1;
      }
      what.push_back("drawn at " + std::to_string(heights[k]));
      if (k == 0) reference = std::move(d);
    }
    for (int factor : {2, 4}) {
      layouts.emplace_back();
      phases.emplace_back();
      if (!layoutOf(boxDownscaled(reference, factor), 1.0 / factor, layouts.back(),
                    phases.back())) {
        return 1;
      }
      what.push_back("proxy 1/" + std::to_string(factor));
    }
    for (int l = 0; l < 2; ++l) {
      for (std::size_t k = 1; k < layouts.size(); ++k) {
        const LayerLayout& a = layouts[k][std::size_t(l)];
        const LayerLayout& r = layouts[0][std::size_t(l)];
        const Agreement g = compare(a, r);
        printRow(name.c_str(), l, what[k], g, phases[k] * kFps, phases[0] * kFps);
        if (why && g.sites < 1) explain(name.c_str(), l, what[k], a, r);
      }
    }
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace
}  // namespace crackfx

constexpr const char* kUsage =
    "usage: sites_agreement [--why] [HEIGHT...] [DRAWING...]\n"
    "  --why: after each row with sites that differ, what placement was given differently\n"
    "  HEIGHT: lines, 16 to 8192 (default 1024 512; the first is the reference)\n"
    "  DRAWING: house or a plate of crackfx_art list (default: house and every plate)\n";

int main(int argc, char** argv) {
  std::vector<int> heights;
  std::vector<std::string> names;
  bool why = false;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "--why") {
      why = true;
      continue;
    }
    if (arg == "-h" || arg == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (!arg.empty() && std::isdigit(static_cast<unsigned char>(arg[0]))) {
      const bool digits = std::all_of(arg.begin(), arg.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      });
      const int h = digits && arg.size() < 6 ? std::atoi(arg.c_str()) : -1;
      if (h < 16 || h > 8192) {
        std::fprintf(stderr,
                     "sites_agreement: height '%s' is not a number of lines from 16 to 8192\n%s",
                     arg.c_str(), kUsage);
        return 2;
      }
      heights.push_back(h);
      continue;
    }
    const auto& plates = crackfx::art::plateNames();
    if (arg != "house" && std::find(plates.begin(), plates.end(), arg) == plates.end()) {
      std::fprintf(stderr,
                   "sites_agreement: '%s' is neither a height nor a drawing (house or a plate of "
                   "crackfx_art list)\n%s",
                   arg.c_str(), kUsage);
      return 2;
    }
    names.push_back(arg);
  }
  if (heights.empty()) heights = {1024, 512};
  if (heights.size() < 2) {
    std::fprintf(stderr,
                 "sites_agreement: give two heights or more (the first is the reference)\n%s",
                 kUsage);
    return 2;
  }
  if (names.empty()) {
    names.push_back("house");
    for (const std::string& plate : crackfx::art::plateNames()) names.push_back(plate);
  }
  return crackfx::run(heights, names, why);
}
