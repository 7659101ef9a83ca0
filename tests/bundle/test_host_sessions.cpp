// The plug-in over a host's session rather than one render: a host that cancels renders (its
// abort), sequences begun and ended beside each other (a viewer's interactive one beside a
// render's), proxy scales that do not make whole pixels of the project, a host whose messages
// are dialogs (message suite v1 only), an RGB plate in the Filter context.
//
// The host is fuzz_ofx_suites' (tests/fuzz/ofx_fuzz_host.h) with no faults (host_shot.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "crackfx/effect.h"
#include "host_shot.h"
#include "instance.h"
#include "ofxMessage.h"
#include "render.h"

namespace crackfx::fuzz {
namespace {

void purge(FuzzHost& host, OfxPlugin& plugin) {
  EXPECT_EQ(callPlugin(host, plugin, kOfxActionPurgeCaches, host.instanceHandle()), kOfxStatOK);
}

// A host that cancels a render (the user scrubs) at its n-th abort call: the render fails
// at once without a message (the host asked for it), and the frame rendered again, the caches
// cold or warm, is the frame never cancelled. Cancelled at abort calls a cold frame in the
// fracture phase makes between its stages and between its simulation's steps.
TEST(HostSessions, ACancelledRenderFailsSilentlyAndLeavesNothingHalfDone) {
  const Shot shot = shotAt(kLate);
  FuzzHost host;
  OfxPlugin& plugin = *OfxGetPlugin(0);
  start(host, plugin, shot, 1.0);
  purge(host, plugin);
  Frame expected;
  expected.status = kOfxStatOK;
  renderInto(host, plugin, shot, {kLate, shot.window}, expected);
  const int calls = host.abortCalls;
  ASSERT_GE(calls, 4) << "the plug-in asks the host's abort too seldom";
  // Each stage's check (the first few), then the simulation's (every 4 steps) at its start,
  // middle and end.
  std::vector<int> cancelAt = {1, 2, 3, 4, 5, 6, calls / 2, calls - 1, calls};
  for (int n : cancelAt) {
    SCOPED_TRACE("cancelled at abort call " + std::to_string(n));
    purge(host, plugin);
    host.abortCalls = 0;
    host.abortRender = [n](int call) { return call >= n; };
    Frame cancelled;
    cancelled.status = kOfxStatOK;
    renderInto(host, plugin, shot, {kLate, shot.window}, cancelled);
    EXPECT_EQ(cancelled.status, kOfxStatFailed);
    EXPECT_TRUE(cancelled.errors.empty()) << cancelled.errors.front();
    host.abortRender = nullptr;
    Frame again;
    again.status = kOfxStatOK;
    renderInto(host, plugin, shot, {kLate, shot.window}, again);
    expectSameFrameAs(again, expected);
  }
  finish(host, plugin);
  expectSameFrameAs(expected, render(shot));
}

PropertySet sequenceArgs(double first, double last, bool interactive) {
  PropertySet args;
  args.props[kOfxImageEffectPropFrameRange] = doubleProperty({first, last});
  args.props[kOfxImageEffectPropFrameStep] = doubleProperty({1.0});
  args.props[kOfxPropIsInteractive] = intProperty({interactive ? 1 : 0});
  args.props[kOfxImageEffectPropRenderScale] = doubleProperty({1.0, 1.0});
  return args;
}

std::vector<ofx::OpenSequence> openSequences(FuzzHost& host) {
  const std::shared_ptr<ofx::Instance> instance = ofx::instanceOf(host.instanceHandle());
  if (instance == nullptr) return {};
  std::lock_guard<std::mutex> lock(instance->sequencesMutex);
  return instance->sequences;
}

// A viewer's interactive render of one frame begun and ended while a sequence renders on
// another thread: the end is that of the viewer's sequence, matched by its range and
// interactivity; the render's stays open (its run ahead goes on), with its own id, and its
// frames are the frames rendered alone.
TEST(HostSessions, AnInteractiveSequenceEndedBesideARenderLeavesTheRendersOpen) {
  const Shot shot = shotAt(kFrame);
  FuzzHost host;
  OfxPlugin& plugin = *OfxGetPlugin(0);
  start(host, plugin, shot, 1.0);
  PropertySet sequence = sequenceArgs(0, 100, false), viewer = sequenceArgs(7, 7, true);
  const OfxImageEffectHandle handle = host.instanceHandle();
  ASSERT_EQ(callPlugin(host, plugin, kOfxImageEffectActionBeginSequenceRender, handle, &sequence),
            kOfxStatOK);
  ASSERT_EQ(callPlugin(host, plugin, kOfxImageEffectActionBeginSequenceRender, handle, &viewer),
            kOfxStatOK);
  std::vector<ofx::OpenSequence> open = openSequences(host);
  ASSERT_EQ(open.size(), 2u);
  EXPECT_NE(open[0].id, open[1].id);
  EXPECT_NE(open[0].id, 0u);
  ASSERT_EQ(callPlugin(host, plugin, kOfxImageEffectActionEndSequenceRender, handle, &viewer),
            kOfxStatOK);
  open = openSequences(host);
  ASSERT_EQ(open.size(), 1u);
  EXPECT_EQ(open[0].last, 100.0);
  EXPECT_FALSE(open[0].interactive);
  Frame frame;
  frame.status = kOfxStatOK;
  renderInto(host, plugin, shot, {kFrame, shot.window}, frame);
  ASSERT_EQ(callPlugin(host, plugin, kOfxImageEffectActionEndSequenceRender, handle, &sequence),
            kOfxStatOK);
  EXPECT_TRUE(openSequences(host).empty());
  // An end the host sends twice, or without a begin, ends nothing more and fails nothing.
  EXPECT_EQ(callPlugin(host, plugin, kOfxImageEffectActionEndSequenceRender, handle, &sequence),
            kOfxStatOK);
  finish(host, plugin);
  expectSameFrameAs(frame, render(shotAt(kFrame)));
}

// A sequence rendering on one thread while a viewer renders frames on another, each in a
// one-frame interactive sequence of its own (begun and ended around it): every frame is the
// frame rendered alone, and at the end no sequence is left open.
TEST(HostSessions, AViewersFramesBesideASequenceOnAnotherThreadAreTheFramesRenderedAlone) {
  const std::vector<double> sequenceTimes = {10, 20, 30, kLate}, viewerTimes = {12, 25, kLate};
  std::map<double, Frame> alone;
  for (double t : sequenceTimes) alone[t] = render(shotAt(t));
  for (double t : viewerTimes) alone[t] = render(shotAt(t));
  const Shot shot = plainShot();
  FuzzHost host;
  OfxPlugin& plugin = *OfxGetPlugin(0);
  start(host, plugin, shot, 1.0);
  purge(host, plugin);
  const OfxImageEffectHandle handle = host.instanceHandle();
  std::map<double, Frame> sequenceFrames, viewerFrames;
  std::thread sequence([&] {
    PropertySet args = sequenceArgs(0, 60, false);
    EXPECT_EQ(callPlugin(host, plugin, kOfxImageEffectActionBeginSequenceRender, handle, &args),
              kOfxStatOK);
    for (double t : sequenceTimes) {
      Frame& frame = sequenceFrames[t];
      frame.status = kOfxStatOK;
      renderInto(host, plugin, shot, {t, shot.window}, frame);
    }
    EXPECT_EQ(callPlugin(host, plugin, kOfxImageEffectActionEndSequenceRender, handle, &args),
              kOfxStatOK);
  });
  std::thread viewer([&] {
    for (double t : viewerTimes) {
      PropertySet args = sequenceArgs(t, t, true);
      EXPECT_EQ(callPlugin(host, plugin, kOfxImageEffectActionBeginSequenceRender, handle, &args),
                kOfxStatOK);
      Frame& frame = viewerFrames[t];
      frame.status = kOfxStatOK;
      renderInto(host, plugin, shot, {t, shot.window}, frame);
      EXPECT_EQ(callPlugin(host, plugin, kOfxImageEffectActionEndSequenceRender, handle, &args),
                kOfxStatOK);
    }
  });
  sequence.join();
  viewer.join();
  EXPECT_TRUE(openSequences(host).empty());
  finish(host, plugin);
  for (auto& [t, frame] : sequenceFrames) {
    SCOPED_TRACE("sequence frame " + std::to_string(t));
    expectSameFrameAs(frame, alone[t]);
  }
  for (auto& [t, frame] : viewerFrames) {
    SCOPED_TRACE("viewer frame " + std::to_string(t));
    expectSameFrameAs(frame, alone[t]);
  }
}

// A host deleting the node whose frame renders (here from inside the render, at its second
// abort call): the render stops, failed, and posts nothing to the instance that is gone; the
// instance is freed when the render lets go of it, and a new one renders the frame.
TEST(HostSessions, AnInstanceDestroyedWhileItRendersStopsTheRender) {
  const Shot shot = shotAt(kLate);
  FuzzHost host;
  OfxPlugin& plugin = *OfxGetPlugin(0);
  start(host, plugin, shot, 1.0);
  purge(host, plugin);
  std::weak_ptr<ofx::Instance> held = ofx::instanceOf(host.instanceHandle());
  OfxStatus destroyed = kOfxStatFailed;
  host.abortRender = [&](int call) {
    if (call == 2) {
      destroyed =
          callPlugin(host, plugin, kOfxActionDestroyInstance, host.instanceHandle(), nullptr);
    }
    return false;
  };
  Frame frame;
  frame.status = kOfxStatOK;
  renderInto(host, plugin, shot, {kLate, shot.window}, frame);
  host.abortRender = nullptr;
  EXPECT_EQ(destroyed, kOfxStatOK);
  EXPECT_EQ(frame.status, kOfxStatFailed);
  EXPECT_TRUE(frame.errors.empty()) << frame.errors.front();
  EXPECT_TRUE(frame.warnings.empty()) << frame.warnings.front();
  EXPECT_TRUE(held.expired());
  EXPECT_EQ(ofx::instanceOf(host.instanceHandle()), nullptr);
  EXPECT_EQ(host.imagesOutstanding(), 0);
  callPlugin(host, plugin, kOfxActionUnload, nullptr);
  expectSameFrameAs(render(shot), render(shotAt(kLate)));
}

// What the plug-in hands core of a shot at `scale` of a `width` x `height` project (every clip
// the project's size at the scale, a part pixel whole): the frame's canonical size and the
// settings read at it.
struct Handed {
  double frameWidth = 0, frameHeight = 0;
  ofx::Settings settings;
};

Handed handedAt(int width, int height, double scale) {
  Shot shot = plainShot();
  shot.scale = scale;
  shot.projectWidth = width;
  shot.projectHeight = height;
  const int w = int(std::ceil(width * scale - 1e-9)), h = int(std::ceil(height * scale - 1e-9));
  shot.window = {0, 0, w, h};
  for (auto& [name, clip] : shot.clips) clip.rod = clip.bounds = clip.picture = {0, 0, w, h};
  FuzzHost host;
  OfxPlugin& plugin = *OfxGetPlugin(0);
  start(host, plugin, shot, 1.0);
  Handed handed;
  const double scales[2] = {scale, scale};
  Diagnostics diagnostics;
  const Status s = ofx::withShotAt(
      *ofx::instanceOf(host.instanceHandle()), kFrame, scales,
      [&](const EffectInputs& inputs, const ofx::Settings& settings) {
        handed.frameWidth = inputs.frameWidth;
        handed.frameHeight = inputs.frameHeight;
        handed.settings = settings;
        return Status::success();
      },
      diagnostics);
  EXPECT_TRUE(s.ok()) << s.message();
  finish(host, plugin);
  return handed;
}

// Proxy scales whose images are a part pixel larger than the project at the scale (a DCI
// scope frame, 2048 x 858: 258 rows at 0.3 are 860 lines over it; 1080 lines at 0.333 are 360
// rows, 1081 lines): core is given the project's frame, and every length the frame's.
TEST(HostSessions, AProxyScaleGetsTheProjectsFrameAndTheFullFramesLengths) {
  for (const auto& [width, height] : {std::pair{2048, 858}, std::pair{1920, 1080}}) {
    const Handed full = handedAt(width, height, 1.0);
    EXPECT_EQ(full.frameWidth, width);
    EXPECT_EQ(full.frameHeight, height);
    for (double scale : {0.333, 0.3, 0.1}) {
      SCOPED_TRACE(std::to_string(width) + " x " + std::to_string(height) + " at " +
                   std::to_string(scale));
      const Handed proxy = handedAt(width, height, scale);
      EXPECT_EQ(proxy.frameWidth, width);
      EXPECT_EQ(proxy.frameHeight, height);
      const EffectParams& a = proxy.settings.effect;
      const EffectParams& b = full.settings.effect;
      EXPECT_EQ(a.drawing.width0, b.drawing.width0);
      EXPECT_EQ(a.drawing.zigWavelength, b.drawing.zigWavelength);
      EXPECT_EQ(a.timing.initialLength, b.timing.initialLength);
      EXPECT_EQ(a.sites[kFrontLayer].falloff, b.sites[kFrontLayer].falloff);
      EXPECT_EQ(a.contours.minArea, b.contours.minArea);
      EXPECT_EQ(a.outline.width, b.outline.width);
    }
  }
}

// A host with message suite v1 only shows each message as a dialog: a warning every frame
// has is shown once, at the first frame, and logged at the others.
TEST(HostSessions, AHostWithTransientMessagesIsWarnedOnceAndLogsTheRepeats) {
  Shot shot = plainShot();
  shot.host = [](FuzzHost& host) { host.withhold(kOfxMessageSuite, 2); };
  shot.clips["FrontMatte"].bytesPerSample = 1;  // says float, gives bytes: a warning a frame
  FuzzHost host;
  OfxPlugin& plugin = *OfxGetPlugin(0);
  start(host, plugin, shot, 1.0);
  std::vector<Frame> frames(3);
  for (Frame& frame : frames) {
    frame.status = kOfxStatOK;
    renderInto(host, plugin, shot, {kFrame, shot.window}, frame);
  }
  int logged = 0;
  for (const PostedMessage& m : host.messages) {
    logged += m.type == kOfxMessageLog && m.text.find("8-bit") != std::string::npos;
  }
  finish(host, plugin);
  ASSERT_EQ(frames[0].warnings.size(), 1u);
  EXPECT_NE(frames[0].warnings.front().find("8-bit"), std::string::npos)
      << frames[0].warnings.front();
  EXPECT_TRUE(frames[1].warnings.empty());
  EXPECT_TRUE(frames[2].warnings.empty());
  EXPECT_EQ(logged, 2);
  // A host with v2 keeps the message on the instance: each frame says it.
  Shot persistent = plainShot();
  persistent.clips["FrontMatte"].bytesPerSample = 1;
  const Frame kept = render(persistent);
  EXPECT_EQ(kept.warnings.size(), 1u);
  expectSameFrameAs(frames[2], kept);
}

// An RGB plate in the Filter context has no alpha to be the front matte: refused by name,
// saying how to give one, whether the host hands RGB or RGBA it made from RGB (alpha 1).
TEST(HostSessions, AnRGBPlateInTheFilterContextIsRefusedByName) {
  Shot filter = shotAt(kFrame);
  filter.context = kOfxImageEffectContextFilter;
  filter.clips.erase("FrontMatte");
  filter.clips.erase("BackMatte");
  Shot rgb = filter;
  rgb.clips["Source"].components = kOfxImageComponentRGB;
  rgb.clips["Source"].componentsCount = 3;
  Shot mapped = filter;
  mapped.instance = [](FuzzHost& host) {
    host.instance().clips["Source"].props.props[kOfxImageClipPropUnmappedComponents] =
        stringProperty({kOfxImageComponentRGB});
  };
  for (const Shot* shot : {&rgb, &mapped}) {
    const Frame frame = render(*shot);
    expectRefusal(frame, "Source");
    if (!frame.errors.empty()) {
      EXPECT_NE(frame.errors.front().find("alpha"), std::string::npos) << frame.errors.front();
      EXPECT_NE(frame.errors.front().find("FrontMatte"), std::string::npos);
    }
  }
  // An RGBA plate still renders, and an RGB one in the General context (its matte given).
  EXPECT_EQ(render(filter).status, kOfxStatOK);
  Shot general = shotAt(kFrame);
  general.clips["Source"].components = kOfxImageComponentRGB;
  general.clips["Source"].componentsCount = 3;
  EXPECT_EQ(render(general).status, kOfxStatOK);
}

// A host that loads the binary twice (one file through two bundles' paths: Load and Describe
// each time) and unloads it once: the instance made under the other load renders on, the
// frame it gave before.
TEST(HostSessions, ABinaryLoadedTwiceAndUnloadedOnceKeepsTheOtherLoadsInstance) {
  const Shot shot = shotAt(kFrame);
  FuzzHost host;
  OfxPlugin& plugin = *OfxGetPlugin(0);
  start(host, plugin, shot, 1.0);
  EXPECT_EQ(callPlugin(host, plugin, kOfxActionLoad, nullptr), kOfxStatOK);
  EXPECT_EQ(callPlugin(host, plugin, kOfxActionDescribe, host.descriptorHandle()), kOfxStatOK);
  EXPECT_EQ(callPlugin(host, plugin, kOfxActionUnload, nullptr), kOfxStatOK);
  Frame frame;
  frame.status = kOfxStatOK;
  renderInto(host, plugin, shot, {kFrame, shot.window}, frame);
  finish(host, plugin);
  expectSameFrameAs(frame, render(shot));
}

// Render arguments some hosts add (draft quality, an interactive render, the sequential render
// status) and regions asked at another render scale than the render's change no frame: a frame
// is a function of its time alone, always at full quality.
TEST(HostSessions, DraftInteractiveAndSequentialRendersAndRegionsAtAnotherScaleChangeNoFrame) {
  const Shot shot = shotAt(kLate);
  FuzzHost host;
  OfxPlugin& plugin = *OfxGetPlugin(0);
  start(host, plugin, shot, 1.0);
  const OfxImageEffectHandle handle = host.instanceHandle();
  PropertySet regionArgs, region;
  regionArgs.props[kOfxPropTime] = doubleProperty({kLate});
  regionArgs.props[kOfxImageEffectPropRenderScale] = doubleProperty({0.5, 0.5});
  regionArgs.props[kOfxImageEffectPropRegionOfInterest] = doubleProperty({0, 0, 20, 15});
  EXPECT_EQ(callPlugin(host, plugin, kOfxImageEffectActionGetRegionOfDefinition, handle,
                       &regionArgs, &region),
            kOfxStatOK);
  PropertySet interest;
  EXPECT_EQ(callPlugin(host, plugin, kOfxImageEffectActionGetRegionsOfInterest, handle, &regionArgs,
                       &interest),
            kOfxStatOK);
  PropertySet args;
  args.props[kOfxPropTime] = doubleProperty({kLate});
  args.props[kOfxImageEffectPropRenderScale] = doubleProperty({1.0, 1.0});
  args.props[kOfxImageEffectPropRenderWindow] = intProperty({0, 0, kWidth, kHeight});
  args.props[kOfxImageEffectPropFieldToRender] = stringProperty({kOfxImageFieldNone});
  args.props[kOfxImageEffectPropRenderQualityDraft] = intProperty({1});
  args.props[kOfxImageEffectPropInteractiveRenderStatus] = intProperty({1});
  args.props[kOfxImageEffectPropSequentialRenderStatus] = intProperty({1});
  ASSERT_EQ(callPlugin(host, plugin, kOfxImageEffectActionRender, handle, &args), kOfxStatOK);
  ASSERT_NE(host.lastOutput(), nullptr);
  Frame frame;
  frame.status = kOfxStatOK;
  readOutput(*host.lastOutput(), {0, 0, kWidth, kHeight}, frame);
  finish(host, plugin);
  expectSameFrameAs(frame, render(shot));
}

// Bottom-up rows (negative rowBytes) and padded rows together, in 8 and 16-bit images (the
// plug-in converts those through float) and into output images only as big as each tile:
// the float frame, rounded.
TEST(HostSessions, BottomUpPaddedRowsOfEveryDepthInTilesGiveTheFrameRounded) {
  const Frame expected = render(shotAt(kLate));
  ASSERT_EQ(expected.status, kOfxStatOK);
  for (const auto& [depth, bytes, top] :
       {std::tuple{kOfxBitDepthByte, 1, 255.0}, std::tuple{kOfxBitDepthShort, 2, 65535.0},
        std::tuple{kOfxBitDepthFloat, 4, 0.0}}) {
    SCOPED_TRACE(depth);
    Shot shot = shotAt(kLate);
    shot.outputIsTheWindow = true;
    for (auto& [name, clip] : shot.clips) {
      clip.depth = depth;
      clip.bytesPerSample = bytes;
      clip.bottomUp = true;
      clip.rowPadding = 12;
    }
    std::vector<Request> tiles;
    for (int y = 0; y < kHeight; y += 7)
      tiles.push_back({kLate, {0, y, kWidth, std::min(y + 7, kHeight)}});
    const Frame frame = renderRequests(shot, tiles);
    ASSERT_EQ(frame.status, kOfxStatOK) << (frame.errors.empty() ? "" : frame.errors.front());
    int off = 0;
    for (std::size_t i = 0; i < expected.samples.size(); ++i) {
      const double want = top == 0.0 ? expected.samples[i]
                                     : std::lround(std::clamp(expected.samples[i], 0.0, 1.0) * top);
      off += frame.samples[i] != want;
    }
    EXPECT_EQ(off, 0) << off << " samples differ";
  }
}

}  // namespace
}  // namespace crackfx::fuzz
