// The test plates: deterministic, well formed, the same picture at two sizes, and their
// outlines where their facts say.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "drawing.h"
#include "measures.h"
#include "plates.h"

namespace crackfx::art {
namespace {

Plate plateNamed(const std::string& name) {
  Plate p;
  EXPECT_TRUE(makePlate(name, &p)) << name;
  return p;
}

void expectSameBits(const Plane& a, const Plane& b, const std::string& what) {
  ASSERT_TRUE(a.sameSize(b)) << what;
  ASSERT_EQ(a.samples.size(), b.samples.size()) << what;
  EXPECT_TRUE(std::equal(a.samples.begin(), a.samples.end(), b.samples.begin(),
                         [](float x, float y) { return std::memcmp(&x, &y, sizeof x) == 0; }))
      << what;
}

TEST(Plates, ThereAreFiftyTwoWithTheirWords) {
  ASSERT_EQ(plateNames().size(), 52u);
  for (const std::string& name : plateNames()) {
    const Plate p = plateNamed(name);
    EXPECT_EQ(p.name, name);
    EXPECT_FALSE(p.summary.empty()) << name;
    EXPECT_FALSE(p.background.empty()) << name;
    EXPECT_FALSE(p.objects.empty()) << name;
  }
  Plate none;
  EXPECT_FALSE(makePlate("no such plate", &none));
}

TEST(Plates, TakeTheirWidthFromTheirAspect) {
  EXPECT_EQ(plateNamed("vase").widthAt(512), 910);
  EXPECT_EQ(plateNamed("fence").widthAt(512), 683);
  EXPECT_EQ(plateNamed("snowman").widthAt(1024), 576);
  EXPECT_EQ(plateNamed("star").widthAt(100), 100);
  EXPECT_EQ(plateNamed("pebble").widthAt(512), 911);
  EXPECT_EQ(plateNamed("pebble").widthAt(1024), 1821);
  EXPECT_EQ(plateNamed("pebble").widthAt(9), 17);       // 16 is even: one more
  EXPECT_EQ(plateNamed("grain").widthAt(576), 720);     // SD
  EXPECT_EQ(plateNamed("apples").widthAt(1080), 2581);  // scope, 2.39:1
}

TEST(Plates, AreDrawnTheSameBitsTwiceAndOnAnyNumberOfThreads) {
  for (const std::string& name : plateNames()) {
    const Plate p = plateNamed(name);
    RenderOptions one, three;
    one.samples = three.samples = 4;  // few samples: quick, and as deterministic as many
    three.threads = 3;
    one.width = three.width = p.widthAt(72);
    const PlatePlanes a = render(p.drawing, 72, one);
    const PlatePlanes b = render(p.drawing, 72, three);
    expectSameBits(a.plate, b.plate, name + " plate");
    expectSameBits(a.clean, b.clean, name + " clean");
    expectSameBits(a.front, b.front, name + " fh");
    expectSameBits(a.back, b.back, name + " bh");
    expectSameBits(a.shadow, b.shadow, name + " shadow");
    const PlatePlanes again = render(plateNamed(name).drawing, 72, one);
    EXPECT_EQ(a.plate.width, p.widthAt(72)) << name;
    expectSameBits(a.plate, again.plate, name + " plate, drawn again");
  }
}

// Opaque plates, mattes in 0..1 with the front half inside the back half (but on the seam
// plates, whose mattes are traced another way: SeamPlatesTraceTheirMattesAsTheyAreSaidTo), and the
// whole drawing of the object (its ink outside the matte included) inside the hole the measures
// use: wherever the plate is not the clean background, the mattes grown by 6 px at 512 lines cover
// it, or the painted shadow's matte does.
TEST(Plates, AreOpaqueAndTheirObjectsLieInTheHole) {
  const int height = 256;
  for (const std::string& name : plateNames()) {
    const Plate p = plateNamed(name);
    RenderOptions quick;
    quick.samples = 4;
    quick.width = p.widthAt(height);
    const PlatePlanes planes = render(p.drawing, height, quick);
    EXPECT_EQ(planes.shadow.empty(), !p.drawing.shadowMatte.has_value()) << name;
    const Plane hole = holeMask(planes.front, planes.back, holeRadius(height));
    long long object = 0;
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < planes.plate.width; ++x) {
        const float* plate = planes.plate.at(x, y);
        const float* clean = planes.clean.at(x, y);
        ASSERT_EQ(plate[3], 1.0f);
        ASSERT_EQ(clean[3], 1.0f);
        const float fh = *planes.front.at(x, y), bh = *planes.back.at(x, y);
        ASSERT_TRUE(fh >= 0 && fh <= 1 && bh >= 0 && bh <= 1) << name;
        if (name.rfind("seam", 0) != 0) {
          ASSERT_LE(fh, bh + 1e-6f) << name << " at " << x << "," << y;
        }
        const bool drawn = plate[0] != clean[0] || plate[1] != clean[1] || plate[2] != clean[2];
        const bool shadowed = !planes.shadow.empty() && *planes.shadow.at(x, y) > 0;
        if (!drawn || shadowed) continue;
        ++object;
        ASSERT_GT(*hole.at(x, y), 0) << name << ": drawn outside the hole at " << x << "," << y;
      }
    }
    EXPECT_GT(object, name == "pebble" || name == "coin" ? 50 : 1000) << name;
  }
}

