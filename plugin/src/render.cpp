#include "render.h"

#include <tbb/global_control.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <mutex>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "crackfx/effect.h"
#include "crackfx/key.h"
#include "crackfx/memory_limit.h"
#include "crackfx/profile.h"
#include "environment.h"
#include "image_copy.h"
#include "messages.h"
#include "sim_store.h"
#include "suites.h"

namespace crackfx::ofx {

namespace {

// A lower bound of the effect's memory a frame pixel: crackfx render peaks at 341 MB on a 1080p
// frame mid-fall, 164 bytes a pixel with the host's own images; its buffers alone take more
// than this.
constexpr double kEffectBytesPerPixel = 64.0;

// An image fetched from a clip, released when it goes out of scope (every clipGetImage is
// matched by clipReleaseImage, also on early returns and exceptions).
class FetchedImage {
 public:
  FetchedImage() = default;
  FetchedImage(const FetchedImage&) = delete;
  FetchedImage& operator=(const FetchedImage&) = delete;
  ~FetchedImage() {
    if (handle_ != nullptr) suites().imageEffect->clipReleaseImage(handle_);
  }

  // kOfxStatFailed from the host means "no image at this time": not an error for the caller.
  OfxStatus fetch(OfxImageClipHandle clip, OfxTime time) {
    return suites().imageEffect->clipGetImage(clip, time, nullptr, &handle_);
  }
  bool valid() const { return handle_ != nullptr; }
  Properties props() const { return Properties(handle_); }

 private:
  OfxPropertySetHandle handle_ = nullptr;
};

OfxRectI rectProperty(const Properties& props, const char* name) {
  int v[4] = {0, 0, 0, 0};
  props.getInts(name, v, 4);
  return {v[0], v[1], v[2], v[3]};
}

// Float is what the effect asks for; hosts that hand out 8 or 16-bit images anyway are served
// through a conversion.
Status describePixels(const FetchedImage& image, const char* clipLabel, OfxPixels& out,
                      Diagnostics& diagnostics) {
  const Properties props = image.props();
  out.bytesPerSample = depthBytes(props.getString(kOfxImageEffectPropPixelDepth).c_str());
  if (out.bytesPerSample == 0) {
    return Status::error(std::string(clipLabel) +
                         ": the host gave pixels of an unsupported depth; set the clip to float");
  }
  out.data = props.getPointer(kOfxImagePropData);
  out.bounds = rectProperty(props, kOfxImagePropBounds);
  out.rod = rectProperty(props, kOfxImagePropRegionOfDefinition);
  out.rowBytes = props.getInt(kOfxImagePropRowBytes);
  out.components = componentCount(props.getString(kOfxImageEffectPropComponents).c_str());
  out.unpremultiplied =
      props.getString(kOfxImageEffectPropPreMultiplication) == kOfxImageUnPreMultiplied;
  std::string note;
  if (Status s = checkLayout(out, clipLabel, note); !s) return s;
  if (!note.empty()) diagnostics.warn(note);
  return Status::success();
}

// The inputs of one render, as core images: copies, or the host's pixels in place (declared
// after `fetched`, so destroyed before the host's images are released).
struct Inputs {
  std::array<FetchedImage, kClipCount> fetched;
  std::array<std::optional<Image>, kClipCount> images;

