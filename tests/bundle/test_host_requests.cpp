// The plug-in under what hosts ask of it, beyond an ordinary host's one window a frame in
// order: odd windows (one-pixel rows, 7 x 3 tiles, windows crossing the image), tiles of two
// frames rendered at once on several threads by one instance (the plug-in says it is fully
// safe), frames out of order and twice, negative and fractional frames, other frame rates and
// a Start Frame of 1000, keyed parameters and a parameter changed between two renders of a
// frame, sequence actions that do not match the frames asked, hosts without the optional
// suites, Alpha mattes and mixed depths, an unpremultiplied plate, NaNs in the inputs.
// Each gives the frame the ordinary host gets for the same request, bit for bit.
//
// The host is fuzz_ofx_suites' (tests/fuzz/ofx_fuzz_host.h) with no faults (host_shot.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "crackfx/effect.h"
#include "host_shot.h"
#include "ofxMessage.h"
#include "ofxMultiThread.h"
#include "ofxProgress.h"

namespace crackfx::fuzz {
namespace {

Frame alone(double time) {
  return render(shotAt(time));
}

// A frame differs from another somewhere (so that a test of sameness can fail).
void expectDifferent(const Frame& a, const Frame& b, const char* what) {
  ASSERT_EQ(a.status, kOfxStatOK);
  ASSERT_EQ(b.status, kOfxStatOK);
  EXPECT_FALSE(a.samples == b.samples) << what;
}

std::vector<Request> tilesOf(int width, int height, double time) {
  std::vector<Request> tiles;
  for (int y = 0; y < kHeight; y += height) {
    for (int x = 0; x < kWidth; x += width) {
      tiles.push_back({time, {x, y, std::min(x + width, kWidth), std::min(y + height, kHeight)}});
    }
  }
  return tiles;
}

// One-pixel rows and columns, 7 x 3 tiles; also into output images only as big as the window,
// as Nuke hands them out.
TEST(HostRequests, OnePixelRowsAndSevenByThreeTilesGiveTheSameFrame) {
  for (const bool windowSized : {false, true}) {
    SCOPED_TRACE(windowSized ? "output images of the window's size" : "output images of the frame");
    Shot early = shotAt(kFrame), late = shotAt(kLate);
    early.outputIsTheWindow = late.outputIsTheWindow = windowSized;
    const Frame whole = alone(kFrame);
    expectSameFrameAs(renderRequests(early, tilesOf(kWidth, 1, kFrame)), whole);
    expectSameFrameAs(renderRequests(early, tilesOf(7, 3, kFrame)), whole);
    const Frame fallen = alone(kLate);
    expectSameFrameAs(renderRequests(late, tilesOf(7, 3, kLate)), fallen);
    expectSameFrameAs(renderRequests(late, tilesOf(1, kHeight, kLate)), fallen);  // columns
    expectDifferent(whole, fallen, "the pieces do not move");
  }
}

// Windows reaching past the frame (a host's tiles of an image with a border): each writes its
// part of the frame; a window past the output image's bounds writes only inside them.
TEST(HostRequests, WindowsCrossingTheImagesBoundsGiveTheSameFrame) {
  const std::vector<Request> quarters = {{kLate, {-5, -3, 20, 16}},
                                         {kLate, {20, -3, kWidth + 5, 16}},
                                         {kLate, {-5, 16, 20, kHeight + 4}},
                                         {kLate, {20, 16, kWidth + 5, kHeight + 4}}};
  Shot border = shotAt(kLate);
  border.clips["Output"].bounds = {-5, -3, kWidth + 5, kHeight + 4};
  expectSameFrameAs(renderRequests(border, quarters), alone(kLate));
  expectSameFrameAs(renderRequests(shotAt(kLate), quarters), alone(kLate));
  Shot windowSized = shotAt(kLate);
  windowSized.outputIsTheWindow = true;
  expectSameFrameAs(renderRequests(windowSized, quarters), alone(kLate));
}

// Empty windows (a host's zero-height strip, a tile wholly outside the output) render nothing
// and fail nothing; the frame's other tiles are as ever.
TEST(HostRequests, EmptyWindowsRenderNothing) {
  std::vector<Request> requests = tilesOf(kWidth, 10, kLate);
  requests.insert(requests.begin() + 1, {{kLate, {10, 10, 10, 20}},
                                         {kLate, {20, 5, 20, 5}},
                                         {kLate, {kWidth + 10, 0, kWidth + 20, 10}}});
  expectSameFrameAs(renderRequests(shotAt(kLate), requests), alone(kLate));
}

// What Nuke does with a fully safe effect: tiles of the frames being viewed at once, on many
// threads, into the same instance.
TEST(HostRequests, TilesOfTwoFramesRenderedAtOnceGiveTheFramesRenderedAlone) {
  const Frame early = alone(kFrame), late = alone(kLate);
  expectDifferent(early, late, "the two frames are the same");
  FuzzHost host;
  OfxPlugin& plugin = *OfxGetPlugin(0);
  const Shot shot = plainShot();
  start(host, plugin, shot, 1.0);
  for (int round = 0; round < 2; ++round) {
    constexpr int kTiles = 4;
    std::vector<Frame> frames(2);
    std::vector<std::thread> threads;
    for (int f = 0; f < 2; ++f) {
      frames[std::size_t(f)].status = kOfxStatOK;
      for (int t = 0; t < kTiles; ++t) {
        threads.emplace_back([&, f, t] {
          const Request r{f == 0 ? kFrame : kLate,
                          {0, kHeight * t / kTiles, kWidth, kHeight * (t + 1) / kTiles}};
          Frame tile;
          tile.status = kOfxStatOK;
          renderInto(host, plugin, shot, r, tile);
          static std::mutex mutex;
          const std::lock_guard<std::mutex> lock(mutex);
          Frame& frame = frames[std::size_t(f)];
          if (tile.status != kOfxStatOK) frame.status = tile.status;
          frame.errors.insert(frame.errors.end(), tile.errors.begin(), tile.errors.end());
          if (frame.samples.empty()) frame.samples.assign(tile.samples.size(), 0.0);
          const std::size_t row = std::size_t(kWidth) * 4;
          for (std::size_t i = std::size_t(r.window.y1) * row; i < std::size_t(r.window.y2) * row;
               ++i) {
            frame.samples[i] = tile.samples[i];
          }
        });
      }
    }
    for (std::thread& t : threads) t.join();
    expectSameFrameAs(frames[0], early);
    expectSameFrameAs(frames[1], late);
  }
  finish(host, plugin);
}

// A shot at any proxy scale: every clip the project's size at the scale, a part pixel whole.
Shot atScale(double time, double scale) {
  Shot shot = shotAt(time);
  shot.scale = scale;
  const int w = int(std::ceil(kWidth * scale - 1e-9)), h = int(std::ceil(kHeight * scale - 1e-9));
  shot.window = {0, 0, w, h};
  for (auto& [name, clip] : shot.clips) clip.rod = clip.bounds = clip.picture = {0, 0, w, h};
  return shot;
}

// Proxy scales that are not powers of two (a third, 0.333, 0.3) and a quarter: a frame with the
// object in it, the same in tiles, without a warning.
TEST(HostRequests, ProxyScalesThatAreNotPowersOfTwoRenderTheirFrame) {
  for (double scale : {0.25, 1.0 / 3.0, 0.333, 0.3}) {
    SCOPED_TRACE("scale " + std::to_string(scale));
    const Shot shot = atScale(kLate, scale);
    const Frame frame = render(shot);
    ASSERT_EQ(frame.status, kOfxStatOK) << (frame.errors.empty() ? "" : frame.errors.front());
    EXPECT_TRUE(frame.warnings.empty()) << frame.warnings.front();
    int opaque = 0;
    for (std::size_t i = 3; i < frame.samples.size(); i += 4) opaque += frame.samples[i] > 0.5;
    EXPECT_GT(opaque, 0) << "no object in the frame";
    expectSameFrameAs(render(shot, 1.0, 3), frame);
  }
}

// A viewer toggling proxy mode in the middle of a sequence: one instance asked for frames at
// scale 1, then 0.5, then 1 again; each is the frame a fresh instance gives at its scale.
TEST(HostRequests, ARenderScaleChangingBetweenFramesGivesEachFrameAtItsScale) {
  const std::vector<Shot> shots = {shotAt(kFrame), atScale(kFrame, 0.5), atScale(kLate, 0.5),
                                   shotAt(kLate), shotAt(kFrame)};
  FuzzHost host;
  OfxPlugin& plugin = *OfxGetPlugin(0);
  start(host, plugin, shots.front(), 1.0);
  std::vector<Frame> frames;
  for (const Shot& shot : shots) {
    for (const auto& [name, clip] : shot.clips) host.instance().clips[name].spec = clip;
    frames.emplace_back();
    frames.back().status = kOfxStatOK;
    renderInto(host, plugin, shot, {shot.time, shot.window}, frames.back());
  }
  finish(host, plugin);
  for (std::size_t i = 0; i < shots.size(); ++i) {
    SCOPED_TRACE("request " + std::to_string(i));
    expectSameFrameAs(frames[i], render(shots[i]));
  }
  expectDifferent(frames[0], frames[1], "the proxy is the full-size frame");
}

// Pixel aspect ratios of real formats (DV's 0.9, 4:3 anamorphic 1.33): the whole plate, the
// same frame every time.
TEST(HostRequests, PixelAspectRatiosOfRealFormatsRenderTheWholePlate) {
  for (double par : {0.9, 1.33, 2.0}) {
    SCOPED_TRACE("pixel aspect " + std::to_string(par));
    const Frame frame = render(shotAt(kLate), par);
    ASSERT_EQ(frame.status, kOfxStatOK) << (frame.errors.empty() ? "" : frame.errors.front());
    int opaqueLeft = 0, opaqueRight = 0;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        const bool opaque = frame.samples[(std::size_t(y) * kWidth + std::size_t(x)) * 4 + 3] > 0;
        (x < kWidth / 2 ? opaqueLeft : opaqueRight) += opaque;
      }
    }
    EXPECT_GT(opaqueLeft, 0);
    EXPECT_GT(opaqueRight, 0);
    expectSameFrameAs(render(shotAt(kLate), par), frame);
  }
}

