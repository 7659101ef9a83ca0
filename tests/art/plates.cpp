// The plates, one function each. Plate units: height 1, y up, the frame 16/9 wide; positions
// are written as fractions of the frame's width (kW * f) where that reads better.
#include "plates.h"

#include <algorithm>
#include <functional>
#include <map>

namespace crackfx::art {
namespace {

constexpr double kW = 16.0 / 9.0;            // the frame's width in plate heights
constexpr double kPx1080 = 1.0 / 1080.0;     // a pixel of a 1080-line plate
const V2 kTowardsLight{-0.6, 0.8};           // light from the upper left
const double kFeather = 6 * kPx1080;         // a feathered matte's ramp
const double kShadowFeather = 10 * kPx1080;  // a painted shadow's soft edge

Rgb ink() {
  return srgb(0x1c1614);
}

// One object as a cartoonist draws it: every fill reaches the middle line of the ink outline
// (which lies where `placement` says against the matte's edge), tones and inner lines stay
// within the fill, and the outline goes on last.
class Inker {
 public:
  Inker(Plate& plate, std::string name, double outlinePx, Placement placement)
      : plate_(plate), width_(outlinePx * kPx1080) {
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
  }

  // Inner lines: thinner than the outline, at least a 1080-line pixel, at most three.
  double innerWidth() const { return std::clamp(0.45 * width_, kPx1080, 3 * kPx1080); }

  // The area painted for a matte region: its edge moved to the ink's middle line.
  Shape painted(const Shape& matte) const { return grow(matte, offset_); }

  void fill(const Shape& matte, const Fill& f) { plate_.drawing.paintObject(painted(matte), f); }
  void tone(const Shape& matte, const Shape& region, const Fill& f) {
    plate_.drawing.paintObject(intersect(region, painted(matte)), f);
  }
  void innerLine(const Shape& matte, const Shape& stroke) { tone(matte, stroke, ink()); }
  // An inner line along the edge of `region`, inside the object.
  void innerEdge(const Shape& matte, const Shape& region) {
    innerLine(matte, band(region, 0, innerWidth()));
  }
  // The outline along every edge of the matte (its holes' too).
  void outline(const Shape& matte) {
    facts_.outlinePaint = plate_.drawing.objects.size();
    plate_.drawing.paintObject(band(matte, offset_, width_), ink());
    const double reach = std::max(offset_ + 0.5 * width_, 0.0);
    facts_.box = unite(facts_.box, grow(matte.bounds(), reach));
  }
  // A cel-shaded body: base colour, a shade crescent away from the light, a highlight.
  void celBody(const Shape& matte, Rgb base, Rgb shade, double depth) {
    fill(matte, base);
    tone(matte, shadeAway(painted(matte), kTowardsLight, depth), shade);
  }
  void done() { plate_.objects.push_back(facts_); }

 private:
  Plate& plate_;
  double width_ = 0, offset_ = 0;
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
  k.done();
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
  k.done();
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
  k.done();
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
  k.done();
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
  j.done();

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
  k.done();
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
  k.done();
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
  k.done();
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
  k.done();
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
  k.done();
}

using DrawFn = void (*)(Plate&);
const std::map<std::string, DrawFn>& catalogue() {
  static const std::map<std::string, DrawFn> m = {
      {"ball", drawBall}, {"bottle", drawBottle}, {"egg", drawEgg},
      {"jug", drawJug},   {"mug", drawMug},       {"pair", drawPair},
      {"pot", drawPot},   {"teapot", drawTeapot}, {"vase", drawVase},
  };
  return m;
}

}  // namespace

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
