#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>

#include "crack_scenes.h"
#include "crackfx/effect.h"
#include "scene/scene.h"
#include "site_layouts.h"

namespace crackfx {
namespace {

using Plate = test::Plates;

Plate bowl(double scale = 1.0) {
  return test::bowlPlates(scale);
}

EffectParams paramsFor(int w, int h) {
  EffectParams p = defaultEffectParams(w, h);
  p.impacts[0].position = {95, 50};
  p.impacts[0].startTime = 0.1;
  p.timing.speed = 300;
  p.sites[kFrontLayer].count = 25;
  p.sites[kBackLayer].count = 15;
  return p;
}

Status render(const Plate& plate, const EffectParams& p, double t, Image& out,
              PixelRect window = {}, int threads = 1, Diagnostics* d = nullptr,
              double scale = 1.0) {
  if (out.empty()) out = Image(plate.plate.width, plate.plate.height, 4, -7.0f);
  FrameRequest r;
  r.time = t;
  r.window = window.empty() ? out.rect() : window;
  r.threads = threads;
  EffectInputs in = plate.inputs();
  in.renderScale = scale;
  return renderFrame(in, p, r, ImageView::of(out), d);
}

TEST(Effect, BeforeTheFirstCrackTheOutputIsThePlateBitForBit) {
  const Plate plate = bowl();
  const EffectParams p = paramsFor(200, 160);
  for (double t : {-1.0, 0.0, 0.05, 0.0999}) {
    Image out;
    ASSERT_TRUE(render(plate, p, t, out).ok());
    EXPECT_EQ(out.pixels, plate.plate.pixels) << t;
  }
  // At the start itself the tip has no width yet: still the plate.
  Image out;
  ASSERT_TRUE(render(plate, p, 0.1, out).ok());
  EXPECT_EQ(out.pixels, plate.plate.pixels);
}

TEST(Effect, CracksInkTheObjectAndLeaveEverythingOutsideUntouched) {
  const Plate plate = bowl();
  const EffectParams p = paramsFor(200, 160);
  Image out;
  ASSERT_TRUE(render(plate, p, 0.35, out).ok());
  int inked = 0;
  for (int y = 0; y < 160; ++y) {
    for (int x = 0; x < 200; ++x) {
      const float* o = out.at(x, y);
      const float* in = plate.plate.at(x, y);
      const bool outside = plate.front.at(x, y)[0] == 0 && plate.back.at(x, y)[0] == 0;
      for (int c = 0; c < 4 && outside; ++c) ASSERT_EQ(o[c], in[c]) << x << "," << y;
      EXPECT_EQ(o[3], in[3]);  // ink lies atop the plate: alpha unchanged
      if (o[0] < in[0] - 0.2f) ++inked;
    }
  }
  EXPECT_GT(inked, 150);
}

TEST(Effect, TilesAndThreadCountsAgreeBitForBit) {
  const Plate plate = bowl();
  const EffectParams p = paramsFor(200, 160);
  for (double t : {0.3, 0.9}) {
    Image whole, tiled(200, 160, 4, -1.0f), threaded;
    ASSERT_TRUE(render(plate, p, t, whole).ok());
    for (const PixelRect& r : {PixelRect{0, 0, 77, 90}, PixelRect{77, 0, 200, 90},
                               PixelRect{0, 90, 131, 160}, PixelRect{131, 90, 200, 160}}) {
      ASSERT_TRUE(render(plate, p, t, tiled, r).ok());
    }
    ASSERT_TRUE(render(plate, p, t, threaded, {}, 4).ok());
    EXPECT_EQ(tiled.pixels, whole.pixels);
    EXPECT_EQ(threaded.pixels, whole.pixels);
    purgeCaches();  // and a rebuilt scene gives the same bits
    Image again;
    ASSERT_TRUE(render(plate, p, t, again, {}, 2).ok());
    EXPECT_EQ(again.pixels, whole.pixels);
  }
}

TEST(Effect, HalfRenderScaleLooksLikeTheFullFrameDownsampled) {
  const Plate full = bowl(1.0), half = bowl(0.5);
  const EffectParams p = paramsFor(200, 160);
  Image a, b;
  ASSERT_TRUE(render(full, p, 0.6, a).ok());
  ASSERT_TRUE(render(half, p, 0.6, b, {}, 1, nullptr, 0.5).ok());
  ASSERT_EQ(b.width, 100);
  // Loose: the half-resolution mattes give outlines a fraction of a pixel apart, so a Voronoi
  // vertex right at the outline may fall on the other side; and a thin antialiased line is not
  // exactly the mean of four thinner ones. Sites (hence cells and cracks) are the same.
  double diff = 0, inkFull = 0, inkHalf = 0;
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 100; ++x) {
      double down = 0, plateDown = 0;
      for (int k = 0; k < 4; ++k) {
        down += 0.25 * a.at(2 * x + k % 2, 2 * y + k / 2)[1];
        plateDown += 0.25 * full.plate.at(2 * x + k % 2, 2 * y + k / 2)[1];
      }
      diff += std::fabs(down - b.at(x, y)[1]);
      inkFull += plateDown - down;
      inkHalf += half.plate.at(x, y)[1] - b.at(x, y)[1];
    }
  }
  EXPECT_GT(inkFull, 10);
  EXPECT_NEAR(inkHalf, inkFull, 0.1 * inkFull);
  EXPECT_LT(diff, 0.35 * inkFull);  // disjoint ink would be 2x
}

