// "house" (after the paper's Fig. 9): a solid cartoon house on a lawn, in two-point perspective.
// The house is modelled in metres and drawn through a pinhole camera whose horizon is the
// scene's horizon, so the floor handles the effect needs (horizon, floor line, field of view)
// are the camera's own. FH is the gable facade with its door, windows and front roof trim; BH is
// the whole silhouette: the side wall and the roof slope that show, plus the hidden back.
#include <algorithm>
#include <cmath>
#include <vector>

#include "scene_kit.h"

namespace crackfx::demo {
namespace {

constexpr double kPi = 3.14159265358979;
constexpr double kHorizon = 0.30;  // scene units: the camera's eye level
constexpr double kEye = 1.6;       // metres above the lawn
constexpr double kFocal = 1.6;     // scene units per unit of tan(angle)

struct V3 {
  double x = 0, y = 0, z = 0;
};

// The house's own frame: x across the facade (-3..3 m), y up, z out of the facade (the back
// wall at z = -7 m); turned 30 degrees so the right side wall faces the camera too.
struct HouseFrame {
  V3 origin{-1.4, 0.0, -15.0};  // the middle of the facade's base, camera space
  double yaw = -30.0 * kPi / 180.0;

  V3 toCamera(V3 p) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {origin.x + p.x * c + p.z * s, origin.y + p.y, origin.z - p.x * s + p.z * c};
  }
  V2 project(V3 p) const {
    const V3 q = toCamera(p);
    return {kFocal * q.x / -q.z, kHorizon + kFocal * (q.y - kEye) / -q.z};
  }
  Shape face(const std::vector<V3>& corners) const {
    std::vector<V2> points;
    for (const V3& c : corners) points.push_back(project(c));
    return polygon(points);
  }
};

constexpr double kHalfWidth = 3.0, kDepth = 7.0, kWallTop = 3.6, kRidge = 6.0;
constexpr double kEaveOut = 3.45, kEaveY = 3.25;  // the roof's edge, past the side wall
constexpr double kTrim = 0.35;                    // roof trim thickness, metres

// Height of the roof's top surface at distance x from the ridge, metres.
double roofY(double x) {
  return kRidge - (kRidge - kEaveY) * std::abs(x) / kEaveOut;
}

Shape facadeShape(const HouseFrame& h) {
  return h.face({{-kHalfWidth, 0, 0},
                 {kHalfWidth, 0, 0},
                 {kHalfWidth, kWallTop, 0},
                 {0, kRidge, 0},
                 {-kHalfWidth, kWallTop, 0}});
}

Shape trimShape(const HouseFrame& h) {
  return h.face({{-kEaveOut, kEaveY, 0},
                 {0, kRidge + kTrim, 0},
                 {kEaveOut, kEaveY, 0},
                 {kEaveOut, kEaveY - kTrim, 0},
                 {0, kRidge, 0},
                 {-kEaveOut, kEaveY - kTrim, 0}});
}

Shape sideWallShape(const HouseFrame& h) {
  return h.face({{kHalfWidth, 0, 0},
                 {kHalfWidth, 0, -kDepth},
                 {kHalfWidth, kWallTop, -kDepth},
                 {kHalfWidth, kWallTop, 0}});
}

Shape roofShape(const HouseFrame& h) {
  const double back = -kDepth - 0.4;
  return h.face({{0, kRidge + kTrim, 0},
                 {kEaveOut, kEaveY, 0},
                 {kEaveOut, kEaveY, back},
                 {0, kRidge + kTrim, back}});
}

Shape eaveShape(const HouseFrame& h) {
  const double back = -kDepth - 0.4;
  return h.face({{kEaveOut, kEaveY, 0},
                 {kEaveOut, kEaveY - kTrim, 0},
                 {kEaveOut, kEaveY - kTrim, back},
                 {kEaveOut, kEaveY, back}});
}

const double kChimney[4] = {1.2, 2.0, -4.6, -5.4};  // x from, x to, z front, z back
constexpr double kChimneyTop = 7.0;

Shape chimneyFront(const HouseFrame& h) {
  const double x1 = kChimney[0], x2 = kChimney[1], z = kChimney[2];
  return h.face(
      {{x1, roofY(x1), z}, {x2, roofY(x2), z}, {x2, kChimneyTop, z}, {x1, kChimneyTop, z}});
}

Shape chimneySide(const HouseFrame& h) {
  const double x = kChimney[1], z1 = kChimney[2], z2 = kChimney[3];
  return h.face({{x, roofY(x), z1}, {x, roofY(x), z2}, {x, kChimneyTop, z2}, {x, kChimneyTop, z1}});
}

// A rectangle on the facade (z = 0) or on the side wall (x = 3, u = depth behind the facade).
Shape facadeRect(const HouseFrame& h, double x1, double y1, double x2, double y2) {
  return h.face({{x1, y1, 0}, {x2, y1, 0}, {x2, y2, 0}, {x1, y2, 0}});
}
Shape sideRect(const HouseFrame& h, double u1, double y1, double u2, double y2) {
  return h.face(
      {{kHalfWidth, y1, -u1}, {kHalfWidth, y1, -u2}, {kHalfWidth, y2, -u2}, {kHalfWidth, y2, -u1}});
}

void drawLawnAndSky(Sketch& s, const HouseFrame& h) {
  const Style& st = style();
  s.fill(above(kHorizon), srgb(0xa6daf5));
  s.fill(intersect(above(kHorizon), below(kHorizon + 0.09)), srgb(0xc9ebfa));
  for (const V2 c : {V2{-0.62, 0.80}, V2{0.55, 0.88}}) {
    const Shape puff =
        intersect(unite({circle(c, 0.055), circle(c + V2{0.07, 0.025}, 0.07),
                         circle(c + V2{0.15, 0}, 0.05), circle(c + V2{-0.06, -0.01}, 0.04)}),
                  above(c.y - 0.035));
    s.inked(puff, srgb(0xffffff), st.thinWidth);
    s.tone(puff, intersect(puff, below(c.y - 0.012)), srgb(0xdbeefa), st.thinWidth);
  }
  // Rolling hills along the horizon, as many as the frame is wide.
  std::vector<Shape> humps;
  const Span hillSpan = spanOf(s.frame.sceneLeft() - 0.4, s.frame.sceneRight() + 0.4, 0.5);
  for (int k = hillSpan.first; k <= hillSpan.last; ++k) {
    humps.push_back(ellipse({k * 0.5 + 0.15 * hash01(3 * k), kHorizon},
                            0.24 + 0.12 * hash01(3 * k + 1), 0.045 + 0.04 * hash01(3 * k + 2)));
  }
  const Shape hills = intersect(unite(humps), above(kHorizon - 0.01));
  s.inked(hills, srgb(0x9dcf79), st.thinWidth);
  s.fill(below(kHorizon), srgb(0x8cc152));
  s.fill(intersect(below(kHorizon), above(kHorizon - 0.035)), srgb(0x7db447));
  s.line(below(kHorizon), st.thinWidth);
  // A path from the door towards the camera.
  const Shape path = h.face({{-0.6, 0, 0}, {0.6, 0, 0}, {3.6, 0, 7}, {1.8, 0, 7}});
  s.inked(path, srgb(0xe4d2a2), st.thinWidth);
}

// The house's shadow on the lawn: the convex hull of its corners pushed along the light.
Shape houseShadow(const HouseFrame& h) {
  const V3 toLight{-0.70, 0.90, 0.35};  // camera space
  std::vector<V3> corners;
  for (double side : {-1.0, 1.0}) {
    for (double z : {0.0, -kDepth}) {
      corners.push_back({side * kHalfWidth, 0, z});
      corners.push_back({side * kEaveOut, kEaveY, z});
    }
  }
  corners.push_back({0, kRidge, 0});
  corners.push_back({0, kRidge, -kDepth});
  std::vector<V2> ground;  // camera-space x and z of each corner's shadow
  for (const V3& c : corners) {
    const V3 q = h.toCamera(c);
    const double t = q.y / toLight.y;
    ground.push_back({q.x - toLight.x * t, q.z - toLight.z * t});
  }
  // Convex hull (monotone chain), then each hull point back into the picture.
  std::sort(ground.begin(), ground.end(),
            [](V2 a, V2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  auto cross = [](V2 o, V2 a, V2 b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<V2> hull(2 * ground.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < ground.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], ground[i]) <= 0) --k;
    hull[k++] = ground[i];
  }
  for (std::size_t i = ground.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], ground[i]) <= 0) --k;
    hull[k++] = ground[i];
  }
  hull.resize(k - 1);
  std::vector<V2> picture;
  for (const V2& g : hull) {
    picture.push_back({kFocal * g.x / -g.y, kHorizon + kFocal * (0 - kEye) / -g.y});
  }
  return polygon(picture);
}