// Hosts that offer only the Filter context (its Source's alpha is the front matte, there is no
// back half): the frame of the General context with the Source as its front matte alone.
TEST(HostRequests, TheFilterContextIsTheGeneralOneWithTheSourceAsFrontMatte) {
  Shot filter = shotAt(kLate);
  filter.context = kOfxImageEffectContextFilter;
  filter.clips.erase("FrontMatte");
  filter.clips.erase("BackMatte");
  Shot general = shotAt(kLate);
  general.clips.erase("BackMatte");
  const Frame frame = render(filter);
  expectSameFrameAs(frame, render(general));
  expectDifferent(frame, alone(kLate), "the back half changes nothing");
}

// A host that says nothing of its project (no extent, size or offset): the frame is the
// Source's region, as the project's would be.
TEST(HostRequests, AHostWithoutAProjectGetsTheFrameOfTheSourcesRegion) {
  Shot shot = shotAt(kLate);
  shot.instance = [](FuzzHost& host) {
    for (const char* p : {kOfxImageEffectPropProjectExtent, kOfxImageEffectPropProjectSize,
                          kOfxImageEffectPropProjectOffset}) {
      host.instance().props.props.erase(p);
    }
  };
  expectSameFrameAs(render(shot), alone(kLate));
}

// An optional clip disconnected and connected again between renders of one instance (a user
// at work in a compositor): each render is the frame of what is connected then.
TEST(HostRequests, AClipDisconnectedAndReconnectedGivesTheFrameOfWhatIsConnected) {
  Shot with = shotAt(kLate);
  with.clips["Background"] = plainClip();
  with.clips["Background"].picture = {6, 4, kWidth + 6, kHeight + 4};
  const Shot without = shotAt(kLate);
  FuzzHost host;
  OfxPlugin& plugin = *OfxGetPlugin(0);
  start(host, plugin, with, 1.0);
  std::vector<Frame> frames(3);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    HostClip& background = host.instance().clips["Background"];
    background.spec.connected = i != 1;
    background.props.props[kOfxImageClipPropConnected] = intProperty({i != 1});
    frames[i].status = kOfxStatOK;
    renderInto(host, plugin, with, {kLate, with.window}, frames[i]);
  }
  finish(host, plugin);
  const Frame connected = render(with);
  expectSameFrameAs(frames[0], connected);
  expectSameFrameAs(frames[1], render(without));
  expectSameFrameAs(frames[2], connected);
  expectDifferent(frames[0], frames[1], "the Background changes nothing");
}