// A proxy render (render scale 0.5, 0.25: the host's inputs downsized by its box filter) is the
// full render's animation: the same sites, hence cells and crack graph, and at the defaults
// (Auto speed) the same crack timing; the crack graph's lengths in proportion.
TEST(Effect, ProxyScalesHaveTheFullRendersSitesAndTiming) {
  // The bowl drawn 4x (800 x 640): its quarter-scale proxy still has 160 lines, a block of the
  // sites' grid (1/64 of the height) 2.5 pixels.
  EffectParams p = defaultEffectParams(800, 640);
  p.impacts[0].position = {380, 200};
  auto sceneAt = [&](double scale, const Plate& plate) {
    EffectInputs in = plate.inputs();
    in.renderScale = scale;
    std::shared_ptr<const scene::Scene> sc;
    EXPECT_TRUE(scene::acquireScene(in, p, 1, sc).ok());
    scene::Cracks cracks;
    EXPECT_TRUE(scene::computeCracks(*sc, p, cracks, nullptr).ok());
    return std::make_pair(sc, cracks);
  };
  const Plate full = bowl(4.0);
  const auto [fullScene, fullCracks] = sceneAt(1.0, full);
  for (double scale : {0.5, 0.25}) {
    Plate proxy = full;
    const int factor = int(std::lround(1.0 / scale));
    for (Image* image : {&proxy.plate, &proxy.front, &proxy.back}) {
      *image = layouts::boxDownscaled(*image, factor);
    }
    const auto [sc, cracks] = sceneAt(scale, proxy);
    for (int l = 0; l < kLayerCount; ++l) {
      const auto& a = fullScene->layer[l].cells.sites;
      const auto& b = sc->layer[l].cells.sites;
      ASSERT_EQ(a.size(), b.size()) << scale;
      // At 0.5 the grid's blocks (5 proxy pixels) lie on pixel edges and the matte's covers
      // are the full render's; at 0.25 a block is 2.5 pixels, the pixels on its edges are
      // shared with the next block as if the matte were flat in them, and a few blocks near
      // one half of cover fall the other way (measured: 2 sites of 70 move).
      int moved = 0;
      for (const Site& s : a) {
        // The same site under the same key, hence the same piece id (matched by key: the
        // sites are numbered by place, so one site moved renumbers those after it).
        const auto same = std::find_if(b.begin(), b.end(), [&](const Site& t) {
          return t.key == s.key && distance(t.position, s.position) < 1e-9;
        });
        moved += same == b.end();
      }
      EXPECT_LE(moved, scale == 0.5 ? 0 : 8) << scale << " layer " << l;
    }
    // The outline traced from fewer pixels moves the graph's ends by a fraction of a pixel.
    EXPECT_NEAR(cracks.release, fullCracks.release, 0.01) << scale;
  }
}

