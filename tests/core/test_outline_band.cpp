// The drawn outline band: ink outside the mattes found with its known width and soft rim, for
// mattes traced at the middle, inside or outside of the line, soft or hard; a handle's hole keeps
// its background; ink in a pocket between two parts is taken; light ink on a dark ground too; a
// painted shadow is not ink; the fill carries no ink into the hole; a line in a colour between
// the sides is found too; an airbrushed edge with no line is taken with the object's share of
// each pixel.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <string>

#include "crackfx/layers.h"
#include "layers/outline_band.h"

namespace crackfx {
namespace {

using Rgb = std::array<float, 3>;
const Rgb kSky = {0.45f, 0.62f, 0.9f};
const Rgb kGround = {0.25f, 0.5f, 0.18f};
const Rgb kBody = {0.85f, 0.45f, 0.2f};
const Rgb kInk = {0.015f, 0.012f, 0.02f};
constexpr int kHorizon = 40;  // rows below it are ground

// Signed distance to a shape's edge, in pixels, negative inside.
using Distance = std::function<double(double, double)>;

Distance discAt(double cx, double cy, double r) {
  return [=](double x, double y) { return std::hypot(x - cx, y - cy) - r; };
}
// A ring, as a mug's handle: the hole inside r0 shows the background.
Distance ringAt(double cx, double cy, double r0, double r1) {
  return [=](double x, double y) {
    const double d = std::hypot(x - cx, y - cy);
    return std::max(d - r1, r0 - d);
  };
}

struct Drawing {
  Image plate, clean, matte, shadow;
};

struct Style {
  double ink = 4.0;     // the line's width, centred on the shape's edge
  double traced = 0.0;  // where the matte runs: 0 the line's middle, -ink/2 inside, +ink/2 out
  bool hardMatte = false;
  Rgb body = kBody;
  Rgb inkColour = kInk;
  bool night = false;  // a dark sky over dark ground instead of kSky over kGround
  // A painted shadow: ground darkened to this share below the object, 0: none.
  double shadowShare = 0.0;
  // An airbrushed edge instead of a line (ink 0): the body fades out over this many pixels,
  // centred on the shape's edge; 0: a sharp edge.
  double airbrush = 0.0;
  double horizon = kHorizon;  // rows below it are ground (a fraction: its row antialiased)
};

// The body's share of a point `dist` from the shape's edge: a smooth ramp when airbrushed.
double bodyShare(double dist, const Style& s) {
  if (s.airbrush <= 0) return dist < 0 ? 1.0 : 0.0;
  const double t = std::clamp(0.5 - dist / s.airbrush, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

Rgb backgroundAt(double x, double y, const Style& s, double cx) {
  Rgb c = y < s.horizon ? kGround : kSky;
  if (s.night) c = y < s.horizon ? Rgb{0.02f, 0.025f, 0.04f} : Rgb{0.01f, 0.012f, 0.03f};
  const bool shadowed =
      s.shadowShare > 0 && y < kHorizon && y > kHorizon - 12 && std::fabs(x - cx) < 30 && y >= 0;
  if (shadowed) {
    for (float& v : c) v *= float(s.shadowShare);
  }
  return c;
}

// A cartoon plate at 4x4 samples a pixel: the background (sky over ground), the object's body,
// its ink line; the clean background beside it, and the matte traced where `style` says.
Drawing draw(const Distance& sd, const Style& s, int w = 96, int h = 80, double cx = 48) {
  Drawing d;
  d.plate = Image(w, h, 4, 1.0f);
  d.clean = Image(w, h, 4, 1.0f);
  d.matte = Image(w, h, 1);
  if (s.shadowShare > 0) d.shadow = Image(w, h, 1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      Rgb plate{0, 0, 0}, clean{0, 0, 0};
      int inMatte = 0, inShadow = 0;
      for (int k = 0; k < 16; ++k) {
        const double px = x + (k % 4 + 0.5) / 4, py = y + (k / 4 + 0.5) / 4;
        const double dist = sd(px, py);
        const Rgb bg = backgroundAt(px, py, s, cx);
        const double body = bodyShare(dist, s);
        const bool ink = s.ink > 0 && std::fabs(dist) <= s.ink / 2;
        for (int i = 0; i < 3; ++i) {
          const double c = ink ? s.inkColour[i] : body * s.body[i] + (1 - body) * bg[i];
          plate[i] += float(c / 16);
          clean[i] += bg[i] / 16;
        }
        inMatte += dist <= s.traced ? 1 : 0;
        inShadow += bg[0] < backgroundAt(px, py, Style{}, cx)[0] ? 1 : 0;
      }
      std::copy(plate.begin(), plate.end(), d.plate.at(x, y));
      std::copy(clean.begin(), clean.end(), d.clean.at(x, y));
      const bool centreIn = sd(x + 0.5, y + 0.5) <= s.traced;
      d.matte.at(x, y)[0] = s.hardMatte ? (centreIn ? 1.0f : 0.0f) : inMatte / 16.0f;
      if (!d.shadow.empty()) d.shadow.at(x, y)[0] = inShadow / 16.0f;
    }
  }
  return d;
}

// Outline parameters for `pixels` image pixels of band (at render scale 1).
InkOutlineParams outlineOf(double pixels, OutlineMode mode = OutlineMode::Auto) {
  InkOutlineParams p;
  p.mode = mode;
  p.width = pixels;  // canonical = image pixels at render scale 1
  return p;
}

detail::OutlineBand bandOf(const Drawing& d, const InkOutlineParams& p, int threads = 1) {
  return detail::findOutlineBand(d.plate, d.matte, Image(), d.shadow, p, threads);
}

// The ink's share of the samples of pixel (x, y); `withBody`: the body's and the ink's.
double inkShareOf(const Distance& sd, const Style& s, int x, int y, bool withBody = false) {
  int ink = 0;
  for (int k = 0; k < 16; ++k) {
    const double d = sd(x + (k % 4 + 0.5) / 4, y + (k / 4 + 0.5) / 4);
    ink += std::fabs(d) <= s.ink / 2 || (withBody && d < 0) ? 1 : 0;
  }
  return ink / 16.0;
}

TEST(OutlineBand, AHardLineOfKnownWidthIsFoundExactly) {
  // A square with a 4-pixel line on pixel boundaries, the matte traced at its middle: the band
  // is the 2 pixels of line outside the matte, all of them and nothing else.
  const Distance square = [](double x, double y) {
    return std::max(std::fabs(x - 48.0), std::fabs(y - 40.0)) - 20.0;
  };
  Style s;
  s.hardMatte = true;
  const Drawing d = draw(square, s);
  const detail::OutlineBand band = bandOf(d, outlineOf(6));
  ASSERT_FALSE(band.coverage.empty());
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 96; ++x) {
      const double out = std::max(std::fabs(x + 0.5 - 48.0), std::fabs(y + 0.5 - 40.0));
      const float expected = out > 20 && out < 22 ? 1.0f : 0.0f;
      ASSERT_EQ(band.coverage.at(x, y)[0], expected) << x << "," << y;
    }
  }
}

// An object cut by the frame's left edge in a thick line: where the line runs off the frame,
// the way out from the matte leaves the frame within the ink, and the background is found
// along the frame's edge instead. Every pixel of ink outside the matte is in the band (found
// without it: the rows where the line meets the edge slantwise, whose ink the fill then drew
// across the hole).
TEST(OutlineBand, AThickLineRunningOffTheFrameIsTakenToTheFramesEdge) {
  for (double cy : {40.0, 37.3}) {
    const Distance disc = discAt(4.0, cy, 26.0);
    Style s;
    s.ink = 10;
    s.hardMatte = true;
    const Drawing d = draw(disc, s);
    const detail::OutlineBand band = bandOf(d, outlineOf(6));
    ASSERT_FALSE(band.coverage.empty());
    int inked = 0;
    for (int y = 0; y < 80; ++y) {
      for (int x = 0; x < 96; ++x) {
        if (d.matte.at(x, y)[0] > 0 || inkShareOf(disc, s, x, y) < 1.0) continue;
        ++inked;
        EXPECT_GT(band.coverage.at(x, y)[0], 0.99f) << x << "," << y << " (cy " << cy << ")";
      }
    }
    EXPECT_GT(inked, 100);
  }
}

TEST(OutlineBand, TheOuterRimGetsTheInkShareOfItsColour) {
  const Distance disc = discAt(48.3, 41.7, 22.4);
  for (double traced : {0.0, -1.5}) {
    Style s;
    s.ink = 3.0;
    s.traced = traced;
    const Drawing d = draw(disc, s);
    const detail::OutlineBand band = bandOf(d, outlineOf(6));
    double worst = 0;
    int rim = 0;
    for (int y = 0; y < 80; ++y) {
      for (int x = 0; x < 96; ++x) {
        if (d.matte.at(x, y)[0] >= 0.5f) continue;
        const double expected = inkShareOf(disc, s, x, y, true);
        worst = std::max(worst, std::fabs(band.coverage.at(x, y)[0] - expected));
        rim += expected > 0.1 && expected < 0.9 ? 1 : 0;
      }
    }
    EXPECT_GT(rim, 50) << "traced at " << traced;
    EXPECT_LT(worst, 0.05) << "traced at " << traced;
  }
}

// A line 0.6 pixels wide (a 3-pixel line at 1080 lines seen at 216), traced at its middle, puts
// no pixel outside the matte more than half ink: its antialiased matte pixels show the ink, and
// the band still takes the ink's share of the pixels beyond them, as a wider line's band does.
TEST(OutlineBand, ALineThinnerThanAPixelStillGivesItsShare) {
  const Distance disc = discAt(48.3, 41.7, 22.4);
  Style s;
  s.ink = 0.6;
  const Drawing d = draw(disc, s);
  const detail::OutlineBand band = bandOf(d, outlineOf(3));
  ASSERT_FALSE(band.coverage.empty());
  double added = 0, inkOutside = 0;
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 96; ++x) {
      const double u = d.matte.at(x, y)[0];
      added += std::max(0.0, band.coverage.at(x, y)[0] - u);
      inkOutside += std::max(0.0, inkShareOf(disc, s, x, y, true) - u);
    }
  }
  ASSERT_GT(inkOutside, 30.0);  // the line's outer half: 0.3 pixels round the disc
  EXPECT_NEAR(added, inkOutside, 0.12 * inkOutside);
}

