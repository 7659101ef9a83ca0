// The plug-in (its entry points, as the bundle exports them) under hosts that lay images out in
// the ways real hosts do: rows bottom-up (negative row bytes), padded rows, bounds off the
// origin, mattes whose region differs from the plate's, 8 and 16-bit images from a host that
// ignores the float the plug-in asks for, pixel aspect 2, no tiles, tiles. Each gives the frame
// an ordinary host gets (bit for bit, or exactly its 8 or 16-bit rounding) or a failed render
// with a message naming the input and the fix; never a crash.
//
// The host is fuzz_ofx_suites' (tests/fuzz/ofx_fuzz_host.h) with no faults.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ofx_fuzz_host.h"

extern "C" OfxPlugin* OfxGetPlugin(int nth);

namespace crackfx::fuzz {
namespace {

constexpr int kWidth = 40, kHeight = 30;
constexpr double kFrame = 12.0;  // the crack is drawn and the pieces start to fall

// An ordinary host's clip: float RGBA over the whole plate, rows upward without padding.
ImageSpec plainClip() {
  ImageSpec spec;
  spec.rod = {0, 0, kWidth, kHeight};
  spec.bounds = spec.rod;
  return spec;
}

struct Shot {
  std::map<std::string, ImageSpec> clips;
  OfxRectI window{0, 0, kWidth, kHeight};
};

Shot plainShot() {
  Shot shot;
  for (const char* name : {"Source", "FrontMatte", "BackMatte", "Output"}) {
    shot.clips[name] = plainClip();
  }
  return shot;
}

// What one render gave: the status, the errors posted and the output's samples as stored, RGBA
// row by row over the plate (pixel (0, 0) first).
struct Frame {
  OfxStatus status = kOfxStatFailed;
  std::vector<std::string> errors;
  std::vector<double> samples;
};

// The output's samples in `window`, as RGBA rows of the plate's size from the output's region
// origin.
void readOutput(const HostImage& out, const OfxRectI& window, Frame& frame) {
  frame.samples.assign(std::size_t(kWidth) * kHeight * 4, 0.0);
  const OfxRectI& b = out.spec.bounds;
  const OfxRectI& r = out.spec.rod;
  for (int y = std::max({b.y1, window.y1, r.y1}); y < std::min({b.y2, window.y2, r.y2}); ++y) {
    for (int x = std::max({b.x1, window.x1, r.x1}); x < std::min({b.x2, window.x2, r.x2}); ++x) {
      const std::size_t at = (std::size_t(y - r.y1) * kWidth + std::size_t(x - r.x1)) * 4;
      for (int c = 0; c < 4; ++c) frame.samples[at + std::size_t(c)] = sampleAt(out, x, y, c);
    }
  }
}

// Loads the plug-in, makes a General instance of `shot`, renders the frame in `tiles` rows of
// windows, and takes everything down again.
Frame render(const Shot& shot, double pixelAspect = 1.0, int tiles = 1) {
  FuzzHost host;
  host.setProjectSize(kWidth, kHeight);
  OfxPlugin& plugin = *OfxGetPlugin(0);
  plugin.setHost(host.ofxHost());
  Frame frame;
  EXPECT_EQ(callPlugin(host, plugin, kOfxActionLoad, nullptr), kOfxStatOK);
  EXPECT_EQ(callPlugin(host, plugin, kOfxActionDescribe, host.descriptorHandle()), kOfxStatOK);
  PropertySet context;
  context.props[kOfxImageEffectPropContext] = stringProperty({kOfxImageEffectContextGeneral});
  EXPECT_EQ(callPlugin(host, plugin, kOfxImageEffectActionDescribeInContext,
                       host.descriptorHandle(), &context),
            kOfxStatOK);
  std::map<std::string, ImageSpec> clips = shot.clips;
  clips["Source"].pixelAspect = pixelAspect;
  host.instantiate(kOfxImageEffectContextGeneral, clips);
  EXPECT_EQ(callPlugin(host, plugin, kOfxActionCreateInstance, host.instanceHandle()), kOfxStatOK);
  frame.samples.assign(std::size_t(kWidth) * kHeight * 4, 0.0);
  frame.status = kOfxStatOK;
  for (int t = 0; t < tiles && frame.status == kOfxStatOK; ++t) {
    const OfxRectI& w = shot.window;
    const int y1 = w.y1 + (w.y2 - w.y1) * t / tiles, y2 = w.y1 + (w.y2 - w.y1) * (t + 1) / tiles;
    PropertySet args;
    args.props[kOfxPropTime] = doubleProperty({kFrame});
    args.props[kOfxImageEffectPropRenderScale] = doubleProperty({1.0, 1.0});
    args.props[kOfxImageEffectPropRenderWindow] = intProperty({w.x1, y1, w.x2, y2});
    const std::size_t before = host.messages.size();
    frame.status =
        callPlugin(host, plugin, kOfxImageEffectActionRender, host.instanceHandle(), &args);
    for (std::size_t i = before; i < host.messages.size(); ++i) {
      if (host.messages[i].type == kOfxMessageError) frame.errors.push_back(host.messages[i].text);
    }
    if (frame.status == kOfxStatOK && host.lastOutput() != nullptr) {
      Frame tile;
      readOutput(*host.lastOutput(), {w.x1, y1, w.x2, y2}, tile);
      const int row1 = y1 - w.y1, row2 = y2 - w.y1;
      for (std::size_t i = std::size_t(row1) * kWidth * 4; i < std::size_t(row2) * kWidth * 4;
           ++i) {
        frame.samples[i] = tile.samples[i];
      }
    }
  }
  EXPECT_EQ(host.imagesOutstanding(), 0);
  EXPECT_TRUE(host.broken.empty()) << host.broken.front();
  callPlugin(host, plugin, kOfxActionDestroyInstance, host.instanceHandle());
  callPlugin(host, plugin, kOfxActionUnload, nullptr);
  return frame;
}

const Frame& reference() {
  static const Frame frame = render(plainShot());
  return frame;
}

void expectSameFrame(const Frame& frame) {
  ASSERT_EQ(frame.status, kOfxStatOK) << (frame.errors.empty() ? "" : frame.errors.front());
  EXPECT_TRUE(frame.errors.empty()) << frame.errors.front();
  EXPECT_TRUE(frame.samples == reference().samples) << "the frame differs from a plain host's";
}

// A refusal: a failed render whose message names `input` and says what to do.
void expectRefusal(const Frame& frame, const std::string& input) {
  EXPECT_EQ(frame.status, kOfxStatFailed);
  ASSERT_EQ(frame.errors.size(), 1u);
  EXPECT_NE(frame.errors.front().find(input), std::string::npos) << frame.errors.front();
}

TEST(HostBehaviours, APlainHostGetsAFrameWithTheCrack) {
  const Frame& frame = reference();
  ASSERT_EQ(frame.status, kOfxStatOK) << (frame.errors.empty() ? "" : frame.errors.front());
  // Not the plate: the effect drew on it (the plate has no alpha outside the disc, the cracked
  // object has pieces and ink).
  int changed = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const double* p = &frame.samples[(std::size_t(y) * kWidth + std::size_t(x)) * 4];
      for (int c = 0; c < 4; ++c) EXPECT_TRUE(std::isfinite(p[c]));
      const double cx = kWidth / 2.0, cy = kHeight / 2.0;
      const bool inside =
          (x - cx) * (x - cx) + (y - cy) * (y - cy) < (kHeight / 3.0) * (kHeight / 3.0);
      if (inside && std::fabs(p[0] - 0.8) > 0.01) ++changed;
    }
  }
  EXPECT_GT(changed, 0) << "the object looks untouched at frame " << kFrame;
}

