// The declarative parameter table: well formed, every entry bound to its own field of the
// right type, defaults from core inside the ranges, values landing where they should.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstring>
#include <set>
#include <string>

#include "crackfx/layers.h"
#include "param_table.h"

namespace crackfx::ofx {
namespace {

const ParamDef& entry(const char* name) {
  for (const ParamDef& def : paramTable()) {
    if (std::strcmp(def.name, name) == 0) return def;
  }
  ADD_FAILURE() << "no parameter named " << name;
  static const ParamDef none;
  return none;
}

void write(Settings& s, const char* name, double a, double b = 0, double c = 0) {
  ParamValue v;
  v.v[0] = a;
  v.v[1] = b;
  v.v[2] = c;
  writeField(entry(name), v, s);
}

bool isScriptName(const char* name) {
  if (name == nullptr || *name == '\0') return false;
  for (const char* c = name; *c != '\0'; ++c) {
    if (!std::isalnum(static_cast<unsigned char>(*c))) return false;
  }
  return true;
}

TEST(ParamTable, NamesAreUniqueScriptNamesAndEveryEntryIsDocumented) {
  std::set<std::string> names;
  std::set<std::string> groups;
  for (const GroupDef& g : paramGroups()) {
    EXPECT_TRUE(groups.insert(g.name).second) << g.name;
    EXPECT_TRUE(names.insert(g.name).second) << g.name;
  }
  for (const ParamDef& def : paramTable()) {
    EXPECT_TRUE(isScriptName(def.name)) << def.name;
    EXPECT_TRUE(names.insert(def.name).second) << "duplicate name " << def.name;
    EXPECT_GT(std::strlen(def.label), 0u) << def.name;
    EXPECT_GT(std::strlen(def.hint), 20u) << def.name << ": the hint should explain";
    EXPECT_EQ(groups.count(def.group), 1u) << def.name << " is in unknown group " << def.group;
    EXPECT_NE(def.bind, nullptr) << def.name;
  }
}

TEST(ParamTable, EachEntryBindsAFieldOfItsKind) {
  Settings s = defaultSettings(kReferenceWidth, kReferenceHeight);
  for (const ParamDef& def : paramTable()) {
    ParamKind found = ParamKind::Real;
    readField(def, s, &found);
    EXPECT_EQ(int(found), int(def.kind)) << def.name;
    if (def.kind == ParamKind::Choice) {
      EXPECT_GE(def.options.size(), 2u) << def.name;
    }
  }
}

TEST(ParamTable, CoreDefaultsLieInsideTheRanges) {
  Settings s = defaultSettings(kReferenceWidth, kReferenceHeight);
  for (const ParamDef& def : paramTable()) {
    if (def.kind != ParamKind::Real && def.kind != ParamKind::Integer &&
        def.kind != ParamKind::Seed) {
      continue;
    }
    const double v = readField(def, s).v[0];
    EXPECT_LE(def.range.min, def.range.displayMin) << def.name;
    EXPECT_LT(def.range.displayMin, def.range.displayMax) << def.name;
    EXPECT_LE(def.range.displayMax, def.range.max) << def.name;
    EXPECT_GE(v, def.range.min) << def.name;
    EXPECT_LE(v, def.range.max) << def.name;
    EXPECT_GE(v, def.range.displayMin) << def.name << " default outside the slider";
    EXPECT_LE(v, def.range.displayMax) << def.name << " default outside the slider";
  }
}

// The components of ParamValue::v a kind uses.
std::vector<int> componentsOf(ParamKind kind) {
  switch (kind) {
    case ParamKind::Point:
      return {0, 1};
    case ParamKind::PointY:
      return {1};
    case ParamKind::Colour:
      return {0, 1, 2};
    case ParamKind::Folder:
      return {};
    default:
      return {0};
  }
}

// A value other than the default for each kind, so a write is visible.
ParamValue changedValue(const ParamDef& def, ParamValue v) {
  switch (def.kind) {
    case ParamKind::Flag:
      v.v[0] = v.v[0] != 0 ? 0 : 1;
      break;
    case ParamKind::Choice:
      v.v[0] = v.v[0] != 0 ? 0 : 1;
      break;
    case ParamKind::Folder:
      v.text += "/elsewhere";
      break;
    case ParamKind::PointY:
      v.v[1] += 7;
      break;
    default:
      for (double& x : v.v) x += 3;
  }
  return v;
}

// Catches a copy-pasted entry that binds the same field as another (or none): changing one
// entry's value changes that entry and no other.
TEST(ParamTable, EveryEntryWritesItsOwnField) {
  const std::vector<ParamDef>& table = paramTable();
  const Settings defaults = defaultSettings(640, 480);
  for (const ParamDef& def : table) {
    Settings s = defaults;
    const ParamValue before = readField(def, s);
    const ParamValue after = changedValue(def, before);
    writeField(def, after, s);
    const ParamValue read = readField(def, s);
    for (int i : componentsOf(def.kind)) EXPECT_FLOAT_EQ(read.v[i], after.v[i]) << def.name;
    EXPECT_EQ(read.text, after.text) << def.name;
    for (const ParamDef& other : table) {
      if (&other == &def) continue;
      Settings untouched = defaults;
      const ParamValue expected = readField(other, untouched);
      const ParamValue got = readField(other, s);
      for (int i : componentsOf(other.kind)) {
        EXPECT_EQ(got.v[i], expected.v[i]) << def.name << " also changed " << other.name;
      }
      EXPECT_EQ(got.text, expected.text) << def.name << " also changed " << other.name;
    }
  }
}

TEST(ParamTable, ValuesLandInTheEffectParams) {
  Settings s = defaultSettings(1000, 500);
  write(s, "view", 2);
  EXPECT_EQ(s.effect.view, ViewMode::CrackGraph);
  write(s, "impact3", 1);
  write(s, "impact3Position", 120.5, 80.25);
  write(s, "impact3Start", 0.75);
  ASSERT_EQ(s.effect.impacts.size(), std::size_t(kMaxImpacts));
  EXPECT_TRUE(s.effect.impacts[2].enabled);
  EXPECT_EQ(s.effect.impacts[2].position, (Vec2{120.5, 80.25}));
  EXPECT_EQ(s.effect.impacts[2].startTime, 0.75);
  write(s, "horizon", 999, 321);  // only y is used
  EXPECT_EQ(s.effect.camera.horizonY, 321);
  write(s, "inkColour", 0.25, 0.5, 1.0);
  EXPECT_EQ(s.effect.drawing.ink[0], 0.25f);
  EXPECT_EQ(s.effect.drawing.ink[2], 1.0f);
  write(s, "backCellCount", 77);
  EXPECT_EQ(s.effect.sites[kBackLayer].count, 77);
  EXPECT_EQ(s.effect.sites[kFrontLayer].count, defaultSettings(1000, 500).effect.sites[0].count);
  write(s, "frontSeed", 123456);
  EXPECT_EQ(s.effect.sites[kFrontLayer].seed, 123456u);
  write(s, "startFrame", 1001);
  EXPECT_EQ(s.startFrame, 1001);
  ParamValue folder;
  folder.text = "/tmp/sim cache";
  writeField(entry("cacheFolder"), folder, s);
  EXPECT_EQ(s.cacheFolder, "/tmp/sim cache");
}

TEST(ParamTable, ChoicesAndSeedsAreClampedIntoRange) {
  Settings s = defaultSettings(100, 100);
  write(s, "view", 42);
  EXPECT_EQ(s.effect.view, ViewMode::Ground);  // the last option
  write(s, "collisionShape", -3);
  EXPECT_EQ(s.effect.sim.shape, CollisionShape::ConvexHull);
  write(s, "releaseSeed", -5);
  EXPECT_EQ(s.effect.release.seed, 0u);
}

TEST(ParamTable, DefaultsComeFromCore) {
  const Settings s = defaultSettings(800, 600);
  const EffectParams core = defaultEffectParams(800, 600);
  Settings copy = s;
  EXPECT_EQ(readField(entry("crackSpeed"), copy).v[0], core.timing.speed);
  EXPECT_EQ(readField(entry("gravity"), copy).v[0], core.sim.gravity);
  ASSERT_FALSE(core.impacts.empty());
  const ParamValue impact = readField(entry("impact1Position"), copy);
  EXPECT_EQ(impact.v[0], core.impacts[0].position.x);
  EXPECT_EQ(impact.v[1], core.impacts[0].position.y);
  EXPECT_EQ(readField(entry("impact1"), copy).v[0], core.impacts[0].enabled ? 1 : 0);
  EXPECT_EQ(readField(entry("horizon"), copy).v[1], core.camera.horizonY);
  // Spare impact slots are off, with their own handle spots, all distinct.
  std::set<std::pair<double, double>> spots;
  for (const char* name : {"impact2Position", "impact3Position", "impact4Position"}) {
    ASSERT_TRUE(entry(name).normalisedSpot.has_value()) << name;
    spots.insert({entry(name).normalisedSpot->x, entry(name).normalisedSpot->y});
  }
  EXPECT_EQ(spots.size(), 3u);
  EXPECT_EQ(readField(entry("impact2"), copy).v[0], 0);
}

TEST(ParamTable, TheOutputChoiceListsTheLayersInOrder) {
  const ParamDef& output = entry("output");
  EXPECT_STREQ(output.label, "Output");
  ASSERT_EQ(output.options.size(), std::size_t(kOutputPassCount));
  for (int i = 0; i < kOutputPassCount; ++i) {
    EXPECT_STREQ(output.options[std::size_t(i)], outputPassName(OutputPass(i)));
  }
  EXPECT_STREQ(output.options[3], "Crack Matte");
  Settings s = defaultSettings(100, 100);
  EXPECT_EQ(s.effect.output, OutputPass::Beauty);
  write(s, "output", 5);
  EXPECT_EQ(s.effect.output, OutputPass::Depth);
}

TEST(ParamTable, SampleCountsAreChoicesOfTheRenderersValues) {
  Settings s = defaultSettings(100, 100);
  EXPECT_EQ(readField(entry("edgeSamples"), s).v[0], 2);  // 8, the renderer's default
  write(s, "edgeSamples", 3);
  EXPECT_EQ(s.effect.render.edgeSamples, 16);
  write(s, "edgeSamples", 0);
  EXPECT_EQ(s.effect.render.edgeSamples, 0);
  write(s, "edgeSamples", 9);  // out of range: the last option
  EXPECT_EQ(s.effect.render.edgeSamples, 16);
  write(s, "shadowSamples", 0);
  EXPECT_EQ(s.effect.render.shadowSamples, 1);
  EXPECT_TRUE(validate(s.effect).ok());
}

TEST(ParamTable, LightShadowAndMotionBlurValuesLandInTheEffectParams) {
  Settings s = defaultSettings(100, 100);
  EXPECT_EQ(s.effect.render.light.shadowDarkness, 0.5);  // shadows on by default
  EXPECT_TRUE(s.effect.shadows.lightFromPaintedShadow);
  write(s, "lightAzimuth", 75);
  write(s, "lightElevation", 20);
  write(s, "shadowSoftness", 4);
  write(s, "shadowDarkness", 0.3);
  write(s, "lightBands", 4);
  write(s, "shadowFade", 0.5);
  write(s, "lightFromShadow", 0);
  write(s, "shutterAngle", 180);
  write(s, "motionBlurSamples", 6);
  write(s, "pieceOutlineWidth", 2);
  const LightParams& l = s.effect.render.light;
  EXPECT_EQ(l.azimuthDegrees, 75);
  EXPECT_EQ(l.elevationDegrees, 20);
  EXPECT_EQ(l.softnessDegrees, 4);
  EXPECT_EQ(l.shadowDarkness, 0.3);
  EXPECT_EQ(l.bands, 4);
  EXPECT_EQ(s.effect.shadows.fadeSeconds, 0.5);
  EXPECT_FALSE(s.effect.shadows.lightFromPaintedShadow);
  EXPECT_EQ(s.effect.motionBlur.shutterDegrees, 180);
  EXPECT_EQ(s.effect.motionBlur.samples, 6);
  EXPECT_EQ(s.effect.render.outline.width, 2);
  // The hints say the units.
  EXPECT_NE(std::string(entry("lightElevation").hint).find("degrees"), std::string::npos);
  EXPECT_NE(std::string(entry("shadowFade").hint).find("Seconds"), std::string::npos);
  EXPECT_NE(std::string(entry("shutterAngle").hint).find("degrees"), std::string::npos);
}

TEST(EffectTime, SecondsCountFromTheStartFrame) {
  EXPECT_DOUBLE_EQ(effectSeconds(48, 24, 24), 1.0);
  EXPECT_DOUBLE_EQ(effectSeconds(1001.5, 1001, 25), 0.02);
  EXPECT_DOUBLE_EQ(effectSeconds(0, 10, 30), -10.0 / 30.0);
}

TEST(EffectTime, FrameRateFallsBackToTheOutputClipThenTo24) {
  EXPECT_EQ(chooseFrameRate(25, 30), 25);
  EXPECT_EQ(chooseFrameRate(0, 30), 30);
  EXPECT_EQ(chooseFrameRate(-1, std::nan("")), 24);
  EXPECT_EQ(chooseFrameRate(INFINITY, 0), 24);
}

}  // namespace
}  // namespace crackfx::ofx

