#include "drawing.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace crackfx::art {
namespace {

float srgbToLinear(double c) {
  return float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

// Every region of a drawing in one list, so that a point's distances are measured once and
// shared by the colours and the mattes: paints (background, shadow, objects, over), then the
// front, back and shadow mattes, then the see-through part of the first two when there is one. A
// region is either sharp (a hard paint or a soft matte: its edge is a step, found by sampling) or
// measured at pixel centres only (a feathered ramp, smooth enough to need no samples, or a hard
// matte, which is binary by its centre).
class Regions {
 public:
  explicit Regions(const Drawing& d) : drawing_(d) {
    for (const auto* list : {&d.background, &d.shadow, &d.objects, &d.over}) {
      for (const Paint& p : *list) add(p.region, p.edge.feather > 0, p.edge.reach());
    }
    front_.region = addMatte(d.front);
    back_.region = addMatte(d.back);
    if (d.shadowMatte) shadow_.region = addMatte(*d.shadowMatte);
    if (d.seeThrough) {
      front_.seeThrough = back_.seeThrough = size();
      add(d.seeThrough->region, d.front.kind == Matte::Kind::Hard, 0.0);
    }
  }

  // Where a matte's distances lie among the regions: its region's, and its see-through part's
  // (-1: none).
  struct MatteIndex {
    int region = -1, seeThrough = -1;
  };
  MatteIndex front() const { return front_; }
  MatteIndex back() const { return back_; }
  MatteIndex shadow() const { return shadow_; }

  int size() const { return int(shapes_.size()); }
  const Drawing& drawing() const { return drawing_; }

  // The distances of the regions listed in `which` at p, into out[i].
  void measure(V2 p, const std::vector<int>& which, double* out) const {
    for (int i : which) out[i] = (*shapes_[std::size_t(i)])(p);
  }

  // Of the regions in `which`, those that may change within `radius` of the point the
  // distances `d` were measured at: sharp ones whose edge may pass there, and (with
  // `ramps`) centre-measured ones whose ramp or edge may. Every other region is constant
  // over that disc, and its distance there has the right sign and lies past its ramp.
  void near(const double* d, double radius, const std::vector<int>& which, bool ramps,
            std::vector<int>& out) const {
    out.clear();
    for (int i : which) {
      const std::size_t k = std::size_t(i);
      if (atCentres_[k] && !ramps) continue;
      if (std::abs(d[i]) <= radius + reach_[k]) out.push_back(i);
    }
  }
  // The centre-measured regions among `which`.
  void centreMeasured(const std::vector<int>& which, std::vector<int>& out) const {
    out.clear();
    for (int i : which) {
      if (atCentres_[std::size_t(i)]) out.push_back(i);
    }
  }

 private:
  void add(const Shape& s, bool atCentres, double reach) {
    shapes_.push_back(&s);
    atCentres_.push_back(atCentres);
    reach_.push_back(reach);
  }
  int addMatte(const Matte& m) {
    add(m.region, m.kind != Matte::Kind::Soft,
        m.kind == Matte::Kind::Feathered ? 0.5 * m.feather : 0.0);
    return size() - 1;
  }

  const Drawing& drawing_;
  MatteIndex front_, back_, shadow_;
  std::vector<const Shape*> shapes_;
  std::vector<bool> atCentres_;
  std::vector<double> reach_;
};

// What a pixel's samples give, summed.
struct Sum {
  double clean[3] = {0, 0, 0}, plate[3] = {0, 0, 0};
  double front = 0, back = 0, shadow = 0;
};

void paintOver(double c[3], const Paint& paint, double distance, V2 p) {
  const double a = paint.edge.coverage(distance);
  if (a <= 0) return;
  const Rgb f = paint.fill.at(p);
  const double rgb[3] = {f.r, f.g, f.b};
  for (int k = 0; k < 3; ++k) {
    const double painted = paint.multiply ? c[k] * rgb[k] : rgb[k];
    c[k] += a * (painted - c[k]);
  }
}

// A see-through part's factor at distances d (1 outside it, or where the matte has none).
double seeThroughAt(const Drawing& dr, int seeThrough, const double* d) {
  return seeThrough >= 0 && d[seeThrough] < 0 ? double(dr.seeThrough->value) : 1.0;
}

double matteAt(const Drawing& dr, const Matte& m, Regions::MatteIndex index, const double* d) {
  const double r = d[index.region];
  const double base =
      m.kind == Matte::Kind::Feathered ? Edge{m.feather}.coverage(r) : (r < 0 ? 1.0 : 0.0);
  return base * seeThroughAt(dr, index.seeThrough, d);
}

// Adds what the point p gives, `weight` times.
void addSample(const Regions& regions, const double* d, V2 p, double weight, Sum& sum) {
  const Drawing& dr = regions.drawing();
  double clean[3] = {0, 0, 0};
  std::size_t i = 0;
  for (const Paint& paint : dr.background) paintOver(clean, paint, d[i++], p);
  double plate[3] = {clean[0], clean[1], clean[2]};
  for (const Paint& paint : dr.shadow) paintOver(plate, paint, d[i++], p);
  for (const Paint& paint : dr.objects) paintOver(plate, paint, d[i++], p);
  for (const Paint& paint : dr.over) {
    paintOver(clean, paint, d[i], p);
    paintOver(plate, paint, d[i++], p);
  }
  for (int k = 0; k < 3; ++k) {
    sum.clean[k] += weight * clean[k];
    sum.plate[k] += weight * plate[k];
  }
  sum.front += weight * matteAt(dr, dr.front, regions.front(), d);
  sum.back += weight * matteAt(dr, dr.back, regions.back(), d);
  if (dr.shadowMatte) sum.shadow += weight * matteAt(dr, *dr.shadowMatte, regions.shadow(), d);
}

constexpr int kBlock = 16;  // pixels a side
// Radii are 1.5 x half a square's diagonal: CSG distances are bounds, and may run a little
// faster than 1 near corners of smooth unions.
constexpr double kSafe = 1.5 * 0.70710678118654752;
constexpr int kMaxDepth = 6;  // 16 samples a side: 4 halvings, and the pixel's own level

struct Grid {
  int height, samples;
  double pixel() const { return 1.0 / height; }
};

// One thread's buffers: the distances and near lists of each level of a pixel's quadtree.
struct Scratch {
  std::vector<double> block, level[kMaxDepth];
  std::vector<int> all, nearBlock, centreOnly, nearCell[kMaxDepth];
};

// Adds the samples of a square cell `side` samples wide, its first sample (i0, j0) of pixel
// (x, y), whose distances at the cell's centre are s.level[depth]. A cell no sharp edge can
// cross is its centre's value times its samples (the same as its samples' mean: constant
// regions, and gradients linear); others split in four down to single samples.
void addCell(const Regions& regions, const Grid& g, int x, int y, int i0, int j0, int side,
             int depth, const std::vector<int>& candidates, Scratch& s, Sum& sum) {
  const double size = g.pixel(), step = size / g.samples;
  const double* d = s.level[depth].data();
  const V2 centre{x * size + (i0 + 0.5 * side) * step, y * size + (j0 + 0.5 * side) * step};
  std::vector<int>& near = s.nearCell[depth];
  regions.near(d, kSafe * side * step, candidates, false, near);
  if (near.empty() || side == 1) {
    addSample(regions, d, centre, double(side) * side, sum);
    return;
  }
  const int half = side / 2;
  for (int q = 0; q < 4; ++q) {
    const int i = i0 + (q & 1) * half, j = j0 + (q >> 1) * half;
    s.level[depth + 1] = s.level[depth];
    const V2 c{x * size + (i + 0.5 * half) * step, y * size + (j + 0.5 * half) * step};
    regions.measure(c, near, s.level[depth + 1].data());
    addCell(regions, g, x, y, i, j, half, depth + 1, near, s, sum);
  }
}

void writePixel(const Regions& regions, const Sum& sum, double n, const double* centreD, int x,
                int y, PlatePlanes& out) {
  const Drawing& dr = regions.drawing();
  auto matte = [&](const Matte& m, double summed, Regions::MatteIndex index) {
    if (m.kind == Matte::Kind::Hard) {
      return centreD[index.region] < 0 ? float(seeThroughAt(dr, index.seeThrough, centreD)) : 0.0f;
    }
    return float(summed / n);
  };
  float* plate = out.plate.at(x, y);
  float* clean = out.clean.at(x, y);
  for (int k = 0; k < 3; ++k) {
    plate[k] = float(sum.plate[k] / n);
    clean[k] = float(sum.clean[k] / n);
  }
  plate[3] = clean[3] = 1.0f;
  *out.front.at(x, y) = matte(dr.front, sum.front, regions.front());
  *out.back.at(x, y) = matte(dr.back, sum.back, regions.back());
  if (dr.shadowMatte) *out.shadow.at(x, y) = matte(*dr.shadowMatte, sum.shadow, regions.shadow());
}

// A block of pixels: every region measured at the block's centre; only those that may change
// within the block are measured again, at its pixels (and their samples).
void renderBlock(const Regions& regions, const Grid& g, int x1, int y1, int x2, int y2, Scratch& s,
                 PlatePlanes& out) {
  const double size = g.pixel();
  const V2 blockCentre{0.5 * (x1 + x2) * size, 0.5 * (y1 + y2) * size};
  regions.measure(blockCentre, s.all, s.block.data());
  const double radius = kSafe * std::max(x2 - x1, y2 - y1) * size;
  regions.near(s.block.data(), radius, s.all, true, s.nearBlock);
  for (int y = y1; y < y2; ++y) {
    for (int x = x1; x < x2; ++x) {
      s.level[0] = s.block;
      regions.measure({(x + 0.5) * size, (y + 0.5) * size}, s.nearBlock, s.level[0].data());
      Sum sum;
      addCell(regions, g, x, y, 0, 0, g.samples, 0, s.nearBlock, s, sum);
      writePixel(regions, sum, double(g.samples) * g.samples, s.level[0].data(), x, y, out);
    }
  }
}

// Bands of kBlock rows from `from` (every `stride`-th band from `band`) up to `to`.
void renderBands(const Regions& regions, const Grid& g, int from, int to, int band, int stride,
                 PlatePlanes& out) {
  Scratch s;
  s.block.assign(std::size_t(regions.size()), 0);
  for (int i = 0; i < regions.size(); ++i) s.all.push_back(i);
  for (int y1 = from + band * kBlock; y1 < to; y1 += stride * kBlock) {
    const int y2 = std::min(y1 + kBlock, to);
    for (int x1 = 0; x1 < out.plate.width; x1 += kBlock) {
      renderBlock(regions, g, x1, y1, std::min(x1 + kBlock, out.plate.width), y2, s, out);
    }
  }
}

}  // namespace

Rgb srgb(std::uint32_t hex) {
  return {srgbToLinear(((hex >> 16) & 0xff) / 255.0), srgbToLinear(((hex >> 8) & 0xff) / 255.0),
          srgbToLinear((hex & 0xff) / 255.0)};
}

Rgb mix(Rgb a, Rgb b, float t) {
  return {a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b)};
}