// One frame a request, from one instance, in the order given.
std::vector<Frame> renderInOrder(const Shot& shot, const std::vector<double>& times) {
  FuzzHost host;
  OfxPlugin& plugin = *OfxGetPlugin(0);
  start(host, plugin, shot, 1.0);
  std::vector<Frame> frames;
  for (double time : times) {
    frames.emplace_back();
    frames.back().status = kOfxStatOK;
    renderInto(host, plugin, shot, {time, shot.window}, frames.back());
  }
  finish(host, plugin);
  return frames;
}

TEST(HostRequests, FramesOutOfOrderAndTwiceGiveTheFramesRenderedAlone) {
  const std::vector<double> times = {kLate, kFrame, kLate, 12.5, kFrame, 3.0};
  const std::vector<Frame> frames = renderInOrder(plainShot(), times);
  for (std::size_t i = 0; i < times.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(times[i]));
    expectSameFrameAs(frames[i], alone(times[i]));
  }
  expectDifferent(frames[1], frames[3], "a half frame later is the same frame");
}

// A moving plate from a host whose image identifier labels the clip, not the image (the same
// identifier at every frame): each frame is the frame of its own plate, whatever came before.
TEST(HostRequests, AMovingPlateGivesEachFrameItsOwnPlateWhateverTheHostsIdentifier) {
  for (const char* identifier : {"", "the Source clip"}) {
    SCOPED_TRACE(std::string("identifier: '") + identifier + "'");
    Shot moving = plainShot();
    moving.clips["Source"].shiftPerFrame = 1;
    moving.clips["Source"].uniqueIdentifier = identifier;
    const std::vector<double> times = {kFrame, 13.0, kLate, 41.0, kFrame};
    const std::vector<Frame> frames = renderInOrder(moving, times);
    for (std::size_t i = 0; i < times.size(); ++i) {
      SCOPED_TRACE("frame " + std::to_string(times[i]));
      Shot alone = moving;
      alone.time = times[i];
      expectSameFrameAs(frames[i], render(alone));
    }
  }
}

