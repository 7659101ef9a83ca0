// "statue" (after the paper's Fig. 10): a sandstone statue of a cartoon hero, fists on hips, on
// a round plinth in a paved square. The arms make two closed loops, so the mattes have holes.
//
// A solid object shows almost nothing of its back, so: FH is everything the viewer sees of the
// statue - the figure and the plinth's sides - and BH is the whole silhouette plus the plinth's
// top face. The only visible part of BH is that top face around the feet; the rest of BH (the
// statue's back) lies behind FH, and the effect fills it from the top face's stone.
#include <cmath>
#include <vector>

#include "scene_kit.h"

namespace crackfx::demo {
namespace {

constexpr double kPi = 3.14159265358979;
constexpr double kHorizon = 0.42;
constexpr double kFloorY = 0.06;       // the plinth's bottom
constexpr double kFeetY = 0.31;        // centre of the plinth's top face: where the figure stands
constexpr double kPartWidth = 0.0048;  // ink between the figure's parts

struct Plinth {
  Shape base, baseTop, drum, cap, capTop;
};

// A slab of half-width rx between y1 (bottom, seen as an arc) and y2 (top), ry its ellipses.
Shape slab(double rx, double ry, double y1, double y2) {
  return unite(box({0, 0.5 * (y1 + y2)}, {rx, 0.5 * (y2 - y1)}), ellipse({0, y1}, rx, ry));
}

Plinth plinth() {
  const double ry = 0.042;
  const double baseBottom = kFloorY + ry, baseTop = baseBottom + 0.035;
  const double capTop = kFeetY, capBottom = capTop - 0.035;
  return {slab(0.205, ry, baseBottom, baseTop), ellipse({0, baseTop}, 0.205, ry),
          slab(0.172, 0.034, baseTop, capBottom + 0.01), slab(0.205, ry, capBottom, capTop),
          ellipse({0, capTop}, 0.205, ry)};
}

// The figure's parts, back to front.
struct Figure {
  std::vector<Shape> legs, feet;
  Shape hips, torso;
  std::vector<Shape> upperArms, forearms, fists;
  Shape neck, head, hair;
  std::vector<Shape> ears;
};

V2 at(double x, double y) {
  return {x, kFeetY + y};
}

Figure figure() {
  Figure f;
  for (double side : {-1.0, 1.0}) {
    f.legs.push_back(taperedCapsule(at(side * 0.045, 0.2), 0.044, at(side * 0.054, 0.045), 0.03));
    f.feet.push_back(box(at(side * 0.06, 0.018), {0.048, 0.02}, 0.018));
    f.upperArms.push_back(
        unite(circle(at(side * 0.128, 0.372), 0.042),
              taperedCapsule(at(side * 0.128, 0.372), 0.036, at(side * 0.218, 0.258), 0.028)));
    f.forearms.push_back(
        taperedCapsule(at(side * 0.218, 0.258), 0.028, at(side * 0.11, 0.206), 0.024));
    f.fists.push_back(circle(at(side * 0.102, 0.204), 0.032));
    f.ears.push_back(circle(at(side * 0.073, 0.49), 0.019));
  }
  f.hips = box(at(0, 0.205), {0.085, 0.045}, 0.03);
  f.torso =
      grow(polygon({at(-0.058, 0.21), at(0.058, 0.21), at(0.118, 0.37), at(-0.118, 0.37)}), 0.028);
  f.neck = capsule(at(0, 0.4), at(0, 0.44), 0.03);
  f.head = unite(circle(at(0, 0.5), 0.074), box(at(0, 0.468), {0.058, 0.042}, 0.036));
  // Hair over the crown with a curved hairline, and a quiff that sweeps up to the right.
  const Shape crown = subtract(intersect(circle(at(0, 0.502), 0.082), above(kFeetY + 0.508)),
                               ellipse(at(0.004, 0.486), 0.064, 0.05));
  f.hair = unite({crown, ellipse(at(-0.008, 0.566), 0.07, 0.03),
                  taperedCapsule(at(-0.035, 0.57), 0.032, at(0.058, 0.604), 0.013)});
  return f;
}

Shape silhouetteOf(const Figure& f) {
  std::vector<Shape> parts = {f.hips, f.torso, f.neck, f.head, f.hair};
  for (const auto* list : {&f.legs, &f.feet, &f.upperArms, &f.forearms, &f.fists, &f.ears}) {
    parts.insert(parts.end(), list->begin(), list->end());
  }
  return unite(parts);
}

Shape star(V2 centre, double outer, double inner) {
  std::vector<V2> points;
  for (int i = 0; i < 10; ++i) {
    const double a = kPi / 2 + i * kPi / 5;
    const double r = i % 2 ? inner : outer;
    points.push_back(centre + V2{r * std::cos(a), r * std::sin(a)});
  }
  return polygon(points);
}

void drawSquare(Sketch& s) {
  const Style& st = style();
  s.fill(above(kHorizon), srgb(0xa9daf2));
  s.fill(intersect(above(kHorizon), below(kHorizon + 0.1)), srgb(0xcbe9f7));
  std::vector<Shape> bushes;
  const Span row = spanOf(s.frame.sceneLeft(), s.frame.sceneRight(), 0.085);
  for (int i = row.first; i <= row.last; ++i) {
    bushes.push_back(circle({i * 0.085, kHorizon + 0.02 + 0.012 * (((i * 7) % 3 + 3) % 3)}, 0.06));
  }
  const Shape hedge = intersect(unite(bushes), above(kHorizon - 0.01));
  s.inked(hedge, srgb(0x6ea95a), st.thinWidth);
  s.tone(hedge, intersect(hedge, below(kHorizon + 0.03)), srgb(0x5a9149), st.thinWidth);
  s.fill(below(kHorizon), srgb(0xd9cfbc));
  s.line(below(kHorizon), st.thinWidth);
  // Paving slabs: rows every 3 m and joints every 2.5 m seen from 1.7 m up, out to 32 m.
  const double eye = 1.7, focal = 1.6, farZ = 32;
  const double nearZ = focal * eye / (kHorizon - s.frame.sceneBottom() + 0.05);  // below frame
  const Rgb joint = srgb(0xb9ad97);
  for (double z = 5 - 3 * std::ceil((5 - nearZ) / 3); z < farZ; z += 3) {
    const double y = kHorizon - focal * eye / z;
    s.fill(box({0, y},
               {2 * std::max(-s.frame.sceneLeft(), s.frame.sceneRight()), 0.0006 + 0.004 / z * 5}),
           joint);
  }
  const double halfWidth = std::max(-s.frame.sceneLeft(), s.frame.sceneRight());
  const Span joints = spanOf(-halfWidth * nearZ / focal, halfWidth * nearZ / focal, 2.5);
  for (int i = joints.first; i <= joints.last; ++i) {
    const double x = i * 2.5 + 1.25;
    const V2 far{focal * x / farZ, kHorizon - focal * eye / farZ};
    const V2 near{focal * x / nearZ, kHorizon - focal * eye / nearZ};
    s.fill(taperedCapsule(far, 0.0004, near, 0.0035), joint);
  }
}

void drawPlinth(Sketch& s, const Plinth& p) {
  const Style& st = style();
  const Rgb side = srgb(0xa9abbb), shade = srgb(0x8b8d9f), top = srgb(0xcfd1dc);
  const V2 light = st.toLight;
  s.inked(p.base, side, kPartWidth);
  s.tone(p.base, shadeAway(p.base, light, 0.12), shade, kPartWidth);
  s.inked(p.baseTop, top, kPartWidth);
  s.inked(p.drum, side, kPartWidth);
  s.tone(p.drum, shadeAway(p.drum, light, 0.1), shade, kPartWidth);
  // A plaque with engraved lines on the drum: texture for the fragments.
  const Shape plaque = box({-0.01, 0.5 * (kFloorY + kFeetY) + 0.005}, {0.085, 0.034}, 0.008);
  s.inked(plaque, srgb(0xc3c5d3), st.thinWidth);
  for (double dy : {0.012, -0.008}) {
    const double y = 0.5 * (kFloorY + kFeetY) + 0.005 + dy;
    s.fill(capsule({-0.06, y}, {0.04, y}, 0.0028), shade);
  }
  s.inked(p.cap, side, kPartWidth);
  s.tone(p.cap, shadeAway(p.cap, light, 0.1), shade, kPartWidth);
  s.inked(p.capTop, top, kPartWidth);
}

void stone(Sketch& s, const Shape& part, double shadeDepth) {
  s.inked(part, srgb(0xdcc69b), kPartWidth);
  s.tone(part, shadeAway(part, style().toLight, shadeDepth), srgb(0xb49a6d), kPartWidth);
}

void drawFace(Sketch& s) {
  const Style& st = style();
  for (double side : {-1.0, 1.0}) {
    // Closed, confident eyes and bold brows, as statues are carved.
    const V2 eye = at(side * 0.029, 0.497);
    s.fill(intersect(outline(circle(eye, 0.014), st.thinWidth), below(eye.y - 0.002)), st.ink);
    s.fill(capsule(at(side * 0.016, 0.521), at(side * 0.046, 0.527), 0.0058), st.ink);
  }
  const V2 nose = at(0.004, 0.479);
  s.fill(intersect(outline(circle(nose, 0.01), st.thinWidth), below(nose.y - 0.002)), st.ink);
  const V2 mouth = at(0.004, 0.478);
  s.fill(intersect(outline(circle(mouth, 0.03), st.thinWidth), below(mouth.y - 0.02)), st.ink);
}

void drawFigure(Sketch& s, const Figure& f) {
  const Style& st = style();
  for (const Shape& leg : f.legs) stone(s, leg, 0.045);
  for (const Shape& foot : f.feet) stone(s, foot, 0.025);
  stone(s, f.hips, 0.05);
  stone(s, f.torso, 0.08);
  s.tone(f.torso, star(at(0, 0.305), 0.046, 0.019), srgb(0xeedfbd), kPartWidth);
  s.line(star(at(0, 0.305), 0.046, 0.019), st.thinWidth);
  const Shape belt = intersect(unite(f.hips, f.torso), box(at(0, 0.222), {1, 0.014}));
  s.tone(unite(f.hips, f.torso), belt, srgb(0xb89f74), kPartWidth);
  s.inked(box(at(0, 0.222), {0.02, 0.016}, 0.004), srgb(0xeedfbd), st.thinWidth);
  for (std::size_t i = 0; i < f.upperArms.size(); ++i) {
    stone(s, f.upperArms[i], 0.04);
    stone(s, f.forearms[i], 0.03);
    stone(s, f.fists[i], 0.035);
  }
  stone(s, f.neck, 0.03);
  for (const Shape& ear : f.ears) stone(s, ear, 0.015);
  stone(s, f.head, 0.06);
  stone(s, f.hair, 0.03);
  drawFace(s);
}

}  // namespace

void drawStatue(Sketch& s) {
  const Style& st = style();
  s.scene.description =
      "A sandstone statue of a cartoon hero, fists on hips, on a round plinth in a paved square "
      "(after the paper's Fig. 10): the arms make two closed loops, holes in the mattes.";
  drawSquare(s);
  s.keepBackground();
  s.paintedShadow(ellipse({0.08, kFloorY + 0.012}, 0.3, 0.05), srgb(0xa7a2b8), s.pixels(0.02));

  const Plinth p = plinth();
  const Figure f = figure();
  drawPlinth(s, p);
  drawFigure(s, f);
  const Shape body = silhouetteOf(f);
  const Shape whole = unite({body, p.base, p.baseTop, p.drum, p.cap, p.capTop});
  s.line(whole, st.inkWidth);

  const double h = 0.5 * st.inkWidth;
  s.frontHalf(unite(grow(unite({body, p.base, p.baseTop, p.drum}), h),
                    subtract(grow(p.cap, h), grow(p.capTop, -0.5 * kPartWidth))));
  s.backHalf(grow(whole, h));

  // A 2.4 m sandstone statue: pieces that grip (no bounce, high friction) and, as slabs 11 cm
  // thick (thicker ones tumbled like dice and spread the pile across the frame), come to lie
  // flat near the plinth; the back half cracks a third of a second behind the front.
  s.param("objectType", "Solid");
  s.impact(1, at(-0.02, 0.33), 0.2);
  s.cameraParams(kHorizon, kFloorY, 45.0, 2.4);
  s.param("thickness", 0.03, 3);
  s.param("backDepth", 0.3, 2);
  s.param("frontCellCount", "60");
  s.param("backCellCount", "24");
  s.centralFalloff("front", 0.3);
  s.param("backDistribution", "Even");
  s.param("frontSeed", "3");
  s.param("backSeed", "4");
  s.crackParams(1.0, 0.02);
  s.backAfterDelay(0.3);
  s.physicsParams({0.1, 0.5, 2.0, 0.0, 0.05, 0.5, 0.3});
  s.param("releaseSeed", "6");  // of those tried, the pile that settles soonest
  s.scene.keyFrames = {0, 8, 14, 24, 30, 33, 38, 50, 108};
}

}  // namespace crackfx::demo
