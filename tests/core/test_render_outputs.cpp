// The fracture render's outputs from one pass: each equals its own single render bit for bit;
// tiles, thread counts and a one-sample shutter change no bit of any of them; motion blur is the
// mean of its samples; the passes composite back into the Beauty; Coverage is the Fragments
// output of a render with its textures, black sides, no outline and no shadows; Id, Depth and
// Motion match a box whose answers are known; bad targets fail with a message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "crackfx/render.h"
#include "render/render_test_scene.h"

namespace crackfx {
namespace {

constexpr int kW = 320, kH = 240;

// Every output as an image of its own, window = the whole frame: first the kAveraged that
// motion blur averages, then those of the frame's own poses.
constexpr int kOutputs = 8, kAveraged = 5;
struct Outputs {
  Image beauty{kW, kH, 4}, fragments{kW, kH, 4}, shadow{kW, kH, 4}, idColour{kW, kH, 4};
  Image coverage{kW, kH, 4};
  Image id{kW, kH, 1}, depth{kW, kH, 1}, motion{kW, kH, 2};

  Image* all(int i) {
    Image* images[kOutputs] = {&beauty,   &fragments, &shadow, &idColour,
                               &coverage, &id,        &depth,  &motion};
    return images[i];
  }
  static constexpr const char* kNames[kOutputs] = {"beauty",   "fragments", "shadow", "idColour",
                                                   "coverage", "id",        "depth",  "motion"};

  RenderTargets targets(int only = -1) {
    RenderTargets t;
    ImageView* views[kOutputs] = {&t.beauty,   &t.fragments, &t.shadow, &t.idColour,
                                  &t.coverage, &t.id,        &t.depth,  &t.motion};
    for (int i = 0; i < kOutputs; ++i) {
      if (only < 0 || only == i) *views[i] = ImageView::of(*all(i));
    }
    return t;
  }
};

bool sameBits(const Image& a, const Image& b) {
  return a.pixels.size() == b.pixels.size() &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)) == 0;
}

struct Fixture {
  render::TestShatter shatter = render::makeTestShatter(kW, kH, 70, 5);
  Image coverageTexture{kW, kH, 4};  // a grey ramp across the texture's alpha
  FramePoses poses;
  RenderParams settings = render::renderParamsWithShadows();

  Fixture() {
    // Half-transparent strips in the texture, so front faces also show what is behind them.
    for (int y = 0; y < kH; y += 9) {
      for (int x = 0; x < kW; ++x) {
        for (int c = 0; c < 4; ++c) shatter.texture.at(x, y)[c] *= 0.5f;
      }
    }
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        const float a = shatter.texture.at(x, y)[3];
        float* c = coverageTexture.at(x, y);
        c[0] = c[1] = c[2] = a * float(x) / kW;
        c[3] = a;
      }
    }
    poses.poses = render::scatteredPoses(shatter.fragments, 0.6, 9);
    poses.motionEndPoses = render::scatteredPoses(shatter.fragments, 0.62, 9);
  }
  FractureScene scene() const {
    FractureScene s = shatter.view();
    s.coverageTexture[0] = &coverageTexture;
    return s;
  }
  void render(const FramePoses& p, const RenderTargets& t, int threads = 2) const {
    const Status s = renderFracture(scene(), p, settings, {0, 0, kW, kH}, 1.0, threads, t);
    ASSERT_TRUE(s.ok()) << s.message();
  }
};

TEST(RenderOutputs, TheSceneHasShadowsOnTheGroundAndOnFragments) {
  const Fixture f;
  Outputs all;
  f.render(f.poses, all.targets());
  Outputs noShadow;
  Fixture flat;
  flat.settings.light.shadowDarkness = 0.0;
  flat.render(flat.poses, noShadow.targets());
  int ground = 0, onFragments = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      ground += *all.shadow.at(x, y) > 0;
      const bool covered = all.fragments.at(x, y)[3] == 1.0f;
      onFragments += covered && all.fragments.at(x, y)[0] < noShadow.fragments.at(x, y)[0];
    }
  }
  EXPECT_GT(ground, kW * kH / 50);
  EXPECT_GT(onFragments, 200);  // pieces shadow each other
}