Rgb Fill::at(V2 p) const {
  const V2 ab = b - a;
  const double len2 = dot(ab, ab);
  if (len2 <= 0) return from;
  if (radial) return mix(from, to, float(std::min(dot(p - a, p - a) / len2, 1.0)));
  return mix(from, to, float(std::clamp(dot(p - a, ab) / len2, 0.0, 1.0)));
}

float Edge::coverage(double distance) const {
  if (feather <= 0) return distance < 0 ? 1.0f : 0.0f;
  const double t = std::clamp(0.5 - distance / feather, 0.0, 1.0);
  return float(t * t * (3 - 2 * t));
}

int samplesPerSide(int height) {
  // The power of two nearest (in ratio) to 1 / (kSampleSpacing x height), in 2..16.
  const double wanted = 1.0 / (kSampleSpacing * height);
  int s = 2;
  while (s < 16 && wanted > s * 1.41421356237) s *= 2;
  return s;
}

int widthFor(int height) {
  return int(std::lround(height * 16.0 / 9.0));
}

PlatePlanes render(const Drawing& drawing, int height, const RenderOptions& options) {
  const int width = options.width > 0 ? options.width : widthFor(height);
  int samples = options.samples > 0 ? std::min(options.samples, 16) : samplesPerSide(height);
  while ((samples & (samples - 1)) != 0) samples &= samples - 1;  // a power of two: halvings
  PlatePlanes out;
  out.plate = Plane(width, height, 4);
  out.clean = Plane(width, height, 4);
  out.front = Plane(width, height, 1);
  out.back = Plane(width, height, 1);
  if (drawing.shadowMatte) out.shadow = Plane(width, height, 1);
  const Regions regions(drawing);
  const int from = std::clamp(options.rowFrom, 0, height);
  const int to = options.rowTo < 0 ? height : std::clamp(options.rowTo, from, height);
  // Bands interleaved between the threads; every pixel is computed alone, so any thread count
  // gives the same bits.
  const Grid grid{height, samples};
  const int threads = std::max(1, options.threads);
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t) {
    workers.emplace_back(renderBands, std::cref(regions), grid, from, to, t, threads,
                         std::ref(out));
  }
  renderBands(regions, grid, from, to, 0, threads, out);
  for (std::thread& w : workers) w.join();
  return out;
}

}  // namespace crackfx::art