// `image` made `scale` times as large by a box filter one output pixel wide (the area of each
// input pixel under the output pixel), as a host makes a proxy; `w` x `h` pixels.
Image boxResampled(const Image& image, double scale, int w, int h) {
  Image out(w, h, image.channels, 0.0f);
  auto overlap = [](double a1, double a2, double b1, double b2) {
    return std::max(0.0, std::min(a2, b2) - std::max(a1, b1));
  };
  const double span = 1.0 / scale;  // input pixels an output pixel covers
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double x1 = x * span, x2 = (x + 1) * span, y1 = y * span, y2 = (y + 1) * span;
      for (int c = 0; c < image.channels; ++c) {
        double sum = 0;
        for (int j = int(y1); j < std::min(image.height, int(std::ceil(y2))); ++j) {
          for (int i = int(x1); i < std::min(image.width, int(std::ceil(x2))); ++i) {
            sum += overlap(x1, x2, i, i + 1) * overlap(y1, y2, j, j + 1) * image.at(i, j)[c];
          }
        }
        out.at(x, y)[c] = float(sum / (span * span));
      }
    }
  }
  return out;
}

// A proxy scale that does not divide the frame into whole pixels (a host's proxy image has a
// part pixel more: 642 lines at 0.333 are 214 rows, 642.6 lines over the scale): given the
// frame's canonical size (EffectInputs::frameWidth, frameHeight), the scene is laid out on the
// full frame, its sites those of the full render but for a few the proxy's matte moves.
TEST(Effect, AProxyGivenTheFramesSizeHasTheFullFramesSites) {
  constexpr int kW = 800, kH = 642;  // no whole number of pixels at 0.333, 0.3 or 0.1
  const auto back = test::ellipse({400, 321}, 280, 220);
  const auto front = test::subtract(back, test::ellipse({400, 381}, 240, 120));
  const EffectParams p = defaultEffectParams(kW, kH);
  Plate full;
  full.back = test::matteOf(back, kW, kH);
  full.front = test::matteOf(front, kW, kH);
  full.plate = test::plateOf(full.back);
  std::shared_ptr<const scene::Scene> fullScene;
  ASSERT_TRUE(scene::acquireScene(full.inputs(), p, 1, fullScene).ok());
  for (double scale : {0.333, 0.3, 0.1}) {
    SCOPED_TRACE("scale " + std::to_string(scale));
    const int w = int(std::ceil(kW * scale - 1e-9)), h = int(std::ceil(kH * scale - 1e-9));
    Plate proxy;
    proxy.back = boxResampled(full.back, scale, w, h);
    proxy.front = boxResampled(full.front, scale, w, h);
    proxy.plate = boxResampled(full.plate, scale, w, h);
    EffectInputs in = proxy.inputs();
    in.renderScale = scale;
    in.frameWidth = kW;
    in.frameHeight = kH;
    std::shared_ptr<const scene::Scene> sc;
    ASSERT_TRUE(scene::acquireScene(in, p, 1, sc).ok());
    EXPECT_EQ(sc->frameWidth, kW);
    EXPECT_EQ(sc->frameHeight, kH);
    for (int l = 0; l < kLayerCount; ++l) {
      const auto& a = fullScene->layer[l].cells.sites;
      const auto& b = sc->layer[l].cells.sites;
      int moved = 0;
      for (const Site& s : a) {
        const auto same = std::find_if(b.begin(), b.end(), [&](const Site& t) {
          return t.key == s.key && distance(t.position, s.position) < 1e-9;
        });
        moved += same == b.end();
      }
      // Measured: 12 and 13 of the front half's 40 move at 0.333 and 0.3 (a thin crescent,
      // whose sites near the outline traced from fewer pixels are kept or not), 0 to 2 of the
      // others; laid out on the frame the proxy's rows make (642.6 or 650 lines), all 70 do.
      ASSERT_EQ(a.size(), b.size()) << "layer " << l;
      EXPECT_LE(moved, int(a.size()) / 3) << "layer " << l << ": " << moved << " of " << a.size();
    }
  }
}

std::string errorOf(const Plate& plate, const EffectParams& p, Diagnostics* d = nullptr) {
  Image out;
  const Status s = render(plate, p, 0.5, out, {}, 1, d);
  return s.ok() ? "ok" : s.message();
}

