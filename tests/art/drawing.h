// A test plate as a drawing: the clean background, a painted shadow, the objects over them and
// the mattes, each a list of regions (shapes.h) in plate heights, rendered at any height.
//
// Antialiasing is a box filter by supersampling: a pixel is the mean of a regular grid of
// samples, found by halving it where a sharp edge may cross (a square no edge crosses counts as
// its centre's value: fills are constant or linear). Feathered ramps are smooth and measured at
// pixel centres. The grid is about kSampleSpacing apart in plate heights (a power of two, 2 to
// 16 samples a side), so at 512 and 1024 lines the samples are the same points and the 1024
// plate box-downsized by 2 is the 512 plate, up to rounding and the ramps' curvature.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "plane.h"
#include "shapes.h"

namespace crackfx::art {

struct Rgb {
  float r = 0, g = 0, b = 0;
};
Rgb srgb(std::uint32_t hex);  // an sRGB-encoded 0xRRGGBB as scene-linear Rec.709
Rgb mix(Rgb a, Rgb b, float t);

// A colour, or a linear gradient from `from` (at point a) to `to` (at point b), clamped; or a
// radial one (a vignette): `from` at the centre a to `to` at the distance |b - a| and beyond,
// by the square of the distance (smooth at the centre, and box-filtered exactly enough).
struct Fill {
  Rgb from, to;
  V2 a, b;
  bool radial = false;
  Fill(Rgb c) : from(c), to(c) {}  // NOLINT: a plain colour is a fill
  Fill(Rgb c1, V2 p1, Rgb c2, V2 p2) : from(c1), to(c2), a(p1), b(p2) {}
  static Fill around(Rgb centre, V2 c, Rgb rim, double radius) {
    Fill f(centre, c, rim, {c.x + radius, c.y});
    f.radial = true;
    return f;
  }
  Rgb at(V2 p) const;
};

// How a region covers a point: hard (in or out, antialiased by the supersampling) or
// feathered (a smooth ramp `feather` plate heights wide, centred on the edge).
struct Edge {
  double feather = 0;  // 0: hard
  float coverage(double distance) const;
  double reach() const { return 0.5 * feather; }  // how far outside the edge coverage > 0
};

struct Paint {
  Shape region;
  Fill fill;
  Edge edge;
  bool multiply = false;  // darkens what is below by the fill's colour instead of covering it
};

// A matte: soft (the region's box-filtered coverage), feathered (its ramp, box-filtered) or
// hard (1 where the pixel's centre is inside, else 0: a binary matte).
struct Matte {
  enum class Kind { Soft, Hard, Feathered };
  Shape region;
  Kind kind = Kind::Soft;
  double feather = 0;  // plate heights, Feathered only
};

// A see-through part of the object (glass, as a keyer gives it): the front and back mattes
// times `value` inside `region`, a sharp region (box-filtered, or by the pixel's centre on a
// hard matte).
struct SeeThrough {
  Shape region;
  float value = 1;
};

struct Drawing {
  std::vector<Paint> background;  // the clean background, in painting order
  std::vector<Paint> shadow;      // the painted shadow, over the background (may be empty)
  std::vector<Paint> objects;     // the objects, over both
  std::vector<Paint> over;        // over everything, the clean background too (a scan's grain)
  Matte front, back;
  std::optional<Matte> shadowMatte;
  std::optional<SeeThrough> seeThrough;

  // Painting helpers: `region` over the background, the shadow or the objects.
  void paintBackground(const Shape& region, const Fill& fill) {
    background.push_back({region, fill, Edge{}, false});
  }
  void paintObject(const Shape& region, const Fill& fill) {
    objects.push_back({region, fill, Edge{}, false});
  }
};

// Everything one plate gives: plate and clean are RGBA (A 1, opaque), the mattes one channel.
struct PlatePlanes {
  Plane plate, front, back, shadow, clean;  // shadow empty when the drawing has none
};

constexpr double kSampleSpacing = 1.0 / 8192;  // plate heights between supersamples

// Samples a side in a pixel of a plate `height` lines high: the power of two nearest to
// 1 / (kSampleSpacing x height), kept in 2..16.
int samplesPerSide(int height);

// The plate at `height` lines, round(height x 16 / 9) pixels wide (`width` 0), or the width
// given. `samples` a side: 0 for samplesPerSide(height), else a power of two (1 to 16). Only the
// rows rowFrom..rowTo when given (the others stay 0).
struct RenderOptions {
  int width = 0;
  int samples = 0;
  int threads = 1;
  int rowFrom = 0, rowTo = -1;  // rows bottom-up, rowTo exclusive; -1: to the top
};
PlatePlanes render(const Drawing& drawing, int height, const RenderOptions& options = {});

int widthFor(int height);  // round(height x 16 / 9)

}  // namespace crackfx::art
