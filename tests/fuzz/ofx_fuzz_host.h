// A small OFX host whose suites answer from the fuzz input: the property, parameter, image
// effect, message, multi-thread and progress suites, as fuzz_ofx_suites hands them to the
// plug-in. Suite calls are counted within each action; the input names the calls that go wrong
// (action, call, how): an error status, a null handle, a short answer (OK with nothing written,
// or a value off the default) or an odd value (NaN, huge, negative, a null string). Every other
// call answers as an honest host would, from what the plug-in set and what the scene says.
//
// The host also watches the promises a plug-in makes to it: every image fetched is released
// once, no handle is used after it was released or before it was given, and the messages posted
// are recorded for the caller's checks.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "fuzz_check.h"
#include "ofxImageEffect.h"

namespace crackfx::fuzz {

// One property: its type and elements (a host's property sets are typed).
struct Property {
  char type = 'i';  // 'i' int, 'd' double, 's' string, 'p' pointer
  std::vector<int> ints;
  std::vector<double> doubles;
  std::vector<std::string> strings;
  std::vector<void*> pointers;
  int size() const;
};

Property intProperty(std::vector<int> values);
Property doubleProperty(std::vector<double> values);
Property stringProperty(std::vector<std::string> values);

struct PropertySet {
  std::map<std::string, Property> props;
};

// How the host lays out one clip's images.
struct ImageSpec {
  bool connected = true;
  OfxRectI rod{0, 0, 0, 0};     // pixel coordinates
  OfxRectI bounds{0, 0, 0, 0};  // the pixels the host has
  std::string depth = kOfxBitDepthFloat;
  std::string components = kOfxImageComponentRGBA;
  int bytesPerSample = 4;  // what the memory really holds a sample
  int componentsCount = 4;
  int rowPadding = 0;     // bytes after each row
  bool bottomUp = false;  // negative rowBytes: the last row first in memory
  double pixelAspect = 1.0;
  bool shortRows = false;  // rowBytes says fewer bytes than a row needs
  // The picture is laid out in `picture` (empty: the region of definition) and painted only
  // inside `painted` (empty: everywhere), transparent black elsewhere: the same picture in
  // images of other regions, or padded with black.
  OfxRectI picture{0, 0, 0, 0};
  OfxRectI painted{0, 0, 0, 0};
  // What the image says of its colours (kOfxImageEffectPropPreMultiplication), and whether the
  // picture's colours are painted multiplied by its alpha (RGBA only).
  std::string premultiplication = kOfxImagePreMultiplied;
  bool premultipliedPixels = false;
  OfxRectI nanPixels{0, 0, 0, 0};  // every sample NaN inside (a broken render upstream)
  int shiftPerFrame = 0;  // the picture moves right so many pixels a frame (a moving plate)
  // kOfxImagePropUniqueIdentifier of every image (empty: none given), whatever its time.
  std::string uniqueIdentifier;
};

// An image the host hands out: its properties and its pixel memory (exactly the rows declared,
// so a read past them is ASan's to see).
struct HostImage {
  PropertySet props;
  std::string clip;  // the clip it came from
  std::unique_ptr<unsigned char[]> memory;
  std::size_t bytes = 0;
  ImageSpec spec;
  unsigned char* firstRow = nullptr;  // pixel (bounds.x1, bounds.y1)
  std::ptrdiff_t rowBytes = 0;        // the real distance between rows (negative: bottom-up)
};

struct HostParam {
  std::string type;
  PropertySet props;
  // The user's keys (time -> every element, canonical); none: the described default.
  std::map<double, std::vector<double>> keys;
};

struct HostClip {
  std::string name;
  PropertySet props;
  ImageSpec spec;
};

struct Effect {
  PropertySet props;
  std::map<std::string, HostParam> params;  // in a descriptor: defined; in an instance: copies
  std::map<std::string, HostClip> clips;
};

struct PostedMessage {
  std::string type;
  std::string text;
};

class FuzzHost {
 public:
  FuzzHost();
  ~FuzzHost();
  FuzzHost(const FuzzHost&) = delete;
  FuzzHost& operator=(const FuzzHost&) = delete;