TEST(Effect, BadInputsGiveClearMessages) {
  Plate plate = bowl();
  const EffectParams good = paramsFor(200, 160);

  Plate empty = plate;
  empty.front = Image(200, 160, 1, 0.0f);
  EXPECT_EQ(errorOf(empty, good).rfind("FrontMatte is empty: ", 0), 0u);

  Plate faint = plate;
  for (float& v : faint.front.pixels) v *= 0.3f;  // nothing above the threshold
  EXPECT_NE(errorOf(faint, good).find("FrontMatte has nothing to crack"), std::string::npos);

  Plate small = plate;
  small.back = Image(100, 80, 1, 1.0f);
  EXPECT_NE(errorOf(small, good).find("BackMatte is 100x80 but Source is 200x160"),
            std::string::npos);

  Plate specks = plate;
  for (int y = 0; y < 160; ++y) {
    for (int x = 0; x < 200; ++x)
      specks.front.at(x, y)[0] = (x % 2 == 0 && y % 2 == 0) ? 1.0f : 0.0f;
  }
  EffectParams noMinimum = good;
  noMinimum.contours.minArea = 0;
  EXPECT_NE(errorOf(specks, noMinimum).find("FrontMatte has 8000 separate specks: raise Minimum"),
            std::string::npos)
      << errorOf(specks, noMinimum);

  EffectParams p = good;
  p.sites[kFrontLayer].count = 0;
  EXPECT_NE(errorOf(plate, p).find("Front Cell Count is 0"), std::string::npos);
  p = good;
  p.sites[kBackLayer].count = 100000;
  EXPECT_NE(errorOf(plate, p).find("Back Cell Count is 100000"), std::string::npos);
  p = good;
  p.timing.speed = std::nan("");
  EXPECT_NE(errorOf(plate, p).find("Speed"), std::string::npos);
  p = good;
  p.drawing.width0 = std::nan("");
  EXPECT_NE(errorOf(plate, p).find("Width"), std::string::npos);
  p = good;
  p.impacts[0].position.x = std::nan("");
  EXPECT_NE(errorOf(plate, p).find("Impact 1 Position is not a number"), std::string::npos);
  p = good;
  p.impacts[0].enabled = false;
  EXPECT_NE(errorOf(plate, p).find("enable at least one impact point"), std::string::npos);

  EffectInputs none;
  Image out(10, 10, 4);
  FrameRequest r;
  r.window = out.rect();
  EXPECT_NE(renderFrame(none, good, r, ImageView::of(out), nullptr).message().find("Source"),
            std::string::npos);
}

TEST(Effect, ImpactOutsideTheObjectIsSnappedWithAWarning) {
  const Plate plate = bowl();
  EffectParams p = paramsFor(200, 160);
  p.impacts[0].position = {190, 10};
  Diagnostics d;
  EXPECT_EQ(errorOf(plate, p, &d), "ok");
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("Impact 1 at (190, 10) is outside the object"), std::string::npos)
      << d.warnings[0];
  Diagnostics again;  // the frames after the first share its crack state: each still says so
  EXPECT_EQ(errorOf(plate, p, &again), "ok");
  EXPECT_EQ(again.warnings, d.warnings);
  Diagnostics none;
  EXPECT_EQ(errorOf(plate, paramsFor(200, 160), &none), "ok");
  EXPECT_TRUE(none.warnings.empty());
}