TEST(HostBehaviours, BottomUpImagesGiveTheSameFrame) {
  Shot shot = plainShot();
  for (auto& [name, clip] : shot.clips) clip.bottomUp = true;
  expectSameFrame(render(shot));
}

TEST(HostBehaviours, PaddedRowsGiveTheSameFrame) {
  Shot shot = plainShot();
  for (auto& [name, clip] : shot.clips) clip.rowPadding = 12;
  expectSameFrame(render(shot));
}

TEST(HostBehaviours, AHostWithoutTilesOrTilesGivesTheSameFrame) {
  expectSameFrame(render(plainShot(), 1.0, 3));
}

TEST(HostBehaviours, AnOutputLargerThanTheFrameGivesTheSameFrame) {
  Shot shot = plainShot();
  shot.clips["Output"].bounds = {-4, -4, kWidth + 4, kHeight + 4};
  expectSameFrame(render(shot));
}

// The frame is (0, 0) to the region's top right: what lies left of or below the origin is the
// host's overscan, which the effect leaves transparent black.
TEST(HostBehaviours, BoundsOffTheOriginRenderTheFrameFromTheOrigin) {
  Shot shot = plainShot();
  constexpr int dx = 7, dy = 5;
  for (auto& [name, clip] : shot.clips) {
    clip.rod = {-dx, -dy, kWidth - dx, kHeight - dy};
    clip.bounds = clip.rod;
  }
  shot.window = shot.clips["Output"].bounds;
  const Frame frame = render(shot);
  ASSERT_EQ(frame.status, kOfxStatOK) << (frame.errors.empty() ? "" : frame.errors.front());
  EXPECT_TRUE(frame.errors.empty());
  int opaque = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const double* p = &frame.samples[(std::size_t(y) * kWidth + std::size_t(x)) * 4];
      const bool overscan = x < dx || y < dy;
      for (int c = 0; c < 4; ++c) {
        ASSERT_TRUE(std::isfinite(p[c]));
        if (overscan) {
          EXPECT_EQ(p[c], 0.0) << "overscan pixel " << x - dx << "," << y - dy;
        }
      }
      if (p[3] == 1.0) ++opaque;
    }
  }
  EXPECT_GT(opaque, 0) << "no object in the frame";
}

