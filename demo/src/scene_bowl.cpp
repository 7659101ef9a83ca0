// "bowl" (after the paper's Fig. 8): a hollow glazed bowl on a wooden floor, seen slightly from
// above. FH is the outer front wall below the rim (with the front lip); BH is the whole bowl
// silhouette, i.e. the inner back wall seen through the opening plus the part of it that the
// front wall hides, which the effect fills.
#include <algorithm>
#include <cmath>

#include "scene_kit.h"

namespace crackfx::demo {
namespace {

constexpr double kHorizon = 0.64;
constexpr double kRimY = 0.50;       // centre of the rim ellipse
constexpr double kRimRx = 0.30;      // rim half-width
constexpr double kRimRy = 0.085;     // rim half-height: seen about 16 degrees from above
constexpr double kBodyDepth = 0.27;  // rim centre to the bottom of the body
constexpr double kFloorY = 0.178;    // where the foot stands

void drawRoom(Sketch& s) {
  const Rgb wood = srgb(0xc98f5a), woodLine = srgb(0xa8743f), wall = srgb(0xeadcb9);
  floorAndWall(s, kHorizon, wood, wall);
  // Wallpaper stripes, then floor boards converging on the vanishing point in the middle.
  const Frame& f = s.frame;
  const Span stripes = spanOf(f.sceneLeft(), f.sceneRight(), 0.2);
  for (int i = stripes.first; i <= stripes.last; ++i) {
    s.fill(intersect(box({i * 0.2, 0.5 * (kHorizon + f.sceneTop() + 0.1)},
                         {0.05, 0.5 * (f.sceneTop() + 0.1 - kHorizon)}),
                     above(kHorizon)),
           srgb(0xe5d5b1));
  }
  // Boards run from near the vanishing point to just below the frame, widening as they come.
  // Board i passes through (0.5 i, -0.6); enough of them to reach the frame's sides.
  const V2 vanish{0, kHorizon};
  const double t1 = 0.12, t2 = (kHorizon - f.sceneBottom() + 0.05) / (kHorizon + 0.6);
  const double reach = std::max(-f.sceneLeft(), f.sceneRight()) / (0.5 * t1);
  for (int i = -int(reach) - 1; i <= int(reach) + 1; ++i) {
    const V2 end{i * 0.5, -0.6};
    s.fill(taperedCapsule(lerp(vanish, end, t1), 0.0008, lerp(vanish, end, t2),
                          0.0008 + 0.0037 * (t2 - t1) / (1 - t1)),
           woodLine);
  }
  s.line(below(kHorizon), style().inkWidth);
}

Shape bodyShape() {
  return intersect(ellipse({0, kRimY}, kRimRx, kBodyDepth), below(kRimY));
}

Shape footShape() {
  return unite(box({0, 0.225}, {0.105, 0.025}), ellipse({0, 0.200}, 0.105, 0.022));
}

// The bowl's horizontal section at height y: its front arc is an ellipse of the rim's aspect.
Shape sectionAt(double y) {
  const double v = (y - kRimY) / kBodyDepth;
  const double rx = kRimRx * std::sqrt(std::max(0.0, 1 - v * v));
  return ellipse({0, y}, rx, rx * kRimRy / kRimRx);
}

// Everything on or above the front arc of the section at height y.
Shape aboveSection(double y) {
  return unite(sectionAt(y), above(y));
}

void drawBand(Sketch& s, const Shape& body, const Shape& bodyShadow) {
  const Style& st = style();
  const double top = 0.425, bottom = 0.355, middle = 0.5 * (top + bottom);
  const Shape band = intersect(subtract(aboveSection(bottom), aboveSection(top)), body);
  s.tone(body, band, srgb(0xf4e8cc), st.inkWidth);
  s.tone(body, intersect(band, bodyShadow), srgb(0xd2c09c), st.inkWidth);
  // Dots around the band, foreshortened towards the sides.
  const double v = (middle - kRimY) / kBodyDepth;
  const double rx = kRimRx * std::sqrt(1 - v * v), ry = rx * kRimRy / kRimRx;
  const double kPi = 3.14159265358979;
  for (int i = 0; i < 11; ++i) {
    const double theta = kPi + (i + 0.5) * kPi / 11;
    const double squash = std::abs(std::sin(theta));
    if (squash < 0.35) continue;
    const V2 c{rx * std::cos(theta), middle + ry * std::sin(theta)};
    const Shape dot = ellipse(c, 0.014 * squash, 0.0145);
    s.tone(body, intersect(dot, band), srgb(0xd4503e), st.inkWidth);
    s.tone(body, intersect(intersect(dot, band), bodyShadow), srgb(0xa63b2e), st.inkWidth);
  }
  s.fill(intersect(outline(sectionAt(top), st.thinWidth), intersect(body, below(top))), st.ink);
  s.fill(intersect(outline(sectionAt(bottom), st.thinWidth), intersect(body, below(bottom))),
         st.ink);
}

void drawBowlBody(Sketch& s) {
  const Style& st = style();
  const Shape foot = footShape(), body = bodyShape();
  s.inked(foot, srgb(0x2f7597));
  s.tone(foot, shadeAway(foot, st.toLight, 0.05), srgb(0x225a79), st.inkWidth);

  s.inked(body, srgb(0x3f90b5));
  const Shape bodyShadow = shadeAway(body, st.toLight, 0.11);
  s.tone(body, bodyShadow, srgb(0x2c6b8d), st.inkWidth);
  s.tone(body, shadeAway(body, st.toLight, 0.035), srgb(0x22597a), st.inkWidth);
  s.tone(body, taperedCapsule({-0.225, 0.455}, 0.016, {-0.175, 0.31}, 0.008), srgb(0x8fcde3),
         st.inkWidth);
  drawBand(s, body, bodyShadow);
}

void drawRimAndInside(Sketch& s) {
  const Style& st = style();
  const Shape rim = ellipse({0, kRimY}, kRimRx, kRimRy);
  const Shape inside = ellipse({0, kRimY + 0.004}, kRimRx - 0.02, kRimRy - 0.013);
  s.inked(rim, srgb(0xf7eedb));
  s.inked(inside, srgb(0xe6d5b2), st.thinWidth);
  // The inner wall on the light's side is in the rim's shadow; the far wall catches the light.
  s.tone(inside, shadeAway(inside, {0.96, -0.28}, 0.13), srgb(0xc4ab80), st.thinWidth);
  s.tone(inside, ellipse({0.13, kRimY + 0.012}, 0.1, 0.03), srgb(0xf3e8d0), st.thinWidth);
}

}  // namespace

void drawBowl(Sketch& s) {
  const Style& st = style();
  DemoScene& scene = s.scene;
  scene.description =
      "A hollow glazed bowl with a dotted band on a wooden floor, seen slightly from above "
      "(after the paper's Fig. 8): the front wall cracks first, then the inner back wall.";

  drawRoom(s);
  s.keepBackground();
  s.paintedShadow(ellipse({0.06, kFloorY + 0.012}, 0.34, 0.062), srgb(0xb3a6c2), s.pixels(0.025));

  drawBowlBody(s);
  drawRimAndInside(s);
  const Shape foot = footShape(), body = bodyShape();
  const Shape silhouette = unite({foot, body, ellipse({0, kRimY}, kRimRx, kRimRy)});
  s.line(silhouette, st.inkWidth);

  const Shape inside = ellipse({0, kRimY + 0.004}, kRimRx - 0.02, kRimRy - 0.013);
  s.frontHalf(
      subtract(grow(unite(body, foot), 0.5 * st.inkWidth), grow(inside, -0.5 * st.thinWidth)));
  s.backHalf(grow(silhouette, 0.5 * st.inkWidth));

  // A 16 cm bowl: thin shards (a 5 mm wall) that fall in a few frames and scatter a little;
  // the crack phase gets the time, as in the paper's Fig. 8.
  s.param("objectType", "Hollow");
  s.impact(1, {-0.07, 0.34}, 0.25);
  s.cameraParams(kHorizon, kFloorY, 40.0, 0.16);
  s.param("thickness", 0.03, 3);
  s.param("backDepth", 0.6, 2);
  s.param("frontCellCount", "36");
  s.param("backCellCount", "28");
  s.centralFalloff("front", 0.25);
  s.param("backDistribution", "Even");
  s.param("frontSeed", "7");
  s.param("backSeed", "8");
  s.crackParams(0.5, 0.02);
  s.physicsParams({0.1, 0.5, 1.5, 0.1, 0.05, 0.5, 0.6});
  s.scene.keyFrames = {0, 12, 24, 40, 54, 56, 57, 59, 108};
}

}  // namespace crackfx::demo
