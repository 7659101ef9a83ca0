// The plug-in's cache of a frame's outputs: a host going through the Output options of one
// frame gets, for every output, the bits it would get rendering that output alone; the key
// covers everything but the Output choice.
#include <gtest/gtest.h>

#include <vector>

#include "effect_fixtures.h"
#include "output_cache.h"
#include "param_table.h"

namespace crackfx::ofx {
namespace {

using test::kBowlHeight;
using test::kBowlWidth;

constexpr OutputPass kInOrder[] = {
    OutputPass::Beauty,     OutputPass::Fragments, OutputPass::Shadow, OutputPass::CrackMatte,
    OutputPass::FragmentId, OutputPass::Depth,     OutputPass::Motion};

std::uint64_t keyOf(const test::Bowl& b, double t) {
  Settings settings = defaultSettings(kBowlWidth, kBowlHeight);
  settings.effect = b.params;
  FrameKeyParts parts;
  parts.settings = settingsKey(settings, "output");
  parts.inputs = hashInputs(b.inputs(), 1);
  parts.time = t;
  parts.frameDuration = b.frameDuration;
  parts.window = {0, 0, kBowlWidth, kBowlHeight};
  return frameKey(parts);
}

Image throughCache(OutputCache& cache, const test::Bowl& b, double t, OutputPass output) {
  test::Bowl with = b;
  with.params.output = output;
  Image out(kBowlWidth, kBowlHeight, 4, -1.0f);
  Diagnostics diagnostics;
  const Status s = cache.render(keyOf(b, t), with.inputs(), with.params, with.request(t),
                                ImageView::of(out), &diagnostics);
  EXPECT_TRUE(s.ok()) << s.message();
  return out;
}

TEST(OutputCache, EveryOutputThroughTheCacheIsItsUncachedRenderBitForBit) {
  test::Bowl b;
  test::paintShadow(b, -40, 40, 0.6);
  b.params.motionBlur.shutterDegrees = 180;
  b.params.motionBlur.samples = 2;
  const double release = b.release();
  OutputCache cache;
  bool first = true;
  for (double t : {0.5 * release, release + 0.1, release + 0.3}) {
    const OutputCache::Counts before = cache.counts();
    for (OutputPass o : kInOrder) {
      EXPECT_TRUE(test::identical(throughCache(cache, b, t, o), b.render(t, o)))
          << outputPassName(o) << " at " << t;
    }
    // The first frame: the first output alone, the second computes them all, the other five
    // are copies. The next frames: the first request computes all seven, six are copies.
    const OutputCache::Counts after = cache.counts();
    EXPECT_EQ(after.single - before.single, first ? 1 : 0);
    EXPECT_EQ(after.combined - before.combined, 1);
    EXPECT_EQ(after.copied - before.copied, first ? 5 : 6);
    first = false;
  }
}

TEST(OutputCache, TheNextFrameComputesTheOutputsThePreviousOneWasAskedFor) {
  test::Bowl b;
  const double t = b.release() + 0.2, dt = 1.0 / 24;
  OutputCache cache;
  const OutputPass asked[] = {OutputPass::Beauty, OutputPass::Depth};
  for (OutputPass o : asked) throughCache(cache, b, t, o);
  // The next frame: Beauty and Depth in one render, the Depth a copy.
  for (OutputPass o : asked) {
    EXPECT_TRUE(test::identical(throughCache(cache, b, t + dt, o), b.render(t + dt, o)))
        << outputPassName(o);
  }
  EXPECT_EQ(cache.counts().single, 1);
  EXPECT_EQ(cache.counts().combined, 2);
  EXPECT_EQ(cache.counts().copied, 1);  // the second frame's Depth
  // An output outside the set is rendered alone, as it looks.
  EXPECT_TRUE(test::identical(throughCache(cache, b, t + dt, OutputPass::Shadow),
                              b.render(t + dt, OutputPass::Shadow)));
  EXPECT_EQ(cache.counts().single, 2);
  EXPECT_EQ(cache.counts().combined, 2);
}

TEST(OutputCache, AFrameAskedForOneOutputTeachesTheNextThatOneIsEnough) {
  test::Bowl b;
  const double t = b.release() + 0.2, dt = 1.0 / 24;
  OutputCache cache;
  throughCache(cache, b, t, OutputPass::Beauty);
  throughCache(cache, b, t, OutputPass::Shadow);       // every output of t
  throughCache(cache, b, t + dt, OutputPass::Beauty);  // predicted: Beauty and Shadow
  EXPECT_EQ(cache.counts().combined, 2);
  // t + dt was asked for Beauty alone: the frames after it are single renders again.
  for (int k = 2; k < 4; ++k) {
    EXPECT_TRUE(test::identical(throughCache(cache, b, t + k * dt, OutputPass::Beauty),
                                b.render(t + k * dt, OutputPass::Beauty)));
  }
  EXPECT_EQ(cache.counts().combined, 2);
  EXPECT_EQ(cache.counts().single, 1 + 2);
}

TEST(OutputCache, AFrameWhoseOutputsWouldTakeMoreThanTheBudgetIsRenderedOneOutputAtATime) {
  test::Bowl b;
  const double t = b.release() + 0.2, dt = 1.0 / 24;
  const double onePass = double(kBowlWidth) * kBowlHeight * 4 * sizeof(float);
  OutputCache cache(1.5 * onePass);
  for (double time : {t, t + dt}) {
    for (OutputPass o : {OutputPass::Beauty, OutputPass::Depth}) {
      EXPECT_TRUE(test::identical(throughCache(cache, b, time, o), b.render(time, o)))
          << outputPassName(o);
    }
  }
  EXPECT_EQ(cache.counts().single, 4);
  EXPECT_EQ(cache.counts().combined, 0);
}

TEST(OutputCache, AnotherFrameIsNeverServedFromTheCache) {
  test::Bowl b;
  const double t = b.release() + 0.2;
  OutputCache cache;
  throughCache(cache, b, t, OutputPass::Beauty);
  throughCache(cache, b, t, OutputPass::Shadow);  // computes every output of t
  EXPECT_EQ(cache.counts().combined, 1);
  // A later time, another light, another input: rendered afresh, as they should look.
  const double later = t + 1.0 / 24;
  EXPECT_TRUE(test::identical(throughCache(cache, b, later, OutputPass::Fragments),
                              b.render(later, OutputPass::Fragments)));
  test::Bowl lit = b;
  lit.params.render.light.azimuthDegrees += 30;
  EXPECT_NE(keyOf(lit, t), keyOf(b, t));
  EXPECT_TRUE(test::identical(throughCache(cache, lit, t, OutputPass::Depth),
                              lit.render(t, OutputPass::Depth)));
  test::Bowl moved = b;
  moved.plates.plate.at(3, 3)[0] += 0.25f;
  EXPECT_NE(keyOf(moved, t), keyOf(b, t));
  // `later` computed the outputs t was asked for (with its own), none of them a copy.
  EXPECT_EQ(cache.counts().combined, 2);
  EXPECT_EQ(cache.counts().copied, 0);
}

TEST(OutputCache, TheKeyCoversEverythingButTheOutputChoice) {
  Settings s = defaultSettings(640, 480);
  const std::uint64_t base = settingsKey(s, "output");
  s.effect.output = OutputPass::Motion;
  EXPECT_EQ(settingsKey(s, "output"), base);
  // Every other entry changes the key.
  for (const ParamDef& def : paramTable()) {
    if (std::string(def.name) == "output") continue;
    Settings changed = defaultSettings(640, 480);
    ParamValue v = readField(def, changed);
    const bool toggle = def.kind == ParamKind::Choice || def.kind == ParamKind::Flag;
    v.v[0] = toggle ? (v.v[0] > 0 ? 0 : 1) : v.v[0] + 1;
    v.v[1] += 1;
    v.v[2] += 0.5;
    v.text += "x";
    writeField(def, v, changed);
    EXPECT_NE(settingsKey(changed, "output"), base) << def.name;
  }
  FrameKeyParts parts;
  const std::uint64_t k = frameKey(parts);
  FrameKeyParts p = parts;
  p.time = 1;
  EXPECT_NE(frameKey(p), k);
  p = parts;
  p.window.x2 = 5;
  EXPECT_NE(frameKey(p), k);
  p = parts;
  p.renderScale[1] = 0.5;
  EXPECT_NE(frameKey(p), k);
  p = parts;
  p.frameDuration = 1.0 / 25;
  EXPECT_NE(frameKey(p), k);
  p = parts;
  p.inputs = 7;
  EXPECT_NE(frameKey(p), k);
}

}  // namespace
}  // namespace crackfx::ofx