  OfxHost* ofxHost() { return &host_; }
  // The project's size: normalised parameter defaults are scaled to it, as hosts do.
  void setProjectSize(int width, int height) {
    projectWidth_ = width;
    projectHeight_ = height;
  }
  double projectSize(int axis) const { return axis == 0 ? projectWidth_ : projectHeight_; }
  Effect& descriptor() { return descriptor_; }
  Effect& instance() { return instance_; }
  // The effect handles the plug-in is given.
  OfxImageEffectHandle descriptorHandle() { return handleOf(&descriptor_); }
  OfxImageEffectHandle instanceHandle() { return handleOf(&instance_); }
  // Makes the instance from the descriptor, as a host does before CreateInstance: the clips
  // described, laid out as `specs` says (a clip not in it is not connected).
  void instantiate(const std::string& context, const std::map<std::string, ImageSpec>& specs);
  // An arguments property set for one action.
  OfxPropertySetHandle arguments(PropertySet& set);

  // Call `call` (counted from 0) of action `action` (counted from 0, Load first) goes wrong
  // as `kind` says, `value` picking the status or the odd value.
  struct Fault {
    int kind = 0;
    int value = 0;
  };
  void addFault(int action, int call, Fault fault) { faults_[{action, call}] = fault; }
  void beginAction() {
    ++action_;
    call_ = 0;
  }
  // The fault of the suite call being made, or null when it answers honestly.
  const Fault* nextFault();

  int imagesOutstanding() const { return int(images_.size()); }
  // The last Output image the plug-in released on the calling thread, to read what it wrote
  // (null before one).
  const HostImage* lastOutput() const;
  // A host without suite `name` at `version`: fetchSuite answers null for it.
  void withhold(const std::string& name, int version) { withheld_.insert({name, version}); }
  bool withholds(const std::string& name, int version) const;
  bool messageSuiteGiven() const { return messageSuiteGiven_; }
  // What the image effect suite's abort answers besides a fault: a host cancelling renders
  // (called under the host's lock, with the number of abort calls made so far, from 1).
  std::function<bool(int)> abortRender;
  int abortCalls = 0;
  std::vector<PostedMessage> messages;
  std::map<std::string, int> imagesMade;  // clipGetImage answers with an image, by clip name
  std::vector<std::string> broken;        // promises the plug-in broke, checked by the caller

  // What the suite functions reach through their C entry points.
  static FuzzHost& current();
  PropertySet* propertySet(OfxPropertySetHandle handle, const char* suiteCall);
  Effect* effect(OfxImageEffectHandle handle, const char* suiteCall);
  HostClip* clip(OfxImageClipHandle handle, const char* suiteCall);
  HostParam* param(OfxParamHandle handle, const char* suiteCall);
  OfxPropertySetHandle makeImage(HostClip& clip, OfxTime time);
  OfxStatus releaseImage(OfxPropertySetHandle handle);
  const char* keep(std::string text);  // host-owned text that lives to the end of the input
  void noteSuiteFetched(const char* name);

 private:
  static OfxImageEffectHandle handleOf(Effect* e) {
    return reinterpret_cast<OfxImageEffectHandle>(e);
  }

  std::map<std::pair<int, int>, Fault> faults_;
  int action_ = -1, call_ = 0;
  OfxHost host_{};
  PropertySet hostProps_;
  Effect descriptor_, instance_;
  std::vector<std::unique_ptr<PropertySet>> argumentSets_;
  std::map<OfxPropertySetHandle, std::unique_ptr<HostImage>> images_;
  std::set<const void*> released_;
  std::map<std::thread::id, std::unique_ptr<HostImage>> lastOutputs_;
  std::set<std::pair<std::string, int>> withheld_;
  std::vector<std::unique_ptr<std::string>> texts_;
  bool messageSuiteGiven_ = false;
  int projectWidth_ = 1, projectHeight_ = 1;
};

// One call of the plug-in's main entry as an action of the host (its calls counted from 0),
// with `in` and `out` as its argument sets (null: none); `out` then holds what the plug-in set.
OfxStatus callPlugin(FuzzHost& host, OfxPlugin& plugin, const char* action,
                     OfxImageEffectHandle handle, PropertySet* in = nullptr,
                     PropertySet* out = nullptr);

// Sample `c` of pixel (x, y) (pixel coordinates, inside the bounds) as stored: 0..255 for 8
// bits, 0..65535 for 16, the float itself for 32.
double sampleAt(const HostImage& image, int x, int y, int c);

// Writes a deterministic picture into an image's memory: a disc on a two-tone ground (RGB),
// the disc as alpha, over the image's bounds (laid out and painted as `spec` says). Output images
// get it too: what the plug-in does not write stays a picture, not zeros that could pass for a
// render.
void paintImage(const ImageSpec& spec, void* firstRow, std::ptrdiff_t rowBytes);

}  // namespace crackfx::fuzz
