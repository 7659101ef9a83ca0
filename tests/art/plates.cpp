// The plates, one function each. Plate units: height 1, y up, the frame 16/9 wide unless the
// plate says otherwise (Plate::aspect); positions are written as fractions of the frame's width
// (kW * f) where that reads better.
#include "plates.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

namespace crackfx::art {
namespace {

constexpr double kW = 16.0 / 9.0;            // the frame's width in plate heights
constexpr double kPx1080 = 1.0 / 1080.0;     // a pixel of a 1080-line plate
const V2 kTowardsLight{-0.6, 0.8};           // light from the upper left
const double kFeather = 6 * kPx1080;         // a feathered matte's ramp
const double kShadowFeather = 10 * kPx1080;  // a painted shadow's soft edge

constexpr std::uint32_t kInk = 0x1c1614;  // the usual dark ink, sRGB

std::string hexWords(std::uint32_t hex) {
  char text[8];
  std::snprintf(text, sizeof text, "#%06x", unsigned(hex));
  return text;
}

// One object as a cartoonist draws it: every fill reaches the middle line of the ink outline
// (which lies where `placement` says against the matte's edge), tones and inner lines stay
// within the fill, and the outline goes on last, in `inkHex` (sRGB): inner lines too. An
// outline of 0 px draws no line at all (the fills still reach the matte's edge).
class Inker {
 public:
  Inker(Plate& plate, std::string name, double outlinePx, Placement placement,
        std::uint32_t inkHex = kInk)
      : plate_(plate), width_(outlinePx * kPx1080), ink_(srgb(inkHex)) {
    switch (placement) {
      case Placement::Straddle:
        offset_ = 0;
        break;
      case Placement::Inside:
        offset_ = -0.5 * width_;
        break;
      case Placement::Outside:
        offset_ = 0.5 * width_;
        break;
    }
    facts_.name = std::move(name);
    facts_.outlinePxAt1080 = outlinePx;
    facts_.placement = placement;
    facts_.inkColour = hexWords(inkHex);
  }

  // Inner lines: thinner than the outline, at least a 1080-line pixel, at most three.
  double innerWidth() const { return std::clamp(0.45 * width_, kPx1080, 3 * kPx1080); }

  // The area painted for a matte region: its edge moved to the ink's middle line.
  Shape painted(const Shape& matte) const { return grow(matte, offset_); }

  void fill(const Shape& matte, const Fill& f) { plate_.drawing.paintObject(painted(matte), f); }
  void tone(const Shape& matte, const Shape& region, const Fill& f) {
    plate_.drawing.paintObject(intersect(region, painted(matte)), f);
  }
  void innerLine(const Shape& matte, const Shape& stroke) { tone(matte, stroke, ink_); }
  // An inner line along the edge of `region`, inside the object.
  void innerEdge(const Shape& matte, const Shape& region) {
    innerLine(matte, band(region, 0, innerWidth()));
  }
  // The outline along every edge of the matte (its holes' too), drawn last: the object is
  // done, and its facts join the plate's.
  void outline(const Shape& matte) {
    facts_.outlinePaint = plate_.drawing.objects.size();
    if (width_ > 0) plate_.drawing.paintObject(band(matte, offset_, width_), ink_);
    const double reach = std::max(offset_ + 0.5 * width_, 0.0);
    facts_.box = grow(matte.bounds(), reach);
    plate_.objects.push_back(facts_);
  }
  // A cel-shaded body: base colour, a shade crescent away from the light, a highlight.
  void celBody(const Shape& matte, Rgb base, Rgb shade, double depth) {
    fill(matte, base);
    tone(matte, shadeAway(painted(matte), kTowardsLight, depth), shade);
  }

