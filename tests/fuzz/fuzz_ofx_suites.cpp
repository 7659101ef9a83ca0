// The plug-in's entry points driven by a host whose suites answer from the fuzz input
// (ofx_fuzz_host.h): Load, Describe, DescribeInContext and CreateInstance, then a few actions in
// any legal order (renders, regions, clip preferences, parameter changes, sequence brackets,
// purges, actions the plug-in does not know), then DestroyInstance and Unload. The scene comes
// first in the input: the context, the plate's size, and each clip's images (regions smaller,
// offset or larger than the plate's, bounds off the origin or outside the region, 8 and 16-bit
// or unknown depths, Alpha, RGB or unknown components, padded, short or bottom-up rows, pixel
// aspect 2, 0.5 or NaN). Promises checked after every action:
//  - the status is one the action may answer;
//  - every image fetched was released once, and no handle was used that the host never gave;
//  - a render that fails tells the user why (an error message), when the host has the suite;
//  - a render that succeeds into float RGBA wrote finite samples in the render window.
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "fuzz_check.h"
#include "ofxImageEffect.h"
#include "ofx_fuzz_host.h"

extern "C" OfxPlugin* OfxGetPlugin(int nth);

namespace {

using crackfx::fuzz::doubleProperty;
using crackfx::fuzz::FuzzHost;
using crackfx::fuzz::ImageSpec;
using crackfx::fuzz::Input;
using crackfx::fuzz::intProperty;
using crackfx::fuzz::PropertySet;
using crackfx::fuzz::stringProperty;

constexpr int kMaxActions = 6;
constexpr std::size_t kActionBytes = 8, kFaultBytes = 5;

OfxRectI rodVariant(Input& in, const OfxRectI& plate) {
  const int w = plate.x2 - plate.x1, h = plate.y2 - plate.y1;
  switch (in.byte() % 8) {
    case 1:  // smaller
      return {plate.x1 + w / 4, plate.y1 + h / 4, plate.x2 - w / 4, plate.y2 - h / 4};
    case 2:  // offset
      return {plate.x1 + 3, plate.y1 + 2, plate.x2 + 3, plate.y2 + 2};
    case 3:  // larger
      return {plate.x1 - 4, plate.y1 - 3, plate.x2 + 4, plate.y2 + 3};
    case 4:  // empty
      return {plate.x1, plate.y1, plate.x1, plate.y1};
    case 5:  // off the origin, below and left of it
      return {plate.x1 - 7, plate.y1 - 5, plate.x2 - 7, plate.y2 - 5};
    default:
      return plate;
  }
}

OfxRectI boundsVariant(Input& in, const OfxRectI& rod) {
  const int w = rod.x2 - rod.x1, h = rod.y2 - rod.y1;
  switch (in.byte() % 8) {
    case 1:  // part of the region (a tile, or a host without full frames)
      return {rod.x1 + w / 3, rod.y1, rod.x2, rod.y2 - h / 3};
    case 2:  // outside the region
      return {rod.x2 + 2, rod.y2 + 1, rod.x2 + 2 + w, rod.y2 + 1 + h};
    case 3:  // no pixels
      return {rod.x1, rod.y1, rod.x1, rod.y2};
    case 4:  // more than the region
      return {rod.x1 - 2, rod.y1 - 2, rod.x2 + 2, rod.y2 + 2};
    case 5:  // inverted
      return {rod.x2, rod.y2, rod.x1, rod.y1};
    default:
      return rod;
  }
}

// The depth the image says and the bytes a sample really takes.
void depthVariant(Input& in, ImageSpec& spec) {
  static const struct {
    const char* depth;
    int bytes;
  } kDepths[] = {
      {kOfxBitDepthFloat, 4}, {kOfxBitDepthByte, 1},  {kOfxBitDepthShort, 2},
      {kOfxBitDepthHalf, 2},  {"OfxBitDepthOdd", 4},  {kOfxBitDepthFloat, 1},  // says float
      {kOfxBitDepthFloat, 2}, {kOfxBitDepthFloat, 4},
  };
  const auto& d = kDepths[in.byte() % 8];
  spec.depth = d.depth;
  spec.bytesPerSample = d.bytes;
}

void componentsVariant(Input& in, ImageSpec& spec, bool matte) {
  switch (in.byte() % 8) {
    case 1:
      spec.components = matte ? kOfxImageComponentAlpha : kOfxImageComponentRGBA;
      spec.componentsCount = matte ? 1 : 4;
      break;
    case 2:
      spec.components = kOfxImageComponentRGB;
      spec.componentsCount = 3;
      break;
    case 3:
      spec.components = "OfxImageComponentOdd";
      spec.componentsCount = 2;
      break;
    case 4:
      spec.components = kOfxImageComponentAlpha;
      spec.componentsCount = 1;
      break;
    default:
      spec.components = kOfxImageComponentRGBA;
      spec.componentsCount = 4;
  }
}

double pixelAspectVariant(Input& in) {
  switch (in.byte() % 8) {
    case 5:
      return 2.0;
    case 6:
      return 0.5;
    case 7:
      return std::numeric_limits<double>::quiet_NaN();
    default:
      return 1.0;
  }
}

ImageSpec imageSpec(Input& in, const OfxRectI& plate, bool connected, bool matte) {
  ImageSpec spec;
  spec.connected = (in.byte() % 8 == 7) ? !connected : connected;
  spec.rod = rodVariant(in, plate);
  spec.bounds = boundsVariant(in, spec.rod);
  depthVariant(in, spec);
  componentsVariant(in, spec, matte);
  spec.rowPadding = 4 * (in.byte() % 4);
  spec.bottomUp = in.flag();
  spec.shortRows = in.byte() == 255;
  spec.pixelAspect = pixelAspectVariant(in);
  return spec;
}

struct Scene {
  bool general = true;
  OfxRectI plate{0, 0, 0, 0};
  std::map<std::string, ImageSpec> specs;
};

Scene readScene(Input& in) {
  Scene scene;
  scene.general = in.byte() % 4 != 3;
  scene.plate = {0, 0, 4 + in.byte() % 44, 4 + in.byte() % 36};
  scene.specs["Source"] = imageSpec(in, scene.plate, true, false);
  scene.specs["FrontMatte"] = imageSpec(in, scene.plate, true, true);
  scene.specs["BackMatte"] = imageSpec(in, scene.plate, true, true);
  scene.specs["Background"] = imageSpec(in, scene.plate, false, false);
  scene.specs["ShadowMatte"] = imageSpec(in, scene.plate, false, true);
  scene.specs["BackTexture"] = imageSpec(in, scene.plate, false, false);
  // The output: the plate's region; its bounds, depth and layout as the host likes.
  ImageSpec out = imageSpec(in, scene.plate, true, false);
  out.connected = true;
  out.rod = scene.plate;
  out.pixelAspect = 1.0;
  out.shortRows = false;
  scene.specs["Output"] = out;
  return scene;
}

// ---- Action arguments ----------------------------------------------------------------------
double timeVariant(Input& in) {
  const int b = in.byte();
  if (b < 240) return b % 40;
  static const double kOdd[] = {std::numeric_limits<double>::quiet_NaN(), -1e9, 1e9,  0.5,
                                std::numeric_limits<double>::infinity(),  -3,   1e15, 2.25};
  return kOdd[b % 8];
}

std::vector<double> scaleVariant(Input& in) {
  switch (in.byte() % 10) {
    case 8:
      return {5e-324, 5e-324};  // the smallest double: the full frame would be infinite
    case 9:
      return {1e-7, 1e-7};
    case 4:
      return {0.5, 0.5};
    case 5:
      return {0.25, 0.5};
    case 6:
      return {0.0, 0.0};
    case 7:
      return {std::numeric_limits<double>::quiet_NaN(), -1.0};
    default:
      return {1.0, 1.0};
  }
}

OfxRectI windowVariant(Input& in, const OfxRectI& b) {
  const int w = b.x2 - b.x1, h = b.y2 - b.y1;
  switch (in.byte() % 10) {
    case 8:  // every int
      return {INT_MIN, INT_MIN, INT_MAX, INT_MAX};
    case 9:  // far out, one pixel
      return {INT_MAX - 1, INT_MIN, INT_MAX, INT_MIN + 1};
    case 4:  // the lower half
      return {b.x1, b.y1, b.x2, b.y1 + h / 2};
    case 5:  // partly outside the image
      return {b.x1 + w / 2, b.y1 - 3, b.x2 + 5, b.y2 - h / 3};
    case 6:  // wholly outside
      return {b.x2 + 10, b.y2 + 10, b.x2 + 20, b.y2 + 20};
    case 7:  // inverted
      return {b.x2, b.y2, b.x1, b.y1};
    default:
      return b;
  }
}

PropertySet renderArgs(Input& in, const Scene& scene) {
  PropertySet args;
  args.props[kOfxPropTime] = doubleProperty({timeVariant(in)});
  args.props[kOfxImageEffectPropRenderScale] = doubleProperty(scaleVariant(in));
  const OfxRectI w = windowVariant(in, scene.specs.at("Output").bounds);
  args.props[kOfxImageEffectPropRenderWindow] = intProperty({w.x1, w.y1, w.x2, w.y2});
  args.props[kOfxImageEffectPropFieldToRender] = stringProperty({kOfxImageFieldNone});
  args.props[kOfxImageEffectPropSequentialRenderStatus] = intProperty({in.flag()});
  args.props[kOfxImageEffectPropInteractiveRenderStatus] = intProperty({in.flag()});
  return args;
}

PropertySet changedArgs(Input& in) {
  static const char* kNames[] = {"bake", "frontCellCount", "noSuchParam", "Source",
                                 "",     "output",         "cacheFolder", "bake"};
  static const char* kReasons[] = {kOfxChangeUserEdited, kOfxChangePluginEdited, kOfxChangeTime,
                                   "OfxChangeOdd"};
  PropertySet args;
  const int which = in.byte();
  args.props[kOfxPropType] = stringProperty({which % 5 == 3 ? kOfxTypeClip : kOfxTypeParameter});
  args.props[kOfxPropName] = stringProperty({kNames[which % 8]});
  args.props[kOfxPropChangeReason] = stringProperty({kReasons[in.byte() % 4]});
  args.props[kOfxPropTime] = doubleProperty({timeVariant(in)});
  args.props[kOfxImageEffectPropRenderScale] = doubleProperty(scaleVariant(in));
  return args;
}

PropertySet sequenceArgs(Input& in) {
  PropertySet args;
  args.props[kOfxImageEffectPropFrameRange] = doubleProperty({0.0, timeVariant(in)});
  args.props[kOfxImageEffectPropFrameStep] = doubleProperty({1.0});
  args.props[kOfxPropIsInteractive] = intProperty({0});
  args.props[kOfxImageEffectPropRenderScale] = doubleProperty(scaleVariant(in));
  return args;
}

PropertySet regionArgs(Input& in, const Scene& scene) {
  PropertySet args;
  args.props[kOfxPropTime] = doubleProperty({timeVariant(in)});
  args.props[kOfxImageEffectPropRenderScale] = doubleProperty(scaleVariant(in));
  const OfxRectI w = windowVariant(in, scene.plate);
  args.props[kOfxImageEffectPropRegionOfInterest] =
      doubleProperty({1.0 * w.x1, 1.0 * w.y1, 1.0 * w.x2, 1.0 * w.y2});
  return args;
}

// ---- The checks ----------------------------------------------------------------------------

bool anyOf(OfxStatus s, std::initializer_list<OfxStatus> allowed) {
  for (OfxStatus a : allowed) {
    if (s == a) return true;
  }
  return false;
}

void checkStatus(const char* action, OfxStatus s) {
  const bool create = std::strcmp(action, kOfxActionCreateInstance) == 0;
  const bool ok =
      create ? anyOf(s, {kOfxStatOK, kOfxStatFailed, kOfxStatErrFatal, kOfxStatErrMemory})
             : anyOf(s, {kOfxStatOK, kOfxStatReplyDefault, kOfxStatFailed, kOfxStatErrFatal,
                         kOfxStatErrMemory, kOfxStatErrBadHandle, kOfxStatErrMissingHostFeature});
  FUZZ_CHECK(ok, std::string(action) + " answered " + std::to_string(s));
}

bool postedError(const FuzzHost& host, std::size_t since) {
  for (std::size_t i = since; i < host.messages.size(); ++i) {
    if (host.messages[i].type == kOfxMessageError && !host.messages[i].text.empty()) return true;
  }
  return false;
}

// Every float sample the render window asked for (where the image has pixels) is finite.
void checkOutputFinite(const FuzzHost& host, const PropertySet& args) {
  const crackfx::fuzz::HostImage* out = host.lastOutput();
  if (out == nullptr || out->spec.bytesPerSample != 4 || out->spec.componentsCount != 4 ||
      out->spec.depth != kOfxBitDepthFloat) {
    return;
  }
  const std::vector<int>& w = args.props.at(kOfxImageEffectPropRenderWindow).ints;
  const OfxRectI& b = out->spec.bounds;
  for (int y = std::max(w[1], b.y1); y < std::min(w[3], b.y2); ++y) {
    for (int x = std::max(w[0], b.x1); x < std::min(w[2], b.x2); ++x) {
      for (int c = 0; c < 4; ++c) {
        FUZZ_CHECK(
            std::isfinite(crackfx::fuzz::sampleAt(*out, x, y, c)),
            "a rendered sample is not finite at " + std::to_string(x) + "," + std::to_string(y));
      }
    }
  }
}

class Driver {
 public:
  Driver(FuzzHost& host, OfxPlugin& plugin) : host_(host), plugin_(plugin) {}

