// The plug-in (its entry points, as the bundle exports them) under hosts that lay images out in
// the ways real hosts do: rows bottom-up (negative row bytes), padded rows, inputs of any region
// (a matte's bounding box, a plate's overscan, a region moved off the origin), 8 and 16-bit
// images from a host that ignores the float the plug-in asks for, pixel aspect 2, no tiles,
// tiles. Each gives the frame an ordinary host gets (bit for bit, or exactly its 8 or 16-bit
// rounding, or the frame of the same pictures padded or cropped to the project's frame) or a
// failed render with a message naming the input and the fix; never a crash.
//
// The host is fuzz_ofx_suites' (tests/fuzz/ofx_fuzz_host.h) with no faults (host_shot.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "host_shot.h"

namespace crackfx::fuzz {
namespace {

// The output's region of definition the plug-in gives for `shot`.
OfxRectD regionOfDefinition(const Shot& shot) {
  FuzzHost host;
  OfxPlugin& plugin = *OfxGetPlugin(0);
  start(host, plugin, shot, 1.0);
  PropertySet args, out;
  args.props[kOfxPropTime] = doubleProperty({kFrame});
  args.props[kOfxImageEffectPropRenderScale] = doubleProperty({1.0, 1.0});
  out.props[kOfxImageEffectPropRegionOfDefinition] = doubleProperty({0, 0, 0, 0});
  EXPECT_EQ(callPlugin(host, plugin, kOfxImageEffectActionGetRegionOfDefinition,
                       host.instanceHandle(), &args, &out),
            kOfxStatOK);
  const std::vector<double>& r = out.props[kOfxImageEffectPropRegionOfDefinition].doubles;
  finish(host, plugin);
  return r.size() == 4 ? OfxRectD{r[0], r[1], r[2], r[3]} : OfxRectD{0, 0, 0, 0};
}

// The regions of interest the plug-in gives for `shot`'s inputs, by clip name.
std::map<std::string, std::vector<double>> regionsOfInterest(const Shot& shot) {
  FuzzHost host;
  OfxPlugin& plugin = *OfxGetPlugin(0);
  start(host, plugin, shot, 1.0);
  PropertySet args, out;
  args.props[kOfxPropTime] = doubleProperty({kFrame});
  args.props[kOfxImageEffectPropRenderScale] = doubleProperty({1.0, 1.0});
  args.props[kOfxImageEffectPropRegionOfInterest] = doubleProperty({0, 0, kWidth, kHeight});
  for (const char* name : {"Source", "FrontMatte", "BackMatte"}) {
    out.props[kOfxImageClipPropRoIPrefix + std::string(name)] = doubleProperty({0, 0, 0, 0});
  }
  EXPECT_EQ(callPlugin(host, plugin, kOfxImageEffectActionGetRegionsOfInterest,
                       host.instanceHandle(), &args, &out),
            kOfxStatOK);
  std::map<std::string, std::vector<double>> rois;
  for (const char* name : {"Source", "FrontMatte", "BackMatte"}) {
    rois[name] = out.props[kOfxImageClipPropRoIPrefix + std::string(name)].doubles;
  }
  finish(host, plugin);
  return rois;
}

const Frame& reference() {
  static const Frame frame = render(plainShot());
  return frame;
}

void expectSameFrame(const Frame& frame) {
  expectSameFrameAs(frame, reference());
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

// The project's frame and a clip whose picture is the plain one but whose region is `region`:
// pixels outside the region are transparent black, pixels beyond the frame are ignored, so the
// frame is the one of the plain clip painted only inside `region`.
void setRegion(ImageSpec& clip, const OfxRectI& region) {
  clip.rod = region;
  clip.bounds = region;
  clip.picture = {0, 0, kWidth, kHeight};
}

Shot paddedShot(const char* name, const OfxRectI& region) {
  Shot shot = plainShot();
  shot.clips[name] = plainClip();
  shot.clips[name].picture = {0, 0, kWidth, kHeight};
  shot.clips[name].painted = region;
  return shot;
}

// A Roto's or a Keyer's matte: the bounding box of its shapes.
TEST(HostBehaviours, AMatteSmallerThanThePlateRendersAsPaddedWithBlack) {
  const OfxRectI box{10, 8, kWidth - 10, kHeight - 8};
  Shot shot = plainShot();
  setRegion(shot.clips["FrontMatte"], box);
  const Frame frame = render(shot);
  const Frame padded = render(paddedShot("FrontMatte", box));
  expectSameFrameAs(frame, padded);
  EXPECT_FALSE(padded.samples == reference().samples) << "the box does not cut the matte";
}

// A Transform's or a Crop's region: partly off the plate.
TEST(HostBehaviours, AMatteOffsetFromThePlateRendersAsCroppedAndPadded) {
  Shot shot = plainShot();
  setRegion(shot.clips["BackMatte"], {3, 2, kWidth + 3, kHeight + 2});
  expectSameFrameAs(render(shot), render(paddedShot("BackMatte", {3, 2, kWidth, kHeight})));
}

TEST(HostBehaviours, AMatteLargerThanThePlateRendersAsCropped) {
  Shot shot = plainShot();
  setRegion(shot.clips["FrontMatte"], {-4, -3, kWidth + 4, kHeight + 3});
  expectSameFrame(render(shot));
}

// Overscan: the plate beyond the format is read by no one; the frame is the format's.
TEST(HostBehaviours, APlateWithOverscanRendersTheFrameOfItsFormat) {
  Shot shot = plainShot();
  for (const char* name : {"Source", "FrontMatte", "BackMatte"}) {
    setRegion(shot.clips[name], {-6, -5, kWidth + 6, kHeight + 5});
  }
  expectSameFrame(render(shot));
}

// The Background shows where the pieces have fallen from: late in the fall.
TEST(HostBehaviours, ABackgroundOfAnotherRegionIsPlacedInTheFrame) {
  const OfxRectI region{-5, 4, kWidth - 9, kHeight + 7};
  Shot shot = shotAt(kLate);
  setRegion(shot.clips["Background"], region);
  Shot padded = paddedShot("Background", {0, 4, kWidth - 9, kHeight});
  padded.time = kLate;
  const Frame frame = render(shot);
  expectSameFrameAs(frame, render(padded));
  Shot whole = shotAt(kLate);
  whole.clips["Background"] = plainClip();
  EXPECT_FALSE(render(whole).samples == frame.samples) << "the Background's region is not used";
}

// A plate moved off the origin: placed by its bounds, the frame stays the project's (what lies
// left of or below the origin is not in it; the frame's part the plate does not cover is
// transparent black).
TEST(HostBehaviours, APlateOffTheOriginIsPlacedByItsBounds) {
  constexpr int dx = 7, dy = 5;
  const OfxRectI region{-dx, -dy, kWidth - dx, kHeight - dy};
  Shot shot = plainShot();
  Shot padded = plainShot();
  for (const char* name : {"Source", "FrontMatte", "BackMatte"}) {
    setRegion(shot.clips[name], region);
    padded.clips[name].picture = {0, 0, kWidth, kHeight};
    padded.clips[name].painted = {0, 0, kWidth - dx, kHeight - dy};
  }
  const Frame frame = render(shot);
  expectSameFrameAs(frame, render(padded));
  int opaque = 0;
  for (std::size_t i = 3; i < frame.samples.size(); i += 4) opaque += frame.samples[i] == 1.0;
  EXPECT_GT(opaque, 0) << "no object in the frame";
}

// At a proxy scale the frame is the project's extent at the scale (here 20 x 15 pixels): a
// plate's overscan at the scale is left out as at full size (the mattes' disc reaches past the
// format's right edge into the overscan).
TEST(HostBehaviours, AtAProxyScaleTheFrameIsTheProjectsAtTheScale) {
  constexpr int w = kWidth / 2, h = kHeight / 2;
  Shot format = plainShot();
  format.scale = 0.5;
  format.window = {0, 0, w, h};
  for (auto& [name, clip] : format.clips) {
    setRegion(clip, {0, 0, w, h});
    clip.picture = {0, 0, w, h};
  }
  Shot overscan = format;
  for (const char* name : {"Source", "FrontMatte", "BackMatte"}) {
    setRegion(overscan.clips[name], {-3, -2, w + 6, h + 2});
    overscan.clips[name].picture = {0, 0, w, h};
  }
  for (Shot* shot : {&format, &overscan}) {
    for (const char* name : {"FrontMatte", "BackMatte"})
      shot->clips[name].picture = {8, 0, w + 8, h};
  }
  const Frame frame = render(format);
  expectSameFrameAs(render(overscan), frame);
  int opaque = 0;
  for (std::size_t i = 3; i < frame.samples.size(); i += 4) opaque += frame.samples[i] == 1.0;
  EXPECT_GT(opaque, 0) << "no object in the frame";
}

// The output's region is the project's frame whatever the inputs' regions: the pieces may fall
// anywhere in it.
TEST(HostBehaviours, TheOutputsRegionIsTheProjectsFrame) {
  Shot shot = plainShot();
  for (const char* name : {"Source", "FrontMatte", "BackMatte"}) {
    setRegion(shot.clips[name], {5, 4, kWidth - 8, kHeight - 3});
  }
  const OfxRectD rod = regionOfDefinition(shot);
  EXPECT_EQ(rod.x1, 0.0);
  EXPECT_EQ(rod.y1, 0.0);
  EXPECT_EQ(rod.x2, double(kWidth));
  EXPECT_EQ(rod.y2, double(kHeight));
}

// Every input is asked for over the whole frame, and for nothing beyond it.
TEST(HostBehaviours, TheInputsRegionsOfInterestAreTheProjectsFrame) {
  Shot shot = plainShot();
  setRegion(shot.clips["Source"], {-6, -5, kWidth + 6, kHeight + 5});
  setRegion(shot.clips["FrontMatte"], {10, 8, kWidth - 10, kHeight - 8});
  const std::vector<double> frame{0, 0, kWidth, kHeight};
  for (const auto& [name, roi] : regionsOfInterest(shot)) EXPECT_EQ(roi, frame) << name;
}

TEST(HostBehaviours, APlateOutsideTheFrameIsRefusedByName) {
  Shot shot = plainShot();
  setRegion(shot.clips["Source"], {kWidth + 2, 0, 2 * kWidth + 2, kHeight});
  const Frame frame = render(shot);
  expectRefusal(frame, "Source");
  if (!frame.errors.empty()) {
    EXPECT_NE(frame.errors.front().find("outside the project's frame"), std::string::npos)
        << frame.errors.front();
  }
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

// Pixel aspect 2 in a project whose extent is canonical (twice the plate's pixels wide): the
// frame is the whole plate, not its left half, and a pure function of the inputs.
TEST(HostBehaviours, PixelAspectTwoRendersTheWholePlate) {
  const Frame frame = render(plainShot(), 2.0);
  ASSERT_EQ(frame.status, kOfxStatOK) << (frame.errors.empty() ? "" : frame.errors.front());
  EXPECT_TRUE(frame.errors.empty());
  for (double v : frame.samples) ASSERT_TRUE(std::isfinite(v));
  int opaqueRight = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = kWidth / 2 + 2; x < kWidth; ++x) {
      opaqueRight += frame.samples[(std::size_t(y) * kWidth + std::size_t(x)) * 4 + 3] == 1.0;
    }
  }
  EXPECT_GT(opaqueRight, 0) << "nothing rendered in the plate's right half";
  EXPECT_TRUE(render(plainShot(), 2.0).samples == frame.samples);
}

// An 8K frame needs more than the 1 GiB allowed: refused by its size alone, before the host is
// asked for any image (a host that reads files on clipGetImage never reads the plate).
TEST(HostBehaviours, AFrameTooLargeForTheMemoryIsRefusedBeforeAnyImageIsFetched) {
  ASSERT_GT(reference().imagesFetched.at("Source"), 0) << "the host counts no image it gives";
  Shot shot = plainShot();
  shot.projectWidth = 8192;
  shot.projectHeight = 4320;
  for (auto& [name, spec] : shot.clips) {
    if (name != "Output") spec.rod = spec.bounds = {0, 0, shot.projectWidth, shot.projectHeight};
  }
  ::setenv("CRACKFX_MEMORY_LIMIT", "1G", 1);
  const Frame frame = render(shot);
  ::unsetenv("CRACKFX_MEMORY_LIMIT");
  expectRefusal(frame, "the frame is 8192 x 4320 pixels");
  ASSERT_EQ(frame.errors.size(), 1u);
  EXPECT_NE(frame.errors.front().find("CRACKFX_MEMORY_LIMIT"), std::string::npos)
      << frame.errors.front();
  EXPECT_TRUE(frame.imagesFetched.empty()) << "the host was asked for images";
}

}  // namespace
}  // namespace crackfx::fuzz