  const Image* image(ClipId id) const {
    const auto& slot = images[static_cast<std::size_t>(id)];
    return slot ? &*slot : nullptr;
  }
};

// The pixel aspect ratio of the plate (canonical x = pixel x x PAR / render scale).
double pixelAspect(const Inputs& in) {
  const FetchedImage& source = in.fetched[static_cast<std::size_t>(ClipId::Source)];
  const double par = source.props().getDouble(kOfxImagePropPixelAspectRatio, 1.0);
  return par > 0 && std::isfinite(par) ? par : 1.0;
}

// The effect's frame in pixels at the render scale: the project's extent (canonical, from
// (0, 0)), x divided by the pixel aspect ratio; a part pixel counts whole, as in a host's
// scaled images. A host that gives no extent: the plate's region from the origin.
FrameSize effectFrame(const Instance& instance, double scale, double par, const Inputs& in) {
  OfxPointD extent{0, 0};
  const FetchedImage& plate = in.fetched[static_cast<std::size_t>(ClipId::Source)];
  if (!projectExtent(instance, extent)) {
    const OfxRectI rod = rectProperty(plate.props(), kOfxImagePropRegionOfDefinition);
    return {rod.x2, rod.y2};
  }
  // Capped far past any memory before it becomes an int: the size checks then refuse it.
  constexpr double kSideCap = 1e9;
  const double width = std::min(extent.x * scale / par, kSideCap);
  const double height = std::min(extent.y * scale, kSideCap);
  return {int(std::ceil(width - 1e-6)), int(std::ceil(height - 1e-6))};
}

// A plate with no pixel in the frame renders nothing of it: a mistake, said as one.
Status checkPlateInFrame(const OfxPixels& plate, FrameSize frame) {
  if (frame.width <= 0 || frame.height <= 0) {
    return Status::error("Source: the frame is empty (" + std::to_string(frame.width) + " x " +
                         std::to_string(frame.height) +
                         " pixels: the project's extent, or without one the plate's region); "
                         "give the project a format and the plate pixels in it");
  }
  const OfxRectI& r = plate.rod;
  if (r.x2 > 0 && r.y2 > 0 && r.x1 < frame.width && r.y1 < frame.height) return Status::success();
  return Status::error("Source: the plate's region (" + std::to_string(r.x1) + ", " +
                       std::to_string(r.y1) + ") to (" + std::to_string(r.x2) + ", " +
                       std::to_string(r.y2) + ") lies outside the project's frame (0, 0) to (" +
                       std::to_string(frame.width) + ", " + std::to_string(frame.height) +
                       "); move the plate into the frame or set the project's format to it");
}

// Every connected input's image, each placed in the frame by its bounds.
Status fetchInputs(const Instance& instance, OfxTime time, double scale, Inputs& in,
                   Diagnostics& diagnostics) {
  for (const ClipSpec& spec : clipSpecs()) {
    if (spec.id == ClipId::Output || !instance.connected(spec.id)) continue;
    const auto i = static_cast<std::size_t>(spec.id);
    OfxStatus s = in.fetched[i].fetch(instance.clip(spec.id), time);
    if (s == kOfxStatErrMemory) throw std::bad_alloc();
  }
  if (!in.fetched[static_cast<std::size_t>(ClipId::Source)].valid()) return Status::success();
  const FrameSize frame = effectFrame(instance, scale, pixelAspect(in), in);
  for (const ClipSpec& spec : clipSpecs()) {
    const auto i = static_cast<std::size_t>(spec.id);
    if (spec.id == ClipId::Output || !in.fetched[i].valid()) continue;  // no image: unconnected
    OfxPixels pixels;
    if (Status st = describePixels(in.fetched[i], spec.label, pixels, diagnostics); !st) return st;
    if (spec.id == ClipId::Source) {
      if (Status st = checkPlateInFrame(pixels, frame); !st) return st;
    }
    in.images[i].emplace();
    if (borrowFrameImage(pixels, frame, *in.images[i])) continue;  // in place, held in `fetched`
    if (Status st = copyToImage(pixels, spec.label, frame, *in.images[i]); !st) return st;
  }
  return Status::success();
}

Status outputPixels(const FetchedImage& out, OfxPixels& pixels, Diagnostics& diagnostics) {
  if (Status s = describePixels(out, "Output", pixels, diagnostics); !s) return s;
  if (pixels.components != 4) {
    return Status::error("Output: the host asked for non-RGBA output; set the node to RGBA");
  }
  return Status::success();
}

double frameRate(const Instance& instance) {
  OfxPropertySetHandle effect = nullptr, output = nullptr;
  suites().imageEffect->getPropertySet(instance.handle, &effect);
  suites().imageEffect->clipGetPropertySet(instance.clip(ClipId::Output), &output);
  return chooseFrameRate(Properties(effect).getDouble(kOfxImageEffectPropFrameRate, 0.0),
                         Properties(output).getDouble(kOfxImageEffectPropFrameRate, 0.0));
}

// The CPUs the host offers, but no more than TBB lets this process use (its CPU affinity, or a
// limit the host set): asked for more, TBB prints a warning on the host's stderr.
int hostThreads() {
  unsigned cpus = 1;
  const OfxMultiThreadSuiteV1* mt = suites().multiThread;
  if (mt == nullptr || mt->multiThreadNumCPUs(&cpus) != kOfxStatOK || cpus == 0) return 1;
  const std::size_t usable =
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  return int(std::max<std::size_t>(1, std::min<std::size_t>(cpus, usable)));
}

// The warnings of a frame as one message, each its own clause.
std::string joined(const std::vector<std::string>& sentences) {
  std::string text;
  for (const std::string& s : sentences) text += (text.empty() ? "" : "; ") + s;
  return text;
}

// A frame's warnings: a persistent message on the instance (message suite v2), replaced by
// each frame's. A host with only v1 shows every message as a dialog: there each warning is
// shown once per instance and, at later frames, written to the host's log.
void warn(Instance& instance, const std::vector<std::string>& warnings) {
  if (persistentMessages()) {
    postWarning(instance.handle, joined(warnings));
    return;
  }
  std::vector<std::string> fresh, repeated;
  {
    std::lock_guard<std::mutex> lock(instance.warnedMutex);
    for (const std::string& w : warnings) {
      (instance.warned.insert(w).second ? fresh : repeated).push_back(w);
    }
  }
  if (!fresh.empty()) postWarning(instance.handle, joined(fresh));
  if (!repeated.empty()) postLog(instance.handle, "warning: " + joined(repeated));
}

// The full-size frame's pixels (the project's extent, or without one the Source's region from
// the origin; x divided by the clip's pixel aspect ratio) must fit the effect's buffers: checked
// from sizes alone, before any image is fetched, so a host that reads a clip's pixels when it is
// fetched is spared reading a plate that cannot be rendered.
Status checkFrameMemory(const Instance& instance, OfxTime time) {
  if (!instance.connected(ClipId::Source)) return Status::success();
  OfxPointD extent{0, 0};
  if (!projectExtent(instance, extent)) {
    OfxRectD rod{0, 0, 0, 0};
    if (suites().imageEffect->clipGetRegionOfDefinition(instance.clip(ClipId::Source), time,
                                                        &rod) != kOfxStatOK) {
      return Status::success();  // no size known yet: the check after the fetch holds
    }
    extent = {rod.x2, rod.y2};
  }
  OfxPropertySetHandle clip = nullptr;
  suites().imageEffect->clipGetPropertySet(instance.clip(ClipId::Source), &clip);
  double par =
      clip != nullptr ? Properties(clip).getDouble(kOfxImagePropPixelAspectRatio, 1.0) : 1.0;
  if (!(par > 0 && std::isfinite(par))) par = 1.0;
  // Capped far past any memory before it becomes an integer; a region not a number or empty is
  // left to the checks that follow the fetch, which name it.
  constexpr double kSizeCap = 1e12;
  const double width = std::min(extent.x / par, kSizeCap), height = std::min(extent.y, kSizeCap);
  if (!(width >= 1 && height >= 1)) return Status::success();
  return checkImageSize("the frame", std::int64_t(std::ceil(width - 1e-6)),
                        std::int64_t(std::ceil(height - 1e-6)), kEffectBytesPerPixel);
}

// The effect's inputs at one time as core takes them (the host's images are held by `in`), and
// every parameter's value then.
struct Shot {
  Inputs in;
  EffectInputs inputs;
  Settings settings;
  double par = 1.0;  // the plate's pixel aspect ratio
};

// The plate has no alpha of its own: the host gave RGB, or RGBA made from an RGB clip.
bool sourceHasNoAlpha(const Instance& instance, const Image& source) {
  if (source.channels == 3) return true;
  OfxPropertySetHandle clip = nullptr;
  suites().imageEffect->clipGetPropertySet(instance.clip(ClipId::Source), &clip);
  return clip != nullptr &&
         Properties(clip).getString(kOfxImageClipPropUnmappedComponents) == kOfxImageComponentRGB;
}

Status fetchShot(const Instance& instance, OfxTime time, const double scale[2], Shot& shot,
                 Diagnostics& diagnostics) {
  if (!(scale[0] > 0 && scale[0] <= 1e6 && std::isfinite(scale[1]) && scale[1] > 0)) {
    return Status::error("the host asked for a render scale of " + std::to_string(scale[0]) +
                         " x " + std::to_string(scale[1]) + "; render at a positive scale");
  }
  Inputs& in = shot.in;
  {
    const profile::Scope timer("fetch input images", "plug-in");
    if (Status s = fetchInputs(instance, time, scale[0], in, diagnostics); !s) return s;
  }
  const Image* source = in.image(ClipId::Source);
  if (source == nullptr) {
    // Connected but without an image: the host could not give one (a file it cannot read, a
    // frame outside the clip's range); it says why, or its own log does.
    return Status::error(instance.connected(ClipId::Source)
                             ? "Source: the host gave no image at this frame although the clip "
                               "is connected; check what feeds it at this frame"
                             : "Source: no image at this frame; connect the plate to Source");
  }

  EffectInputs& inputs = shot.inputs;
  inputs.source = source;
  // Filter context: the plate's alpha is the front matte and there is no back half. An RGB
  // plate has none (its red channel, or the host's alpha of 1 everywhere, would make a shape
  // of the picture or the whole frame the object): refused, saying how to give one.
  if (!instance.general && sourceHasNoAlpha(instance, *source)) {
    return Status::error(
        "Source is RGB, without alpha: in the Filter context the plate's alpha is the front "
        "matte; give the plate an alpha (a premultiplied RGBA plate), or use the effect in the "
        "General context and connect the matte to FrontMatte");
  }
  inputs.frontMatte = instance.general ? in.image(ClipId::FrontMatte) : source;
  inputs.backMatte = in.image(ClipId::BackMatte);
  inputs.backTexture = in.image(ClipId::BackTexture);
  inputs.background = in.image(ClipId::Background);
  inputs.shadowMatte = in.image(ClipId::ShadowMatte);
  inputs.sideTexture = in.image(ClipId::SideTexture);
  inputs.renderScale = scale[0];
  if (std::fabs(scale[0] - scale[1]) > 1e-9) {
    diagnostics.warn("the host renders with different x and y scales; the x scale is used");
  }

  // The effect's buffers (layers, textures, samples) take at least kEffectBytesPerPixel a pixel
  // of the full-size frame: refused before they are made when the memory cannot hold them.
  // A tiny scale makes the full frame huge, or infinite: capped (far past any memory) before it
  // becomes an integer, so the size check below refuses it by its size.
  const double fullWidth = source->width / scale[0], fullHeight = source->height / scale[0];
  constexpr double kSizeCap = 1e12;
  if (Status s = checkImageSize("the frame", std::int64_t(std::ceil(std::min(fullWidth, kSizeCap))),
                                std::int64_t(std::ceil(std::min(fullHeight, kSizeCap))),
                                kEffectBytesPerPixel);
      !s) {
    return s;
  }
  shot.par = pixelAspect(in);
  // The frame in canonical pixels: the project's (x over the pixel aspect ratio), whatever the
  // proxy scale; a proxy's images are whole pixels, a part pixel more than the frame at the
  // scale (1080 lines at 0.333: 360 rows, 1081 lines over the scale). Without a project: the
  // plate's size over the scale.
  if (OfxPointD extent{0, 0}; projectExtent(instance, extent)) {
    inputs.frameWidth = extent.x / shot.par;
    inputs.frameHeight = extent.y;
  }
  const int frameWidth = int(std::lround(inputs.frameWidth > 0 ? inputs.frameWidth : fullWidth));
  const int frameHeight =
      int(std::lround(inputs.frameHeight > 0 ? inputs.frameHeight : fullHeight));
  if (Status s = readSettings(instance.params, time, frameWidth, frameHeight, shot.par,
                              shot.settings, diagnostics);
      !s) {
    return s;
  }
  return rayTracerIsaFromEnvironment(shot.settings.effect.render.isa);
}

// The clip each image of EffectInputs comes from, in InputHashes order (Filter: the Source is
// also the front matte).
std::array<ClipId, InputHashes::kCount> inputClips(bool general) {
  return {ClipId::Source,     general ? ClipId::FrontMatte : ClipId::Source,
          ClipId::BackMatte,  ClipId::BackTexture,
          ClipId::Background, ClipId::ShadowMatte,
          ClipId::SideTexture};
}

// A hash of about 4096 pixels spread evenly over an image, row after row (on a 1080p frame one
// in 507, on every other row). Empty when the layout is not one to read.
std::string sampledPixels(const Properties& props) {
  const auto* data = static_cast<const unsigned char*>(props.getPointer(kOfxImagePropData));
  const OfxRectI b = rectProperty(props, kOfxImagePropBounds);
  const long long rowBytes = props.getInt(kOfxImagePropRowBytes);
  const long long width = static_cast<long long>(b.x2) - b.x1;
  const long long height = static_cast<long long>(b.y2) - b.y1;
  const long long sample = depthBytes(props.getString(kOfxImageEffectPropPixelDepth).c_str()) *
                           componentCount(props.getString(kOfxImageEffectPropComponents).c_str());
  if (data == nullptr || width <= 0 || height <= 0 || sample <= 0 ||
      std::llabs(rowBytes) < width * sample) {
    return "";
  }
  KeyBuilder h(0x706978656c73);
  const long long stride = (width * height / 4096) | 1;
  for (long long i = 0; i < width * height; i += stride) {
    h.addBytes(data + (i / width) * rowBytes + (i % width) * sample, std::size_t(sample));
  }
  char text[24];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h.value()));
  return text;
}