TEST(OutlineBand, AMatteTracedOutsideTheLineHasNoBand) {
  Style s;
  s.traced = s.ink / 2 + 0.5;
  const Drawing d = draw(discAt(48, 40, 22), s);
  const detail::OutlineBand band = bandOf(d, outlineOf(6));
  double total = 0;
  for (float v : band.coverage.pixels) total += v;
  EXPECT_LT(total, 1.0);
}

TEST(OutlineBand, ADarkObjectsDarkerInkIsFound) {
  Style s;
  s.body = {0.06f, 0.05f, 0.07f};  // darker than both bands, lighter than the ink
  const Distance disc = discAt(48, 40, 22);
  const Drawing d = draw(disc, s);
  const detail::OutlineBand band = bandOf(d, outlineOf(6));
  // Every pixel of the line outside the matte, with at least half its area ink, is taken.
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 96; ++x) {
      if (d.matte.at(x, y)[0] >= 0.5f || inkShareOf(disc, s, x, y) < 0.5) continue;
      EXPECT_GT(band.coverage.at(x, y)[0], 0.4f) << x << "," << y;
    }
  }
}

// The handle: the line around the hole belongs to the object, the background seen through the
// hole stays known (the fill keeps it bit for bit).
TEST(OutlineBand, AHandlesHoleKeepsItsBackgroundAndLosesItsRim) {
  Style s;
  const Distance handle = ringAt(48, 44, 12, 26);
  const Drawing d = draw(handle, s);
  LayerInputs in;
  in.plate = &d.plate;
  in.frontMatte = &d.matte;
  in.outline = outlineOf(6);
  Layers l;
  ASSERT_TRUE(buildLayers(in, l).ok());
  // The rim of the hole (radius 12 minus the line's outer half) is in the matte now.
  EXPECT_EQ(l.matte[kFrontLayer].at(48 + 10, 44)[0], 1.0f);
  EXPECT_EQ(l.matte[kFrontLayer].at(48 - 11, 44)[0], 1.0f);
  // The hole's middle is no band, and the clean background there is the plate's own.
  for (int y = 40; y < 48; ++y) {
    for (int x = 44; x < 52; ++x) {
      EXPECT_EQ(l.outline.at(x, y)[0], 0.0f);
      EXPECT_EQ(std::memcmp(l.backgroundAt(d.plate, x, y), d.plate.at(x, y), 4 * sizeof(float)), 0);
    }
  }
}

