// Stage 6 (paper §6, Fig. 7): each cell becomes a slab on its layer's vertical depth plane, the
// back face pushed along each vertex's own camera ray so the slab hides its sides at rest.
#include "crackfx/fragments.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/number_text.h"
#include "crackfx/layers.h"
#include "crackfx/parallel.h"
#include "fragments/triangulate.h"

namespace crackfx {

namespace {

constexpr float kSideDarkening = 0.6f;
constexpr float kNeutralSide[3] = {0.18f, 0.18f, 0.18f};
constexpr float kMinCoverage = 1e-3f;    // texture samples less covered than this are empty
constexpr float kInkLuma = 0.25f;        // of a bright tone's luma: darker samples are ink
constexpr double kBrightQuantile = 0.9;  // the cell's bright tone: this quantile of its lumas
constexpr int kColourLevels = 8;         // per channel, for the fill colour's histogram

struct LayerPlane {
  double depth = 0;      // metres: front face on z = -depth
  double thickness = 0;  // metres
};

// Where one island of a layer lies on the image: its lowest row and its box, and the island
// it stands on: itself, or the lowest of the islands below it (a figure on its pedestal).
struct IslandExtent {
  double lowest = 1e300;  // +infinity: no cell
  Box2 box;
  std::size_t standsOn = 0;
};

bool overlapAcross(const Box2& a, const Box2& b) {
  return a.min.x <= b.max.x && b.min.x <= a.max.x;
}

// An island stands on what lies below it across some of its width (lower islands first, so a
// stack stands on its lowest island); with nothing below, on the ground at its own lowest row.
void findWhatIslandsStandOn(std::vector<IslandExtent>& islands) {
  std::vector<std::size_t> order(islands.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return islands[a].lowest < islands[b].lowest;
  });
  for (std::size_t k = 0; k < order.size(); ++k) {
    IslandExtent& e = islands[order[k]];
    e.standsOn = order[k];
    for (std::size_t j = 0; j < k; ++j) {
      const IslandExtent& below = islands[order[j]];
      if (below.lowest < e.lowest && overlapAcross(below.box, e.box)) {
        e.standsOn = below.standsOn;
        break;  // the lowest such island: the others below stand on it or on the ground
      }
    }
  }
}

// The layer and the island a cell's fragment is built in (any layer but the back is the front).
int layerOf(const Cell& c) {
  return c.layer == kBackLayer ? kBackLayer : kFrontLayer;
}
std::size_t islandOf(const Cell& c) {
  return std::size_t(std::max(0, c.island));
}

std::vector<IslandExtent> islandExtents(const std::vector<Cell>& cells, int layer) {
  std::vector<IslandExtent> out;
  for (const Cell& c : cells) {
    if (layerOf(c) != layer) continue;
    if (islandOf(c) >= out.size()) out.resize(islandOf(c) + 1);
    IslandExtent& e = out[islandOf(c)];
    for (const Vec2& p : c.shape.outer) {
      e.lowest = std::min(e.lowest, p.y);
      e.box.extend(p);
    }
  }
  findWhatIslandsStandOn(out);
  return out;
}

double lowestOf(const std::vector<IslandExtent>& islands) {
  double y = 1e300;
  for (const IslandExtent& e : islands) y = std::min(y, e.lowest);
  return y;
}

// How much farther away than the layer's lowest island an island stands, so that several
// objects on one floor each stand where their own lowest row meets the ground: the ground's
// depth at that row over its depth at the layer's lowest row (1 for the lowest island, and when
// either row is not on the ground).
double islandDepthRatio(const Camera& camera, double lowest, double layerLowest) {
  if (lowest >= 1e300 || layerLowest >= 1e300) return 1.0;
  const double own = camera.groundDepthOfRow(lowest);
  const double base = camera.groundDepthOfRow(layerLowest);
  if (!(std::isfinite(own) && std::isfinite(base) && base > 0)) return 1.0;
  return std::max(1.0, own / base);
}

// Moves a planned plane forward until its island's lowest back edge stands on the ground.
double groundedDepth(const Camera& camera, double planned, double thickness, double lowest) {
  if (lowest >= 1e300) return planned;
  const double ground = camera.groundDepthOfRow(lowest);
  return std::isfinite(ground) ? std::min(planned, ground - thickness) : planned;
}

// An island standing on another takes its plane (one slab, as one island would be).
void standOnTheirSupports(const std::vector<IslandExtent>& islands,
                          std::vector<LayerPlane>& planes) {
  for (std::size_t i = 0; i < islands.size(); ++i) planes[i] = planes[islands[i].standsOn];
}

bool overlap(const Box2& a, const Box2& b) {
  return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y;
}

// Per layer, per island (Cell::island): FH where the floor row meets the ground, BH `backDepth` x
// object width behind it, each island farther by islandDepthRatio; a plane moves towards the
// camera as far as needed for its island's lowest back edge to stand on the ground, and a BH
// island never reaches into the slab of a FH island its box overlaps (of every FH island when it
// overlaps none).
struct LayerPlanes {
  std::vector<LayerPlane> island[2];
  const LayerPlane& of(const Cell& c) const { return island[layerOf(c)][islandOf(c)]; }
};

void layerPlanes(const std::vector<Cell>& cells, const Camera& camera, const FragmentParams& params,
                 LayerPlanes& planes) {
  const double d =
      params.thickness * camera.objectHeight * (params.type == ObjectType::Solid ? 1.5 : 1.0);
  const double width =
      (camera.objectBounds.max.x - camera.objectBounds.min.x) * camera.metresPerPixelAtObject;
  const std::vector<IslandExtent> front = islandExtents(cells, kFrontLayer);
  const std::vector<IslandExtent> back = islandExtents(cells, kBackLayer);
  const double frontLowest = lowestOf(front), backLowest = lowestOf(back);
  for (const IslandExtent& e : front) {
    const double planned = camera.floorDepth * islandDepthRatio(camera, e.lowest, frontLowest);
    planes.island[kFrontLayer].push_back({groundedDepth(camera, planned, d, e.lowest), d});
  }
  standOnTheirSupports(front, planes.island[kFrontLayer]);
  for (const IslandExtent& e : back) {
    const double planned = (camera.floorDepth + params.backDepth * width) *
                           islandDepthRatio(camera, e.lowest, backLowest);
    double depth = groundedDepth(camera, planned, d, e.lowest);
    // Never into the front slab: the halves overlap on the image, so they must not in depth.
    double frontDepth = frontLowest >= 1e300 ? camera.floorDepth : 0.0;
    const bool overlapsAny = std::any_of(
        front.begin(), front.end(), [&](const IslandExtent& f) { return overlap(f.box, e.box); });
    for (std::size_t k = 0; k < front.size(); ++k) {
      if (front[k].lowest >= 1e300 || (overlapsAny && !overlap(front[k].box, e.box))) continue;
      frontDepth = std::max(frontDepth, planes.island[kFrontLayer][k].depth);
    }
    planes.island[kBackLayer].push_back({std::max(depth, frontDepth + 1.001 * d), d});
  }
  standOnTheirSupports(back, planes.island[kBackLayer]);
}

// A sample of the texture inside a cell: its unpremultiplied colour and coverage.
struct ColourSample {
  float rgb[3];
  float alpha;
};

// The texture's samples inside the cell, on a grid of at most ~2000 (empty pixels skipped).
std::vector<ColourSample> cellSamples(const Image& texture, double scale, const Polygon& shape) {
  std::vector<ColourSample> out;
  if (texture.channels != 4 || texture.empty()) return out;
  const PixelRect window = texture.rect();
  const Box2 b = bounds(shape);
  const double x0 = std::max(double(window.x1), std::floor(b.min.x * scale));
  const double y0 = std::max(double(window.y1), std::floor(b.min.y * scale));
  const double x1 = std::min(double(window.x2), std::ceil(b.max.x * scale));
  const double y1 = std::min(double(window.y2), std::ceil(b.max.y * scale));
  if (!(x1 > x0 && y1 > y0)) return out;
  const double step = std::max(1.0, std::sqrt((x1 - x0) * (y1 - y0) / 2000.0));
  for (double y = y0 + 0.5 * step; y < y1; y += step) {
    for (double x = x0 + 0.5 * step; x < x1; x += step) {
      if (!contains(shape, {x / scale, y / scale})) continue;
      const float* px = texture.atFrame(int(x), int(y));
      if (!(px[3] > kMinCoverage)) continue;
      ColourSample c{};
      for (int k = 0; k < 3; ++k) c.rgb[k] = std::max(0.0f, px[k] / px[3]);
      c.alpha = px[3];
      out.push_back(c);
    }
  }
  return out;
}

float luma(const float rgb[3]) {
  return 0.2126f * rgb[0] + 0.7152f * rgb[1] + 0.0722f * rgb[2];
}

// Histogram bin of a colour: kColourLevels levels per channel, even in the square root (so dark
// tones are told apart as well as light ones); highlights above 1 share the top level.
int colourBin(const float rgb[3]) {
  int bin = 0;
  for (int k = 0; k < 3; ++k) {
    const double q = std::sqrt(std::min(1.0, double(rgb[k]))) * kColourLevels;
    bin = bin * kColourLevels + std::min(kColourLevels - 1, int(q));
  }
  return bin;
}

// The cell's fill colour: the most covered colour bin (ties: the lowest bin) once ink lines are
// left out (samples far darker than a bright tone of the cell: its 90th percentile of luma, which
// small highlights do not reach); the coverage-weighted mean of the samples in that bin. Unlike
// the mean of the whole cell, ink lines and highlights do not pull it to grey.
bool fillColour(const Image& texture, double scale, const Polygon& shape, float out[3]) {
  const std::vector<ColourSample> samples = cellSamples(texture, scale, shape);
  if (samples.empty()) return false;
  std::vector<float> lumas;
  std::vector<int> bins;
  for (const ColourSample& c : samples) {
    lumas.push_back(luma(c.rgb));
    bins.push_back(colourBin(c.rgb));
  }
  std::vector<float> ranked = lumas;
  const std::size_t bright = std::size_t(kBrightQuantile * double(ranked.size() - 1));
  std::nth_element(ranked.begin(), ranked.begin() + std::ptrdiff_t(bright), ranked.end());
  const float ink = kInkLuma * ranked[bright];
  std::vector<double> weight(std::size_t(kColourLevels * kColourLevels * kColourLevels), 0.0);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    // Never all left out: the bright quantile's own sample is above the ink level.
    if (lumas[i] >= ink) weight[std::size_t(bins[i])] += samples[i].alpha;
  }
  const int mode = int(std::max_element(weight.begin(), weight.end()) - weight.begin());
  double sum[3] = {0, 0, 0}, cover = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (bins[i] != mode) continue;
    const ColourSample& c = samples[i];
    for (int k = 0; k < 3; ++k) sum[k] += double(c.rgb[k]) * c.alpha;
    cover += c.alpha;
  }
  if (!(cover > 0)) return false;
  for (int k = 0; k < 3; ++k) out[k] = float(sum[k] / cover);
  return true;
}