double meanAbsolute(const Plane& a, const Plane& b, int channels) {
  double sum = 0;
  for (std::size_t i = 0; i < a.pixelCount(); ++i) {
    for (int c = 0; c < channels; ++c) {
      sum += std::abs(a.samples[i * a.channels + c] - b.samples[i * b.channels + c]);
    }
  }
  return sum / double(a.pixelCount() * channels);
}

float largestDifference(const Plane& a, const Plane& b, int channels) {
  float largest = 0;
  for (std::size_t i = 0; i < a.pixelCount(); ++i) {
    for (int c = 0; c < channels; ++c) {
      largest = std::max(largest,
                         std::abs(a.samples[i * a.channels + c] - b.samples[i * b.channels + c]));
    }
  }
  return largest;
}

// At H lines with 2n samples a side and at 2H with n, the samples are the same points: the
// larger plate box-downsized by 2 is the smaller one, up to float rounding, except where a
// feathered ramp is measured at pixel centres (a centre at H is not the mean of four at 2H).
TEST(Plates, AtTwiceTheHeightAreTheSamePicture) {
  for (const std::string& name : plateNames()) {
    const Plate p = plateNamed(name);
    RenderOptions small, large;
    small.samples = 8;
    small.width = int(std::lround(64 * p.aspect));  // even or odd: the larger is twice as wide
    large.samples = 4;
    large.width = 2 * small.width;
    const PlatePlanes a = render(p.drawing, 64, small);
    const PlatePlanes b = render(p.drawing, 128, large);
    const Plane plate = boxDownsize2(b.plate), clean = boxDownsize2(b.clean);
    const bool airbrushed = std::any_of(p.drawing.objects.begin(), p.drawing.objects.end(),
                                        [](const Paint& paint) { return paint.edge.feather > 0; });
    const bool ramps = p.matte == "feathered" || p.drawing.shadowMatte.has_value() || airbrushed;
    // Behind are flat bands and gradients; a gradient's clamp at its ends is not linear across
    // a pixel, hence the looser bound for the clean background.
    EXPECT_LT(largestDifference(clean, a.clean, 3), 5e-4f) << name;
    if (!ramps) {
      EXPECT_LT(largestDifference(plate, a.plate, 3), 2e-5f) << name;
      if (p.matte == "soft") {
        EXPECT_LT(largestDifference(boxDownsize2(b.front), a.front, 1), 2e-5f) << name;
        EXPECT_LT(largestDifference(boxDownsize2(b.back), a.back, 1), 2e-5f) << name;
      }
    } else {
      EXPECT_LT(meanAbsolute(plate, a.plate, 3), 2e-3) << name;
    }
  }
}

// An ink outline's place against the matte's edge, on one row across the object's left edge
// (chosen clear of inner lines) at 1080 lines. The ink's coverage of each pixel is found by
// drawing the plate again with the outline in another colour: the difference is that coverage
// times the difference of the colours, exactly.
struct EdgeRow {
  const char* plate;
  double y, x1, x2;  // plate heights: the row and the stretch that holds one left edge
};