// Summed RGB difference of the filled background from the clean one, worst over the frame.
float worstFillError(const Layers& l, const Drawing& d) {
  float worst = 0;
  for (int y = 0; y < d.plate.height; ++y) {
    for (int x = 0; x < d.plate.width; ++x) {
      const float* b = l.backgroundAt(d.plate, x, y);
      float e = 0;
      for (int c = 0; c < 3; ++c) e += std::fabs(b[c] - d.clean.at(x, y)[c]);
      worst = std::max(worst, e);
    }
  }
  return worst;
}

Layers texturedLayers(const Drawing& d, const InkOutlineParams& p) {
  LayerInputs in;
  in.plate = &d.plate;
  in.frontMatte = &d.matte;
  in.shadowMatte = d.shadow.empty() ? nullptr : &d.shadow;
  in.outline = p;
  Layers l;
  EXPECT_TRUE(buildLayers(in, l).ok());
  return l;
}

// With the band the fill carries nothing of the object into the hole; with the outline off it
// carries at least `without` (summed RGB): the failure the band mends.
void expectTheBandMendsTheFill(const Drawing& d, double width, float without,
                               const std::string& what) {
  EXPECT_LT(worstFillError(texturedLayers(d, outlineOf(width)), d), 0.06f) << what;
  InkOutlineParams off = outlineOf(width);
  off.mode = OutlineMode::Off;
  EXPECT_GT(worstFillError(texturedLayers(d, off), d), without) << what;
}

