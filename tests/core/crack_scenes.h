// Small synthetic plates for the crack-model tests: shapes given as inside tests in canonical
// pixels, mattes antialiased by 4x4 supersampling, plates with a colour gradient so that every
// pixel differs from its neighbours.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>

#include "crackfx/effect.h"
#include "crackfx/geometry.h"
#include "crackfx/image.h"

namespace crackfx::test {

using Shape = std::function<bool(Vec2)>;

inline Shape disc(Vec2 c, double r) {
  return [=](Vec2 p) { return distance(p, c) <= r; };
}
inline Shape ring(Vec2 c, double r0, double r1) {
  return [=](Vec2 p) {
    const double d = distance(p, c);
    return d >= r0 && d <= r1;
  };
}
// A concave five-pointed star: radius between rIn and rOut with the angle.
inline Shape star(Vec2 c, double rIn, double rOut, int points = 5) {
  return [=](Vec2 p) {
    const Vec2 d = p - c;
    const double a = std::atan2(d.y, d.x);
    const double u = std::fabs(std::fmod(a * points / (2 * M_PI) + 100.5, 1.0) - 0.5) * 2;  // 0 tip
    return length(d) <= rOut + (rIn - rOut) * u;
  };
}
inline Shape unite(Shape a, Shape b) {
  return [=](Vec2 p) { return a(p) || b(p); };
}
inline Shape subtract(Shape a, Shape b) {
  return [=](Vec2 p) { return a(p) && !b(p); };
}
inline Shape ellipse(Vec2 c, double rx, double ry) {
  return [=](Vec2 p) {
    const double x = (p.x - c.x) / rx, y = (p.y - c.y) / ry;
    return x * x + y * y <= 1;
  };
}

// Matte of `shape` at `scale` image px per canonical px (pixel centres sampled 4x4).
inline Image matteOf(const Shape& shape, int w, int h, double scale = 1.0) {
  Image m(w, h, 1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      int in = 0;
      for (int sy = 0; sy < 4; ++sy) {
        for (int sx = 0; sx < 4; ++sx) {
          in += shape({(x + (sx + 0.5) / 4) / scale, (y + (sy + 0.5) / 4) / scale}) ? 1 : 0;
        }
      }
      m.at(x, y)[0] = float(in) / 16.0f;
    }
  }
  return m;
}

// Opaque plate: a background gradient, the object drawn as another gradient over `matte`.
inline Image plateOf(const Image& matte) {
  Image p(matte.width, matte.height, 4);
  for (int y = 0; y < p.height; ++y) {
    for (int x = 0; x < p.width; ++x) {
      const float u = float(x) / p.width, v = float(y) / p.height, a = matte.at(x, y)[0];
      const float bg[3] = {0.2f + 0.3f * u, 0.4f, 0.6f - 0.2f * v};
      const float fg[3] = {0.9f - 0.3f * v, 0.6f + 0.2f * u, 0.2f};
      float* px = p.at(x, y);
      for (int c = 0; c < 3; ++c) px[c] = fg[c] * a + bg[c] * (1 - a);
      px[3] = 1.0f;
    }
  }
  return p;
}

// Fast antialiased matte of an ellipse (one distance estimate per pixel), for big frames.
inline Image ellipseMatte(Vec2 c, double rx, double ry, int w, int h, double scale = 1.0) {
  Image m(w, h, 1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double px = ((x + 0.5) / scale - c.x) / rx, py = ((y + 0.5) / scale - c.y) / ry;
      const double d = (std::sqrt(px * px + py * py) - 1.0) * std::min(rx, ry) * scale;
      m.at(x, y)[0] = float(std::clamp(0.5 - d, 0.0, 1.0));
    }
  }
  return m;
}

inline double matteArea(const Image& matte, double scale = 1.0) {
  double s = 0;
  for (float v : matte.pixels) s += v;
  return s / (scale * scale);
}

// A plate with its front and back mattes, and the effect's inputs over them.
struct Plates {
  Image plate, front, back;
  EffectInputs inputs() const {
    EffectInputs in;
    in.source = &plate;
    in.frontMatte = &front;
    in.backMatte = back.empty() ? nullptr : &back;
    return in;
  }
};

// A hollow bowl in a 200x160 canonical frame at `scale` image px per canonical px: BH the whole
// silhouette, FH its front wall (so BH shows inside the bowl).
inline Plates bowlPlates(double scale = 1.0) {
  Plates p;
  const auto back = ellipse({100, 80}, 70, 55);
  const auto front = subtract(back, ellipse({100, 95}, 60, 30));
  const int w = int(std::lround(200 * scale)), h = int(std::lround(160 * scale));
  p.back = matteOf(back, w, h, scale);
  p.front = matteOf(front, w, h, scale);
  p.plate = plateOf(p.back);
  return p;
}

}  // namespace crackfx::test