// The host's identity of a fetched image and its layout, or "" when the host gives none. A
// host's identifier should change whenever the image does (it is what it is for); a hash of
// some of its pixels is added, so that a host whose identifier names the clip rather than the
// image (the same at every frame) does not make one frame's plate stand for another's when the
// picture moves. The whole image is hashed again whenever this changes.
std::string imageIdentity(const FetchedImage& image) {
  if (!image.valid()) return "";
  const Properties props = image.props();
  const std::string id = props.getString(kOfxImagePropUniqueIdentifier);
  if (id.empty()) return "";
  const std::string pixels = sampledPixels(props);
  if (pixels.empty()) return "";
  const OfxRectI b = rectProperty(props, kOfxImagePropBounds);
  return id + "|" + pixels + "|" + std::to_string(b.x1) + "," + std::to_string(b.y1) + "," +
         std::to_string(b.x2) + "," + std::to_string(b.y2) + "|" +
         std::to_string(props.getInt(kOfxImagePropRowBytes)) + "|" +
         props.getString(kOfxImageEffectPropPixelDepth) + "|" +
         props.getString(kOfxImageEffectPropComponents) + "|" +
         props.getString(kOfxImageEffectPropPreMultiplication);
}

// The inputs' hash for the frame key, each image hashed only when the host gives another one
// than last time (InputHashMemo).
std::uint64_t inputsKey(Instance& instance, const Shot& shot, int threads, InputHashes* hashes) {
  const std::array<ClipId, InputHashes::kCount> clips = inputClips(instance.general);
  std::array<std::string, InputHashes::kCount> identities;
  InputHashes known;
  for (std::size_t i = 0; i < clips.size(); ++i) {
    identities[i] = imageIdentity(shot.in.fetched[static_cast<std::size_t>(clips[i])]);
    known.image[i] = instance.inputHashes.known(int(clips[i]), identities[i]);
  }
  const std::uint64_t key = hashInputs(shot.inputs, threads, hashes, &known);
  for (std::size_t i = 0; i < clips.size(); ++i) {
    instance.inputHashes.remember(int(clips[i]), identities[i], hashes->image[i]);
  }
  return key;
}