TEST(HostBehaviours, AMatteSmallerThanThePlateIsRefusedByName) {
  Shot shot = plainShot();
  shot.clips["FrontMatte"].rod = {10, 8, kWidth - 10, kHeight - 8};
  shot.clips["FrontMatte"].bounds = shot.clips["FrontMatte"].rod;
  expectRefusal(render(shot), "FrontMatte");
}

TEST(HostBehaviours, AMatteOffsetFromThePlateIsRefusedByName) {
  Shot shot = plainShot();
  shot.clips["BackMatte"].rod = {3, 2, kWidth + 3, kHeight + 2};
  shot.clips["BackMatte"].bounds = shot.clips["BackMatte"].rod;
  expectRefusal(render(shot), "BackMatte");
}

TEST(HostBehaviours, AMatteLargerThanThePlateIsRefusedByName) {
  Shot shot = plainShot();
  shot.clips["FrontMatte"].rod = {-4, -3, kWidth + 4, kHeight + 3};
  shot.clips["FrontMatte"].bounds = shot.clips["FrontMatte"].rod;
  expectRefusal(render(shot), "FrontMatte");
}

void setDepth(ImageSpec& spec, const char* depth, int bytes) {
  spec.depth = depth;
  spec.bytesPerSample = bytes;
}

// A host that ignores the float the plug-in asks for: 8 or 16-bit inputs (whose values here
// are exact in every depth) give the float frame, and an 8 or 16-bit output its rounding.
void expectRoundedFrame(const char* depth, int bytes, double scale) {
  Shot shot = plainShot();
  for (auto& [name, clip] : shot.clips) setDepth(clip, depth, bytes);
  const Frame frame = render(shot);
  ASSERT_EQ(frame.status, kOfxStatOK) << (frame.errors.empty() ? "" : frame.errors.front());
  const std::vector<double>& expected = reference().samples;
  int off = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const double rounded = std::lround(std::clamp(expected[i], 0.0, 1.0) * scale);
    if (frame.samples[i] != rounded) ++off;
  }
  EXPECT_EQ(off, 0) << off << " samples differ from the float frame's rounding";
}

TEST(HostBehaviours, EightBitImagesGiveTheFloatFrameRounded) {
  expectRoundedFrame(kOfxBitDepthByte, 1, 255.0);
}

TEST(HostBehaviours, SixteenBitImagesGiveTheFloatFrameRounded) {
  expectRoundedFrame(kOfxBitDepthShort, 2, 65535.0);
}

TEST(HostBehaviours, AHostThatSaysFloatButGivesBytesIsReadAtItsRows) {
  Shot shot = plainShot();
  setDepth(shot.clips["Source"], kOfxBitDepthFloat, 1);
  setDepth(shot.clips["FrontMatte"], kOfxBitDepthFloat, 1);
  setDepth(shot.clips["BackMatte"], kOfxBitDepthFloat, 1);
  const Frame frame = render(shot);
  expectSameFrame(frame);
}

TEST(HostBehaviours, HalfFloatImagesAreRefusedByName) {
  Shot shot = plainShot();
  setDepth(shot.clips["Source"], kOfxBitDepthHalf, 2);
  expectRefusal(render(shot), "Source");
}

TEST(HostBehaviours, PixelAspectTwoRendersItsOwnFrame) {
  const Frame frame = render(plainShot(), 2.0);
  ASSERT_EQ(frame.status, kOfxStatOK) << (frame.errors.empty() ? "" : frame.errors.front());
  EXPECT_TRUE(frame.errors.empty());
  for (double v : frame.samples) ASSERT_TRUE(std::isfinite(v));
  // The aspect is used (the cells are laid out in square canonical pixels), and it is a pure
  // function of the inputs: the same frame again.
  EXPECT_FALSE(frame.samples == reference().samples);
  EXPECT_TRUE(render(plainShot(), 2.0).samples == frame.samples);
}

}  // namespace
}  // namespace crackfx::fuzz