// Volume and centre of mass of a closed mesh (divergence theorem, about its first vertex).
void massProperties(const std::vector<Vec3>& v, const std::vector<std::array<int, 3>>& tris,
                    double& volume, Vec3& com) {
  const Vec3 r = v.front();
  double vol = 0;
  Vec3 c;
  for (const auto& t : tris) {
    const Vec3 a = v[t[0]] - r, b = v[t[1]] - r, d = v[t[2]] - r;
    const double w = dot(a, cross(b, d)) / 6.0;
    vol += w;
    c = c + (a + b + d) * (w / 4.0);
  }
  volume = vol;
  com = vol > 0 ? r + c * (1.0 / vol) : r;
}

void appendSides(const Ring& ring, int first, int n, Fragment& f) {
  const int m = int(ring.size());
  for (int i = 0; i < m; ++i) {
    const int a = first + i, b = first + (i + 1) % m;
    f.triangles.push_back({a, b + n, b});
    f.triangles.push_back({a, a + n, b + n});
    f.faceKinds.push_back(kFaceSide);
    f.faceKinds.push_back(kFaceSide);
  }
}

// One slab; false when the cell has no area left after cleaning.
bool buildOne(const Cell& cell, const Camera& camera, const LayerPlane& plane, Fragment& f) {
  const Polygon shape = cleanPolygon(cell.shape);
  if (shape.outer.empty()) return false;
  std::vector<std::array<int, 3>> face;
  triangulatePolygon(shape, face);

  std::vector<Vec2> rings(shape.outer);
  for (const Ring& h : shape.holes) rings.insert(rings.end(), h.begin(), h.end());
  const int n = int(rings.size());
  f.vertices.resize(2 * n);
  for (int i = 0; i < n; ++i) {
    f.vertices[i] = camera.onDepthPlane(rings[i], plane.depth);
    f.vertices[i + n] = camera.onDepthPlane(rings[i], plane.depth + plane.thickness);
  }
  for (const auto& t : face) {
    f.triangles.push_back(t);
    f.faceKinds.push_back(kFaceFront);
  }
  for (const auto& t : face) {
    f.triangles.push_back({t[0] + n, t[2] + n, t[1] + n});
    f.faceKinds.push_back(kFaceBack);
  }
  appendSides(shape.outer, 0, n, f);
  int first = int(shape.outer.size());
  for (const Ring& h : shape.holes) {
    appendSides(h, first, n, f);
    first += int(h.size());
  }

  Vec3 com;
  massProperties(f.vertices, f.triangles, f.volume, com);
  if (!(f.volume > 0)) return false;
  for (Vec3& v : f.vertices) v = v - com;
  f.rest = Pose{Quat{}, com};
  f.thickness = plane.thickness;
  f.planeDepth = plane.depth;
  return true;
}