// The host's abort (kOfxImageEffectSuite abort) as core asks it, between a frame's stages and
// simulation steps: a compositor cancels a render when the user scrubs or edits a parameter.
// An instance the host destroyed meanwhile is cancelled too (its handle is not asked again).
CancelCheck hostAbort(const Instance& instance) {
  const OfxImageEffectSuiteV1* effect = suites().imageEffect;
  if (effect == nullptr || effect->abort == nullptr) {
    return [&instance] { return instance.destroyed.load(); };
  }
  return [effect, &instance] {
    return instance.destroyed.load() || effect->abort(instance.handle) != 0;
  };
}

// The open sequence a frame at `time` is rendered in (the one going furthest), if any.
bool sequenceOf(Instance& instance, OfxTime time, OpenSequence& out) {
  std::lock_guard<std::mutex> lock(instance.sequencesMutex);
  bool found = false;
  for (const OpenSequence& s : instance.sequences) {
    if (time >= s.first && time < s.last && (!found || s.last > out.last)) {
      out = s;
      found = true;
    }
  }
  return found;
}

// Renders the render window into the output image; also reports warnings through
// `diagnostics`, and the Cache Folder it rendered with in `cacheFolder`.
Status renderInto(Instance& instance, const Properties& inArgs, const OfxPixels& output,
                  Diagnostics& diagnostics, std::string* cacheFolder) {
  const OfxTime time = inArgs.getDouble(kOfxPropTime);
  double scale[2] = {1.0, 1.0};
  inArgs.getDoubles(kOfxImageEffectPropRenderScale, scale, 2);
  const OfxRectI window = rectProperty(inArgs, kOfxImageEffectPropRenderWindow);

  Shot shot;
  if (Status s = fetchShot(instance, time, scale, shot, diagnostics); !s) return s;
  EffectInputs& inputs = shot.inputs;
  const Settings& settings = shot.settings;
  const double par = shot.par;
  *cacheFolder = settings.cacheFolder;
  FrameRequest request;
  request.cancelled = hostAbort(instance);
  if (isCancelled(request.cancelled)) return cancelledStatus();

  const double rate = frameRate(instance);
  request.time = effectSeconds(time, settings.startFrame, rate);
  request.frameDuration = 1.0 / rate;
  request.window = {window.x1, window.y1, window.x2, window.y2};
  request.threads = hostThreads();
  request.simulationStore = folderStore(settings.cacheFolder);
  if (OpenSequence sequence; sequenceOf(instance, time, sequence)) {
    request.sequenceEnd = effectSeconds(sequence.last, settings.startFrame, rate);
    request.sequence = sequence.id;
  }
  FrameKeyParts key;
  key.settings = settingsKey(settings, "output");
  InputHashes hashes;
  {
    const profile::Scope timer("frame key", "plug-in");
    key.inputs = inputsKey(instance, shot, request.threads, &hashes);
  }
  inputs.hashes = &hashes;
  key.time = request.time;
  key.frameDuration = request.frameDuration;
  key.window = request.window;
  key.renderScale[0] = scale[0];
  key.renderScale[1] = scale[1];
  key.pixelAspect = par;
  key.general = instance.general;
  const std::uint64_t frame = frameKey(key);
  if (output.bytesPerSample == 4) {
    ImageView view;
    view.data = static_cast<float*>(const_cast<void*>(output.data));
    view.bounds = {output.bounds.x1, output.bounds.y1, output.bounds.x2, output.bounds.y2};
    view.rowBytes = output.rowBytes;
    view.channels = 4;
    return instance.outputs.render(frame, inputs, settings.effect, request, view, &diagnostics);
  }
  // An 8 or 16-bit output: render the window in float, then convert.
  const PixelRect clipped = request.window.intersect(
      {output.bounds.x1, output.bounds.y1, output.bounds.x2, output.bounds.y2});
  if (Status s = checkImageSize("Output: the render window", std::max(1, clipped.width()),
                                std::max(1, clipped.height()), 16.0);
      !s) {
    return s;
  }
  Image buffer(std::max(1, clipped.width()), std::max(1, clipped.height()), 4);
  ImageView view = ImageView::of(buffer);
  view.bounds = {clipped.x1, clipped.y1, clipped.x1 + buffer.width, clipped.y1 + buffer.height};
  request.window = clipped;
  if (Status s =
          instance.outputs.render(frame, inputs, settings.effect, request, view, &diagnostics);
      !s) {
    return s;
  }
  copyFromImage(buffer, clipped.x1, clipped.y1, {clipped.x1, clipped.y1, clipped.x2, clipped.y2},
                output);
  return Status::success();
}

}  // namespace