// The crack state is shared by every frame of a scene and its impacts, timing and drawing: the
// same object for the same parameters, the state computeCracks gives, another one when an impact
// moves.
TEST(Effect, FramesShareTheCrackStateOfTheirSceneAndParameters) {
  const Plate plate = bowl();
  EffectParams p = paramsFor(200, 160);
  const EffectInputs in = plate.inputs();
  std::shared_ptr<const scene::Scene> sc;
  ASSERT_TRUE(scene::acquireScene(in, p, 1, sc).ok());
  std::shared_ptr<const scene::Cracks> first, second, moved;
  ASSERT_TRUE(scene::acquireCracks(*sc, p, first, nullptr).ok());
  ASSERT_TRUE(scene::acquireCracks(*sc, p, second, nullptr).ok());
  EXPECT_EQ(first.get(), second.get());
  scene::Cracks computed;
  ASSERT_TRUE(scene::computeCracks(*sc, p, computed, nullptr).ok());
  EXPECT_EQ(first->start, computed.start);
  EXPECT_EQ(first->release, computed.release);
  for (int l = 0; l < sc->layerCount; ++l) {
    EXPECT_EQ(first->timing[l].nodeTime, computed.timing[l].nodeTime) << l;
    ASSERT_EQ(first->paths[l].size(), computed.paths[l].size()) << l;
    for (std::size_t i = 0; i < computed.paths[l].size(); ++i) {
      EXPECT_EQ(first->paths[l][i].points, computed.paths[l][i].points) << l << " " << i;
    }
  }
  // Each of what the state is made from gives another one: an impact's place, the crack speed,
  // the zig paths' seed.
  EffectParams at = p;
  at.impacts[0].position.x += 12;
  ASSERT_TRUE(scene::acquireCracks(*sc, at, moved, nullptr).ok());
  EXPECT_NE(moved.get(), first.get());
  EXPECT_NE(moved->timing[kFrontLayer].nodeTime, first->timing[kFrontLayer].nodeTime);
  EffectParams faster = p;
  faster.timing.speed = 900.0;
  ASSERT_TRUE(scene::acquireCracks(*sc, faster, moved, nullptr).ok());
  EXPECT_NE(moved.get(), first.get());
  EXPECT_NE(moved->timing[kFrontLayer].nodeTime, first->timing[kFrontLayer].nodeTime);
  EffectParams seeded = p;
  seeded.drawing.seed += 1;
  ASSERT_TRUE(scene::acquireCracks(*sc, seeded, moved, nullptr).ok());
  EXPECT_NE(moved.get(), first.get());
  bool zigged = false;
  for (std::size_t i = 0; i < first->paths[kFrontLayer].size(); ++i) {
    zigged = zigged || moved->paths[kFrontLayer][i].points != first->paths[kFrontLayer][i].points;
  }
  EXPECT_TRUE(zigged);
}