TEST(RenderOutputs, EachOutputOfACombinedRenderEqualsItsSingleRender) {
  const Fixture f;
  Outputs combined;
  f.render(f.poses, combined.targets());
  for (int i = 0; i < kOutputs; ++i) {
    Outputs single;
    f.render(f.poses, single.targets(i));
    EXPECT_TRUE(sameBits(*combined.all(i), *single.all(i))) << Outputs::kNames[i];
  }
}

TEST(RenderOutputs, TilesAndThreadsChangeNoBitOfAnyOutput) {
  const Fixture f;
  Outputs whole;
  f.render(f.poses, whole.targets(), 1);
  Outputs threaded;
  f.render(f.poses, threaded.targets(), 4);
  for (int i = 0; i < kOutputs; ++i) {
    EXPECT_TRUE(sameBits(*whole.all(i), *threaded.all(i))) << Outputs::kNames[i];
  }
  std::shared_ptr<const FractureFrame> frame;
  ASSERT_TRUE(prepareFractureFrame(f.scene(), f.poses, f.settings, frame).ok());
  Outputs tiled;
  const int cx = 101, cy = 77;  // off the 4-pixel packet grid
  const PixelRect tiles[4] = {{0, 0, cx, cy}, {cx, 0, kW, cy}, {0, cy, cx, kH}, {cx, cy, kW, kH}};
  for (const PixelRect& tile : tiles) {
    ASSERT_TRUE(renderFractureFrame(*frame, tile, 1.0, 3, tiled.targets()).ok());
  }
  for (int i = 0; i < kOutputs; ++i) {
    EXPECT_TRUE(sameBits(*whole.all(i), *tiled.all(i))) << Outputs::kNames[i];
  }
}

TEST(RenderOutputs, OneShutterSampleIsNoMotionBlurBitForBit) {
  const Fixture f;
  Outputs still;
  f.render(f.poses, still.targets());
  FramePoses blurred = f.poses;
  blurred.shutter = {f.poses.poses};
  Outputs once;
  f.render(blurred, once.targets());
  for (int i = 0; i < kOutputs; ++i) {
    EXPECT_TRUE(sameBits(*still.all(i), *once.all(i))) << Outputs::kNames[i];
  }
}

// Two samples: the averaged outputs are the mean (a + b) / 2 of the samples' own renders; the
// Id, Depth and Motion outputs stay those of the frame's own poses.
TEST(RenderOutputs, MotionBlurIsTheMeanOfItsSamples) {
  const Fixture f;
  FramePoses a = f.poses, b = f.poses;
  b.poses = render::scatteredPoses(f.shatter.fragments, 0.64, 9);
  Outputs ra, rb, still;
  f.render(a, ra.targets());
  f.render(b, rb.targets());
  f.render(f.poses, still.targets());
  FramePoses blurred = f.poses;
  blurred.shutter = {a.poses, b.poses};
  Outputs mean;
  f.render(blurred, mean.targets());
  for (int i = 0; i < kAveraged; ++i) {
    Image expected = *ra.all(i);
    for (std::size_t k = 0; k < expected.pixels.size(); ++k) {
      expected.pixels[k] += rb.all(i)->pixels[k];
      expected.pixels[k] /= 2.0f;
    }
    EXPECT_TRUE(sameBits(expected, *mean.all(i))) << Outputs::kNames[i];
    EXPECT_FALSE(sameBits(*ra.all(i), *rb.all(i))) << Outputs::kNames[i];  // the test means it
  }
  for (int i = kAveraged; i < kOutputs; ++i) {
    EXPECT_TRUE(sameBits(*still.all(i), *mean.all(i))) << Outputs::kNames[i];
  }
}

// The render Coverage stands for: its textures as the front faces', black sides, no outline,
// no shadows; its Fragments output. Still and blurred (the shutter's pose sets in order).
Image coverageByItsOwnRender(const Fixture& f, const FramePoses& poses) {
  Fixture own;
  own.poses = poses;
  for (Fragment& fragment : own.shatter.fragments) {
    std::fill(fragment.sideColour, fragment.sideColour + 3, 0.0f);
  }
  own.shatter.texture = f.coverageTexture;
  own.settings.outline.enabled = false;
  own.settings.light.shadowDarkness = 0.0;
  Outputs o;
  own.render(poses, o.targets(1));
  return o.fragments;
}

