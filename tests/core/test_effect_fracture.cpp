// The effect's Final frames across the release: 2D cracks, then the 3D fracture of the cached
// simulation, continuous at the release and at rest in the end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "crack_scenes.h"
#include "crackfx/effect.h"
#include "effect/still_frame.h"
#include "effect_fixtures.h"
#include "scene/scene.h"
#include "simulation/sim_internal.h"

namespace crackfx {
namespace {

struct Fixture {
  test::Plates plates = test::bowlPlates();
  EffectParams params = defaultEffectParams(200, 160);

  Image render(double t, int threads = 1, PixelRect window = {0, 0, 200, 160},
               double sequenceEnd = std::numeric_limits<double>::quiet_NaN()) {
    Image out(200, 160, 4, -1.0f);
    FrameRequest request;
    request.time = t;
    request.window = window;
    request.threads = threads;
    request.sequenceEnd = sequenceEnd;
    const EffectInputs in = plates.inputs();
    const Status s = renderFrame(in, params, request, ImageView::of(out), nullptr);
    EXPECT_TRUE(s.ok()) << s.message();
    return out;
  }

  // When the cracks have crossed the whole object (both halves), from the crack model itself.
  double cracksThrough() {
    std::shared_ptr<const scene::Scene> sc;
    const EffectInputs in = plates.inputs();
    EXPECT_TRUE(scene::acquireScene(in, params, 1, sc).ok());
    scene::Cracks cracks;
    EXPECT_TRUE(scene::computeCracks(*sc, params, cracks, nullptr).ok());
    return cracks.release;
  }

  Image crackFrame(double t) {
    std::shared_ptr<const scene::Scene> sc;
    const EffectInputs in = plates.inputs();
    EXPECT_TRUE(scene::acquireScene(in, params, 1, sc).ok());
    scene::Cracks cracks;
    EXPECT_TRUE(scene::computeCracks(*sc, params, cracks, nullptr).ok());
    Image out(200, 160, 4);
    scene::renderCrackFrame(*sc, cracks, params.drawing, plates.plate, t, {0, 0, 200, 160}, 1,
                            ImageView::of(out));
    return out;
  }
};

int pixelsDiffering(const Image& a, const Image& b, double tolerance) {
  int n = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) n += test::maxChannelDifference(a, b, x, y) > tolerance;
  }
  return n;
}

TEST(EffectFracture, BeforeTheReleaseTheFrameIsTheTwoDimensionalCrackFrame) {
  Fixture f;
  const double through = f.cracksThrough();
  ASSERT_TRUE(std::isfinite(through));
  const double t = 0.5 * (f.params.impacts[0].startTime + through);
  EXPECT_TRUE(test::identical(f.render(t), f.crackFrame(t)));
}

TEST(EffectFracture, TheFirstFractureFrameLooksLikeTheLastCrackFrame) {
  Fixture f;
  const double release = f.cracksThrough() + f.params.release.delay;
  const Image crack = f.crackFrame(release);
  const Image fracture = f.render(release);
  // At rest the 3D render is the 2D frame but at antialiased silhouette pixels, where the
  // render's edge samples meet the mattes' 4x4 coverage: only pixels an outline crosses may
  // differ. A curve of length L crosses at most sqrt(2) L + 1 pixels; the bowl's outlines are
  // its silhouette (ellipse 70 x 55, 394 px) and the front half's upper edge (60 x 30, 291 px).
  int differing = 0;
  for (int y = 0; y < crack.height; ++y) {
    for (int x = 0; x < crack.width; ++x) {
      if (test::maxChannelDifference(crack, fracture, x, y) <= 0.02) continue;
      ++differing;
      EXPECT_TRUE(test::nearOutline(f.plates, x, y)) << "pixel " << x << ", " << y << " differs";
    }
  }
  EXPECT_LT(differing, std::sqrt(2.0) * test::bowlOutlineLength() + 2);
  double sum = 0;
  for (std::size_t i = 0; i < crack.pixels.size(); ++i) {
    sum += std::fabs(crack.pixels[i] - fracture.pixels[i]);
  }
  EXPECT_LT(sum / crack.pixels.size(), 0.003);
}