// Light ink on a dark ground (chalk on a night sky): lighter than both sides, found the same way.
TEST(OutlineBand, LightInkOnADarkGroundIsFound) {
  Style s;
  s.night = true;
  s.body = {0.3f, 0.4f, 0.55f};
  s.inkColour = {0.95f, 0.9f, 0.75f};
  const Distance disc = discAt(48.3, 41.7, 22.4);
  const Drawing d = draw(disc, s);
  const detail::OutlineBand band = bandOf(d, outlineOf(6));
  ASSERT_FALSE(band.coverage.empty());
  double worst = 0;
  int inked = 0;
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 96; ++x) {
      if (d.matte.at(x, y)[0] >= 0.5f) continue;
      const double expected = inkShareOf(disc, s, x, y, true);
      worst = std::max(worst, std::fabs(band.coverage.at(x, y)[0] - expected));
      inked += expected > 0.5 ? 1 : 0;
    }
  }
  EXPECT_GT(inked, 100);
  EXPECT_LT(worst, 0.05);
  const Layers l = texturedLayers(d, outlineOf(6));
  EXPECT_LT(worstFillError(l, d), 0.06f);
}

TEST(OutlineBand, TheFillCarriesNoInkIntoTheHole) {
  for (double traced : {0.0, -2.0}) {
    for (bool hard : {false, true}) {
      Style s;
      s.traced = traced;
      s.hardMatte = hard;
      const Drawing d = draw(discAt(48.4, 38.6, 21), s);
      const Layers l = texturedLayers(d, outlineOf(6));
      // Sky over ground with a horizon through the hole: the rows continue, exactly but at
      // the horizon's own antialiased row.
      EXPECT_LT(worstFillError(l, d), 0.06f) << "traced " << traced << " hard " << hard;
    }
  }
}