TEST(Plates, OutlinesLieWhereTheirFactsSay) {
  const EdgeRow rows[] = {
      {"ball", 0.20, 0.20, 0.33},   {"bottle", 0.45, 0.85, 1.0},   {"egg", 0.40, 1.10, 1.25},
      {"jug", 0.45, 0.50, 0.65},    {"mug", 0.25, 0.58, 0.70},     {"pair", 0.30, 0.30, 0.45},
      {"pot", 0.25, 0.45, 0.60},    {"teapot", 0.19, 0.45, 0.55},  {"vase", 0.30, 0.85, 1.0},
      {"leaf", 0.48, 0.49, 0.58},   {"broom", 0.60, 0.92, 0.977},  {"pebble", 0.30, 1.04, 1.09},
      {"rings", 0.50, 0.46, 0.55},  {"snowman", 0.30, 0.09, 0.20}, {"fence", 0.25, 0.50, 0.60},
      {"plank", 0.13, 0.22, 0.30},  {"letter", 0.50, 0.45, 0.52},  {"cup", 0.42, 0.65, 0.75},
      {"can", 0.42, 0.52, 0.62},    {"dice", 0.20, 0.53, 0.585},   {"bus", 0.36, 0.0, 0.10},
      {"clock", 0.52, 0.70, 0.80},  {"lamp", 0.40, 0.55, 0.64},    {"plum", 0.30, 0.50, 0.62},
      {"cheese", 0.45, 0.48, 0.60}, {"crate", 0.30, 0.49, 0.60},   {"loose", 0.42, 0.61, 0.72},
      {"tight", 0.42, 0.61, 0.72},  {"seamgap", 0.40, 0.55, 0.70}, {"snug", 0.42, 0.61, 0.72},
      {"inset", 0.42, 0.61, 0.72},  {"magnet", 0.45, 0.53, 0.64},  {"coin", 0.25, 0.69, 0.711},
      {"sign", 0.25, 1.225, 1.24},  {"apples", 0.27, 0.38, 0.45},  {"tilted", 0.40, 0.66, 0.74},
      {"donut", 0.19, 0.41, 0.48},
  };  // star and cushion have no outline, pear's brush line no one width, sketch's line is
      // broken; book's mattes reach past its outline, to its drop shadow; banner's edges run
      // along rows and off the frame, tomato's left edge off it; grain's specks darken the line
      // and glass's matte falls to one half 11 px inside it
  const int height = 1080;
  for (const EdgeRow& r : rows) {
    Plate p = plateNamed(r.plate);
    RenderOptions one;
    one.rowFrom = int(r.y * height);
    one.rowTo = one.rowFrom + 1;
    const PlatePlanes drawn = render(p.drawing, height, one);
    const ObjectFacts& facts = p.objects.front();  // the object whose edge the row crosses
    const std::size_t outline = facts.outlinePaint;
    const Fill ink = p.drawing.objects[outline].fill;
    p.drawing.objects[outline].fill = Fill(Rgb{1, 0, 1});
    const PlatePlanes recoloured = render(p.drawing, height, one);
    const float green = ink.from.g;  // the ink's green; the new colour's is 0
    const double w = facts.outlinePxAt1080;
    double inkSum = 0, inkMoment = 0, matte = 0;
    const int x1 = int(r.x1 * height), x2 = int(r.x2 * height), y = one.rowFrom;
    for (int x = x1; x < x2; ++x) {
      const double coverage = (drawn.plate.at(x, y)[1] - recoloured.plate.at(x, y)[1]) / green;
      inkSum += coverage;
      inkMoment += coverage * (x + 0.5);
      matte += *drawn.front.at(x, y);
    }
    ASSERT_GT(inkSum, 0.5) << r.plate;
    const double inkCentre = inkMoment / inkSum;
    const double edge = x2 - matte;  // the matte covers the stretch from its edge to x2
    double expected = edge;          // straddle
    if (facts.placement == Placement::Inside) expected = edge + 0.5 * inkSum;
    if (facts.placement == Placement::Outside) expected = edge - 0.5 * inkSum;
    expected += facts.matteOffPxAt1080;  // a matte traced loosely lies further out
    // A hard matte's edge is known to half a pixel; soft and feathered ones to a few hundredths.
    const double tolerance = p.matte == "hard" ? 0.55 : 0.12;
    EXPECT_NEAR(inkCentre, expected, tolerance) << r.plate << " " << placementName(facts.placement);
    // Across the row the line is at least its width wide, more where the edge slants.
    EXPECT_GE(inkSum, 0.97 * w) << r.plate;
    EXPECT_LE(inkSum, 1.35 * w) << r.plate;
  }
}

