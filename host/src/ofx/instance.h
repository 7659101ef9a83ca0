// An image effect instance and the actions a host runs on it: create, clip preferences,
// region of definition, identity, regions of interest, sequence and frame renders, destroy.
// No files here: clip pixels come from ClipSource objects and frames go to memory.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "crackfx/image.h"
#include "crackfx/status.h"
#include "ofx/effect.h"

namespace crackfx::host {

// The project an instance lives in (kOfxImageEffectPropProjectSize...).
struct ProjectSettings {
  int width = 0;                  // pixels
  int height = 0;                 // pixels
  double pixelAspectRatio = 1.0;  // pixel width / height; canonical x = pixel x * this
  double frameRate = 24.0;        // frames per second
  double firstFrame = 1.0;        // the time line (TimeLine suite, clip frame ranges)
  double lastFrame = 1.0;
};

// What clipGetImage hands out: an image's properties plus the pixels they point at. Owned by
// its instance (never deleted through a PropertySet pointer).
class ImageObject : public PropertySet {
 public:
  ImageObject() : PropertySet("image") {}
  std::shared_ptr<const Image> keepAlive;  // an input frame referenced without copying
  std::vector<unsigned char> pixels;       // converted pixels, when a copy was needed
};

// Makes the `width` x `height` pixel image of a full-size input image at render scale `scale`
// (pixel (x, y) covers the full image's [x / scale, (x + 1) / scale) x [y / scale, ...)): the
// host's filter for proxy renders. Must give the same pixels on every call.
using ImageResizer =
    std::function<Status(const Image& full, double scale, int width, int height, Image* out)>;

class Instance : public Effect {
 public:
  // Builds the instance from the context's descriptor, connects `inputs` (clip name to
  // source), sets the project, runs kOfxActionCreateInstance and the clip preferences.
  static Status create(Plugin& plugin, const std::string& context, const ProjectSettings& project,
                       const std::map<std::string, std::shared_ptr<ClipSource>>& inputs,
                       std::unique_ptr<Instance>* out);
  ~Instance() override;  // kOfxActionDestroyInstance when creation had succeeded
  Instance* asInstance() override { return this; }

  const ProjectSettings& project() const { return project_; }
  Param* param(const std::string& name) const { return params().find(name); }

  // Tells the plug-in that the user changed these parameters (kOfxActionInstanceChanged in a
  // Begin/End bracket), then refreshes the clip preferences.
  Status paramsChanged(const std::vector<std::string>& names, double time);
  // Asks the plug-in for its clip preferences again (after the host itself changed a parameter
  // the plug-in lists in kOfxImageEffectPropClipPreferencesSlaveParam).
  Status refreshClipPreferences() { return clipPreferences(); }
  Status beginSequence(double first, double last, double step);
  Status endSequence();
  // The OFX render scale every action carries from now on (kOfxImageEffectPropRenderScale,
  // image pixels per canonical pixel): 1 renders at full size, below 1 is a compositor's proxy
  // mode. Input images are handed out at scaledSize() of their size, made by `resize`; regions
  // of definition and interest stay canonical. Fails unless 0 < scale <= 1.
  Status setRenderScale(double scale, ImageResizer resize);
  double renderScale() const { return scale_; }
  // Pixels, at the render scale, of `fullPixels` pixels at full size (rounded up, at least 1).
  int scaledSize(int fullPixels) const;
  // Renders the frame at `time` as `tiles` horizontal strips (1: whole; ignored by plug-ins
  // that do not support tiles). `out`: the project's size at the render scale, RGBA
  // premultiplied, row 0 bottom; pixels outside the effect's region of definition are
  // transparent black. Its memory is used again when it is big enough (Image::refill).
  Status renderFrame(double time, int tiles, Image* out);
  // True when the last renderFrame copied an input (kOfxImageEffectActionIsIdentity).
  bool lastFrameWasIdentity() const { return lastIdentity_; }
  // Images the plug-in fetched and never released, over the instance's life.
  int leakedImages() const { return leaked_; }
  // Tiles used by the last renderFrame (1 when the plug-in cannot render tiles).
  int lastTiles() const { return lastTiles_; }

  // ---- called by the C suites ----
  double currentTime() const { return time_; }
  void setCurrentTime(double time) { time_ = time; }
  OfxStatus getImage(Clip* clip, double time, PropertySet** image);
  // clipReleaseImage: finds the instance that handed `image` out; kOfxStatErrBadHandle for
  // anything else (an image released twice, a foreign pointer).
  static OfxStatus releaseImage(PropertySet* image);
  OfxStatus clipRegionOfDefinition(Clip* clip, double time, OfxRectD* rod);
  void postMessage(const std::string& type, const std::string& text);
  void setPersistentMessage(const std::string& type, const std::string& text);
  void clearPersistentMessage();

 private:
  Instance(Plugin& plugin, const Effect& descriptor, const ProjectSettings& project);
  struct RenderTarget {
    PixelRect bounds;
    std::string components, depth, premultiplication;
    unsigned char* data = nullptr;      // the Output image's pixels: `pixels`, or the frame's
    std::vector<unsigned char> pixels;  // when the plug-in's layout is not the frame's
  };

  void setupProject();
  void convertNormalisedDefaults();
  Status clipPreferencesDefaults();
  Status clipPreferences();
  Status regionOfDefinition(double time, OfxRectD* rod);
  OfxRectD defaultRegionOfDefinition(double time);
  OfxRectD inputRegion(const Clip& clip) const;
  Status inputFrame(Clip& clip, double time, std::shared_ptr<const Image>* image);
  Status copyIdentity(const std::string& clipName, double time, const PixelRect& window,
                      Image* out);
  static PixelRect stripOf(const PixelRect& window, int index, int count);
  Status renderStrip(double time, const PixelRect& strip);
  Status renderWindow(double time, const PixelRect& strip);
  void releaseLeakedImages(double time);
  Status actionFailed(const std::string& what, OfxStatus status);
  OfxStatus callAction(const char* action, PropertySet* in, PropertySet* out);
  void flushMessages(bool withHostError);
  void noteHostError(const std::string& text);
  std::string takeHostError();  // and forgets it
  void defineSequenceArgs(PropertySet& args, double first, double last, double step) const;

  // An input frame at the render scale, kept while its source says it is the same.
  struct ScaledFrame {
    std::string identity;
    std::shared_ptr<const Image> image;
  };

  ProjectSettings project_;
  double scale_ = 1.0;
  ImageResizer resize_;
  std::mutex scaledMutex_;
  std::map<std::string, ScaledFrame> scaled_;  // by clip name
  bool created_ = false;
  double time_ = 1.0;
  bool lastIdentity_ = false;
  int lastTiles_ = 1;
  int leaked_ = 0;
  std::unique_ptr<RenderTarget> target_;  // the Output image while a frame renders
  double renderTime_ = 0.0;               // that frame's time and region of definition
  OfxRectD renderRod_{0, 0, 0, 0};
  std::mutex imagesMutex_;
  std::map<PropertySet*, std::unique_ptr<ImageObject>> liveImages_;
  std::mutex messageMutex_;
  std::vector<std::string> pendingErrors_;
  std::string hostError_;  // why the host failed the plug-in during the current action
  bool persistentShown_ = true;
  std::string persistent_;
  std::string persistentType_;
  // The warnings and notes shown already: a plug-in that sets the same one on every frame of a
  // render (a compositor shows it once, beside the node) is shown it once.
  std::set<std::pair<std::string, std::string>> shownPersistent_;
};

}  // namespace crackfx::host