TEST(RenderOutputs, CoverageIsTheFragmentsOfItsOwnRenderBitForBit) {
  const Fixture f;
  FramePoses blurred = f.poses;
  blurred.shutter = {f.poses.poses, render::scatteredPoses(f.shatter.fragments, 0.64, 9)};
  for (const FramePoses* poses : {&f.poses, static_cast<const FramePoses*>(&blurred)}) {
    Outputs all;
    f.render(*poses, all.targets());
    const Image expected = coverageByItsOwnRender(f, *poses);
    EXPECT_TRUE(sameBits(expected, all.coverage)) << poses->shutter.size() << " shutter samples";
    EXPECT_FALSE(sameBits(expected, all.fragments));  // the test means it
  }
}

// Beauty = Fragments over (Background darkened by darkness x Shadow), as render.h says.
TEST(RenderOutputs, ThePassesCompositeIntoTheBeauty) {
  const Fixture f;
  Outputs o;
  f.render(f.poses, o.targets());
  const float d = float(f.settings.light.shadowDarkness);
  float worst = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const float* fr = o.fragments.at(x, y);
      const float* bg = f.shatter.background.at(x, y);
      const float s = d * o.shadow.at(x, y)[0];
      const float under[4] = {bg[0] * (1 - s), bg[1] * (1 - s), bg[2] * (1 - s),
                              s + bg[3] * (1 - s)};
      for (int c = 0; c < 4; ++c) {
        worst = std::max(worst, std::fabs(fr[c] + (1 - fr[3]) * under[c] - o.beauty.at(x, y)[c]));
      }
    }
  }
  EXPECT_LT(worst, 2e-5f);
}

// A box 4 m ahead of a level camera 1 m up, moving 0.1 m to the right over two frames.
struct MovingBox {
  Camera camera = render::makeTestCamera(kW, kH, 40.0, 1.0, 0.0);
  std::vector<Fragment> fragments;
  Image texture{kW, kH, 4, 1.0f};
  Image background{kW, kH, 4, 0.5f};
  FramePoses poses;

  MovingBox() {
    fragments.push_back(render::makeBox({0.3, 0.3, 0.3}, 7, 0));
    fragments[0].rest.translation = {0, 1, -4};
    poses.poses = restPoses(fragments);
    poses.motionEndPoses = poses.poses;
    poses.motionEndPoses[0].translation.x += 0.1;
    poses.motionFrames = 2.0;
  }
  Outputs render() const {
    FractureScene s;
    s.camera = &camera;
    s.fragments = &fragments;
    s.texture[0] = &texture;
    s.coverageTexture[0] = &texture;
    s.background = &background;
    Outputs o;
    const Status st = renderFracture(s, poses, render::renderParamsWithShadows(), {0, 0, kW, kH},
                                     1.0, 1, o.targets());
    EXPECT_TRUE(st.ok()) << st.message();
    return o;
  }
};

TEST(RenderOutputs, IdDepthAndMotionOfAKnownBox) {
  const MovingBox box;
  const Outputs o = box.render();
  const int cx = kW / 2, cy = kH / 2;
  EXPECT_EQ(*o.id.at(cx, cy), 7.0f);
  EXPECT_NEAR(*o.depth.at(cx, cy), 3.7, 1e-5);  // the front face, 0.3 m before the centre
  // Pinhole: a move parallel to the image plane by 0.1 m at depth 3.7 m is f x 0.1 / 3.7
  // pixels, here over 2 frames.
  EXPECT_NEAR(o.motion.at(cx, cy)[0], box.camera.focal * 0.1 / 3.7 / 2.0, 1e-4);
  EXPECT_NEAR(o.motion.at(cx, cy)[1], 0.0, 1e-6);
  float colour[3];
  fragmentIdColour(7, colour);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(o.idColour.at(cx, cy)[c], colour[c]);
  EXPECT_EQ(o.idColour.at(cx, cy)[3], 1.0f);

  const int sky = kH - 3, ground = 3;
  EXPECT_EQ(*o.id.at(5, sky), -1.0f);
  EXPECT_EQ(*o.depth.at(5, sky), std::numeric_limits<float>::infinity());
  EXPECT_EQ(o.idColour.at(5, sky)[3], 0.0f);
  EXPECT_EQ(o.motion.at(5, sky)[0], 0.0f);
  const Ray r = box.camera.ray({5.5, ground + 0.5});
  const double groundDepth = (r.origin.y / -r.direction.y) * r.direction.z * -1.0;
  EXPECT_NEAR(*o.depth.at(5, ground), groundDepth, 1e-3 * groundDepth);
  EXPECT_EQ(*o.id.at(5, ground), -1.0f);
}