// The worst difference over the pixels not wholly in the matte between the object's share the
// mattes and the band take (the larger of the two) and its true share of body and ink, and the
// number of pixels of body alone outside the matte.
struct Taken {
  double worst = 0;
  int bodyOutside = 0;
};
Taken takenAgainstDrawn(const Distance& sd, const Style& s, const Drawing& d,
                        const detail::OutlineBand& band) {
  Taken t;
  for (int y = 0; y < d.plate.height; ++y) {
    for (int x = 0; x < d.plate.width; ++x) {
      const float u = d.matte.at(x, y)[0];
      if (u >= 1.0f) continue;
      const double expected = inkShareOf(sd, s, x, y, true);
      const double taken = std::max(u, band.coverage.at(x, y)[0]);
      t.worst = std::max(t.worst, std::fabs(taken - expected));
      t.bodyOutside += u < 0.5f && expected > 0.99 && inkShareOf(sd, s, x, y) < 0.01 ? 1 : 0;
    }
  }
  return t;
}

// A matte traced 1 to 6 pixels within the line's inner edge (at 1080 lines, with the default
// width) leaves a strip of the body outside it, then the line: the band takes the strip and the
// line (each pixel's share of body and ink, its outer rim with the ink's share), so the fill
// carries neither into the hole.
TEST(OutlineBand, AMatteTracedInsideTheLineTakesTheFillOutsideItAndTheLine) {
  const Distance disc = discAt(48.3, 41.7, 22.4);
  for (bool hard : {false, true}) {
    for (double gap : {1.0, 2.5, 4.0, 6.0}) {
      Style s;
      s.ink = 3.0;
      s.traced = -s.ink / 2 - gap;
      s.hardMatte = hard;
      const Drawing d = draw(disc, s);
      const std::string what = "gap " + std::to_string(gap) + (hard ? " hard" : " soft");
      const detail::OutlineBand band = bandOf(d, outlineOf(10));
      ASSERT_FALSE(band.coverage.empty()) << what;
      const Taken t = takenAgainstDrawn(disc, s, d, band);
      EXPECT_GT(t.bodyOutside, gap > 2 ? 200 : 20) << what;
      EXPECT_LT(t.worst, 0.05) << what;
      EXPECT_LT(worstFillError(texturedLayers(d, outlineOf(10)), d), 0.06f) << what;
    }
  }
}

// Traced inside, a matte splits where the object narrows (two discs joined by a neck 8 px
// thick and 3 px long, its box running on into both discs so that no seam is drawn: islands
// 12 px apart, within the width): the neck's fill between the two islands is the object's too.
TEST(OutlineBand, AMatteTracedInsideThatSplitsAtANeckTakesTheNeck) {
  const Distance a = discAt(30.8, 40.2, 16), b = discAt(65.8, 40.2, 16);
  const Distance dumbbell = [&](double x, double y) {
    const double neck = std::max(std::fabs(y - 40.2) - 4.0, std::fabs(x - 48.3) - 8.0);
    return std::min({a(x, y), b(x, y), neck});
  };
  for (bool hard : {false, true}) {
    Style s;
    s.ink = 3.0;
    s.traced = -s.ink / 2 - 3.0;  // the neck's matte: 8 - 2 x 4.5 px thick, none
    s.hardMatte = hard;
    const Drawing d = draw(dumbbell, s);
    ASSERT_EQ(d.matte.at(48, 40)[0], 0.0f);
    const detail::OutlineBand band = bandOf(d, outlineOf(10));
    ASSERT_FALSE(band.coverage.empty());
    int neck = 0;  // pixels of body alone outside the matte between the islands, all taken
    for (int y = 37; y < 44; ++y) {
      for (int x = 44; x < 53; ++x) {
        if (d.matte.at(x, y)[0] > 0.0f || inkShareOf(dumbbell, s, x, y, true) < 1.0) continue;
        if (inkShareOf(dumbbell, s, x, y) > 0.0) continue;
        EXPECT_EQ(band.coverage.at(x, y)[0], 1.0f) << x << "," << y << (hard ? " hard" : " soft");
        ++neck;
      }
    }
    EXPECT_GT(neck, 20);
  }
}