// The drum's column through its middle, at 1080 lines, across the front rim of its head (the
// seam): the gap plate leaves 3 px of the drum in neither matte there, the overlap plate 4 px
// in both, and the nested plate's front matte is the whole drum, its head in both.
TEST(Plates, SeamPlatesTraceTheirMattesAsTheyAreSaidTo) {
  const int height = 1080;
  struct Counts {
    int neither = 0, both = 0, frontOnly = 0, backOnly = 0;
  };
  auto across = [&](const std::string& name) {
    const Plate p = plateNamed(name);
    RenderOptions rows;
    rows.rowFrom = int(0.45 * height);  // the rim is about 0.51 up
    rows.rowTo = int(0.70 * height);
    const PlatePlanes planes = render(p.drawing, height, rows);
    const int x = int(0.47 * 16.0 / 9.0 * height);
    Counts c;
    for (int y = rows.rowFrom; y < rows.rowTo; ++y) {
      const float fh = *planes.front.at(x, y), bh = *planes.back.at(x, y);
      const bool inDrum = y < int(0.63 * height);  // below the head's back rim
      if (inDrum && fh + bh < 0.5f) ++c.neither;
      if (fh > 0.5f && bh > 0.5f) ++c.both;
      if (fh > 0.5f && bh < 0.5f) ++c.frontOnly;
      if (fh < 0.5f && bh > 0.5f) ++c.backOnly;
    }
    return c;
  };
  const Counts gap = across("seamgap");
  EXPECT_EQ(gap.neither, 3);
  EXPECT_EQ(gap.both, 0);
  const Counts overlap = across("seamoverlap");
  EXPECT_EQ(overlap.neither, 0);
  EXPECT_EQ(overlap.both, 4);
  const Counts nested = across("seamnested");
  EXPECT_EQ(nested.neither, 0);
  EXPECT_EQ(nested.backOnly, 0);
  EXPECT_GT(nested.both, 100);  // the head, 0.14 of the height tall
}

}  // namespace
// The badly keyed jar's mattes hold pinholes inside it and specks around it (rows across its
// middle at 1080 lines); the dark plate stays under 0.07 and the bright one goes over 1.
TEST(Plates, KeyedDarkAndBrightPlatesAreWhatTheySay) {
  RenderOptions strip;
  strip.rowFrom = 300;
  strip.rowTo = 420;
  const PlatePlanes speckle = render(plateNamed("speckle").drawing, 1080, strip);
  const double cx = 0.45 * 16.0 / 9.0 * 1080;  // the jar's middle column, its body +-0.17 high
  int pinholes = 0, specks = 0;
  for (int y = strip.rowFrom; y < strip.rowTo; ++y) {
    for (int x = 0; x < speckle.front.width; ++x) {
      const float m = *speckle.front.at(x, y);
      const double off = std::abs(x + 0.5 - cx) / 1080;
      if (off < 0.14 && m < 0.5f) ++pinholes;
      if (off > 0.20 && m > 0.5f) ++specks;
    }
  }
  EXPECT_GT(pinholes, 10);
  EXPECT_GT(specks, 10);
  RenderOptions quick;
  quick.samples = 2;
  for (const char* name : {"night", "glare"}) {
    const PlatePlanes planes = render(plateNamed(name).drawing, 128, quick);
    float largest = 0;
    for (std::size_t i = 0; i < planes.plate.pixelCount(); ++i) {
      for (int c = 0; c < 3; ++c) largest = std::max(largest, planes.plate.samples[i * 4 + c]);
    }
    if (std::string(name) == "night") {
      EXPECT_LT(largest, 0.07f);
    } else {
      EXPECT_GT(largest, 3.0f);
    }
  }
}

// The glass's mattes are one half over its body and whole on its rim, where the wall shows
// through the plate; the scanned page's grain lies over the clean background as over the plate.
TEST(Plates, GlassIsHalfInItsMattesAndGrainIsOverEverything) {
  const int height = 512;
  auto row = [&](const char* name, double up) {  // one row of the plate, `up` of its height
    RenderOptions one;
    one.rowFrom = int(up * height);
    one.rowTo = one.rowFrom + 1;
    const Plate p = plateNamed(name);
    one.width = p.widthAt(height);
    return render(p.drawing, height, one);
  };
  const int cx = int(0.50 * 16.0 / 9.0 * height);
  const PlatePlanes body = row("glass", 0.45), base = row("glass", 0.16), rim = row("glass", 0.70);
  EXPECT_FLOAT_EQ(*body.front.at(cx, int(0.45 * height)), 0.5f);
  EXPECT_FLOAT_EQ(*body.back.at(cx, int(0.45 * height)), 0.5f);
  EXPECT_FLOAT_EQ(*base.front.at(cx, int(0.16 * height)), 1.0f);
  EXPECT_FLOAT_EQ(*rim.front.at(cx, int(0.70 * height)), 1.0f);
  const PlatePlanes grain = row("grain", 0.85);  // the wall, above the toaster
  const int y = int(0.85 * height);
  float paper = 0;  // the wall's own green, between the specks
  for (int x = 0; x < grain.clean.width; ++x) paper = std::max(paper, grain.clean.at(x, y)[1]);
  int darkened = 0, apart = 0;
  for (int x = 0; x < grain.clean.width; ++x) {
    darkened += grain.clean.at(x, y)[1] < 0.98f * paper;
    apart += std::memcmp(grain.plate.at(x, y), grain.clean.at(x, y), 3 * sizeof(float)) != 0;
  }
  EXPECT_GT(darkened, grain.clean.width / 20);  // specks across the row
  EXPECT_EQ(apart, 0);  // the plate is its clean background there, grain and all
}

}  // namespace crackfx::art