// Depth and Id are never blended: a pixel on the box's outline takes the front-most sample's.
TEST(RenderOutputs, DepthAndIdAreNotBlendedAtEdges) {
  const MovingBox box;
  const Outputs o = box.render();
  int edges = 0;
  for (int x = 1; x < kW - 1; ++x) {
    const float a = o.idColour.at(x, kH / 2)[3];
    if (a == 0.0f || a == 1.0f) continue;
    ++edges;  // partly covered: the box is the front-most sample
    EXPECT_EQ(*o.id.at(x, kH / 2), 7.0f);
    EXPECT_NEAR(*o.depth.at(x, kH / 2), 3.7, 0.05);
  }
  EXPECT_EQ(edges, 2);
}

TEST(RenderOutputs, TheFragmentsOutputHasNoBackground) {
  const MovingBox box;
  const Outputs o = box.render();
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(o.fragments.at(5, kH - 3)[c], 0.0f);
    EXPECT_EQ(o.fragments.at(kW / 2, kH / 2)[c], o.beauty.at(kW / 2, kH / 2)[c]);
  }
}

TEST(RenderOutputs, BadTargetsAndPosesFailWithAMessage) {
  const MovingBox box;
  FractureScene s;
  s.camera = &box.camera;
  s.fragments = &box.fragments;
  s.texture[0] = &box.texture;
  s.background = &box.background;
  const RenderParams settings = defaultRenderParams();
  const PixelRect window{0, 0, kW, kH};
  auto message = [&](const FramePoses& p, const RenderTargets& t) {
    return renderFracture(s, p, settings, window, 1.0, 1, t).message();
  };
  Image three(kW, kH, 3), small(kW / 2, kH, 1);
  RenderTargets t;
  t.shadow = ImageView::of(three);
  EXPECT_NE(message(box.poses, t).find("Shadow output has 3 channels: give it 1 or 4"),
            std::string::npos);
  t = {};
  t.depth = ImageView::of(small);
  EXPECT_NE(message(box.poses, t).find("Depth output image does not cover"), std::string::npos);
  Image rgba(kW, kH, 4);
  t = {};
  t.coverage = ImageView::of(rgba);
  EXPECT_NE(message(box.poses, t).find("Coverage output needs the front half coverage texture"),
            std::string::npos);
  Image motion(kW, kH, 2);
  t = {};
  t.motion = ImageView::of(motion);
  FramePoses noMotionEnd = box.poses;
  noMotionEnd.motionEndPoses.clear();
  EXPECT_NE(message(noMotionEnd, t).find("FramePoses::motionEndPoses"), std::string::npos);
  FramePoses p = box.poses;
  p.motionEndPoses.push_back(p.motionEndPoses[0]);
  EXPECT_NE(message(p, t).find("2 motion end poses for 1 fragments"), std::string::npos);
  p = box.poses;
  p.motionFrames = 0.0;
  EXPECT_NE(message(p, t).find("frames on"), std::string::npos);
  p = box.poses;
  p.shutter = {p.poses, {}};
  EXPECT_NE(message(p, t).find("motion blur sample 2"), std::string::npos);
  p = box.poses;
  p.motionEndPoses[0].translation.z = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(p, t).find("fragment 7 has motion end poses that are not numbers"),
            std::string::npos);
}

}  // namespace
}  // namespace crackfx