Status withShotAt(const Instance& instance, OfxTime time, const double scale[2],
                  const std::function<Status(const EffectInputs&, const Settings&)>& use,
                  Diagnostics& diagnostics) {
  if (Status s = checkFrameMemory(instance, time); !s) return s;
  Shot shot;
  if (Status s = fetchShot(instance, time, scale, shot, diagnostics); !s) return s;
  return use(shot.inputs, shot.settings);
}

int hostThreadCount() {
  return hostThreads();
}

OfxStatus beginSequenceRender(Instance& instance, const Properties& inArgs) {
  const double first = inArgs.getDouble(kOfxImageEffectPropFrameRange, 0.0);
  if (Status s = checkFrameMemory(instance, first); !s) {
    postError(instance.handle, s.message());
    return kOfxStatFailed;
  }
  double range[2] = {0.0, 0.0};
  const bool sound = inArgs.getDoubles(kOfxImageEffectPropFrameRange, range, 2) &&
                     std::isfinite(range[0]) && std::isfinite(range[1]) && range[0] <= range[1];
  if (!sound) return kOfxStatOK;  // no range: nothing to run ahead to
  static std::atomic<std::uint64_t> lastId{0};
  OpenSequence sequence;
  sequence.first = range[0];
  sequence.last = range[1];
  sequence.interactive = inArgs.getInt(kOfxPropIsInteractive, 0) != 0;
  sequence.id = ++lastId;
  std::lock_guard<std::mutex> lock(instance.sequencesMutex);
  instance.sequences.push_back(sequence);
  return kOfxStatOK;
}