  OfxStatus call(const char* action, OfxImageEffectHandle handle, PropertySet* in = nullptr,
                 PropertySet* out = nullptr) {
    const std::size_t messagesBefore = host_.messages.size();
    const OfxStatus s = crackfx::fuzz::callPlugin(host_, plugin_, action, handle, in, out);
    if (std::getenv("CRACKFX_FUZZ_TRACE") != nullptr) trace(action, s, messagesBefore);
    checkStatus(action, s);
    FUZZ_CHECK(host_.broken.empty(), std::string(action) + ": " + host_.broken.front());
    FUZZ_CHECK(host_.imagesOutstanding() == 0, std::string(action) + " kept images");
    const bool render = std::strcmp(action, kOfxImageEffectActionRender) == 0;
    if (render && s == kOfxStatFailed && host_.messageSuiteGiven()) {
      FUZZ_CHECK(postedError(host_, messagesBefore), "a failed render said nothing");
    }
    return s;
  }

  // CRACKFX_FUZZ_TRACE=1: what an input does, action by action (to read a finding).
  void trace(const char* action, OfxStatus s, std::size_t messagesBefore) const {
    std::fprintf(stderr, "%s -> %d\n", action, s);
    for (std::size_t i = messagesBefore; i < host_.messages.size(); ++i) {
      std::fprintf(stderr, "  %s: %s\n", host_.messages[i].type.c_str(),
                   host_.messages[i].text.c_str());
    }
  }