void drawWindow(Sketch& s, const Shape& frame, const Shape& glass, const Shape& highlight,
                Rgb frameColour, Rgb glassColour, Rgb lightColour) {
  const Style& st = style();
  s.inked(frame, frameColour, st.thinWidth);
  s.inked(glass, glassColour, st.thinWidth);
  s.tone(glass, highlight, lightColour, st.thinWidth);
}

void drawSide(Sketch& s, const HouseFrame& h) {
  const Style& st = style();
  const Shape wall = sideWallShape(h);
  s.inked(wall, srgb(0xcb8f45));
  for (double y = 0.45; y < kWallTop; y += 0.45) {
    s.tone(wall,
           capsule(h.project({kHalfWidth, y, 0}), h.project({kHalfWidth, y, -kDepth}), 0.0012),
           srgb(0xb27a37), st.inkWidth);
  }
  s.tone(wall, intersect(wall, sideRect(h, 0, kWallTop - 0.45, kDepth, kWallTop)), srgb(0xb27a37),
         st.inkWidth);
  for (double u : {1.4, 4.3}) {
    drawWindow(s, sideRect(h, u - 0.12, 1.08, u + 1.32, 2.52), sideRect(h, u, 1.2, u + 1.2, 2.4),
               sideRect(h, u + 0.15, 1.2, u + 0.45, 2.4), srgb(0xd3ccbf), srgb(0x5c9fc1),
               srgb(0x8cc3dc));
    s.line(sideRect(h, u + 0.6, 1.2, u + 0.6, 2.4), st.thinWidth);
  }
}