// EndSequenceRender's arguments repeat BeginSequenceRender's: the sequence ended is the last
// begun with the same range and interactivity (a host that gives none: the last begun). Only
// its runs ahead stop; another instance's, or another sequence's of this one, go on.
OfxStatus endSequenceRender(Instance& instance, const Properties& inArgs) {
  double range[2] = {0.0, 0.0};
  const bool given = inArgs.getDoubles(kOfxImageEffectPropFrameRange, range, 2);
  const bool interactive = inArgs.getInt(kOfxPropIsInteractive, 0) != 0;
  std::uint64_t id = 0;
  {
    std::lock_guard<std::mutex> lock(instance.sequencesMutex);
    std::vector<OpenSequence>& open = instance.sequences;
    auto ended = open.end();
    for (auto it = open.begin(); it != open.end(); ++it) {
      if (!given ||
          (it->first == range[0] && it->last == range[1] && it->interactive == interactive)) {
        ended = it;
      }
    }
    if (ended == open.end() && !open.empty()) ended = open.end() - 1;
    if (ended == open.end()) return kOfxStatOK;
    id = ended->id;
    open.erase(ended);
  }
  endSequence(id);
  return kOfxStatOK;
}

void endSequences(Instance& instance) {
  std::vector<OpenSequence> open;
  {
    std::lock_guard<std::mutex> lock(instance.sequencesMutex);
    open.swap(instance.sequences);
  }
  for (const OpenSequence& s : open) endSequence(s.id);
}