TEST(EffectFracture, PiecesFallAfterTheReleaseAndRestInTheEnd) {
  Fixture f;
  const double release = f.cracksThrough() + f.params.release.delay;
  const Image atRelease = f.render(release);
  const Image falling = f.render(release + 0.4);
  // A third of the frame is object: most of it has moved away after 0.4 s.
  EXPECT_GT(pixelsDiffering(atRelease, falling, 0.05), 2000);
  const Image late = f.render(12.0);
  const Image later = f.render(13.0);
  EXPECT_TRUE(test::identical(late, later));
  EXPECT_GT(pixelsDiffering(atRelease, late, 0.05), 2000);
}

TEST(EffectFracture, FramesDoNotDependOnOrderThreadsOrTiles) {
  Fixture f;
  const double release = f.cracksThrough() + f.params.release.delay;
  const double times[3] = {release + 0.1, release + 0.35, release + 0.8};
  std::vector<Image> forward;
  for (double t : times) forward.push_back(f.render(t));
  purgeCaches();
  for (int i = 2; i >= 0; --i) {
    EXPECT_TRUE(test::identical(f.render(times[i], 2), forward[i])) << "frame " << i << " reversed";
  }
  Image tiled(200, 160, 4, -1.0f);
  for (PixelRect tile : {PixelRect{0, 0, 100, 80}, PixelRect{100, 0, 200, 80},
                         PixelRect{0, 80, 100, 160}, PixelRect{100, 80, 200, 160}}) {
    FrameRequest request;
    request.time = times[1];
    request.window = tile;
    const EffectInputs in = f.plates.inputs();
    ASSERT_TRUE(renderFrame(in, f.params, request, ImageView::of(tiled), nullptr).ok());
  }
  EXPECT_TRUE(test::identical(tiled, forward[1]));
}

// A cold fracture frame on several threads runs its simulation on a thread of its own while the
// textures are built: one run, and the frame of a one-thread cold render, bit for bit.
TEST(EffectFracture, AColdFrameSimulatedAheadIsTheFrameOfOneThread) {
  Fixture f;
  const double t = f.cracksThrough() + f.params.release.delay + 0.4;
  purgeCaches();
  const Image alone = f.render(t, 1);
  purgeCaches();
  const std::uint64_t runs = simRunsStarted();
  const Image ahead = f.render(t, 2);
  EXPECT_EQ(simRunsStarted(), runs + 1) << "the frame did not use the run started ahead";
  EXPECT_TRUE(test::identical(ahead, alone));
}

// The frames of a sequence before the release start the simulation running ahead to the
// sequence's end; the falling frames then find it made: one run, and the frames of renders
// that never ran ahead, bit for bit.
TEST(EffectFracture, ASequenceRunningItsSimulationAheadRendersTheSameFrames) {
  Fixture f;
  const double release = f.cracksThrough() + f.params.release.delay;
  const double times[4] = {release - 0.2, release - 0.1, release + 0.3, release + 1.5};
  purgeCaches();
  std::vector<Image> alone;
  for (double t : times) alone.push_back(f.render(t, 2));
  purgeCaches();
  const std::uint64_t runs = simRunsStarted();
  const double end = release + 1.5;
  EXPECT_TRUE(test::identical(f.render(times[0], 2, {0, 0, 200, 160}, end), alone[0]));
  for (int i = 1; i < 4; ++i) {
    EXPECT_TRUE(test::identical(f.render(times[i], 2, {0, 0, 200, 160}, end), alone[i]))
        << "frame " << i;
  }
  EXPECT_EQ(simRunsStarted(), runs + 1);
  // One thread: no run ahead, the same frames.
  purgeCaches();
  EXPECT_TRUE(test::identical(f.render(times[3], 1, {0, 0, 200, 160}, end), alone[3]));
}