void drawRoof(Sketch& s, const HouseFrame& h) {
  const Style& st = style();
  const Shape roof = roofShape(h);
  s.inked(roof, srgb(0xcf5a40));
  const double back = -kDepth - 0.4;
  for (double t = 0.2; t < 0.99; t += 0.2) {
    const V3 a{t * kEaveOut, kRidge + kTrim + t * (kEaveY - kRidge - kTrim), 0};
    const V3 b{a.x, a.y, back};
    s.tone(roof, capsule(h.project(a), h.project(b), 0.0016), srgb(0xa9432f), st.inkWidth);
  }
  s.inked(eaveShape(h), srgb(0xd2cbbf));
  const Shape front = chimneyFront(h), side = chimneySide(h);
  s.inked(side, srgb(0x8e4230));
  s.inked(front, srgb(0xb85b3f));
  // The chimney's shadow on the roof, cast to the right.
  s.tone(roof,
         intersect(roof, h.face({{kChimney[1], roofY(kChimney[1]), kChimney[2]},
                                 {kChimney[1] + 0.9, roofY(kChimney[1] + 0.9), kChimney[2]},
                                 {kChimney[1] + 0.9, roofY(kChimney[1] + 0.9), kChimney[3]},
                                 {kChimney[1], roofY(kChimney[1]), kChimney[3]}})),
         srgb(0xa9432f), st.inkWidth);
}