// Before the Start Frame (negative frames, the half frame before it) the output is the plate,
// as at the Start Frame itself before the first impact.
TEST(HostRequests, FramesBeforeTheStartFrameAreThePlate) {
  const Frame plate = alone(0.0);
  ASSERT_EQ(plate.status, kOfxStatOK);
  const double* centre = &plate.samples[(std::size_t(kHeight / 2) * kWidth + kWidth / 2) * 4];
  EXPECT_FLOAT_EQ(float(centre[0]), 0.8f);
  EXPECT_FLOAT_EQ(float(centre[3]), 1.0f);
  for (double time : {-0.5, -7.0, -1001.0}) {
    SCOPED_TRACE("frame " + std::to_string(time));
    expectSameFrameAs(alone(time), plate);
  }
}

// The effect's clock is seconds: half a second is the same frame at any frame rate, at a whole
// or a fractional frame (a retime, a motion blur sub-frame), and from a Start Frame of 1000.
TEST(HostRequests, TheSameSecondGivesTheSameFrameAtAnyFrameRate) {
  const Frame half = alone(kFrame);  // 12 of 24 fps
  struct Case {
    double rate, frame, startFrame;
  };
  for (const Case& c : {Case{50, 25, 0}, Case{25, 12.5, 0}, Case{23.976, 11.988, 0},
                        Case{29.97, 14.985, 0}, Case{24, 1012, 1000}, Case{50, 1025, 1000}}) {
    SCOPED_TRACE(std::to_string(c.rate) + " fps, frame " + std::to_string(c.frame));
    Shot shot = shotAt(c.frame);
    shot.frameRate = c.rate;
    if (c.startFrame != 0) shot.keys["startFrame"] = {{0.0, {c.startFrame}}};
    expectSameFrameAs(render(shot), half);
  }
}