// The search for ink beyond a strip of the body's colour outside the matte crosses nothing but
// that colour (and its mix with the ink): a dark line of the background a little way out (a
// board's edge), beyond a body drawn with no line or beyond the object's own line, is not taken.
TEST(OutlineBand, ADarkLineOfTheBackgroundBeyondTheObjectIsNotTaken) {
  const Distance disc = discAt(48.3, 41.7, 22.4);
  // The background's line (a board's edge): 2 px wide, upright, 4 to 6 px beyond the disc.
  const Distance beyond = [](double x, double) { return x - (48.3 + 22.4 + 5.0); };
  Style line;
  line.ink = 2.0;
  for (double ink : {0.0, 3.0}) {
    Style s;
    s.ink = ink;
    s.traced = ink > 0 ? 0.0 : -3.0;
    Drawing d = draw(disc, s);
    for (int y = 0; y < 80; ++y) {
      for (int x = 0; x < 96; ++x) {
        const double share = inkShareOf(beyond, line, x, y);
        float* p = d.plate.at(x, y);
        for (int c = 0; c < 3; ++c) p[c] = float(share * kInk[c] + (1 - share) * p[c]);
      }
    }
    const detail::OutlineBand band = bandOf(d, outlineOf(10));
    double worst = 0;
    for (int y = 0; y < 80 && !band.coverage.empty(); ++y) {
      for (int x = 0; x < 96; ++x) {
        if (inkShareOf(disc, s, x, y, true) > 0.0) continue;  // the object's own pixels
        worst = std::max(worst, double(band.coverage.at(x, y)[0]));
      }
    }
    EXPECT_LT(worst, 0.05) << "ink " << ink;
  }
}

// Where two parts meet (a handle on a body), the wedge between them narrows below the ink's
// width: there the outline fills it, and no background lies beyond it before the object again.
// Left out of the band, the wedge's ink would be the background the rows beside it continue.
TEST(OutlineBand, InkInAPocketBetweenTwoPartsIsTaken) {
  // A mug's body and its handle, a ring that leaves the body's side at a sharp angle.
  const Distance body = [](double x, double y) {
    return std::max(std::fabs(x - 45.3) - 25, std::fabs(y - 70.4) - 60);
  };
  const Distance handle = ringAt(79.3, 70.4, 22, 40);
  const Distance mug = [=](double x, double y) { return std::min(body(x, y), handle(x, y)); };
  for (bool hard : {false, true}) {
    Style s;
    s.ink = 8;
    s.hardMatte = hard;
    const Drawing d = draw(mug, s, 150, 145, 60);
    const Layers l = texturedLayers(d, outlineOf(10));
    EXPECT_LT(worstFillError(l, d), 0.06f) << "hard " << hard;
  }
}

TEST(OutlineBand, WithTheOutlineOffTheFillLeavesTheLineOutsideTheMatte) {
  const Drawing d = draw(discAt(48.4, 38.6, 21), Style{});
  InkOutlineParams off;
  off.mode = OutlineMode::Off;
  const Layers l = texturedLayers(d, off);
  EXPECT_GT(worstFillError(l, d), 0.3f);  // the failure the band is there to mend
}

TEST(OutlineBand, APaintedShadowBesideTheObjectIsNotInk) {
  Style s;
  s.shadowShare = 0.35;
  // The object stands on the ground, its bottom in the painted shadow.
  const Distance disc = discAt(48, 50, 22);
  const Drawing d = draw(disc, s);
  const detail::OutlineBand band = bandOf(d, outlineOf(8));
  int shadowTaken = 0, inkMissed = 0;
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 96; ++x) {
      if (d.matte.at(x, y)[0] >= 0.5f) continue;
      const double ink = inkShareOf(disc, s, x, y);
      const float a = band.coverage.at(x, y)[0];
      if (ink == 0 && a > 0) ++shadowTaken;
      if (ink >= 0.5 && a < 0.4f) ++inkMissed;
    }
  }
  EXPECT_EQ(shadowTaken, 0);
  EXPECT_EQ(inkMissed, 0);
  // And the fill restores the shadowless ground (the clean background) around the object.
  const Layers l = texturedLayers(d, outlineOf(8));
  Drawing unshadowed = d;
  unshadowed.clean = draw(disc, Style{}).clean;
  EXPECT_LT(worstFillError(l, unshadowed), 0.06f);
}