void drawFacade(Sketch& s, const HouseFrame& h) {
  const Style& st = style();
  const Shape wall = facadeShape(h);
  s.inked(wall, srgb(0xf5c76a));
  for (double y = 0.45; y < kRidge - 0.4; y += 0.45) {
    s.tone(wall, capsule(h.project({-kHalfWidth, y, 0}), h.project({kHalfWidth, y, 0}), 0.0012),
           srgb(0xdcab55), st.inkWidth);
  }
  // The roof trim's shadow on the gable.
  s.tone(wall,
         h.face({{-kHalfWidth, kWallTop, 0},
                 {0, kRidge, 0},
                 {kHalfWidth, kWallTop, 0},
                 {kHalfWidth, kWallTop - 0.45, 0},
                 {0, kRidge - 0.45, 0},
                 {-kHalfWidth, kWallTop - 0.45, 0}}),
         srgb(0xdcab55), st.inkWidth);
  // Door with its trim, panels and knob.
  s.inked(facadeRect(h, -0.72, 0, 0.72, 2.3), srgb(0xf6f1e7), st.thinWidth);
  const Shape door = facadeRect(h, -0.55, 0, 0.55, 2.12);
  s.inked(door, srgb(0x8e522e), st.thinWidth);
  s.tone(door, facadeRect(h, 0.3, 0, 0.55, 2.12), srgb(0x6f3e22), st.thinWidth);
  s.line(facadeRect(h, -0.38, 1.15, 0.38, 1.9), st.thinWidth);
  s.line(facadeRect(h, -0.38, 0.25, 0.38, 0.95), st.thinWidth);
  s.inked(circle(h.project({0.36, 1.05, 0}), 0.007), srgb(0xf2c14e), st.thinWidth);
  for (double x : {-2.45, 1.35}) {
    drawWindow(s, facadeRect(h, x - 0.12, 1.08, x + 1.22, 2.52),
               facadeRect(h, x, 1.2, x + 1.1, 2.4),
               h.face({{x, 1.55, 0}, {x + 0.55, 2.4, 0}, {x + 0.85, 2.4, 0}, {x, 1.95, 0}}),
               srgb(0xf6f1e7), srgb(0x8ccfe8), srgb(0xd6f2fc));
    s.line(facadeRect(h, x + 0.55, 1.2, x + 0.55, 2.4), st.thinWidth);
    s.line(facadeRect(h, x, 1.8, x + 1.1, 1.8), st.thinWidth);
    s.inked(facadeRect(h, x - 0.2, 0.98, x + 1.3, 1.1), srgb(0xf6f1e7), st.thinWidth);
  }
  // Round attic window in the gable.
  std::vector<V3> ring, pane;
  for (int i = 0; i < 40; ++i) {
    const double a = 2 * kPi * i / 40;
    ring.push_back({0.58 * std::cos(a), 4.55 + 0.58 * std::sin(a), 0});
    pane.push_back({0.44 * std::cos(a), 4.55 + 0.44 * std::sin(a), 0});
  }
  drawWindow(s, h.face(ring), h.face(pane), facadeRect(h, -0.3, 4.55, 0.05, 5.1), srgb(0xf6f1e7),
             srgb(0x8ccfe8), srgb(0xd6f2fc));
  s.inked(trimShape(h), srgb(0xf6f1e7));
}

}  // namespace

void drawHouse(Sketch& s) {
  const Style& st = style();
  s.scene.description =
      "A solid cartoon house on a lawn in two-point perspective (after the paper's Fig. 9): the "
      "gable facade with its door and windows cracks first, then the side wall and the roof.";
  const HouseFrame h;
  drawLawnAndSky(s, h);
  s.keepBackground();
  s.paintedShadow(houseShadow(h), srgb(0x9aa6b8), 1.5);

  drawSide(s, h);
  drawRoof(s, h);
  drawFacade(s, h);
  const Shape front = unite(facadeShape(h), trimShape(h));
  const Shape whole =
      unite({front, sideWallShape(h), roofShape(h), eaveShape(h), chimneyFront(h), chimneySide(h)});
  s.line(whole, st.inkWidth);
  s.frontHalf(grow(front, 0.5 * st.inkWidth));
  s.backHalf(grow(whole, 0.5 * st.inkWidth));

  const double halfFov = std::atan(0.5 * s.frame.width / (kFocal * s.frame.unit));
  // A 6 m house takes seconds to fall and settle, so its cracks run fast, both halves at once
  // (the back half a quarter second behind), and it lets go after about a second.
  s.param("objectType", "Solid");
  s.impact(1, h.project({-0.9, 3.1, 0}), 0.15);
  s.impact(2, h.project({kHalfWidth, 2.0, -3.5}), 0.3);
  s.cameraParams(kHorizon, h.project({kHalfWidth, 0, 0}).y, 2 * halfFov * 180 / kPi,
                 kRidge + kTrim);
  s.param("thickness", 0.04, 3);
  s.param("backDepth", 0.55, 2);
  s.param("frontCellCount", "48");
  s.param("backCellCount", "40");
  s.param("frontDistribution", "Even");
  s.param("backDistribution", "Even");
  s.param("frontSeed", "11");
  s.param("backSeed", "12");
  s.crackParams(1.1, 0.02);
  s.backAfterDelay(0.25);
  // Pieces collide as their true (convex-part) shapes and no longer push apart at release, so
  // spin alone leaves walls and columns standing edge on edge: a burst twice the default
  // throws them off each other and the house comes down to a low pile (all at rest by frame 82).
  s.physicsParams({0.6, 2.5, 0.6, 0.25, 0.05, 0.1, 0.3});
  s.param("releaseSeed", "8");  // of those tried, the lowest pile
  s.scene.keyFrames = {0, 8, 14, 22, 26, 30, 38, 56, 108};
}

}  // namespace crackfx::demo
