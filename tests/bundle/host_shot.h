// A shot as a host hands it to the plug-in (its clips' layouts, the project, the frame rate, the
// user's keys) and the renders of it: the test host of test_host_behaviours and
// test_host_requests, over fuzz_ofx_suites' host (tests/fuzz/ofx_fuzz_host.h) with no faults.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "ofx_fuzz_host.h"

extern "C" OfxPlugin* OfxGetPlugin(int nth);

namespace crackfx::fuzz {

inline constexpr int kWidth = 40, kHeight = 30;
inline constexpr double kFrame = 12.0;  // the crack is drawn and the pieces start to fall

// An ordinary host's clip: float RGBA over the whole plate, rows upward without padding.
inline ImageSpec plainClip() {
  ImageSpec spec;
  spec.rod = {0, 0, kWidth, kHeight};
  spec.bounds = spec.rod;
  return spec;
}

// One Render action: the time and the window (pixels at the render scale).
struct Request {
  double time = kFrame;
  OfxRectI window{0, 0, kWidth, kHeight};
};

struct Shot {
  std::map<std::string, ImageSpec> clips;
  OfxRectI window{0, 0, kWidth, kHeight};
  double time = kFrame;
  double scale = 1.0;  // the render scale; the clips' regions are the host's at it
  int projectWidth = kWidth, projectHeight = kHeight;  // pixels (x times the plate's aspect)
  double frameRate = 24.0;
  // The user's keys of parameters, by script name (time -> every element, canonical).
  std::map<std::string, std::map<double, std::vector<double>>> keys;
  // Called before Load: what the host is (the suites it lacks).
  std::function<void(FuzzHost&)> host;
  // Called after the host made the instance, before CreateInstance: what it says of it.
  std::function<void(FuzzHost&)> instance;
  std::string context = kOfxImageEffectContextGeneral;
  // The Output image of each Render is the render window's size (Nuke's), not the clip's.
  bool outputIsTheWindow = false;
};

inline Shot plainShot() {
  Shot shot;
  for (const char* name : {"Source", "FrontMatte", "BackMatte", "Output"}) {
    shot.clips[name] = plainClip();
  }
  return shot;
}

constexpr double kLate = 40.0;  // a frame of the plain shot with its pieces in the air

// The plain shot at `time`.
inline Shot shotAt(double time) {
  Shot shot = plainShot();
  shot.time = time;
  return shot;
}

// What one render gave: the status, the errors posted and the output's samples as stored, RGBA
// row by row over the plate (pixel (0, 0) first).
struct Frame {
  OfxStatus status = kOfxStatFailed;
  std::vector<std::string> errors;
  std::vector<std::string> warnings;
  std::vector<double> samples;
  std::map<std::string, int> imagesFetched;  // by clip name
};

// The output's samples in `window` (clipped to the output's bounds and region) into `frame`'s
// RGBA rows of the plate's size from the output's region origin.
inline void readOutput(const HostImage& out, const OfxRectI& window, Frame& frame) {
  if (frame.samples.empty()) frame.samples.assign(std::size_t(kWidth) * kHeight * 4, 0.0);
  const OfxRectI& b = out.spec.bounds;
  const OfxRectI& r = out.spec.rod;
  const int x2 = std::min({b.x2, window.x2, r.x2, r.x1 + kWidth});
  const int y2 = std::min({b.y2, window.y2, r.y2, r.y1 + kHeight});
  for (int y = std::max({b.y1, window.y1, r.y1}); y < y2; ++y) {
    for (int x = std::max({b.x1, window.x1, r.x1}); x < x2; ++x) {
      const std::size_t at = (std::size_t(y - r.y1) * kWidth + std::size_t(x - r.x1)) * 4;
      for (int c = 0; c < 4; ++c) frame.samples[at + std::size_t(c)] = sampleAt(out, x, y, c);
    }
  }
}

// Loads the plug-in and makes an instance of `shot` (General unless it says) in a project of
// the plate's size.
inline void start(FuzzHost& host, OfxPlugin& plugin, const Shot& shot, double pixelAspect) {
  host.setProjectSize(int(std::lround(shot.projectWidth * pixelAspect)),
                      shot.projectHeight);  // canonical
  if (shot.host) shot.host(host);
  plugin.setHost(host.ofxHost());
  EXPECT_EQ(callPlugin(host, plugin, kOfxActionLoad, nullptr), kOfxStatOK);
  EXPECT_EQ(callPlugin(host, plugin, kOfxActionDescribe, host.descriptorHandle()), kOfxStatOK);
  PropertySet context;
  context.props[kOfxImageEffectPropContext] = stringProperty({shot.context});
  EXPECT_EQ(callPlugin(host, plugin, kOfxImageEffectActionDescribeInContext,
                       host.descriptorHandle(), &context),
            kOfxStatOK);
  std::map<std::string, ImageSpec> clips = shot.clips;
  clips["Source"].pixelAspect = pixelAspect;
  host.instantiate(shot.context, clips);
  host.instance().props.props[kOfxImageEffectPropFrameRate] = doubleProperty({shot.frameRate});
  for (auto& [name, clip] : host.instance().clips) {
    clip.props.props[kOfxImageEffectPropFrameRate] = doubleProperty({shot.frameRate});
  }
  for (const auto& [name, keys] : shot.keys) {
    ASSERT_EQ(host.instance().params.count(name), 1u) << "no parameter " << name;
    host.instance().params[name].keys = keys;
  }
  if (shot.instance) shot.instance(host);
  EXPECT_EQ(callPlugin(host, plugin, kOfxActionCreateInstance, host.instanceHandle()), kOfxStatOK);
}

// Takes everything down again, checking the plug-in kept its promises to the host.
inline void finish(FuzzHost& host, OfxPlugin& plugin) {
  EXPECT_EQ(host.imagesOutstanding(), 0);
  EXPECT_TRUE(host.broken.empty()) << host.broken.front();
  callPlugin(host, plugin, kOfxActionDestroyInstance, host.instanceHandle());
  callPlugin(host, plugin, kOfxActionUnload, nullptr);
}

// One Render action of a live instance, its output's window read into `frame` (errors and
// warnings posted meanwhile added to it; a failure stays in frame.status).
inline void renderInto(FuzzHost& host, OfxPlugin& plugin, const Shot& shot, const Request& r,
                       Frame& frame) {
  PropertySet args;
  args.props[kOfxPropTime] = doubleProperty({r.time});
  args.props[kOfxImageEffectPropRenderScale] = doubleProperty({shot.scale, shot.scale});
  args.props[kOfxImageEffectPropRenderWindow] =
      intProperty({r.window.x1, r.window.y1, r.window.x2, r.window.y2});
  args.props[kOfxImageEffectPropFieldToRender] = stringProperty({kOfxImageFieldNone});
  if (shot.outputIsTheWindow)
    host.instance().clips[kOfxImageEffectOutputClipName].spec.bounds = r.window;
  const std::size_t before = host.messages.size();
  const OfxStatus status =
      callPlugin(host, plugin, kOfxImageEffectActionRender, host.instanceHandle(), &args);
  if (frame.samples.empty()) frame.samples.assign(std::size_t(kWidth) * kHeight * 4, 0.0);
  if (frame.status == kOfxStatOK) frame.status = status;
  for (std::size_t i = before; i < host.messages.size(); ++i) {
    if (host.messages[i].type == kOfxMessageError) frame.errors.push_back(host.messages[i].text);
    if (host.messages[i].type == kOfxMessageWarning) {
      frame.warnings.push_back(host.messages[i].text);
    }
  }
  if (status == kOfxStatOK && host.lastOutput() != nullptr) {
    readOutput(*host.lastOutput(), r.window, frame);
  }
}

// Renders `requests` of `shot` one after the other in one instance: the frame they make up.
inline Frame renderRequests(const Shot& shot, const std::vector<Request>& requests,
                            double pixelAspect = 1.0) {
  FuzzHost host;
  OfxPlugin& plugin = *OfxGetPlugin(0);
  start(host, plugin, shot, pixelAspect);
  Frame frame;
  frame.status = kOfxStatOK;
  for (const Request& r : requests) {
    renderInto(host, plugin, shot, r, frame);
    if (frame.status != kOfxStatOK) break;
  }
  frame.imagesFetched = host.imagesMade;
  finish(host, plugin);
  return frame;
}

// Renders `shot`'s frame in `tiles` rows of windows.
inline Frame render(const Shot& shot, double pixelAspect = 1.0, int tiles = 1) {
  std::vector<Request> requests;
  const OfxRectI& w = shot.window;
  for (int t = 0; t < tiles; ++t) {
    const int y1 = w.y1 + (w.y2 - w.y1) * t / tiles, y2 = w.y1 + (w.y2 - w.y1) * (t + 1) / tiles;
    requests.push_back({shot.time, {w.x1, y1, w.x2, y2}});
  }
  return renderRequests(shot, requests, pixelAspect);
}

inline void expectSameFrameAs(const Frame& frame, const Frame& expected) {
  ASSERT_EQ(frame.status, kOfxStatOK) << (frame.errors.empty() ? "" : frame.errors.front());
  ASSERT_EQ(expected.status, kOfxStatOK)
      << (expected.errors.empty() ? "" : expected.errors.front());
  EXPECT_TRUE(frame.errors.empty()) << frame.errors.front();
  EXPECT_TRUE(frame.samples == expected.samples) << "the frame differs from the expected one";
}

// A refusal: a failed render whose message names `input` and says what to do.
inline void expectRefusal(const Frame& frame, const std::string& input) {
  EXPECT_EQ(frame.status, kOfxStatFailed);
  ASSERT_EQ(frame.errors.size(), 1u);
  EXPECT_NE(frame.errors.front().find(input), std::string::npos) << frame.errors.front();
}

}  // namespace crackfx::fuzz
