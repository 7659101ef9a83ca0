// The fracture render is a pure function of its inputs and each pixel's coordinates: the whole
// frame equals the same frame rendered as tiles (cut off the packet grid), any thread count
// gives the same bits, and a second render in the same process gives the first one's bits.
#include <gtest/gtest.h>

#include <cstring>

#include "crackfx/render.h"
#include "render/render_test_scene.h"

namespace crackfx {
namespace {

constexpr int kW = 320, kH = 240;

struct Fixture {
  render::TestShatter shatter = render::makeTestShatter(kW, kH, 70, 5);
  std::vector<Pose> poses = render::scatteredPoses(shatter.fragments, 0.45, 9);
  RenderParams settings = render::renderParamsWithShadows();

  Fixture() {
    // Half-transparent strips in the texture, so front faces also show what is behind them.
    for (int y = 0; y < kH; y += 9) {
      for (int x = 0; x < kW; ++x) {
        for (int c = 0; c < 4; ++c) shatter.texture.at(x, y)[c] *= 0.5f;
      }
    }
  }
  Image whole(double scale, int threads) const {
    Image out(int(kW * scale), int(kH * scale), 4);
    const Status s = renderFracture(shatter.view(), poses, settings, out.rect(), scale, threads,
                                    ImageView::of(out));
    EXPECT_TRUE(s.ok()) << s.message();
    return out;
  }
};

// Scaled textures for a render scale below 1: nearest texel, enough for a comparison.
void downscale(Fixture& f, double scale) {
  auto shrink = [&](const Image& in) {
    Image out(int(kW * scale), int(kH * scale), 4);
    for (int y = 0; y < out.height; ++y) {
      for (int x = 0; x < out.width; ++x) {
        std::memcpy(out.at(x, y), in.at(int(x / scale), int(y / scale)), 4 * sizeof(float));
      }
    }
    return out;
  };
  f.shatter.texture = shrink(f.shatter.texture);
  f.shatter.background = shrink(f.shatter.background);
}

TEST(RenderDeterminism, TheSceneShowsEdgesSidesAndTransparency) {
  const Fixture f;
  const Image out = f.whole(1.0, 1);
  int changed = 0;
  for (std::size_t i = 0; i < out.pixels.size(); i += 4) {
    changed += std::memcmp(&out.pixels[i], &f.shatter.background.pixels[i], 16) != 0;
  }
  EXPECT_GT(changed, kW * kH / 10);  // a meaningful comparison: fragments fill part of the frame
}

TEST(RenderDeterminism, TilesEqualTheWholeFrameBitForBit) {
  const Fixture f;
  const Image reference = f.whole(1.0, 1);
  std::shared_ptr<const FractureFrame> frame;
  ASSERT_TRUE(prepareFractureFrame(f.shatter.view(), f.poses, f.settings, frame).ok());
  // Four tiles cut off the 4-pixel packet grid, each into its own buffer.
  const int cx = 101, cy = 77;
  const PixelRect tiles[4] = {{0, 0, cx, cy}, {cx, 0, kW, cy}, {0, cy, cx, kH}, {cx, cy, kW, kH}};
  for (const PixelRect& tile : tiles) {
    Image buffer(tile.width(), tile.height(), 4);
    ImageView view = ImageView::of(buffer);
    view.bounds = tile;
    ASSERT_TRUE(renderFractureFrame(*frame, tile, 1.0, 2, view).ok());
    for (int y = tile.y1; y < tile.y2; ++y) {
      ASSERT_EQ(std::memcmp(view.at(tile.x1, y), reference.at(tile.x1, y),
                            std::size_t(tile.width()) * 4 * sizeof(float)),
                0)
          << "row " << y << " of tile " << tile.x1 << "," << tile.y1;
    }
  }
}

TEST(RenderDeterminism, OneThreadEqualsFourBitForBit) {
  const Fixture f;
  EXPECT_EQ(f.whole(1.0, 1).pixels, f.whole(1.0, 4).pixels);
}

// Catches state a render keeps or advances for the next one (a random state, a cache, a
// scratch buffer read before it is written), which a host rendering frames in any order in
// one process would show. Other processes are compared by the render references (tests/render:
// each frame rendered by a fresh crackfx process against committed bits) and
// ProxyTest.ProxyFramesAreTheSameInEveryProcess.
TEST(RenderDeterminism, ASecondRenderInTheSameProcessGivesTheSameBits) {
  const Fixture f;
  const Image a = f.whole(1.0, 2);
  const Image b = f.whole(1.0, 2);
  EXPECT_EQ(a.pixels, b.pixels);
}

TEST(RenderDeterminism, HalfScaleTilesEqualTheWholeFrame) {
  Fixture f;
  downscale(f, 0.5);
  const Image reference = f.whole(0.5, 1);
  Image tiled(kW / 2, kH / 2, 4);
  const PixelRect tiles[2] = {{0, 0, 63, kH / 2}, {63, 0, kW / 2, kH / 2}};
  for (const PixelRect& tile : tiles) {
    ASSERT_TRUE(
        renderFracture(f.shatter.view(), f.poses, f.settings, tile, 0.5, 3, ImageView::of(tiled))
            .ok());
  }
  EXPECT_EQ(tiled.pixels, reference.pixels);
}

// A background given as a base with a patch over a window renders exactly as the same picture
// given whole, for the clean and the painted background alike (shadows, pieces in front,
// half-transparent texture); a patch outside its base is refused.
TEST(RenderDeterminism, BackgroundPatchesAreTheBackgroundsTheyMake) {
  const Fixture f;
  const PixelRect window{60, 40, 250, 170};
  auto shifted = [&](const Image& in, float add) {
    Image out = in;
    for (float& v : out.pixels) v = v * 0.5f + add;
    return out;
  };
  const Image base = shifted(f.shatter.background, 0.1f);
  const Image paintedBase = shifted(f.shatter.background, 0.3f);
  Image patch(window, 4), paintedPatch = patch;
  Image whole = base, paintedWhole = paintedBase;
  for (int y = window.y1; y < window.y2; ++y) {
    for (int x = window.x1; x < window.x2; ++x) {
      for (int c = 0; c < 4; ++c) {
        const float v = f.shatter.background.at(x, y)[c];
        patch.atFrame(x, y)[c] = whole.at(x, y)[c] = v;
        paintedPatch.atFrame(x, y)[c] = paintedWhole.at(x, y)[c] = 0.8f * v;
      }
    }
  }
  for (float fade : {1.0f, 0.5f}) {
    FractureScene given = f.shatter.view();
    given.background = &whole;
    given.paintedBackground = &paintedWhole;
    given.backgroundFade = fade;
    FractureScene patched = given;
    patched.background = &base;
    patched.backgroundPatch = &patch;
    patched.paintedBackground = &paintedBase;
    patched.paintedPatch = &paintedPatch;
    Image a(kW, kH, 4), b(kW, kH, 4);
    ASSERT_TRUE(renderFracture(given, f.poses, f.settings, a.rect(), 1.0, 2, ImageView::of(a)));
    ASSERT_TRUE(renderFracture(patched, f.poses, f.settings, b.rect(), 1.0, 2, ImageView::of(b)));
    EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * 4), 0) << fade;
  }
  Image beyond = patch;
  beyond.x0 = kW - 10;
  FractureScene outside = f.shatter.view();
  outside.backgroundPatch = &beyond;
  Image out(kW, kH, 4);
  const Status s =
      renderFracture(outside, f.poses, f.settings, out.rect(), 1.0, 1, ImageView::of(out));
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("background patch"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace crackfx