 private:
  Plate& plate_;
  double width_ = 0, offset_ = 0;
  Rgb ink_;
  ObjectFacts facts_;
};

Matte matte(const Shape& region, const std::string& kind) {
  if (kind == "hard") return {region, Matte::Kind::Hard};
  if (kind == "feathered") return {region, Matte::Kind::Feathered, kFeather};
  return {region, Matte::Kind::Soft};
}

void setMattes(Plate& p, const Shape& front, const Shape& back) {
  p.drawing.front = matte(front, p.matte);
  p.drawing.back = matte(back, p.matte);
}

// Backgrounds.
void skyAndGround(Plate& p, double horizon, Rgb sky, Rgb ground) {
  p.drawing.paintBackground(everywhere(), sky);
  p.drawing.paintBackground(below(horizon), ground);
  p.background =
      "sky over ground, flat bands, horizon " + std::to_string(int(horizon * 100)) + "% up";
}

void paintedShadow(Plate& p, const Shape& region, Rgb tint) {
  p.drawing.shadow.push_back({region, tint, Edge{kShadowFeather}, true});
  p.drawing.shadowMatte = Matte{region, Matte::Kind::Feathered, kShadowFeather};
}

// A highlight: a short soft-ended capsule in a lighter tone.
Shape glint(V2 a, V2 b, double r) {
  return capsule(a, b, r);
}

// Everything on or above the front arc of a horizontal section of a round body (an ellipse of
// half-axes rx, ry centred at c): its edge inside the body is the arc a painted ring follows.
// The two parts overlap by ry / 2, so that no seam runs between them: a union's distance is
// only a bound inside, and near 0 along a seam of parts that merely touch.
Shape onOrAboveArc(V2 c, double rx, double ry) {
  return unite({intersect(ellipse(c, rx, ry), below(c.y + 0.5 * ry)), above(c.y)});
}

void drawPot(Plate& p) {
  p.summary = "a round terracotta pot with a rim and a painted band, cel-shaded";
  p.matte = "soft";
  skyAndGround(p, 0.50, srgb(0xa6d8ef), srgb(0x7fb35a));
  const double cx = 0.40 * kW;
  const Shape body = ellipse({cx, 0.36}, 0.20, 0.21);
  const Shape neck = box({cx, 0.60}, {0.115, 0.06});
  const Shape rim = box({cx, 0.675}, {0.14, 0.025}, 0.015);
  const Shape pot = unite({body, neck, rim});
  Inker k(p, "pot", 3, Placement::Straddle);
  k.celBody(pot, srgb(0xd36b3c), srgb(0xa64a28), 0.06);
  k.tone(pot, intersect(rim, above(0.665)), srgb(0xe48a58));
  k.tone(pot, glint({cx - 0.12, 0.44}, {cx - 0.08, 0.49}, 0.018), srgb(0xeea278));
  // A painted band around the belly, between the front arcs of two sections.
  const Shape upper = onOrAboveArc({cx, 0.40}, 0.21, 0.05);
  const Shape lower = onOrAboveArc({cx, 0.33}, 0.21, 0.05);
  k.tone(pot, subtract(lower, upper), srgb(0xf0d9a8));
  k.innerEdge(pot, upper);
  k.innerEdge(pot, lower);
  k.innerEdge(pot, above(0.65));
  setMattes(p, pot, pot);
  k.outline(pot);
}

void drawVase(Plate& p) {
  p.summary = "a tall blue vase, hollow: its dark inside shows through the mouth";
  p.matte = "soft";
  p.drawing.paintBackground(everywhere(), srgb(0xb5dcf0));
  p.drawing.paintBackground(below(0.47), srgb(0x9cc98a));  // far fields
  p.drawing.paintBackground(below(0.42), srgb(0xcdb57c));  // a sandy floor
  p.background = "sky, far fields and a sandy floor, flat bands, horizon 42% up";
  const double cx = 0.64 * kW;
  const Shape turned = lathe(cx, {{0.09, 0.075},
                                  {0.086, 0.09},
                                  {0.11, 0.13},
                                  {0.16, 0.19},
                                  {0.19, 0.30},
                                  {0.17, 0.42},
                                  {0.10, 0.52},
                                  {0.066, 0.60},
                                  {0.062, 0.70},
                                  {0.08, 0.78},
                                  {0.11, 0.83}});
  const Shape lip = ellipse({cx, 0.835}, 0.125, 0.042);
  const Shape vase = unite({turned, lip});
  const Shape mouth = ellipse({cx, 0.838}, 0.097, 0.026);
  const Shape front = subtract(vase, mouth);
  Inker k(p, "vase", 3, Placement::Straddle);
  k.fill(vase, srgb(0x24160e));  // the inside, seen through the mouth
  k.tone(vase, ellipse({cx, 0.85}, 0.085, 0.014), srgb(0x3a2416));
  k.celBody(front, srgb(0x3f82c4), srgb(0x2b5e95), 0.055);
  k.tone(front, subtract(lip, mouth), srgb(0x6aa6dc));
  k.tone(front, glint({cx - 0.12, 0.40}, {cx - 0.09, 0.47}, 0.016), srgb(0x8cc0ea));
  // Two rings around the body and the join of neck and body.
  for (double y : {0.28, 0.34}) k.innerEdge(front, onOrAboveArc({cx, y}, 0.2, 0.045));
  k.innerEdge(front, onOrAboveArc({cx, 0.11}, 0.09, 0.015));
  setMattes(p, front, vase);
  k.outline(front);
}

void drawMug(Plate& p) {
  p.summary = "a white mug of coffee with a blue stripe; the background shows through its handle";
  p.matte = "hard";
  p.drawing.paintBackground(everywhere(), srgb(0xeadfc4));  // wall
  p.drawing.paintBackground(below(0.40), srgb(0x8e5a33));   // table edge
  p.drawing.paintBackground(below(0.385), srgb(0xb47e4d));  // table top
  p.background = "wall over a table with a darker edge, flat bands, table edge 40% up";
  const double cx = 0.45 * kW;
  const Shape body = unite({box({cx, 0.33}, {0.16, 0.20}, 0.01), ellipse({cx, 0.13}, 0.16, 0.035),
                            ellipse({cx, 0.53}, 0.16, 0.04)});
  const V2 hc{cx + 0.19, 0.34};
  const Shape handle = subtract(ellipse(hc, 0.13, 0.13), ellipse(hc, 0.075, 0.085));
  const Shape mug = unite({body, handle});
  const Shape coffee = ellipse({cx, 0.53}, 0.135, 0.028);
  const Shape front = subtract(mug, coffee);
  Inker k(p, "mug", 8, Placement::Straddle);
  k.fill(mug, srgb(0x4d2b17));
  k.tone(mug, ellipse({cx + 0.03, 0.534}, 0.07, 0.011), srgb(0x7a4a2a));
  k.celBody(front, srgb(0xf5f0e6), srgb(0xcbc1b1), 0.05);
  const Shape stripe = intersect(box({cx, 0.31}, {0.2, 0.035}), body);
  k.tone(front, stripe, srgb(0x3a6ea5));
  k.innerEdge(front, stripe);
  k.tone(front, subtract(ellipse({cx, 0.53}, 0.16, 0.04), coffee), srgb(0xfbf8f2));
  k.innerEdge(front, ellipse({cx, 0.53}, 0.16, 0.04));
  setMattes(p, front, mug);
  k.outline(front);
}

void drawBall(Plate& p) {
  p.summary = "a small beach ball low on the left, far from the frame's middle";
  p.matte = "hard";
  p.drawing.paintBackground(everywhere(), srgb(0xd9e7d2));
  p.drawing.paintBackground(below(0.30), srgb(0xc9a87a));
  p.background = "pale wall over a floor, flat bands, floor line 30% up";
  const V2 c{0.22 * kW, 0.20};
  const Shape ball = circle(c, 0.125);
  Inker k(p, "ball", 1, Placement::Straddle);
  k.fill(ball, srgb(0xf7f3ea));
  const Shape left = intersect(ball, ellipse({c.x - 0.16, c.y}, 0.12, 0.2));
  const Shape right = intersect(ball, ellipse({c.x + 0.16, c.y}, 0.12, 0.2));
  k.tone(ball, left, srgb(0xe0483a));
  k.tone(ball, right, srgb(0x2f77c0));
  k.tone(ball, circle({c.x, c.y + 0.01}, 0.03), srgb(0xf2c230));
  k.tone(ball, shadeAway(ball, kTowardsLight, 0.035), srgb(0x9a8f86));
  k.innerEdge(ball, left);
  k.innerEdge(ball, right);
  k.innerEdge(ball, circle({c.x, c.y + 0.01}, 0.03));
  setMattes(p, ball, ball);
  k.outline(ball);
}

void drawPair(Plate& p) {
  p.summary = "two objects: a jar of jam (outline inside its matte) and an apple (outside)";
  p.matte = "soft";
  p.drawing.paintBackground(everywhere(),
                            Fill(srgb(0xf4e6c8), V2{0, 0.0}, srgb(0xd8b88a), V2{0, 1.0}));
  p.background = "a vertical gradient, light below to warm above";
  const double jx = 0.30 * kW;
  const Shape jarBody = box({jx, 0.40}, {0.17, 0.25}, 0.06);
  const Shape lid = box({jx, 0.69}, {0.15, 0.05}, 0.02);
  const Shape jar = unite({jarBody, lid});
  Inker j(p, "jar", 1, Placement::Inside);
  j.celBody(jar, srgb(0xb8323f), srgb(0x86212c), 0.05);
  j.tone(jar, lid, srgb(0xd6a43c));
  j.tone(jar, intersect(lid, shadeAway(lid, kTowardsLight, 0.03)), srgb(0xa87c25));
  const Shape label = box({jx, 0.40}, {0.12, 0.09}, 0.01);
  j.tone(jar, label, srgb(0xf6eed8));
  j.innerEdge(jar, label);
  j.innerLine(jar, capsule({jx - 0.07, 0.42}, {jx + 0.07, 0.42}, 0.006));
  j.innerLine(jar, capsule({jx - 0.05, 0.37}, {jx + 0.05, 0.37}, 0.004));
  j.innerEdge(jar, lid);
  j.tone(jar, glint({jx - 0.14, 0.25}, {jx - 0.14, 0.55}, 0.012), srgb(0xe07a84));
  j.outline(jar);

  const V2 a{0.70 * kW, 0.30};
  const Shape apple = unite({circle({a.x - 0.05, a.y}, 0.11), circle({a.x + 0.05, a.y}, 0.11),
                             circle({a.x, a.y - 0.04}, 0.1),
                             capsule({a.x, a.y + 0.08}, {a.x + 0.015, a.y + 0.16}, 0.008),
                             ellipse({a.x + 0.06, a.y + 0.15}, 0.045, 0.018)});
  Inker k(p, "apple", 1, Placement::Outside);
  k.celBody(apple, srgb(0xc9352b), srgb(0x8f2219), 0.05);
  k.tone(apple, ellipse({a.x + 0.06, a.y + 0.15}, 0.045, 0.018), srgb(0x5aa03e));
  k.tone(apple, capsule({a.x, a.y + 0.08}, {a.x + 0.015, a.y + 0.16}, 0.008), srgb(0x6b4424));
  k.tone(apple, glint({a.x - 0.09, a.y + 0.03}, {a.x - 0.06, a.y + 0.07}, 0.014), srgb(0xef8a7c));
  k.outline(apple);
  setMattes(p, unite({jar, apple}), unite({jar, apple}));
}

void drawBottle(Plate& p) {
  p.summary = "a green bottle with a label, its shadow painted on the ground";
  p.matte = "hard";
  skyAndGround(p, 0.55, srgb(0x9ccfe8), srgb(0x86b862));
  const double cx = 0.58 * kW;
  const Shape bottle =
      unite({box({cx, 0.32}, {0.11, 0.22}, 0.05), ellipse({cx, 0.54}, 0.11, 0.07),
             box({cx, 0.64}, {0.04, 0.08}), box({cx, 0.735}, {0.05, 0.02}, 0.008)});
  paintedShadow(p, ellipse({cx + 0.17, 0.115}, 0.24, 0.045), {0.55f, 0.58f, 0.72f});
  Inker k(p, "bottle", 3, Placement::Inside);
  k.celBody(bottle, srgb(0x3f9460), srgb(0x2a6a43), 0.045);
  const Shape label = box({cx, 0.30}, {0.11, 0.09});
  k.tone(bottle, label, srgb(0xf2e7c9));
  k.tone(bottle, box({cx, 0.30}, {0.11, 0.02}), srgb(0xc7413a));
  k.innerEdge(bottle, label);
  k.tone(bottle, glint({cx - 0.07, 0.42}, {cx - 0.07, 0.52}, 0.012), srgb(0x8fd0a6));
  setMattes(p, bottle, bottle);
  k.outline(bottle);
}

void drawJug(Plate& p) {
  p.summary = "a big ochre jug, nine tenths of the frame's height, with a handle and a spout";
  p.matte = "feathered";
  skyAndGround(p, 0.35, srgb(0xb0dcf2), srgb(0x92bf68));
  const double cx = 0.50 * kW;
  const Shape body = ellipse({cx, 0.40}, 0.30, 0.35);
  const Shape neck = box({cx, 0.80}, {0.13, 0.10});
  const Shape lip = ellipse({cx, 0.90}, 0.17, 0.05);
  const Shape spout =
      polygon({{cx - 0.12, 0.86}, {cx - 0.26, 0.93}, {cx - 0.22, 0.86}, {cx - 0.12, 0.78}});
  const V2 hc{cx + 0.30, 0.55};
  const Shape handle = subtract(ellipse(hc, 0.12, 0.20), ellipse(hc, 0.06, 0.13));
  const Shape jug = unite({body, neck, lip, spout, handle});
  Inker k(p, "jug", 8, Placement::Inside);
  k.celBody(jug, srgb(0xe2aa4a), srgb(0xb07c2a), 0.07);
  k.tone(jug, glint({cx - 0.20, 0.45}, {cx - 0.14, 0.60}, 0.025), srgb(0xf2cf88));
  k.tone(jug, intersect(lip, above(0.90)), srgb(0xf0c26e));
  // Rings around the neck's foot and the belly, on the body alone (not across the handle).
  const Shape turned = unite({body, neck});
  k.innerLine(jug,
              intersect(band(onOrAboveArc({cx, 0.72}, 0.16, 0.03), 0, k.innerWidth()), turned));
  for (double y : {0.30, 0.38}) {
    k.innerLine(jug, intersect(band(onOrAboveArc({cx, y}, 0.31, 0.06), 0, k.innerWidth()), turned));
  }
  setMattes(p, jug, jug);
  k.outline(jug);
}

void drawEgg(Plate& p) {
  p.summary = "a speckled egg on the right, its outline drawn outside the matte";
  p.matte = "feathered";
  p.drawing.paintBackground(everywhere(),
                            Fill(srgb(0xa9d3d9), V2{0.2, 1.0}, srgb(0xe8d6b4), V2{1.6, 0.0}));
  p.background = "a gentle diagonal gradient, teal at the top left to sand at the bottom right";
  const double cx = 0.74 * kW, base = 0.22;
  const Shape egg = unite({intersect(ellipse({cx, base + 0.17}, 0.15, 0.17), below(base + 0.17)),
                           intersect(ellipse({cx, base + 0.17}, 0.15, 0.23), above(base + 0.17))});
  Inker k(p, "egg", 8, Placement::Outside);
  k.celBody(egg, srgb(0xf3e4c6), srgb(0xcdb690), 0.05);
  for (V2 s : {V2{-0.06, 0.28}, V2{0.04, 0.33}, V2{-0.02, 0.17}, V2{0.07, 0.21}, V2{0.0, 0.27}}) {
    k.tone(egg, ellipse({cx + s.x, base + s.y}, 0.014, 0.010), srgb(0xa88a5e));
  }
  k.tone(egg, glint({cx - 0.08, base + 0.28}, {cx - 0.06, base + 0.33}, 0.015), srgb(0xfff6e6));
  setMattes(p, egg, egg);
  k.outline(egg);
}

void drawTeapot(Plate& p) {
  p.summary = "a teal teapot with a spout, a lid and a handle, outline outside the matte";
  p.matte = "soft";
  skyAndGround(p, 0.48, srgb(0xa3d2ea), srgb(0xd3c08a));
  const double cx = 0.35 * kW;
  const Shape body = ellipse({cx, 0.36}, 0.22, 0.17);
  const Shape base = box({cx, 0.19}, {0.12, 0.03}, 0.01);
  const Shape lid = ellipse({cx, 0.55}, 0.12, 0.05);
  const Shape knob = circle({cx, 0.625}, 0.03);
  const Shape spout = polygon({{cx - 0.16, 0.28},
                               {cx - 0.31, 0.45},
                               {cx - 0.35, 0.50},
                               {cx - 0.31, 0.51},
                               {cx - 0.18, 0.40},
                               {cx - 0.12, 0.42}});
  const V2 hc{cx + 0.22, 0.38};
  const Shape handle = subtract(ellipse(hc, 0.10, 0.11), ellipse(hc, 0.05, 0.065));
  const Shape pot = unite({body, base, lid, knob, spout, handle});
  Inker k(p, "teapot", 3, Placement::Outside);
  k.celBody(pot, srgb(0x3aa6a0), srgb(0x267672), 0.05);
  k.tone(pot, unite({lid, knob}), srgb(0x58c2b9));
  k.innerEdge(pot, lid);
  k.innerEdge(pot, knob);
  k.tone(pot, glint({cx - 0.14, 0.40}, {cx - 0.10, 0.46}, 0.016), srgb(0x9ae0d6));
  setMattes(p, pot, pot);
  k.outline(pot);
}

// A point `r` from `c` at `degrees` (counter-clockwise from +x).
V2 polar(V2 c, double r, double degrees) {
  const double a = degrees * 3.14159265358979323846 / 180.0;
  return {c.x + r * std::cos(a), c.y + r * std::sin(a)};
}

void drawLeaf(Plate& p) {
  p.summary = "a green leaf with a thick dark green outline (coloured ink, not black)";
  p.matte = "soft";
  p.drawing.paintBackground(everywhere(), srgb(0xf3e9c6));
  p.drawing.paintBackground(dots({0.08, 0.08}, 0.018), srgb(0xe0c48a));
  p.background = "a textured wallpaper: pale yellow with a grid of darker dots";
  const double cx = 0.45 * kW, cy = 0.45;
  const Shape blade =
      unite({ellipse({cx, cy}, 0.28, 0.14),
             polygon({{cx + 0.20, cy + 0.09}, {cx + 0.36, cy}, {cx + 0.20, cy - 0.09}})});
  const Shape stem = capsule({cx + 0.34, cy}, {cx + 0.44, cy - 0.06}, 0.012);
  const Shape leaf = unite({blade, stem});
  Inker k(p, "leaf", 8, Placement::Straddle, 0x2d5a1e);
  k.celBody(leaf, srgb(0x6cbf4a), srgb(0x4f9a36), 0.05);
  k.tone(leaf, stem, srgb(0x7a5a2e));
  k.innerLine(leaf, capsule({cx - 0.26, cy}, {cx + 0.33, cy}, 0.003));
  for (double x : {-0.12, 0.0, 0.12}) {
    k.innerLine(leaf, capsule({cx + x, cy}, {cx + x - 0.06, cy + 0.08}, 0.002));
    k.innerLine(leaf, capsule({cx + x, cy}, {cx + x - 0.06, cy - 0.08}, 0.002));
  }
  setMattes(p, leaf, leaf);
  k.outline(leaf);
}

void drawStar(Plate& p) {
  p.summary = "a flat orange star with no outline at all, cut by the frame's bottom edge";
  p.matte = "hard";
  p.aspect = 1.0;
  p.drawing.paintBackground(everywhere(), srgb(0xc9d6e3));
  p.drawing.paintBackground(below(0.22), srgb(0x8f9fb0));
  p.background = "a pale wall over a darker floor, flat bands, floor line 22% up";
  const V2 c{0.5, 0.16};
  std::vector<V2> points;
  for (int i = 0; i < 10; ++i) points.push_back(polar(c, i % 2 ? 0.15 : 0.34, 90 + 36 * i));
  const Shape star = polygon(points);
  Inker k(p, "star", 0, Placement::Straddle);
  k.fill(star, srgb(0xf29b30));
  k.tone(star, shadeAway(star, kTowardsLight, 0.04), srgb(0xd07418));
  k.tone(star, circle({c.x - 0.05, c.y + 0.12}, 0.03), srgb(0xffc46a));
  setMattes(p, star, star);
  k.outline(star);
}

void drawBroom(Plate& p) {
  p.summary = "a broom: a long thin handle, cut by the frame's top edge, over a straw head";
  p.matte = "hard";
  skyAndGround(p, 0.30, srgb(0xe8e2d4), srgb(0xb9a98e));
  p.background = "a pale wall over a floor, flat bands, floor line 30% up";
  const double cx = 0.55 * kW;
  const Shape handle = box({cx, 0.66}, {0.014, 0.46}, 0.006);
  const Shape head =
      polygon({{cx - 0.05, 0.24}, {cx + 0.05, 0.24}, {cx + 0.13, 0.04}, {cx - 0.13, 0.04}});
  const Shape broom = unite({handle, head, box({cx, 0.245}, {0.05, 0.018}, 0.006)});
  Inker k(p, "broom", 3, Placement::Inside);
  k.fill(broom, srgb(0x9b6a3c));
  k.tone(broom, head, srgb(0xe3c26a));
  k.tone(broom, shadeAway(head, kTowardsLight, 0.03), srgb(0xb8983f));
  for (double x : {-0.08, -0.04, 0.0, 0.04, 0.08}) {
    k.innerLine(broom, capsule({cx + 0.3 * x, 0.22}, {cx + x, 0.06}, 0.0015));
  }
  k.tone(broom, box({cx, 0.245}, {0.05, 0.018}, 0.006), srgb(0xc0392b));
  setMattes(p, broom, broom);
  k.outline(broom);
}

void drawPebble(Plate& p) {
  p.summary = "a tiny grey pebble, a twentieth of the frame's height, on sand (odd width)";
  p.matte = "feathered";
  p.oddWidth = true;
  p.drawing.paintBackground(everywhere(),
                            Fill(srgb(0xe9d3a4), V2{0.0, 1.0}, srgb(0xcdae78), V2{1.7, 0.0}));
  p.background = "sand, a diagonal gradient";
  const V2 c{0.62 * kW, 0.30};
  const Shape pebble = ellipse(c, 0.040, 0.022);
  Inker k(p, "pebble", 3, Placement::Outside);
  k.celBody(pebble, srgb(0x9a9c9e), srgb(0x6f7173), 0.012);
  k.tone(pebble, glint({c.x - 0.012, c.y + 0.010}, {c.x + 0.002, c.y + 0.013}, 0.004),
         srgb(0xc8cacc));
  setMattes(p, pebble, pebble);
  k.outline(pebble);
}

void drawRings(Plate& p) {
  p.summary = "a life ring with a blue hoop floating in its hole: a hole in a hole, 80% high";
  p.matte = "soft";
  skyAndGround(p, 0.45, srgb(0xaedcf0), srgb(0x3f8fc0));
  p.background = "sky over sea, flat bands, horizon 45% up";
  const V2 c{0.5 * kW, 0.5};
  const Shape outer = subtract(circle(c, 0.40), circle(c, 0.27));
  const Shape inner = subtract(circle(c, 0.17), circle(c, 0.08));
  const Shape rings = unite({outer, inner});
  Inker k(p, "rings", 8, Placement::Straddle);
  k.celBody(rings, srgb(0xf6f1e8), srgb(0xcfc6b8), 0.04);
  for (double a : {45.0, 135.0, 225.0, 315.0}) {
    const Shape wedge = polygon({c, polar(c, 0.6, a - 18), polar(c, 0.6, a + 18)});
    k.tone(rings, intersect(outer, wedge), srgb(0xe0483a));
  }
  k.tone(rings, inner, srgb(0x2f77c0));
  k.tone(rings, intersect(inner, shadeAway(inner, kTowardsLight, 0.03)), srgb(0x1f5690));
  setMattes(p, rings, rings);
  k.outline(rings);
}

void drawSnowman(Plate& p) {
  p.summary = "a pale blue snowman drawn in light cream ink on a night sky (portrait)";
  p.matte = "soft";
  p.aspect = 9.0 / 16.0;
  const double w = p.aspect;
  p.drawing.paintBackground(everywhere(),
                            Fill(srgb(0x141a33), V2{0, 1.0}, srgb(0x2a3558), V2{0, 0.2}));
  p.drawing.paintBackground(below(0.16), srgb(0x3b4a6e));
  p.background = "a dark night sky, graded, over dark snow 16% up";
  const double cx = 0.5 * w;
  const Shape body = unite({circle({cx, 0.30}, 0.16), circle({cx, 0.55}, 0.11)});
  const Shape hat = unite({box({cx, 0.665}, {0.09, 0.008}), box({cx, 0.71}, {0.055, 0.045})});
  const Shape snowman = unite({body, hat});
  Inker k(p, "snowman", 3, Placement::Straddle, 0xfff4d6);
  k.celBody(snowman, srgb(0xa9c4e0), srgb(0x7f9cc0), 0.04);
  k.tone(snowman, hat, srgb(0x3a3f55));
  k.innerEdge(snowman, hat);
  k.innerEdge(snowman, circle({cx, 0.55}, 0.11));
  for (double y : {0.26, 0.32, 0.38}) k.innerLine(snowman, circle({cx, y}, 0.008));
  k.tone(snowman, polygon({{cx, 0.555}, {cx + 0.07, 0.54}, {cx, 0.535}}), srgb(0xf08a30));
  setMattes(p, snowman, snowman);
  k.outline(snowman);
}

void drawFence(Plate& p) {
  p.summary = "a red bucket in front of a wooden fence whose boards have dark lines (4:3)";
  p.matte = "hard";
  p.aspect = 4.0 / 3.0;
  const double w = p.aspect;
  p.drawing.paintBackground(everywhere(), srgb(0xbfe0f2));
  const Rgb wood = srgb(0xd9b98c), line = srgb(0x3b2a1e);
  for (double x = 0.04; x < w; x += 0.13) {
    const Shape board = box({x, 0.34}, {0.055, 0.30});
    p.drawing.paintBackground(board, wood);
    p.drawing.paintBackground(band(board, -1.5 * kPx1080, 3 * kPx1080), line);
  }
  for (double y : {0.18, 0.52}) {
    const Shape rail = box({0.5 * w, y}, {w, 0.025});
    p.drawing.paintBackground(rail, srgb(0xc9a877));
    p.drawing.paintBackground(band(rail, -1.5 * kPx1080, 3 * kPx1080), line);
  }
  p.drawing.paintBackground(below(0.08), srgb(0x7fb35a));
  p.background = "a fence of boards and rails, each edged with a dark line, over grass";
  const double cx = 0.5 * w;
  const Shape pail =
      polygon({{cx - 0.12, 0.10}, {cx + 0.12, 0.10}, {cx + 0.16, 0.40}, {cx - 0.16, 0.40}});
  const Shape rim = box({cx, 0.40}, {0.17, 0.02}, 0.01);
  const V2 hc{cx, 0.40};
  const Shape handle =
      intersect(subtract(ellipse(hc, 0.15, 0.17), ellipse(hc, 0.13, 0.15)), above(0.42));
  const Shape bucket = unite({pail, rim, handle});
  Inker k(p, "bucket", 3, Placement::Straddle);
  k.celBody(bucket, srgb(0xd0392b), srgb(0x9a2419), 0.04);
  k.tone(bucket, rim, srgb(0xe8604f));
  k.tone(bucket, handle, srgb(0x8a8f96));
  k.innerEdge(bucket, rim);
  setMattes(p, bucket, bucket);
  k.outline(bucket);
}

void drawPlank(Plate& p) {
  p.summary = "a long flat plank lying low across the frame, its wood grain painted on";
  p.matte = "hard";
  p.drawing.paintBackground(everywhere(), srgb(0xdfe6ea));
  p.drawing.paintBackground(below(0.20), srgb(0xa89a86));
  p.background = "a pale wall over a floor, flat bands, floor line 20% up";
  const double cx = 0.50 * kW, cy = 0.13;
  const Shape plank = box({cx, cy}, {0.62, 0.045}, 0.008);
  Inker k(p, "plank", 3, Placement::Straddle);
  // The grain: the body graded from light to dark along its length, with darker streaks and a
  // knot drawn in the same tone.
  k.fill(plank, Fill(srgb(0xe0b27a), V2{cx - 0.62, cy}, srgb(0xb27c46), V2{cx + 0.62, cy}));
  const Rgb streak = srgb(0x93602f);
  for (int i = 0; i < 6; ++i) {
    const double y = cy - 0.03 + 0.012 * i, x0 = cx - 0.58 + 0.09 * (i % 3);
    k.tone(plank, capsule({x0, y}, {x0 + 0.35 + 0.05 * i, y + 0.002}, 0.0018), streak);
    k.tone(plank, capsule({x0 + 0.55, y - 0.001}, {x0 + 0.95, y}, 0.0018), streak);
  }
  const Shape knot = ellipse({cx + 0.25, cy + 0.005}, 0.03, 0.013);
  k.tone(plank, knot, srgb(0xa06a38));
  k.innerEdge(plank, knot);
  setMattes(p, plank, plank);
  k.outline(plank);
}

void drawLetter(Plate& p) {
  p.summary = "a thin red letter C, an outline only a few cells thick, with nothing inside";
  p.matte = "hard";
  skyAndGround(p, 0.30, srgb(0xf0e8d8), srgb(0xc4b59a));
  p.background = "a pale wall over a floor, flat bands, floor line 30% up";
  const V2 c{0.45 * kW, 0.50};
  const Shape ring = subtract(circle(c, 0.30), circle(c, 0.255));
  const Shape opening = polygon({c, polar(c, 0.6, -40), polar(c, 0.6, 40)});
  const Shape letter = subtract(ring, opening);
  Inker k(p, "letter", 3, Placement::Straddle);
  k.celBody(letter, srgb(0xd8352a), srgb(0xa5241b), 0.015);
  setMattes(p, letter, letter);
  k.outline(letter);
}

void drawCup(Plate& p) {
  p.summary = "a white cup and saucer in a grey outline on a white-ish wall and table";
  p.matte = "soft";
  p.drawing.paintBackground(everywhere(), srgb(0xf4f2ec));
  p.drawing.paintBackground(below(0.30), srgb(0xe6e2d8));
  p.background = "an off-white wall over an off-white table, flat bands, table edge 30% up";
  const double cx = 0.50 * kW;
  const Shape bowl = intersect(ellipse({cx, 0.42}, 0.19, 0.24), below(0.52));
  const Shape saucer = ellipse({cx, 0.17}, 0.30, 0.04);
  const V2 hc{cx + 0.20, 0.40};
  const Shape handle = subtract(ellipse(hc, 0.08, 0.075), ellipse(hc, 0.045, 0.04));
  const Shape cup = unite({bowl, saucer, handle});
  Inker k(p, "cup", 3, Placement::Inside, 0x8a8a8a);
  k.celBody(cup, srgb(0xfcfcfa), srgb(0xe4e2dc), 0.04);
  k.innerEdge(cup, saucer);
  k.innerEdge(cup, ellipse({cx, 0.52}, 0.19, 0.03));
  setMattes(p, cup, cup);
  k.outline(cup);
}

void drawCan(Plate& p) {
  p.summary = "a tin can standing on the frame's bottom edge, its metal painted as a gradient";
  p.matte = "soft";
  skyAndGround(p, 0.45, srgb(0xc2d9e6), srgb(0x9f8f7a));
  const double cx = 0.40 * kW;
  const Shape can = box({cx, 0.27}, {0.15, 0.27}, 0.012);  // from row 0 up
  Inker k(p, "can", 3, Placement::Inside);
  // Brushed metal: light on the left, dark on the right, a label graded the other way.
  k.fill(can, Fill(srgb(0xe8ecef), V2{cx - 0.15, 0}, srgb(0x6d747a), V2{cx + 0.15, 0}));
  const Shape label = box({cx, 0.25}, {0.15, 0.13});
  k.tone(can, label, Fill(srgb(0xd44b2a), V2{cx, 0.12}, srgb(0xf2b33a), V2{cx, 0.38}));
  k.innerEdge(can, label);
  for (double y : {0.45, 0.48}) k.innerLine(can, capsule({cx - 0.14, y}, {cx + 0.14, y}, 0.002));
  setMattes(p, can, can);
  k.outline(can);
}

// A die's body: a square with rounded corners.
Shape die(V2 c, double half) {
  return box(c, {half, half}, 0.25 * half);
}

void drawDice(Plate& p) {
  p.summary = "three small dice, and a speck of ink the mattes take for a fourth object";
  p.matte = "hard";
  p.drawing.paintBackground(everywhere(), srgb(0x2f6b4a));
  p.drawing.paintBackground(below(0.35), srgb(0x24573b));
  p.background = "green felt, flat bands, table edge 35% up";
  const double half = 0.045;
  const V2 centres[] = {{0.34 * kW, 0.20}, {0.50 * kW, 0.28}, {0.63 * kW, 0.17}};
  const int pips[] = {3, 5, 2};
  std::vector<Shape> all;
  for (int d = 0; d < 3; ++d) {
    const V2 c = centres[d];
    const Shape body = die(c, half);
    Inker k(p, "die " + std::to_string(d + 1), 3, Placement::Straddle);
    k.celBody(body, srgb(0xf6f3ec), srgb(0xcfc9bd), 0.015);
    const double o = 0.5 * half;
    const V2 spots[] = {{-o, o}, {o, -o}, {0, 0}, {o, o}, {-o, -o}};
    const int order[6][5] = {{}, {2}, {0, 1}, {0, 2, 1}, {0, 3, 4, 1}, {0, 3, 2, 4, 1}};
    for (int i = 0; i < pips[d]; ++i)
      k.innerLine(body, circle(c + spots[order[pips[d]][i]], 0.007));
    k.outline(body);
    all.push_back(body);
  }
  // A speck on the felt that the rotoscoper's matte took in: a fourth island a few pixels wide.
  const Shape speck = circle({0.78 * kW, 0.30}, 0.004);
  p.drawing.paintObject(speck, srgb(kInk));
  all.push_back(speck);
  setMattes(p, unite(all), unite(all));
}

void drawBook(Plate& p) {
  p.summary = "a book cut by the frame's right edge; its thin drop shadow lies inside the mattes";
  p.matte = "soft";
  skyAndGround(p, 0.40, srgb(0xe9dcc2), srgb(0xa67c52));
  p.background = "a wall over a wooden table, flat bands, table edge 40% up";
  const Shape book = box({0.92 * kW, 0.40}, {0.26, 0.19}, 0.01);
  // The shadow, a thin strip below and left of the cover, painted darker over the table and the
  // wall; the matte traced around book and shadow together.
  const Shape drop = subtract(translate(book, {-0.018, -0.018}), book);
  p.drawing.paintObject(intersect(drop, below(0.40)), srgb(0x6e4f33));
  p.drawing.paintObject(intersect(drop, above(0.40)), srgb(0x9c9079));
  Inker k(p, "book", 3, Placement::Straddle);
  k.celBody(book, srgb(0x2f5fa3), srgb(0x22467a), 0.03);
  const Shape spine = box({0.92 * kW - 0.23, 0.40}, {0.03, 0.19});
  k.tone(book, spine, srgb(0x244c86));
  k.innerEdge(book, spine);
  k.tone(book, box({0.92 * kW + 0.02, 0.47}, {0.13, 0.03}), srgb(0xf0d27a));
  const Shape both = unite({book, drop});
  setMattes(p, both, both);
  k.outline(book);
}

void drawBus(Plate& p) {
  p.summary = "a yellow bus 95% of the frame's width, with windows and wheels";
  p.matte = "feathered";
  skyAndGround(p, 0.25, srgb(0xa8d6ee), srgb(0x8a8f94));
  p.background = "sky over a grey road, flat bands, horizon 25% up";
  const double cx = 0.50 * kW, half = 0.475 * kW;
  const Shape body = box({cx, 0.36}, {half, 0.20}, 0.04);
  std::vector<Shape> wheels;
  for (double f : {0.17, 0.80}) wheels.push_back(circle({f * kW, 0.16}, 0.085));
  const Shape bus = unite({body, wheels[0], wheels[1]});
  Inker k(p, "bus", 8, Placement::Inside);
  k.celBody(bus, srgb(0xf4c232), srgb(0xcf9b1c), 0.04);
  for (int i = 0; i < 7; ++i) {
    const Shape window = box({cx - half + 0.16 + 0.215 * i, 0.44}, {0.08, 0.07}, 0.01);
    k.tone(bus, window, srgb(0xbfe3f5));
    k.innerEdge(bus, window);
  }
  k.innerLine(bus, capsule({cx - half + 0.04, 0.30}, {cx + half - 0.04, 0.30}, 0.003));
  for (const Shape& wheel : wheels) {
    k.tone(bus, wheel, srgb(0x2b2b2e));
    k.tone(bus, grow(wheel, -0.05), srgb(0x9a9ca0));
  }
  setMattes(p, bus, bus);
  k.outline(bus);
}

void drawClock(Plate& p) {
  p.summary = "a round wall clock with two hands, in front of a brick wall";
  p.matte = "hard";
  p.drawing.paintBackground(everywhere(), srgb(0xd8d0c2));
  p.drawing.paintBackground(translate(bricks({0.12, 0.055}, 0.008), {0.0, 0.12}), srgb(0xb4553a));
  p.drawing.paintBackground(below(0.12), srgb(0x8a6f55));
  p.background = "a brick wall in running bond, pale mortar, over a brown floor 12% up";
  const V2 c{0.55 * kW, 0.52};
  const Shape clock = circle(c, 0.21);
  Inker k(p, "clock", 3, Placement::Straddle);
  k.celBody(clock, srgb(0x2f6f9f), srgb(0x22557c), 0.03);
  const Shape face = circle(c, 0.17);
  k.tone(clock, face, srgb(0xf6f1e4));
  k.innerEdge(clock, face);
  k.innerLine(clock, capsule(c, {c.x, c.y + 0.13}, 0.006));
  k.innerLine(clock, capsule(c, {c.x + 0.08, c.y - 0.03}, 0.008));
  setMattes(p, clock, clock);
  k.outline(clock);
}

void drawLamp(Plate& p) {
  p.summary = "a table lamp with a pleated shade, in front of a wallpaper of diagonal stripes";
  p.matte = "soft";
  p.drawing.paintBackground(everywhere(), srgb(0xe9e2f0));
  p.drawing.paintBackground(stripes(0.06, 0.025), srgb(0xb9a6d3));
  p.drawing.paintBackground(below(0.15), srgb(0x9c8466));
  p.background = "a wallpaper of diagonal stripes (lilac on pale lilac) over a wooden floor 15% up";
  const double cx = 0.36 * kW;
  const Shape shade =
      polygon({{cx - 0.19, 0.52}, {cx + 0.19, 0.52}, {cx + 0.11, 0.80}, {cx - 0.11, 0.80}});
  const Shape stem = box({cx, 0.34}, {0.025, 0.18});
  const Shape base = ellipse({cx, 0.17}, 0.13, 0.04);
  const Shape lamp = unite({shade, stem, base});
  Inker k(p, "lamp", 3, Placement::Straddle);
  k.celBody(lamp, srgb(0xf2c14e), srgb(0xc99a2e), 0.04);
  k.tone(lamp, unite({stem, base}), srgb(0x5a6270));
  for (double x : {-0.08, 0.0, 0.08}) {
    k.innerLine(lamp, capsule({cx + x * 1.3, 0.53}, {cx + x * 0.75, 0.79}, 0.002));
  }
  k.innerEdge(lamp, shade);
  setMattes(p, lamp, lamp);
  k.outline(lamp);
}

// A brush stroke along the edge of `s`: its middle line on the edge, its width swelling and
// thinning between `thin` and `thick` (plate heights) as it goes round `centre`, and wobbling
// off the edge by up to `wobble`, as an inker's brush does.
Shape brushBand(const Shape& s, V2 centre, double thin, double thick, double wobble) {
  auto distance = [s, centre, thin, thick, wobble](V2 p) {
    const double a = std::atan2(p.y - centre.y, p.x - centre.x);
    const double swell = 0.5 + 0.3 * std::sin(3 * a + 0.7) + 0.2 * std::sin(7 * a);
    const double width = thin + (thick - thin) * std::clamp(swell, 0.0, 1.0);
    const double off = wobble * std::sin(11 * a + 1.3);
    return std::abs(s(p) - off) - 0.5 * width;
  };
  return Shape(distance, grow(s.bounds(), wobble + thick));
}

void drawPlum(Plate& p) {
  p.summary = "a dark plum in a mid-blue outline: ink lighter than the fill, darker than the wall";
  p.matte = "soft";
  skyAndGround(p, 0.28, srgb(0xefe6d6), srgb(0xc9b79c));
  p.background = "a pale wall over a floor, flat bands, floor line 28% up";
  const V2 c{0.42 * kW, 0.34};
  const Shape plum = unite({ellipse(c, 0.19, 0.21), circle({c.x + 0.07, c.y + 0.12}, 0.11),
                            capsule({c.x + 0.02, c.y + 0.20}, {c.x + 0.05, c.y + 0.30}, 0.012)});
  Inker k(p, "plum", 8, Placement::Straddle, 0x4a78c8);
  k.celBody(plum, srgb(0x4a1f4f), srgb(0x2e1232), 0.05);
  k.tone(plum, capsule({c.x + 0.02, c.y + 0.20}, {c.x + 0.05, c.y + 0.30}, 0.012), srgb(0x6b4a2a));
  k.tone(plum, glint({c.x - 0.11, c.y + 0.06}, {c.x - 0.08, c.y + 0.12}, 0.015), srgb(0x8a5a92));
  k.innerLine(plum, capsule({c.x + 0.01, c.y + 0.18}, {c.x - 0.04, c.y - 0.12}, 0.002));
  setMattes(p, plum, plum);
  k.outline(plum);
}

void drawCushion(Plate& p) {
  p.summary = "a pink cushion with no outline, its edge airbrushed soft; the matte at its middle";
  p.matte = "soft";
  skyAndGround(p, 0.32, srgb(0xd8e4ee), srgb(0x8e8a9a));
  p.background = "a pale blue wall over a grey floor, flat bands, floor line 32% up";
  const V2 c{0.55 * kW, 0.26};
  const Shape cushion = box(c, {0.27, 0.13}, 0.08);
  const Edge airbrush{12 * kPx1080};
  p.drawing.objects.push_back({cushion, srgb(0xe48aa6), airbrush, false});
  p.drawing.objects.push_back(
      {intersect(shadeAway(cushion, kTowardsLight, 0.05), grow(cushion, -0.01)), srgb(0xbd5f80),
       airbrush, false});
  p.drawing.objects.push_back(
      {circle({c.x - 0.02, c.y + 0.01}, 0.02), srgb(0x9a3c5e), airbrush, false});
  ObjectFacts facts;
  facts.name = "cushion";
  facts.box = grow(cushion.bounds(), airbrush.reach());
  p.objects.push_back(facts);
  setMattes(p, cushion, cushion);
}

void drawPear(Plate& p) {
  p.summary = "a pear in a wobbly brush outline (1.5 to 10 px), the horizon across its middle";
  p.matte = "soft";
  p.drawing.paintBackground(everywhere(),
                            Fill(srgb(0x4f8fd6), V2{0, 1.0}, srgb(0xf2d6b0), V2{0, 0.40}));
  p.drawing.paintBackground(below(0.40), srgb(0x7aa84e));
  p.background = "a sky graded from blue above to peach at the horizon, over grass 40% up";
  const V2 c{0.36 * kW, 0.30};
  const Shape pear = unite({circle(c, 0.18), circle({c.x + 0.03, c.y + 0.22}, 0.11),
                            capsule({c.x + 0.03, c.y + 0.30}, {c.x + 0.06, c.y + 0.40}, 0.012)});
  Inker k(p, "pear", 0, Placement::Straddle);
  k.celBody(pear, srgb(0xcfd64a), srgb(0x9aa32e), 0.05);
  k.tone(pear, capsule({c.x + 0.03, c.y + 0.30}, {c.x + 0.06, c.y + 0.40}, 0.012), srgb(0x6b4a2a));
  k.tone(pear, glint({c.x - 0.10, c.y + 0.04}, {c.x - 0.07, c.y + 0.10}, 0.015), srgb(0xeff2a0));
  // The brush line, drawn as the outline: its facts say its mean width.
  k.outline(pear);
  ObjectFacts& facts = p.objects.back();
  facts.outlinePaint = p.drawing.objects.size();
  facts.outlinePxAt1080 = 5.75;
  p.drawing.paintObject(
      brushBand(pear, {c.x, c.y + 0.1}, 1.5 * kPx1080, 10 * kPx1080, 1.5 * kPx1080), srgb(kInk));
  facts.box = grow(pear.bounds(), 7 * kPx1080);
  setMattes(p, pear, pear);
}

// A round blue tin whose matte (`kind`: soft or hard) was traced `gapPx` (at 1080 lines) off the
// 3 px ink line: beyond its outer edge (gapPx > 0: a strip of background inside the matte) or
// within its inner edge (gapPx < 0: the line and a strip of the fill outside the matte).
void drawTracedOff(Plate& p, double gapPx, const char* kind = "soft") {
  p.matte = kind;
  skyAndGround(p, 0.30, srgb(0xe6e0ec), srgb(0xa99c8a));
  p.background = "a pale lilac wall over a floor, flat bands, floor line 30% up";
  const V2 c{0.50 * kW, 0.33};
  const Shape tin = unite({box(c, {0.22, 0.20}, 0.03), ellipse({c.x, c.y + 0.20}, 0.22, 0.05),
                           box({c.x, c.y + 0.27}, {0.05, 0.025}, 0.01)});
  Inker k(p, "tin", 3, gapPx > 0 ? Placement::Inside : Placement::Outside);
  // The Inker lays the line against the matte it is given; this one is drawn straddling the
  // tin's edge, so it is given the tin moved to the line's outer or inner edge.
  const Shape drawnAgainst = grow(tin, (gapPx > 0 ? 1.5 : -1.5) * kPx1080);
  k.celBody(drawnAgainst, srgb(0x3f7fc0), srgb(0x2c5d91), 0.04);
  k.tone(drawnAgainst, box({c.x, c.y - 0.02}, {0.22, 0.06}), srgb(0xf0c64a));
  k.innerEdge(drawnAgainst, box({c.x, c.y - 0.02}, {0.22, 0.06}));
  k.innerEdge(drawnAgainst, ellipse({c.x, c.y + 0.20}, 0.22, 0.05));
  k.outline(drawnAgainst);
  p.objects.back().matteOffPxAt1080 = gapPx - (gapPx > 0 ? 1.5 : -1.5);
  const Shape traced = grow(tin, gapPx * kPx1080);
  setMattes(p, traced, traced);
}

void drawLoose(Plate& p) {
  p.summary = "a tin whose matte was traced 4 px outside its line: background inside the matte";
  drawTracedOff(p, 1.5 + 4);
}

void drawTight(Plate& p) {
  p.summary = "a tin whose matte was traced 4 px inside its line: line and fill outside the matte";
  drawTracedOff(p, -1.5 - 4);
}

void drawSnug(Plate& p) {
  p.summary = "a tin whose hard matte was traced 2 px inside its line: line and fill outside it";
  drawTracedOff(p, -1.5 - 2, "hard");
}

void drawInset(Plate& p) {
  p.summary = "a tin whose matte was traced 6 px inside its line: line and fill outside the matte";
  drawTracedOff(p, -1.5 - 6);
}

void drawCheese(Plate& p) {
  p.summary = "a wedge of cheese with two holes right through it; the horizon crosses its middle";
  p.matte = "hard";
  skyAndGround(p, 0.36, srgb(0x9fd0ec), srgb(0x6fae55));
  const double x0 = 0.30 * kW;
  const Shape wedge =
      polygon({{x0, 0.12}, {x0 + 0.62, 0.12}, {x0 + 0.62, 0.50}, {x0 + 0.05, 0.62}, {x0, 0.56}});
  const Shape holes =
      unite({circle({x0 + 0.18, 0.34}, 0.06), ellipse({x0 + 0.44, 0.27}, 0.07, 0.05)});
  const Shape cheese = subtract(wedge, holes);
  Inker k(p, "cheese", 3, Placement::Straddle);
  k.celBody(cheese, srgb(0xf5cf4a), srgb(0xd9a92a), 0.04);
  k.tone(cheese, circle({x0 + 0.50, 0.44}, 0.025), srgb(0xd9a92a));
  k.tone(cheese, circle({x0 + 0.10, 0.20}, 0.018), srgb(0xd9a92a));
  k.innerLine(cheese, capsule({x0 + 0.01, 0.555}, {x0 + 0.615, 0.495}, 0.002));
  setMattes(p, cheese, cheese);
  k.outline(cheese);
}

// Cross-hatching: ink lines `spacing` apart at +45 and -45 degrees, `width` wide.
Shape crossHatch(double spacing, double width) {
  auto distance = [spacing, width](V2 p) {
    auto across = [spacing](double u) { return std::abs(u - spacing * std::round(u / spacing)); };
    const double k = 0.70710678118654752;
    return std::min(across(k * (p.x + p.y)), across(k * (p.x - p.y))) - 0.5 * width;
  };
  return Shape(distance, Box{-1e9, -1e9, 1e9, 1e9});
}

void drawCrate(Plate& p) {
  p.summary = "a wooden crate cross-hatched in ink on its shaded side, over a vignetted wall";
  p.matte = "soft";
  const double w = kW;
  p.drawing.paintBackground(everywhere(),
                            Fill::around(srgb(0xf0e4cc), {0.5 * w, 0.55}, srgb(0x8c7658), 1.05));
  p.background = "a wall with a soft vignette: light in the middle, darker towards the corners";
  const V2 c{0.44 * kW, 0.34};
  const Shape crate = box(c, {0.24, 0.22}, 0.01);
  Inker k(p, "crate", 3, Placement::Straddle);
  k.fill(crate, srgb(0xc8914e));
  const Shape shaded = box({c.x + 0.12, c.y}, {0.12, 0.22});
  k.tone(crate, shaded, srgb(0xa9733a));
  k.tone(crate, intersect(shaded, crossHatch(0.018, 1.6 * kPx1080)), srgb(kInk));
  for (double y : {-0.11, 0.11}) k.innerLine(crate, box({c.x, c.y + y}, {0.24, 0.003}));
  k.innerLine(crate, box({c.x, c.y}, {0.003, 0.22}));
  setMattes(p, crate, crate);
  k.outline(crate);
}

void drawBanner(Plate& p) {
  p.summary = "a red banner hung across the top: it touches the frame's top and both sides";
  p.matte = "soft";
  p.drawing.paintBackground(everywhere(),
                            Fill(srgb(0xe8dcc6), V2{0, 1.0}, srgb(0xcfc0a4), V2{0, 0.2}));
  p.drawing.paintBackground(below(0.20), srgb(0x8f7a62));
  p.background = "a wall graded darker downwards over a floor 20% up";
  // Its hem above the default horizon (60% up): it hangs, and its pieces must fall to a floor
  // below it.
  std::vector<V2> edge{{-0.1, 1.1}, {kW + 0.1, 1.1}, {kW + 0.1, 0.70}};
  for (int i = 8; i >= 0; --i) {  // a scalloped lower edge, eight points
    const double x = kW * i / 8.0;
    edge.push_back({x, i % 2 ? 0.62 : 0.70});
  }
  edge.push_back({-0.1, 0.70});
  const Shape banner = polygon(edge);
  Inker k(p, "banner", 3, Placement::Straddle);
  k.celBody(banner, srgb(0xc8342c), srgb(0x952019), 0.03);
  k.tone(banner, box({0.5 * kW, 0.85}, {0.5 * kW + 0.1, 0.025}), srgb(0xf2c64a));
  k.innerEdge(banner, box({0.5 * kW, 0.85}, {0.5 * kW + 0.1, 0.025}));
  setMattes(p, banner, banner);
  k.outline(banner);
}

// How a drum's two mattes meet along the front rim of its head: the way a hand traces them.
enum class Seam {
  Gap,      // the front matte stops 3 px (at 1080 lines) short of the head's: the drum's side
            // between them is in neither
  Overlap,  // each reaches 2 px across the rim into the other: 4 px in both
  Nested,   // the front matte is the whole drum, the back one the head inside it
};

// A drum seen from a little above: a red shell with yellow hoops, and its pale head. FrontMatte
// is the shell, BackMatte the head (the part seen behind the front rim), traced as `seam` says.
void drawDrum(Plate& p, Seam seam) {
  p.matte = "soft";
  p.drawing.paintBackground(everywhere(), srgb(0xe3dccb));
  p.drawing.paintBackground(below(0.28), srgb(0x9c8f7e));
  p.background = "a pale wall over a grey-brown floor, flat bands, floor line 28% up";
  const V2 c{0.47 * kW, 0.40};
  const double rx = 0.24, ry = 0.07;
  const Shape head = ellipse({c.x, c.y + 0.18}, rx, ry);
  const Shape shell = unite({box({c.x, c.y}, {rx, 0.18}), ellipse({c.x, c.y - 0.18}, rx, ry)});
  const Shape drum = unite({head, shell});
  const Shape side = subtract(drum, head);
  Inker k(p, "drum", 3, Placement::Straddle);
  k.celBody(drum, srgb(0xc8352e), srgb(0x96231d), 0.05);
  for (double y : {c.y + 0.13, c.y - 0.23}) {
    k.tone(drum,
           intersect(side, subtract(ellipse({c.x, y}, rx + 0.01, ry + 0.02),
                                    ellipse({c.x, y + 0.025}, rx + 0.01, ry + 0.02))),
           srgb(0xf0c040));
  }
  k.fill(head, srgb(0xf3ead2));
  k.tone(head, ellipse({c.x - 0.06, c.y + 0.195}, 0.08, 0.02), srgb(0xfffaea));
  k.innerEdge(drum, head);
  const double px = kPx1080;
  switch (seam) {
    case Seam::Gap:
      setMattes(p, subtract(drum, grow(head, 3 * px)), head);
      break;
    case Seam::Overlap:
      // Along the front rim only: behind the head's middle the front matte keeps off it.
      setMattes(p, subtract(drum, unite({grow(head, -2 * px), intersect(head, above(c.y + 0.18))})),
                intersect(grow(head, 2 * px), drum));
      break;
    case Seam::Nested:
      setMattes(p, drum, head);
      break;
  }
  k.outline(drum);
}

void drawSeamGap(Plate& p) {
  p.summary = "a drum whose mattes leave a 3 px gap along the rim: its side there in neither";
  drawDrum(p, Seam::Gap);
}

void drawSeamOverlap(Plate& p) {
  p.summary = "a drum whose mattes overlap by 4 px along the rim: those pixels in both";
  drawDrum(p, Seam::Overlap);
}

void drawSeamNested(Plate& p) {
  p.summary = "a drum whose FrontMatte is the whole drum, its BackMatte the head inside it";
  drawDrum(p, Seam::Nested);
}

// A parcel drawn in a sketchy line: the 4 px outline broken into dashes (gaps of about 14 px
// at 1080 lines where the pen lifted), two strokes overshooting the corners by 6 px.
void drawSketch(Plate& p) {
  p.summary = "a parcel in a sketchy, broken outline: gaps where the pen lifted, corners overshot";
  p.matte = "soft";
  skyAndGround(p, 0.30, srgb(0xeee6d6), srgb(0xb3a38a));
  p.background = "a pale wall over a floor, flat bands, floor line 30% up";
  const V2 c{0.52 * kW, 0.36};
  const Shape parcel = polygon({{c.x - 0.26, c.y - 0.22},
                                {c.x + 0.25, c.y - 0.24},
                                {c.x + 0.27, c.y + 0.20},
                                {c.x - 0.24, c.y + 0.23}});
  Inker k(p, "parcel", 0, Placement::Straddle);  // the line drawn below, broken
  k.celBody(parcel, srgb(0xc99a5e), srgb(0xa67a43), 0.05);
  k.tone(parcel, box({c.x, c.y}, {0.3, 0.03}), srgb(0xe8d9b0));
  k.innerLine(parcel, capsule({c.x - 0.20, c.y + 0.12}, {c.x - 0.05, c.y + 0.13}, 0.0015));
  k.outline(parcel);
  ObjectFacts& facts = p.objects.back();
  facts.outlinePaint = p.drawing.objects.size();
  facts.outlinePxAt1080 = 4;
  const double w = 4 * kPx1080, over = 6 * kPx1080;
  p.drawing.paintObject(intersect(band(parcel, 0, w), stripes(0.05, 0.037)), srgb(kInk));
  p.drawing.paintObject(
      capsule({c.x - 0.26 - over, c.y - 0.22}, {c.x - 0.10, c.y - 0.2265}, 0.5 * w), srgb(kInk));
  p.drawing.paintObject(
      capsule({c.x + 0.27, c.y + 0.20}, {c.x + 0.2695, c.y + 0.20 + over}, 0.5 * w), srgb(kInk));
  facts.box = grow(parcel.bounds(), over + w);
  setMattes(p, parcel, parcel);
}

// A tomato in a very thick line (20 px at 1080 lines), cut by the frame's left edge.
void drawTomato(Plate& p) {
  p.summary = "a tomato in a very thick outline (20 px), cut by the frame's left edge";
  p.matte = "soft";
  skyAndGround(p, 0.35, srgb(0xdfe9d8), srgb(0x9c8a70));
  p.background = "a pale green wall over a floor, flat bands, floor line 35% up";
  const V2 c{0.08 * kW, 0.38};
  // Circles: their distances are exact, and a line this thick drawn along an ellipse's
  // (a bound) would reach further out than its width.
  const Shape tomato = unite({circle(c, 0.25), circle({c.x + 0.02, c.y + 0.26}, 0.05)});
  Inker k(p, "tomato", 20, Placement::Straddle);
  k.celBody(tomato, srgb(0xd93a2b), srgb(0xa8261b), 0.06);
  k.tone(tomato, circle({c.x + 0.02, c.y + 0.26}, 0.05), srgb(0x4f8a2a));
  k.tone(tomato, glint({c.x + 0.05, c.y + 0.10}, {c.x + 0.12, c.y + 0.13}, 0.02), srgb(0xf08a78));
  setMattes(p, tomato, tomato);
  k.outline(tomato);
}

// A road sign on a pole 8 px wide (at 1080 lines), standing on the frame's bottom edge; 2:1.
void drawSign(Plate& p) {
  p.summary = "a road sign on a pole 8 px wide, standing on the frame's bottom edge (2:1)";
  p.matte = "soft";
  p.aspect = 2.0;
  skyAndGround(p, 0.40, srgb(0xa9d4ee), srgb(0x8fb96a));
  p.background = "sky over grass, flat bands, horizon 40% up";
  const double cx = 0.62 * 2.0;
  const Shape pole = box({cx, 0.25}, {4 * kPx1080, 0.30});
  const Shape disc = circle({cx, 0.68}, 0.14);
  const Shape sign = unite({pole, disc});
  Inker k(p, "sign", 2, Placement::Straddle);
  k.fill(sign, srgb(0x9aa0a6));
  k.tone(sign, disc, srgb(0xd8322a));
  k.tone(sign, box({cx, 0.68}, {0.095, 0.025}), srgb(0xf6f2ea));
  k.innerEdge(sign, box({cx, 0.68}, {0.095, 0.025}));
  setMattes(p, sign, sign);
  k.outline(sign);
}

// A coin 30 px high at 1080 lines (14 at 512): the smallest object a user might crack.
void drawCoin(Plate& p) {
  p.summary = "a tiny gold coin, 30 px high at 1080 lines, on a table";
  p.matte = "soft";
  skyAndGround(p, 0.45, srgb(0xe4dccb), srgb(0x8a6242));
  p.background = "a wall over a brown table, flat bands, table edge 45% up";
  const V2 c{0.40 * kW, 0.25};
  const Shape coin = circle(c, 15 * kPx1080);
  Inker k(p, "coin", 3, Placement::Straddle);
  k.celBody(coin, srgb(0xe7b935), srgb(0xb98a1c), 0.005);
  setMattes(p, coin, coin);
  k.outline(coin);
}

// A horseshoe magnet, a concave U, its mattes feathered over 10 px (at 1080 lines): softer
// than its 3 px line, so that the matte's ramp reaches past the ink into the background.
void drawMagnet(Plate& p) {
  p.summary = "a U-shaped magnet whose mattes are feathered over 10 px, softer than its line";
  p.matte = "feathered";
  skyAndGround(p, 0.28, srgb(0xd6dde8), srgb(0x7e8796));
  p.background = "a pale blue-grey wall over a grey floor, flat bands, floor line 28% up";
  const V2 c{0.45 * kW, 0.55};
  const Shape arch = intersect(subtract(circle(c, 0.22), circle(c, 0.11)), above(c.y));
  const Shape left = box({c.x - 0.165, c.y - 0.16}, {0.055, 0.16});
  const Shape right = box({c.x + 0.165, c.y - 0.16}, {0.055, 0.16});
  const Shape magnet = unite({arch, left, right});
  Inker k(p, "magnet", 3, Placement::Straddle);
  k.celBody(magnet, srgb(0xd42f2f), srgb(0xa01f1f), 0.04);
  const Shape tips = below(c.y - 0.22);
  k.tone(magnet, tips, srgb(0xc9ced6));
  k.innerEdge(magnet, tips);
  const Matte feathered{magnet, Matte::Kind::Feathered, 10 * kPx1080};
  p.drawing.front = p.drawing.back = feathered;
  k.outline(magnet);
}

void drawSpeckle(Plate& p) {
  p.summary = "a jar keyed badly: pinholes in its mattes, specks over the frame, a stray blob";
  p.matte = "soft";
  skyAndGround(p, 0.30, srgb(0xdfe6d4), srgb(0xb08d63));
  p.background = "a pale wall over a wooden floor, flat bands, floor line 30% up";
  const double cx = 0.45 * kW;
  const Shape jar =
      unite({box({cx, 0.36}, {0.17, 0.24}, 0.05), box({cx, 0.63}, {0.13, 0.035}, 0.01)});
  Inker k(p, "jar", 3, Placement::Straddle);
  k.celBody(jar, srgb(0xd9a441), srgb(0xb07f28), 0.04);
  const Shape label = box({cx, 0.34}, {0.17, 0.08});
  k.tone(jar, label, srgb(0xf3ecd8));
  k.innerEdge(jar, label);
  k.tone(jar, glint({cx - 0.12, 0.45}, {cx - 0.12, 0.52}, 0.012), srgb(0xf0cf84));
  // The key, as a keyer leaves it: pinholes 1 to 3 px wide (at 1080 lines) across the jar, well
  // inside its line; specks of that size over the frame around it; a blob 26 px wide in the
  // wall's far corner, where nothing is drawn.
  const Shape pinholes =
      intersect(specks(0.025, 0.6 * kPx1080, 1.6 * kPx1080, 0.5, 7), grow(jar, -0.02));
  const Shape salt =
      subtract(specks(0.035, 0.6 * kPx1080, 1.6 * kPx1080, 0.35, 11), grow(jar, 0.02));
  const Shape blob = circle({0.92 * kW, 0.86}, 13 * kPx1080);
  const Shape keyed = unite({subtract(jar, pinholes), salt, blob});
  setMattes(p, keyed, keyed);
  k.outline(jar);
}

void drawNight(Plate& p) {
  p.summary = "a dark red postbox at night: every value of the plate below 0.07 (a dark plate)";
  p.matte = "soft";
  skyAndGround(p, 0.40, srgb(0x0c1222), srgb(0x17130e));
  p.background = "a night sky over dark ground, flat bands, horizon 40% up";
  const double cx = 0.55 * kW;
  const Shape post = unite({box({cx, 0.33}, {0.12, 0.27}, 0.02), ellipse({cx, 0.60}, 0.12, 0.06)});
  Inker k(p, "postbox", 3, Placement::Straddle, 0x030303);
  k.celBody(post, srgb(0x4a1210), srgb(0x300a09), 0.035);
  const Shape slot = box({cx, 0.50}, {0.06, 0.008}, 0.004);
  k.tone(post, slot, srgb(0x080707));
  const Shape plaque = box({cx, 0.36}, {0.06, 0.04}, 0.006);
  k.tone(post, plaque, srgb(0x26262c));
  k.innerEdge(post, plaque);
  k.innerEdge(post, above(0.56));
  setMattes(p, post, post);
  k.outline(post);
}

void drawGlare(Plate& p) {
  p.summary =
      "a beach ball in glaring sun: sky, sand and ball over 1 (an HDR plate), a glint of 12";
  p.matte = "soft";
  p.drawing.paintBackground(everywhere(), Rgb{2.4f, 2.9f, 3.4f});
  p.drawing.paintBackground(below(0.35), Rgb{2.2f, 1.8f, 1.1f});
  p.background = "a sky over sand, both over 1 (3.4 and 2.2 at their brightest), horizon 35% up";
  const V2 c{0.60 * kW, 0.28};
  const Shape ball = circle(c, 0.20);
  Inker k(p, "ball", 3, Placement::Straddle);
  k.fill(ball, Rgb{1.8f, 1.8f, 1.7f});
  const Shape left = intersect(ball, ellipse({c.x - 0.26, c.y}, 0.19, 0.32));
  const Shape right = intersect(ball, ellipse({c.x + 0.26, c.y}, 0.19, 0.32));
  k.tone(ball, left, Rgb{1.6f, 0.25f, 0.2f});
  k.tone(ball, right, Rgb{0.3f, 0.6f, 1.9f});
  k.tone(ball, shadeAway(ball, kTowardsLight, 0.05), Rgb{0.9f, 0.9f, 1.0f});
  k.innerEdge(ball, left);
  k.innerEdge(ball, right);
  k.tone(ball, glint({c.x - 0.09, c.y + 0.10}, {c.x - 0.05, c.y + 0.13}, 0.015),
         Rgb{12.0f, 12.0f, 11.0f});
  setMattes(p, ball, ball);
  k.outline(ball);
}

void drawTelly(Plate& p) {
  p.summary = "a television set over 95% of the frame, its screen, knobs and grille in inner lines";
  p.matte = "soft";
  skyAndGround(p, 0.20, srgb(0xe4d8c4), srgb(0x9b7653));
  p.background = "a wall over a floor, flat bands, floor line 20% up";
  const V2 c{0.50 * kW, 0.50};
  const double side =
      0.4873;  // of each side's half: 97.5% of the width and height, 95% of the area
  const Shape set = box(c, {side * kW, side}, 0.06);
  Inker k(p, "television", 3, Placement::Straddle);
  k.celBody(set, srgb(0x8c5a34), srgb(0x6b4226), 0.04);
  const Shape screen = box({c.x - 0.20, 0.52}, {0.52, 0.38}, 0.08);
  k.tone(set, screen,
         Fill(srgb(0x7fa3a8), V2{c.x - 0.70, 0.90}, srgb(0x3c5a60), V2{c.x + 0.30, 0.15}));
  k.innerEdge(set, screen);
  for (double y : {0.74, 0.54}) {
    const Shape knob = circle({c.x + 0.62, y}, 0.07);
    k.tone(set, knob, srgb(0xd8c9a8));
    k.innerEdge(set, knob);
    k.innerLine(set, capsule({c.x + 0.62, y}, {c.x + 0.62, y + 0.05}, 0.004));
  }
  for (int i = 0; i < 6; ++i) {
    const double y = 0.16 + 0.035 * i;
    k.innerLine(set, capsule({c.x + 0.50, y}, {c.x + 0.74, y}, 0.003));
  }
  setMattes(p, set, set);
  k.outline(set);
}

// Three apples on a table in a 2.39:1 scope frame, each its own island in the mattes, one
// further back on the table than the others.
void drawApples(Plate& p) {
  p.summary = "three apples on a table, each its own island in the mattes (2.39:1 scope)";
  p.matte = "soft";
  p.aspect = 2.39;
  skyAndGround(p, 0.42, srgb(0xeadfc8), srgb(0x9c6b45));
  p.background = "a wall over a wooden table, flat bands, table edge 42% up";
  const V2 at[] = {{0.24 * 2.39, 0.16}, {0.50 * 2.39, 0.28}, {0.77 * 2.39, 0.12}};
  const double sizes[] = {1.0, 0.85, 1.1};
  std::vector<Shape> all;
  for (int i = 0; i < 3; ++i) {
    const V2 a{at[i].x, at[i].y + 0.11 * sizes[i]};
    const double r = 0.11 * sizes[i];
    const Shape leaf = ellipse({a.x + 0.6 * r, a.y + 1.35 * r}, 0.4 * r, 0.16 * r);
    const Shape stalk = capsule({a.x, a.y + 0.7 * r}, {a.x + 0.12 * r, a.y + 1.45 * r}, 0.07 * r);
    const Shape apple = unite({circle({a.x - 0.45 * r, a.y}, r), circle({a.x + 0.45 * r, a.y}, r),
                               circle({a.x, a.y - 0.35 * r}, 0.9 * r), stalk, leaf});
    Inker k(p, "apple " + std::to_string(i + 1), 3, Placement::Straddle);
    k.celBody(apple, srgb(i == 1 ? 0x7fb83a : 0xc9352b), srgb(i == 1 ? 0x5a8a22 : 0x8f2219),
              0.4 * r);
    k.tone(apple, leaf, srgb(0x4f9a38));
    k.tone(apple, stalk, srgb(0x6b4424));
    k.tone(apple, glint({a.x - 0.8 * r, a.y + 0.25 * r}, {a.x - 0.55 * r, a.y + 0.6 * r}, 0.12 * r),
           srgb(i == 1 ? 0xc6e48a : 0xef8a7c));
    k.outline(apple);
    all.push_back(apple);
  }
  setMattes(p, unite(all), unite(all));
}

// A drinking glass whose body lets the striped wall show through: the keyer's mattes are 0.5
// over the body and 1 on its rim, its base and its line (a semi-transparent object).
void drawGlass(Plate& p) {
  p.summary = "a drinking glass the wall shows through, its mattes 0.5 over the body (glass)";
  p.matte = "soft";
  p.drawing.paintBackground(everywhere(), srgb(0xe8dcc0));
  p.drawing.paintBackground(stripes(0.10, 0.035), srgb(0xb8d0a0));
  p.drawing.paintBackground(below(0.30), srgb(0x8a6a4a));
  p.background = "a wallpaper of green diagonal stripes over a wooden table, table edge 30% up";
  const double cx = 0.50 * kW;
  const Shape body =
      polygon({{cx - 0.13, 0.14}, {cx + 0.13, 0.14}, {cx + 0.18, 0.70}, {cx - 0.18, 0.70}});
  const Shape base = box({cx, 0.16}, {0.13, 0.035}, 0.01);
  const Shape rim = ellipse({cx, 0.70}, 0.18, 0.035);
  const Shape glass = unite({body, base, rim});
  Inker k(p, "glass", 3, Placement::Straddle);
  // The body tints what lies behind it; the rim, the base and two streaks of light are opaque.
  p.drawing.objects.push_back({k.painted(glass), srgb(0xc8e4ec), Edge{}, true});
  k.tone(glass, base, srgb(0xa9cdd8));
  k.innerEdge(glass, base);
  k.innerLine(glass, band(rim, 0, k.innerWidth()));
  const Shape streaks = unite({capsule({cx - 0.12, 0.26}, {cx - 0.145, 0.60}, 0.012),
                               capsule({cx + 0.10, 0.30}, {cx + 0.115, 0.45}, 0.007)});
  k.tone(glass, streaks, srgb(0xf8fbfc));
  setMattes(p, glass, glass);
  p.drawing.seeThrough =
      SeeThrough{subtract(grow(body, -0.01), unite({grow(base, 0.01), grow(rim, 0.01)})), 0.5f};
  k.outline(glass);
}

// A toaster on an SD frame (720 x 576, 5:4, square pixels), grain over everything: dark
// specks of paper and scanner dust over the plate and the clean background alike.
void drawGrain(Plate& p) {
  p.summary = "a toaster on a scanned page: paper grain and dust over everything (SD 5:4)";
  p.matte = "soft";
  p.aspect = 1.25;
  skyAndGround(p, 0.34, srgb(0xd9e4ea), srgb(0xc4a47a));
  p.background = "a pale wall over a table, flat bands, table edge 34% up, grain over all";
  const double cx = 0.50 * 1.25;
  const Shape bodyShape = box({cx, 0.36}, {0.28, 0.19}, 0.07);
  const Shape feet = unite(
      {box({cx - 0.20, 0.16}, {0.035, 0.02}, 0.008), box({cx + 0.20, 0.16}, {0.035, 0.02}, 0.008)});
  const Shape lever = box({cx + 0.31, 0.44}, {0.035, 0.018}, 0.008);
  const Shape toaster = unite({bodyShape, feet, lever});
  Inker k(p, "toaster", 3, Placement::Straddle);
  k.celBody(toaster, srgb(0xc8ccd2), srgb(0x9ea4ad), 0.05);
  for (double dx : {-0.10, 0.10}) {
    const Shape slot = box({cx + dx, 0.53}, {0.08, 0.012}, 0.006);
    k.tone(toaster, slot, srgb(0x2a2624));
  }
  k.tone(toaster, feet, srgb(0x2a2624));
  k.tone(toaster, glint({cx - 0.22, 0.30}, {cx - 0.22, 0.45}, 0.012), srgb(0xf2f4f6));
  setMattes(p, toaster, toaster);
  k.outline(toaster);
  // The grain: fine specks 0.4 to 1 px (at 1080 lines) darkening the paper, sparser dust up
  // to 2 px darker still.
  p.drawing.over.push_back(
      {specks(0.004, 0.4 * kPx1080, 1.0 * kPx1080, 0.7, 23), srgb(0xd0d0d0), Edge{}, true});
  p.drawing.over.push_back(
      {specks(0.02, 1.0 * kPx1080, 2.0 * kPx1080, 0.4, 29), srgb(0x8c8c8c), Edge{}, true});
}

// A white milk carton tilted 30 degrees, resting on one corner, on a saturated background.
void drawTilted(Plate& p) {
  p.summary = "a white milk carton tilted 30 degrees on a saturated teal wall and red floor";
  p.matte = "soft";
  skyAndGround(p, 0.30, srgb(0x1f8a8c), srgb(0xc23a2c));
  p.background = "a saturated teal wall over a red floor, flat bands, floor line 30% up";
  const V2 foot{0.46 * kW, 0.20};  // the corner it rests on
  const Shape upright = unite({box({foot.x + 0.12, foot.y + 0.25}, {0.12, 0.25}, 0.01),
                               polygon({{foot.x, foot.y + 0.49},
                                        {foot.x + 0.24, foot.y + 0.49},
                                        {foot.x + 0.17, foot.y + 0.60},
                                        {foot.x + 0.07, foot.y + 0.60}}),
                               box({foot.x + 0.12, foot.y + 0.615}, {0.06, 0.025}, 0.005)});
  const Shape label = box({foot.x + 0.12, foot.y + 0.22}, {0.12, 0.08});
  const Shape carton = rotate(upright, foot, 30);
  Inker k(p, "carton", 3, Placement::Straddle);
  k.celBody(carton, srgb(0xf7f6f0), srgb(0xd4d6d8), 0.04);
  k.tone(carton, rotate(label, foot, 30), srgb(0x3a6fc4));
  k.innerEdge(carton, rotate(label, foot, 30));
  const Shape fold = capsule({foot.x, foot.y + 0.49}, {foot.x + 0.24, foot.y + 0.49}, 0.002);
  k.innerLine(carton, rotate(fold, foot, 30));
  setMattes(p, carton, carton);
  k.outline(carton);
}

// A ring doughnut sitting low, its bottom 2% above the frame's bottom edge: the background
// shows through its hole, and its pile lands below the frame.
void drawDonut(Plate& p) {
  p.summary = "a ring doughnut sitting low, 2% above the frame's bottom edge; a hole right through";
  p.matte = "soft";
  skyAndGround(p, 0.40, srgb(0xf2d7e0), srgb(0x8fb0c9));
  p.background = "a pink wall over a blue table, flat bands, table edge 40% up";
  const V2 c{0.42 * kW, 0.02 + 0.17};
  const Shape donut = subtract(ellipse(c, 0.30, 0.17), ellipse({c.x, c.y + 0.01}, 0.09, 0.045));
  Inker k(p, "doughnut", 3, Placement::Straddle);
  k.celBody(donut, srgb(0xd99a52), srgb(0xb0733a), 0.04);
  const Shape icing = intersect(ellipse({c.x, c.y + 0.03}, 0.27, 0.13), donut);
  k.tone(donut, icing, srgb(0xf4a6c4));
  k.innerEdge(donut, icing);
  for (int i = 0; i < 9; ++i) {
    const double a = 20.0 + 40.0 * i;
    const V2 at = polar({c.x, c.y + 0.03}, 0.19, a);
    k.innerLine(donut, capsule(at, {at.x + 0.015, at.y + 0.006}, 0.004));
  }
  setMattes(p, donut, donut);
  k.outline(donut);
}

using DrawFn = void (*)(Plate&);
const std::map<std::string, DrawFn>& catalogue() {
  static const std::map<std::string, DrawFn> m = {
      {"ball", drawBall},
      {"bottle", drawBottle},
      {"broom", drawBroom},
      {"egg", drawEgg},
      {"fence", drawFence},
      {"jug", drawJug},
      {"leaf", drawLeaf},
      {"mug", drawMug},
      {"pair", drawPair},
      {"pebble", drawPebble},
      {"pot", drawPot},
      {"rings", drawRings},
      {"snowman", drawSnowman},
      {"star", drawStar},
      {"teapot", drawTeapot},
      {"vase", drawVase},
      {"plank", drawPlank},
      {"letter", drawLetter},
      {"cup", drawCup},
      {"can", drawCan},
      {"dice", drawDice},
      {"book", drawBook},
      {"bus", drawBus},
      {"clock", drawClock},
      {"lamp", drawLamp},
      {"plum", drawPlum},
      {"cushion", drawCushion},
      {"pear", drawPear},
      {"loose", drawLoose},
      {"tight", drawTight},
      {"cheese", drawCheese},
      {"crate", drawCrate},
      {"banner", drawBanner},
      {"seamgap", drawSeamGap},
      {"seamoverlap", drawSeamOverlap},
      {"seamnested", drawSeamNested},
      {"snug", drawSnug},
      {"inset", drawInset},
      {"sketch", drawSketch},
      {"tomato", drawTomato},
      {"sign", drawSign},
      {"coin", drawCoin},
      {"magnet", drawMagnet},
      {"speckle", drawSpeckle},
      {"night", drawNight},
      {"glare", drawGlare},
      {"telly", drawTelly},
      {"apples", drawApples},
      {"glass", drawGlass},
      {"grain", drawGrain},
      {"tilted", drawTilted},
      {"donut", drawDonut},
  };
  return m;
}

}  // namespace

int Plate::widthAt(int height) const {
  const int width = int(std::lround(height * aspect));
  return oddWidth && width % 2 == 0 ? width + 1 : width;
}

std::string Plate::sizeWords() const {
  const std::pair<double, const char*> known[] = {
      {16.0 / 9.0, "16:9"}, {4.0 / 3.0, "4:3"}, {1.0, "1:1"}, {9.0 / 16.0, "9:16"},
      {2.0, "2:1"},         {2.39, "2.39:1"},   {1.25, "5:4"}};
  std::string words = "other";
  for (const auto& [ratio, name] : known) {
    if (std::abs(aspect - ratio) < 1e-9) words = name;
  }
  return oddWidth ? words + ", odd width" : words;
}

const char* placementName(Placement p) {
  switch (p) {
    case Placement::Straddle:
      return "straddle";
    case Placement::Inside:
      return "inside";
    case Placement::Outside:
      return "outside";
  }
  return "?";
}

const std::vector<std::string>& plateNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& entry : catalogue()) n.push_back(entry.first);
    return n;
  }();
  return names;
}

bool makePlate(const std::string& name, Plate* out) {
  const auto it = catalogue().find(name);
  if (it == catalogue().end()) return false;
  Plate p;
  p.name = name;
  it->second(p);
  *out = std::move(p);
  return true;
}

}  // namespace crackfx::art