namespace crackfx::ofx {
namespace {

TEST(InputHashMemo, AnImageTheHostNamesAsBeforeKeepsItsHashAnotherOneIsHashedAgain) {
  InputHashMemo memo;
  EXPECT_EQ(memo.known(0, "plate|0,0,8,8"), 0u);
  memo.remember(0, "plate|0,0,8,8", 42);
  memo.remember(2, "matte|0,0,8,8", 7);
  EXPECT_EQ(memo.known(0, "plate|0,0,8,8"), 42u);
  EXPECT_EQ(memo.known(2, "matte|0,0,8,8"), 7u);
  // Another image of the clip, another clip, or no identity from the host: unknown.
  EXPECT_EQ(memo.known(0, "plate|0,0,8,9"), 0u);
  EXPECT_EQ(memo.known(1, "plate|0,0,8,8"), 0u);
  EXPECT_EQ(memo.known(0, ""), 0u);
  memo.remember(0, "", 5);
  EXPECT_EQ(memo.known(0, ""), 0u);
  // The clip's new image replaces the old one.
  memo.remember(0, "plate@2|0,0,8,8", 43);
  EXPECT_EQ(memo.known(0, "plate|0,0,8,8"), 0u);
  EXPECT_EQ(memo.known(0, "plate@2|0,0,8,8"), 43u);
}

}  // namespace
}  // namespace crackfx::ofx