// A line in a colour between the two sides, neither darker nor lighter than both (an orange
// line round a dark plum, over sky and ground): it is found as the line along the matte's edge
// inside, and the fill carries none of it into the hole. (A colour that is nearly a mix of the
// fill and the background is taken for a soft edge: its share of the object instead.)
TEST(OutlineBand, ALineInAColourBetweenTheSidesIsFound) {
  const Distance disc = discAt(48.4, 38.6, 21);
  for (bool hard : {false, true}) {
    Style s;
    s.ink = 6;
    s.hardMatte = hard;
    s.body = {0.07f, 0.014f, 0.08f};
    s.inkColour = {0.75f, 0.3f, 0.1f};
    const Drawing d = draw(disc, s);
    const detail::OutlineBand band = bandOf(d, outlineOf(8));
    int inked = 0, missed = 0;
    for (int y = 0; y < 80; ++y) {
      for (int x = 0; x < 96; ++x) {
        if (d.matte.at(x, y)[0] >= 0.5f || inkShareOf(disc, s, x, y) < 0.9) continue;
        ++inked;
        missed += band.coverage.at(x, y)[0] < 0.9f ? 1 : 0;
      }
    }
    EXPECT_GT(inked, 100) << "hard " << hard;
    EXPECT_EQ(missed, 0) << "hard " << hard;
    expectTheBandMendsTheFill(d, 8, 0.3f, hard ? "hard" : "soft");
  }
}

// No line, an edge airbrushed over 8 pixels and the matte at its middle: the half of the ramp
// outside the matte holds the body's colour. Left there, the rows would carry it across the
// hole; the band takes it, the body's share of each pixel, and the fill leaves none of it.
TEST(OutlineBand, AnAirbrushedEdgeIsTakenWithTheObjectsShare) {
  const Distance disc = discAt(48.4, 38.6, 21);
  for (bool hard : {false, true}) {
    Style s;
    s.ink = 0;
    s.airbrush = 8;
    s.hardMatte = hard;
    const Drawing d = draw(disc, s);
    const detail::OutlineBand band = bandOf(d, outlineOf(6));
    ASSERT_FALSE(band.coverage.empty());
    double worst = 0;
    int rim = 0;
    for (int y = 0; y < 80; ++y) {
      for (int x = 0; x < 96; ++x) {
        const double dist = disc(x + 0.5, y + 0.5);
        if (d.matte.at(x, y)[0] >= 0.5f || dist > 3.5) continue;
        double expected = 0;  // the body's share of the pixel's 16 samples
        for (int k = 0; k < 16; ++k) {
          expected += bodyShare(disc(x + (k % 4 + 0.5) / 4, y + (k / 4 + 0.5) / 4), s) / 16;
        }
        worst = std::max(worst, std::fabs(band.coverage.at(x, y)[0] - expected));
        rim += expected > 0.1 ? 1 : 0;
      }
    }
    EXPECT_GT(rim, 200) << "hard " << hard;
    // The object's colour is estimated from the pixels inside (the ramp's inner half is a mix
    // too), the background's from those beyond the ramp: a share, to about a seventh.
    EXPECT_LT(worst, 0.15) << "hard " << hard;
    expectTheBandMendsTheFill(d, 6, 0.15f, hard ? "hard" : "soft");
  }
}

// A band of the background beside the object, antialiased across a row (a horizon), does not
// fade away from the object: it is not taken for a soft edge.
TEST(OutlineBand, AnAntialiasedHorizonBesideASharpEdgeIsNotASoftEdge) {
  Style s;
  s.ink = 0;
  s.horizon = kHorizon + 0.5;  // row kHorizon half ground, half sky
  const Distance disc = discAt(48.4, kHorizon + 6.3, 21);
  const Drawing d = draw(disc, s);
  const detail::OutlineBand band = bandOf(d, outlineOf(6));
  for (int x = 0; x < 96; ++x) {
    if (disc(x + 0.5, kHorizon + 0.5) > 2.0) {
      EXPECT_EQ(band.coverage.at(x, kHorizon)[0], 0.0f) << x;
    }
  }
}