// A keyed parameter is read at the frame rendered: halfway between two keys, the frame of the
// value halfway.
TEST(HostRequests, KeyedParametersGiveTheFrameOfTheirValueAtTheFrame) {
  Shot keyed = shotAt(kFrame);
  keyed.keys["crackWidth"] = {{0.0, {2.0}}, {24.0, {8.0}}};
  keyed.keys["impact1Position"] = {{0.0, {10.0, 12.0}}, {24.0, {30.0, 20.0}}};
  Shot fixed = shotAt(kFrame);
  fixed.keys["crackWidth"] = {{0.0, {5.0}}};
  fixed.keys["impact1Position"] = {{0.0, {20.0, 16.0}}};
  const Frame frame = render(keyed);
  expectSameFrameAs(frame, render(fixed));
  expectDifferent(frame, alone(kFrame), "the keys change nothing");
}

// A user's edit between two renders of the same frame: the second render is the edited frame,
// with or without the host's InstanceChanged, PurgeCaches or SyncPrivateData between them.
TEST(HostRequests, AParameterChangedBetweenTwoRendersOfAFrameIsRendered) {
  for (const char* action :
       {"", kOfxActionInstanceChanged, kOfxActionPurgeCaches, kOfxActionSyncPrivateData}) {
    SCOPED_TRACE(std::string("between them: ") + action);
    for (const char* name : {"crackWidth", "frontCellCount"}) {
      SCOPED_TRACE(name);
      const double time = std::string(name) == "crackWidth" ? kFrame : kLate;
      Shot before = shotAt(time), after = shotAt(time);
      const double a = std::string(name) == "crackWidth" ? 2.0 : 6.0;
      const double b = std::string(name) == "crackWidth" ? 7.0 : 14.0;
      before.keys[name] = {{0.0, {a}}};
      after.keys[name] = {{0.0, {b}}};
      FuzzHost host;
      OfxPlugin& plugin = *OfxGetPlugin(0);
      start(host, plugin, before, 1.0);
      Frame first, second;
      first.status = second.status = kOfxStatOK;
      renderInto(host, plugin, before, {time, before.window}, first);
      host.instance().params[name].keys = after.keys[name];
      if (std::string(action) == kOfxActionInstanceChanged) {
        PropertySet args;
        args.props[kOfxPropType] = stringProperty({kOfxTypeParameter});
        args.props[kOfxPropName] = stringProperty({name});
        args.props[kOfxPropChangeReason] = stringProperty({kOfxChangeUserEdited});
        args.props[kOfxPropTime] = doubleProperty({time});
        args.props[kOfxImageEffectPropRenderScale] = doubleProperty({1.0, 1.0});
        EXPECT_EQ(callPlugin(host, plugin, action, host.instanceHandle(), &args), kOfxStatOK);
      } else if (*action != '\0') {
        const OfxStatus s = callPlugin(host, plugin, action, host.instanceHandle());
        EXPECT_TRUE(s == kOfxStatOK || s == kOfxStatReplyDefault) << s;
      }
      renderInto(host, plugin, after, {time, after.window}, second);
      finish(host, plugin);
      expectSameFrameAs(first, render(before));
      expectSameFrameAs(second, render(after));
      expectDifferent(first, second, "the edit changes nothing");
    }
  }
}

// BeginSequenceRender of other frames than those asked (a host rendering a range of a
// sequence, then a frame outside it), or none at all, changes no frame.
TEST(HostRequests, SequenceActionsOfOtherFramesChangeNoFrame) {
  FuzzHost host;
  OfxPlugin& plugin = *OfxGetPlugin(0);
  const Shot shot = plainShot();
  start(host, plugin, shot, 1.0);
  PropertySet args;
  args.props[kOfxImageEffectPropFrameRange] = doubleProperty({100.0, 200.0});
  args.props[kOfxImageEffectPropFrameStep] = doubleProperty({1.0});
  args.props[kOfxPropIsInteractive] = intProperty({0});
  args.props[kOfxImageEffectPropRenderScale] = doubleProperty({1.0, 1.0});
  EXPECT_EQ(callPlugin(host, plugin, kOfxImageEffectActionBeginSequenceRender,
                       host.instanceHandle(), &args),
            kOfxStatOK);
  Frame frame;
  frame.status = kOfxStatOK;
  renderInto(host, plugin, shot, {kFrame, shot.window}, frame);
  EXPECT_EQ(callPlugin(host, plugin, kOfxImageEffectActionEndSequenceRender, host.instanceHandle(),
                       &args),
            kOfxStatOK);
  finish(host, plugin);
  expectSameFrameAs(frame, alone(kFrame));
}