  void act(Input& in, const Scene& scene) {
    const OfxImageEffectHandle effect = host_.instanceHandle();
    PropertySet args, out;
    switch (in.byte() % 10) {
      case 0:
        args = renderArgs(in, scene);
        if (call(kOfxImageEffectActionRender, effect, &args) == kOfxStatOK) {
          checkOutputFinite(host_, args);
        }
        break;
      case 1:
        args = regionArgs(in, scene);
        out.props[kOfxImageEffectPropRegionOfDefinition] = doubleProperty({0, 0, 0, 0});
        call(kOfxImageEffectActionGetRegionOfDefinition, effect, &args, &out);
        break;
      case 2:
        args = regionArgs(in, scene);
        call(kOfxImageEffectActionGetRegionsOfInterest, effect, &args, &out);
        break;
      case 3:
        call(kOfxImageEffectActionGetClipPreferences, effect, nullptr, &out);
        break;
      case 4:
        args = changedArgs(in);
        call(kOfxActionBeginInstanceChanged, effect, &args);
        call(kOfxActionInstanceChanged, effect, &args);
        call(kOfxActionEndInstanceChanged, effect, &args);
        break;
      case 5:
        args = sequenceArgs(in);
        call(kOfxImageEffectActionBeginSequenceRender, effect, &args);
        break;
      case 6:
        args = sequenceArgs(in);
        call(kOfxImageEffectActionEndSequenceRender, effect, &args);
        break;
      case 7:
        call(kOfxActionPurgeCaches, effect);
        call(kOfxActionSyncPrivateData, effect);
        break;
      case 8:
        args = renderArgs(in, scene);
        call(kOfxImageEffectActionIsIdentity, effect, &args, &out);
        break;
      default:
        call("org.crackfx.fuzz.NoSuchAction", effect, &args, &out);
        call(kOfxImageEffectActionGetTimeDomain, effect, nullptr, &out);
    }
  }