// Once the ink has settled, a thread reuses the cracked textures it drew for a later frame; the
// frames are those of fresh renders, and another ink colour is not served the old textures.
TEST(EffectFracture, SettledInkIsReusedOnlyForTheSameCracks) {
  Fixture f;
  const double t = f.cracksThrough() + f.params.release.delay + 2.0;
  f.render(t);  // draws the settled ink
  const Image later = f.render(t + 0.5);
  purgeCaches();  // new textures: nothing kept matches them
  EXPECT_TRUE(test::identical(later, f.render(t + 0.5)));
  f.params.drawing.ink[0] = 0.9f;
  const Image red = f.render(t + 0.5);
  EXPECT_GT(pixelsDiffering(red, later, 0.05), 20);
  purgeCaches();
  EXPECT_TRUE(test::identical(red, f.render(t + 0.5)));
}

// At rest every frame renders the same bits: a thread keeps a frame that repeats the one it
// rendered before and serves it to the next with the same key, bit for bit the frame a fresh
// render gives, for the window asked; a frame with another parameter is rendered.
TEST(EffectFracture, ARepeatedFrameAtRestIsServedAsItsOwnRender) {
  Fixture f;
  purgeCaches();
  f.render(12.0);
  f.render(13.0);  // repeats 12 s: kept
  const std::uint64_t served = fracture::stillFramesServed();
  const Image repeated = f.render(14.0);
  EXPECT_EQ(fracture::stillFramesServed(), served + 1);
  const Image tile = f.render(15.0, 1, {20, 30, 120, 100});  // another window: rendered
  EXPECT_EQ(fracture::stillFramesServed(), served + 1);
  EffectParams green = f.params;
  green.render.outline.colour[1] = 0.8f;
  std::swap(green, f.params);
  const Image greenFrame = f.render(16.0);
  EXPECT_EQ(fracture::stillFramesServed(), served + 1);
  EXPECT_TRUE(test::identical(greenFrame, f.render(17.0)));  // repeats 16 s: kept
  std::swap(green, f.params);
  purgeCaches();
  const Image fresh = f.render(14.0);
  EXPECT_TRUE(test::identical(repeated, fresh));
  EXPECT_GT(pixelsDiffering(greenFrame, fresh, 0.05), 20);
  for (int y = 30; y < 100; ++y) {
    for (int x = 20; x < 120; ++x) {
      ASSERT_EQ(test::maxChannelDifference(tile, fresh, x, y), 0.0) << x << ", " << y;
    }
  }
}

// Inputs the effect reads in place (an OFX host's pixels) give the frame their copies give.
TEST(EffectFracture, BorrowedInputsGiveTheFramesOfOwnedOnes) {
  Fixture f;
  const double t = f.cracksThrough() + f.params.release.delay + 0.35;
  const Image owned = f.render(t, 2);
  const Image before = f.render(t - 0.4, 2);  // the crack phase
  purgeCaches();
  const test::Plates& p = f.plates;
  const Image plate = Image::borrow(p.plate.data(), p.plate.width, p.plate.height, 4);
  const Image front = Image::borrow(p.front.data(), p.front.width, p.front.height, 1);
  const Image back = Image::borrow(p.back.data(), p.back.width, p.back.height, 1);
  EffectInputs in;
  in.source = &plate;
  in.frontMatte = &front;
  in.backMatte = &back;
  for (double time : {t, t - 0.4}) {
    Image out(200, 160, 4, -1.0f);
    FrameRequest request;
    request.time = time;
    request.window = {0, 0, 200, 160};
    request.threads = 2;
    ASSERT_TRUE(renderFrame(in, f.params, request, ImageView::of(out), nullptr).ok());
    EXPECT_TRUE(test::identical(out, time == t ? owned : before)) << "t = " << time;
  }
}

}  // namespace
}  // namespace crackfx