OfxStatus render(Instance& instance, const Properties& inArgs) {
  const std::uint64_t runsBefore = simulationRunsStarted();
  if (Status s = checkFrameMemory(instance, inArgs.getDouble(kOfxPropTime)); !s) {
    postError(instance.handle, s.message());
    return kOfxStatFailed;
  }
  FetchedImage output;
  OfxStatus fetched = output.fetch(instance.clip(ClipId::Output), inArgs.getDouble(kOfxPropTime));
  if (fetched == kOfxStatErrMemory) return kOfxStatErrMemory;
  Status status;
  OfxPixels pixels;
  Diagnostics diagnostics;
  std::string cacheFolder;
  if (fetched != kOfxStatOK || !output.valid()) {
    status = Status::error("Output: the host gave no image to render into; render again");
  } else if (status = outputPixels(output, pixels, diagnostics); status) {
    status = renderInto(instance, inArgs, pixels, diagnostics, &cacheFolder);
  }
  if (!status) {
    // Cancelled by the host: it asked for it and throws the image away; nothing to tell.
    if (!isCancelled(hostAbort(instance))) postError(instance.handle, status.message());
    return kOfxStatFailed;
  }
  if (instance.destroyed) return kOfxStatFailed;  // its messages have no instance to go to
  if (simulationRunsStarted() > runsBefore) {
    postLog(instance.handle,
            "this render simulated the pieces' fall (no baked simulation of the "
            "shot in Cache Folder)");
    if (Status kept = checkCacheFolderWritable(cacheFolder); !kept) {
      diagnostics.warn(kept.message());
    }
  }
  if (!diagnostics.warnings.empty()) {
    warn(instance, diagnostics.warnings);
  } else {
    clearMessage(instance.handle);
  }
  return kOfxStatOK;
}

}  // namespace crackfx::ofx