 private:
  FuzzHost& host_;
  OfxPlugin& plugin_;
};

void session(FuzzHost& host, OfxPlugin& plugin, std::vector<Input>& actions, const Scene& scene) {
  Driver driver(host, plugin);
  if (driver.call(kOfxActionLoad, nullptr) != kOfxStatOK) return;
  const char* context =
      scene.general ? kOfxImageEffectContextGeneral : kOfxImageEffectContextFilter;
  PropertySet contextArgs;
  contextArgs.props[kOfxImageEffectPropContext] = stringProperty({context});
  if (driver.call(kOfxActionDescribe, host.descriptorHandle()) == kOfxStatOK &&
      driver.call(kOfxImageEffectActionDescribeInContext, host.descriptorHandle(), &contextArgs) ==
          kOfxStatOK) {
    host.instantiate(context, scene.specs);
    // A failed CreateInstance leaves no instance data: the actions after it meet that.
    driver.call(kOfxActionCreateInstance, host.instanceHandle());
    for (Input& action : actions) driver.act(action, scene);
    driver.call(kOfxActionDestroyInstance, host.instanceHandle());
  }
  driver.call(kOfxActionUnload, nullptr);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  ::setenv("CRACKFX_MEMORY_LIMIT", "256M", 1);
  return 0;
}

// The input: the scene, the number of actions after CreateInstance and kActionBytes for each,
// then the faults, kFaultBytes each: action, call (two bytes), kind, value.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  const Scene scene = readScene(in);
  std::vector<Input> actions;
  const int count = 1 + in.byte() % kMaxActions;
  for (int i = 0; i < count; ++i) {
    const std::size_t at = size - in.left(), n = std::min(kActionBytes, in.left());
    actions.emplace_back(data + at, n);
    for (std::size_t b = 0; b < n; ++b) in.byte();
  }
  FuzzHost host;
  host.setProjectSize(scene.plate.x2, scene.plate.y2);
  while (in.left() >= kFaultBytes) {
    const int action = in.byte();
    const int call = in.byte() << 8 | in.byte();
    const int kind = in.byte();
    host.addFault(action, call, {kind, in.byte()});
  }
  OfxPlugin* plugin = OfxGetPlugin(0);
  FUZZ_CHECK(plugin != nullptr, "no plug-in");
  plugin->setHost(host.ofxHost());
  session(host, *plugin, actions, scene);
  return 0;
}