TEST(OutlineBand, OffGivesTheMattesAsGiven) {
  const Drawing d = draw(discAt(48, 40, 22), Style{});
  LayerInputs in;
  in.plate = &d.plate;
  in.frontMatte = &d.matte;
  in.outline.mode = OutlineMode::Off;
  Layers l;
  ASSERT_TRUE(buildLayers(in, l).ok());
  EXPECT_TRUE(l.outline.empty());
  EXPECT_EQ(l.matte[kFrontLayer].pixels, d.matte.pixels);
}

TEST(OutlineBand, FixedWidthTakesEveryPixelWithinIt) {
  const Drawing d = draw(discAt(48, 40, 22), Style{});
  const detail::OutlineBand band = bandOf(d, outlineOf(3, OutlineMode::Fixed));
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 96; ++x) {
      if (d.matte.at(x, y)[0] >= 0.5f) continue;
      const double out = std::hypot(x + 0.5 - 48, y + 0.5 - 40) - 22;
      const float a = band.coverage.at(x, y)[0];
      if (out < 2.0) {
        EXPECT_EQ(a, 1.0f) << x << "," << y;
      } else if (out > 5.0) {
        EXPECT_EQ(a, 0.0f) << x << "," << y;
      }
    }
  }
}

TEST(OutlineBand, TheBandGoesToTheHalfItBorders) {
  // A bowl: BH the whole ellipse, FH its lower part; the line below goes to both, the line
  // around the rim above to the back half alone.
  const Distance bowl = [](double x, double y) {
    const double ex = (x - 48) / 30, ey = (y - 40) / 24;
    return (std::sqrt(ex * ex + ey * ey) - 1.0) * 24;
  };
  const Drawing d = draw(bowl, Style{});
  Image front = d.matte;
  for (int y = 40; y < 80; ++y) {
    for (int x = 0; x < 96; ++x) front.at(x, y)[0] = 0.0f;
  }
  Image back = d.matte;
  detail::OutlineBand band =
      detail::findOutlineBand(d.plate, front, back, Image(), outlineOf(6), 1);
  detail::addOutlineBand(band, front, back, 1);
  EXPECT_EQ(front.at(48, 15)[0], 1.0f);  // the line below the bowl: the front half's
  EXPECT_EQ(back.at(48, 15)[0], 1.0f);
  EXPECT_EQ(front.at(48, 65)[0], 0.0f);  // the line above it: the back half's alone
  EXPECT_EQ(back.at(48, 65)[0], 1.0f);
}

TEST(OutlineBand, TheBandDoesNotDependOnTheThreadCount) {
  Style s;
  s.ink = 3.3;
  const Drawing d = draw(ringAt(47.2, 41.9, 9.5, 27.3), s);
  const detail::OutlineBand one = bandOf(d, outlineOf(6), 1);
  const detail::OutlineBand four = bandOf(d, outlineOf(6), 4);
  EXPECT_EQ(one.coverage.pixels, four.coverage.pixels);
  EXPECT_EQ(one.front, four.front);
}

// Wide enough for several blocks of columns in the column pass (256 columns) and of pixels in
// the coverage (4096: the ring's edges give some 12000 pixels near them).
TEST(OutlineBand, AWideBandDoesNotDependOnTheThreadCount) {
  Style s;
  s.ink = 3.3;
  const Distance ring = ringAt(450.3, 200.6, 60.5, 190.2);
  const Drawing d = draw(ring, s, 900, 400, 450.3);
  const detail::OutlineBand one = bandOf(d, outlineOf(6), 1);
  ASSERT_GT(std::count_if(one.coverage.pixels.begin(), one.coverage.pixels.end(),
                          [](float v) { return v > 0.0f; }),
            4000);
  for (int threads : {2, 3, 8}) {
    const detail::OutlineBand many = bandOf(d, outlineOf(6), threads);
    EXPECT_EQ(one.coverage.pixels, many.coverage.pixels) << threads;
    EXPECT_EQ(one.front, many.front) << threads;
  }
}

TEST(OutlineBand, ANegativeWidthIsRefused) {
  InkOutlineParams p;
  p.width = -1;
  EXPECT_FALSE(validate(p).ok());
}

}  // namespace
}  // namespace crackfx