TEST(Effect, ConcurrentRendersOfOneSceneBuildItOnceAndAgree) {
  const Plate plate = bowl();
  const EffectParams p = paramsFor(200, 160);
  purgeCaches();
  const int builds = scene::sceneBuilds();
  std::vector<Image> outs(4, Image(200, 160, 4));
  std::vector<std::thread> threads;
  std::atomic<int> failures{0};
  for (int k = 0; k < 4; ++k) {
    threads.emplace_back([&, k] {
      FrameRequest r;
      r.time = 0.4;
      r.window = outs[k].rect();
      if (!renderFrame(plate.inputs(), p, r, ImageView::of(outs[k]), nullptr).ok()) ++failures;
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(failures.load(), 0);
  EXPECT_EQ(scene::sceneBuilds(), builds + 1);
  for (int k = 1; k < 4; ++k) EXPECT_EQ(outs[k].pixels, outs[0].pixels);
}

// Hashes handed in by the caller (hashInputs') key the caches as the images' own would: the same
// frame, and the scene built once for both renders; a wrong matte hash is believed (a new scene),
// which shows that they are used.
TEST(Effect, GivenInputHashesKeyTheCachesLikeTheImages) {
  const Plate plate = bowl();
  const EffectParams p = paramsFor(200, 160);
  purgeCaches();
  FrameRequest r;
  r.time = 1.2;  // the fracture phase: the textures are keyed too
  r.window = {0, 0, 200, 160};
  Image plain(200, 160, 4), hashed(200, 160, 4), wrong(200, 160, 4);
  const int builds = scene::sceneBuilds();
  ASSERT_TRUE(renderFrame(plate.inputs(), p, r, ImageView::of(plain), nullptr).ok());
  EffectInputs in = plate.inputs();
  InputHashes hashes;
  const std::uint64_t all = hashInputs(in, 1, &hashes);
  EXPECT_EQ(all, hashInputs(in, 1));
  // Known hashes are taken as they are: the true ones give the same key, another one another.
  EXPECT_EQ(hashInputs(in, 1, nullptr, &hashes), all);
  InputHashes source{};
  source.image[InputHashes::kSource] = hashes.image[InputHashes::kSource] ^ 1;
  EXPECT_NE(hashInputs(in, 1, nullptr, &source), all);
  in.hashes = &hashes;
  ASSERT_TRUE(renderFrame(in, p, r, ImageView::of(hashed), nullptr).ok());
  EXPECT_EQ(scene::sceneBuilds(), builds + 1);
  EXPECT_EQ(hashed.pixels, plain.pixels);
  InputHashes other = hashes;
  other.image[1] ^= 1;  // the front matte's
  in.hashes = &other;
  ASSERT_TRUE(renderFrame(in, p, r, ImageView::of(wrong), nullptr).ok());
  EXPECT_EQ(scene::sceneBuilds(), builds + 2);
  EXPECT_EQ(wrong.pixels, plain.pixels);
}

Image flatRgba(int w, int h, float r, float g, float b) {
  Image im(w, h, 4, 1.0f);
  for (int i = 0; i < w * h; ++i) im.pixels[std::size_t(i) * 4] = r;
  for (int i = 0; i < w * h; ++i) im.pixels[std::size_t(i) * 4 + 1] = g;
  for (int i = 0; i < w * h; ++i) im.pixels[std::size_t(i) * 4 + 2] = b;
  return im;
}

// The side texture is an input like the others: it enters the inputs' hash, and a render with
// another texture (or none) after one with a texture shows the new one, never a cached frame
// of the old; the same texture again gives the same bits.
TEST(Effect, TheSideTextureKeysTheFrameAndIsNeverTakenFromAnotherRender) {
  const Plate plate = bowl();
  const EffectParams p = paramsFor(200, 160);
  FrameRequest r;
  r.time = 1.2;  // the pieces have fallen: their sides show
  r.window = {0, 0, 200, 160};
  const Image red = flatRgba(200, 160, 0.9f, 0.05f, 0.05f);
  const Image blue = flatRgba(200, 160, 0.05f, 0.05f, 0.9f);
  EffectInputs in = plate.inputs();
  const std::uint64_t none = hashInputs(in, 1);
  Image plain(200, 160, 4), withRed(200, 160, 4), withBlue(200, 160, 4), again(200, 160, 4);
  ASSERT_TRUE(renderFrame(in, p, r, ImageView::of(plain), nullptr).ok());
  in.sideTexture = &red;
  const std::uint64_t redKey = hashInputs(in, 1);
  ASSERT_TRUE(renderFrame(in, p, r, ImageView::of(withRed), nullptr).ok());
  in.sideTexture = &blue;
  EXPECT_NE(hashInputs(in, 1), redKey);
  EXPECT_NE(redKey, none);
  ASSERT_TRUE(renderFrame(in, p, r, ImageView::of(withBlue), nullptr).ok());
  in.sideTexture = &red;
  ASSERT_TRUE(renderFrame(in, p, r, ImageView::of(again), nullptr).ok());
  EXPECT_NE(withRed.pixels, plain.pixels);
  EXPECT_NE(withBlue.pixels, withRed.pixels);
  EXPECT_EQ(again.pixels, withRed.pixels);
}

TEST(Effect, ASideTextureThatCannotBeUsedIsRefusedByName) {
  const Plate plate = bowl();
  EffectParams p = paramsFor(200, 160);
  FrameRequest r;
  r.time = 0.0;  // refused on every frame, not only once the sides show
  r.window = {0, 0, 200, 160};
  Image out(200, 160, 4);
  EffectInputs in = plate.inputs();
  p.fragments.sides[kFrontLayer].tone = SideTone::Texture;
  Status s = renderFrame(in, p, r, ImageView::of(out), nullptr);
  EXPECT_NE(s.message().find("Front Sides is Texture but the SideTexture input is not connected"),
            std::string::npos)
      << s.message();
  const Image small = flatRgba(100, 80, 0.5f, 0.5f, 0.5f);
  in.sideTexture = &small;
  s = renderFrame(in, p, r, ImageView::of(out), nullptr);
  EXPECT_NE(s.message().find("SideTexture is 100x80 but Source is 200x160"), std::string::npos)
      << s.message();
  Image notANumber = flatRgba(200, 160, 0.5f, 0.5f, 0.5f);
  notANumber.pixels[77] = std::numeric_limits<float>::quiet_NaN();
  in.sideTexture = &notANumber;
  s = renderFrame(in, p, r, ImageView::of(out), nullptr);
  EXPECT_NE(s.message().find("SideTexture has NaN"), std::string::npos) << s.message();
}

// The cracked texture covers the texture's window (the box its matte covers) and is the texture
// itself before the cracks; later it carries them over the whole layer.
TEST(Effect, CrackedTexturesCarryTheCracksOverTheWholeLayer) {
  const Plate plate = bowl();
  const EffectParams p = paramsFor(200, 160);
  std::shared_ptr<const scene::Scene> sc;
  ASSERT_TRUE(scene::acquireScene(plate.inputs(), p, 1, sc).ok());
  scene::Cracks cracks;
  ASSERT_TRUE(scene::computeCracks(*sc, p, cracks, nullptr).ok());
  std::shared_ptr<const Layers> textures;
  ASSERT_TRUE(scene::acquireTextures(*sc, plate.inputs(), 1, textures).ok());
  ASSERT_TRUE(textures->hasTextures());
  for (int layer : {kFrontLayer, kBackLayer}) {
    const Image& texture = textures->texture[layer];
    Image cracked;
    scene::crackedTexture(*sc, cracks, *textures, p.drawing, layer, 0.0, 1, cracked);
    const PixelRect w = cracked.rect();
    EXPECT_TRUE(w == texture.rect());
    EXPECT_GT(w.width() * w.height(), 2000);
    EXPECT_LT(w.width() * w.height(), 200 * 160);
    ASSERT_EQ(cracked.width, texture.width);
    ASSERT_EQ(cracked.height, texture.height);
    EXPECT_EQ(std::memcmp(cracked.data(), texture.data(), texture.sampleCount() * 4), 0)
        << "before the cracks: the texture itself, to the bit";
    const double late = cracks.release + 1.0;
    scene::crackedTexture(*sc, cracks, *textures, p.drawing, layer, late, 1, cracked);
    EXPECT_TRUE(cracked.rect() == w);
    int inked = 0, hidden = 0;
    for (int y = w.y1; y < w.y2; ++y) {
      for (int x = w.x1; x < w.x2; ++x) {
        const float* o = cracked.atFrame(x, y);
        const float* t = textures->texel(layer, x, y);
        EXPECT_EQ(o[3], t[3]);  // atop: coverage unchanged
        if (t[3] == 0) {
          EXPECT_EQ(o[0], t[0]);
        }
        inked += o[0] < t[0] - 0.2f;
        hidden += plate.front.at(x, y)[0] == 1.0f && o[0] < t[0] - 0.2f;
      }
    }
    EXPECT_GT(inked, 150) << layer;
    // The back half is cracked where the front half hides it too: the fragments reveal it.
    if (layer == kBackLayer) {
      EXPECT_GT(hidden, 50);
    }
  }
}

TEST(Effect, DefaultsCrackA1080pObjectWithinTheFirstSecond) {
  Plate plate;
  plate.back = test::ellipseMatte({960, 560}, 420, 380, 1920, 1080);
  plate.front = test::ellipseMatte({960, 500}, 400, 320, 1920, 1080);
  plate.plate = Image(1920, 1080, 4, 0.5f);
  const EffectParams p = defaultEffectParams(1920, 1080);
  std::shared_ptr<const scene::Scene> sc;
  ASSERT_TRUE(scene::acquireScene(plate.inputs(), p, 2, sc).ok());
  scene::Cracks cracks;
  ASSERT_TRUE(scene::computeCracks(*sc, p, cracks, nullptr).ok());
  EXPECT_GT(cracks.start, 0.0);       // frame 0 is the plate
  EXPECT_LT(cracks.start, 1.0 / 24);  // frame 1 already cracks
  EXPECT_LT(cracks.release, 1.0);     // both halves cracked through within a second
  EXPECT_GT(cracks.timing[kBackLayer].start, cracks.timing[kFrontLayer].complete);  // FH first
  EXPECT_GT(cracks.release, 0.3);  // and the growth is visible over several frames
}

}  // namespace
}  // namespace crackfx