bool finiteRing(const Ring& ring) {
  return std::all_of(ring.begin(), ring.end(),
                     [](Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); });
}

}  // namespace

FragmentParams defaultFragmentParams() {
  return FragmentParams{};
}

Status validate(const FragmentParams& p) {
  if (!(p.thickness > 0 && p.thickness <= 1)) {
    return Status::error("Thickness is " + numberText(p.thickness) +
                         ": set it above 0 and at most 1 (a fraction of the object's height)");
  }
  if (!(p.backDepth >= 0 && p.backDepth <= 10)) {
    return Status::error("Back Depth is " + numberText(p.backDepth) +
                         ": set it between 0 and 10 (a fraction of the object's width)");
  }
  for (int layer = 0; layer < 2; ++layer) {
    for (float c : p.sides[layer].colour) {
      if (!(c >= 0 && std::isfinite(c))) {
        return Status::error(std::string(layer == 0 ? "Front" : "Back") +
                             " Side Colour has a negative or infinite channel: set each of R, G "
                             "and B to 0 or more");
      }
    }
  }
  return Status::success();
}

Status buildFragments(const std::vector<Cell>& cells, const Camera& camera,
                      const FragmentParams& params, const Image* const textures[2], double scale,
                      std::vector<Fragment>& out, int threads) {
  out.clear();
  if (Status s = validate(params); !s) return s;
  if (!(camera.floorDepth > 0 && camera.objectHeight > 0)) {
    return Status::error(
        "the camera is not set up: check the Horizon, Floor Line and Object Height");
  }
  if (cells.size() > std::size_t(kMaxFragments)) {
    return Status::error("the object would break into " + numberText(double(cells.size())) +
                         " fragments (its cells, and the pieces a concave outline cuts them "
                         "into), more than the " +
                         numberText(kMaxFragments) +
                         " that can be simulated: lower Front Cell Count or Back Cell Count");
  }
  if (!(scale > 0 && std::isfinite(scale))) {
    return Status::error("the render scale is " + numberText(scale) +
                         ": it must be a positive number");
  }
  for (const Cell& c : cells) {
    if (!finiteRing(c.shape.outer) ||
        !std::all_of(c.shape.holes.begin(), c.shape.holes.end(), finiteRing)) {
      return Status::error("a cell outline is not a number: check the mattes and site settings");
    }
  }
  LayerPlanes planes;
  layerPlanes(cells, camera, params, planes);
  // Each fragment from its own cell alone, then kept in cell order.
  std::vector<Fragment> built(cells.size());
  std::vector<char> kept(cells.size(), 0);
  parallelFor(int(cells.size()), threads, [&](int i) {
    const Cell& cell = cells[std::size_t(i)];
    const int layer = layerOf(cell);
    Fragment& f = built[std::size_t(i)];
    f.id = cell.id;
    f.pieceId = cell.pieceId;
    f.layer = layer;
    if (!buildOne(cell, camera, planes.of(cell), f)) return;
    const SideFaces& sides = params.sides[layer];
    if (sides.tone == SideTone::Colour) {
      std::copy(sides.colour, sides.colour + 3, f.sideColour);
      kept[std::size_t(i)] = 1;
      return;
    }
    float colour[3];
    const Image* texture = textures ? textures[layer] : nullptr;
    const bool found = texture != nullptr && fillColour(*texture, scale, cell.shape, colour);
    for (int k = 0; k < 3; ++k)
      f.sideColour[k] = (found ? colour[k] : kNeutralSide[k]) * kSideDarkening;
    kept[std::size_t(i)] = 1;
  });
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (kept[i]) out.push_back(std::move(built[i]));
  }
  return Status::success();
}

}  // namespace crackfx