namespace crackfx::ofx {
namespace {

// A tripwire, not a layout rule: when a field is added to core's parameter structs, its size
// changes and this test names the struct. Add the field's entry to the table in
// plugin/src/param_table.cpp (one entry: name, label, hint, range, CRACKFX_FIELD(p.x.y)), then
// update the size here. Sizes are those of Linux x86-64.
TEST(ParamTable, CoreParameterStructsHaveNoUnmappedField) {
  struct Known {
    const char* name;
    std::size_t size, mapped;
  };
  const Known structs[] = {
      {"InkOutlineParams", sizeof(InkOutlineParams), 16},
      {"ContourParams", sizeof(ContourParams), 24},
      {"SiteParams", sizeof(SiteParams), 24},
      {"ImpactPoint", sizeof(ImpactPoint), 32},
      {"CrackTimingParams", sizeof(CrackTimingParams), 40},
      {"CrackDrawParams", sizeof(CrackDrawParams), 80},
      {"CameraParams", sizeof(CameraParams), 48},
      {"SideFaces", sizeof(SideFaces), 16},
      {"FragmentParams", sizeof(FragmentParams), 56},
      {"ReleaseParams", sizeof(ReleaseParams), 40},
      {"SimParams", sizeof(SimParams), 88},
      {"LightParams", sizeof(LightParams), 56},
      {"OutlineParams", sizeof(OutlineParams), 32},
      {"RenderParams", sizeof(RenderParams), 104},  // isa: from CRACKFX_EMBREE_ISA, no parameter
      {"ShadowParams", sizeof(ShadowParams), 16},
      {"MotionBlurParams", sizeof(MotionBlurParams), 16},
      {"EffectParams", sizeof(EffectParams), 608},
  };
  for (const Known& k : structs) {
    EXPECT_EQ(k.size, k.mapped) << k.name
                                << " changed: map its new field in plugin/src/param_table.cpp";
  }
}

TEST(ParamTable, LengthsAreInPixelsAt1080LinesAndSayIt) {
  int lengths = 0;
  for (const ParamDef& def : paramTable()) {
    const bool saysIt = std::strstr(def.hint, "at 1080 lines") != nullptr;
    EXPECT_EQ(saysIt, def.unit != ParamUnit::Plain) << def.name;
    if (def.unit != ParamUnit::Plain) {
      EXPECT_EQ(def.kind, ParamKind::Real) << def.name;
      ++lengths;
    }
  }
  EXPECT_EQ(entry("crackWidth").unit, ParamUnit::Length);
  EXPECT_EQ(entry("crackSpeed").unit, ParamUnit::Length);
  EXPECT_EQ(entry("outlineMinArea").unit, ParamUnit::Area);
  EXPECT_GE(lengths, 12);
}

TEST(ParamTable, ALengthMeansTheSameShareOfAnyFrame) {
  EXPECT_DOUBLE_EQ(toCanonical(ParamUnit::Length, 2.5, 540), 1.25);
  EXPECT_DOUBLE_EQ(toCanonical(ParamUnit::Length, 2.5, 2160), 5.0);
  EXPECT_DOUBLE_EQ(toCanonical(ParamUnit::Area, 25, 540), 6.25);
  EXPECT_DOUBLE_EQ(toCanonical(ParamUnit::Plain, 0.3, 540), 0.3);
  EXPECT_DOUBLE_EQ(toCanonical(ParamUnit::Length, 7, 1080), 7.0);  // 1080-line projects unchanged
  EXPECT_DOUBLE_EQ(fromCanonical(ParamUnit::Area, toCanonical(ParamUnit::Area, 3, 512), 512), 3.0);
}

// A host that lacks a parameter leaves core's default for the frame; it must be the value the
// host would have given (its 1080-line default) converted to that frame.
TEST(ParamTable, CoreDefaultsOfAFrameAreThe1080DefaultsConverted) {
  Settings at1080 = defaultSettings(kReferenceWidth, kReferenceHeight);
  Settings at540 = defaultSettings(960, 540);
  for (const ParamDef& def : paramTable()) {
    if (def.unit == ParamUnit::Plain) continue;
    const double given = readField(def, at1080).v[0];
    EXPECT_DOUBLE_EQ(readField(def, at540).v[0], toCanonical(def.unit, given, 540)) << def.name;
  }
}

}  // namespace
}  // namespace crackfx::ofx