// A host with only the three suites the plug-in needs renders the same frame, and a refusal
// still comes back as a failed render (no message suite to say why).
TEST(HostRequests, AHostWithoutTheOptionalSuitesGetsTheSameFrame) {
  Shot bare = plainShot();
  bare.host = [](FuzzHost& host) {
    host.withhold(kOfxMultiThreadSuite, 1);
    host.withhold(kOfxMessageSuite, 1);
    host.withhold(kOfxMessageSuite, 2);
    host.withhold(kOfxProgressSuite, 1);
    host.withhold(kOfxProgressSuite, 2);
  };
  const Frame frame = render(bare);
  expectSameFrameAs(frame, alone(kFrame));
  EXPECT_TRUE(frame.warnings.empty());
  Shot refused = bare;
  refused.clips["Source"].rod = refused.clips["Source"].bounds = {kWidth + 2, 0, 2 * kWidth, 9};
  const Frame failed = render(refused);
  EXPECT_EQ(failed.status, kOfxStatFailed);
  EXPECT_TRUE(failed.errors.empty());
}

// Single-channel mattes (a Keyer's, a Roto's Alpha output) and clips of mixed depths from a
// host that ignores the float the plug-in asks for: the frame of the same pictures in float
// RGBA (their values are exact in every depth).
TEST(HostRequests, AlphaMattesAndMixedDepthsGiveTheSameFrame) {
  Shot alpha = shotAt(kLate);
  for (const char* name : {"FrontMatte", "BackMatte"}) {
    alpha.clips[name].components = kOfxImageComponentAlpha;
    alpha.clips[name].componentsCount = 1;
  }
  expectSameFrameAs(render(alpha), alone(kLate));
  Shot mixed = shotAt(kLate);
  mixed.clips["Source"].depth = kOfxBitDepthByte;
  mixed.clips["Source"].bytesPerSample = 1;
  mixed.clips["FrontMatte"].depth = kOfxBitDepthShort;
  mixed.clips["FrontMatte"].bytesPerSample = 2;
  mixed.clips["FrontMatte"].components = kOfxImageComponentAlpha;
  mixed.clips["FrontMatte"].componentsCount = 1;
  expectSameFrameAs(render(mixed), alone(kLate));
}

// A plate the host says is unpremultiplied (a Read of a straight-alpha PNG) is the same
// picture as its premultiplied form: the same frame.
TEST(HostRequests, AnUnpremultipliedPlateGivesTheFrameOfItsPremultipliedForm) {
  for (double time : {0.0, kLate}) {
    SCOPED_TRACE("frame " + std::to_string(time));
    Shot premultiplied = shotAt(time), straight = shotAt(time);
    premultiplied.clips["Source"].premultipliedPixels = true;
    straight.clips["Source"].premultiplication = kOfxImageUnPreMultiplied;
    expectSameFrameAs(render(straight), render(premultiplied));
  }
}

// NaNs in an input (a broken render upstream): refused, naming the input, never a crash, a
// hang or NaNs passed on; whether or not the caches hold the mattes of the frame already (a
// user connecting a Background to a shot that rendered without one).
TEST(HostRequests, NaNsInTheInputsAreRefusedByName) {
  for (const bool warm : {false, true}) {
    for (const char* name : {"Source", "FrontMatte", "BackMatte", "Background", "ShadowMatte",
                             "BackTexture", "SideTexture"}) {
      SCOPED_TRACE(std::string(name) + (warm ? ", after a frame of the same mattes" : ""));
      if (warm) {
        ASSERT_EQ(alone(kLate).status, kOfxStatOK);
      } else {
        purgeCaches();
      }
      Shot nan = shotAt(kLate);
      nan.clips[name] = plainClip();
      nan.clips[name].nanPixels = {14, 10, 18, 13};
      const Frame frame = render(nan);
      expectRefusal(frame, std::string(name) + " has NaN or infinite values");
      for (double v : frame.samples) ASSERT_TRUE(std::isfinite(v));
    }
  }
}

}  // namespace
}  // namespace crackfx::fuzz
