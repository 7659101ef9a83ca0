#include "job/render_job.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <numeric>
#include <sstream>
#include <utility>

#include "io/exr_layers.h"
#include "io/exr_repeat.h"
#include "io/exr_write.h"
#include "io/half_convert.h"
#include "io/temp_files.h"
#include "job/frame_writer.h"
#include "job/output_pattern.h"
#include "job/profile.h"
#include "ofx/plugin.h"
#include "ofxImageEffect.h"

namespace crackfx::job {

Status applySettings(host::Instance& instance, const std::vector<ParamSetting>& settings,
                     double time) {
  std::vector<std::string> changed;
  for (const auto& setting : settings) {
    host::Param* param = instance.param(setting.name);
    if (!param) {
      std::vector<std::string> names;
      for (const auto& p : instance.params().params()) {
        if (p->info().kind != host::ValueKind::None) names.push_back(p->name());
      }
      std::string message = "unknown parameter '" + setting.name + "' (" + setting.origin + ")";
      std::string close = closestName(setting.name, names);
      message += close.empty() ? std::string("") : "; did you mean '" + close + "'?";
      message += " (crackfx describe " + instance.plugin()->id() + " lists the parameters)";
      return Status::error(message);
    }
    host::ParamValue value;
    Status status = parseParamValue(*param, setting.text, &value);
    if (!status.ok()) return Status::error(status.message() + " (" + setting.origin + ")");
    if (setting.keyed && param->props().intAt(kOfxParamPropAnimates, 0, 1) == 0) {
      return Status::error("parameter " + param->name() + " of " + instance.plugin()->id() +
                           " does not animate; give it one value (--set " + param->name() +
                           "=VALUE) (" + setting.origin + ")");
    }
    if (setting.keyed) {
      param->setKey(setting.frame, value);
    } else {
      param->curve().clear();
      param->keysChanged();
      param->setStaticValue(value);
    }
    if (std::find(changed.begin(), changed.end(), param->name()) == changed.end()) {
      changed.push_back(param->name());
    }
  }
  return instance.paramsChanged(changed, time);
}

std::vector<std::pair<std::string, std::string>> frameMetadata(const host::Instance& instance,
                                                               double time) {
  std::vector<std::pair<std::string, std::string>> out;
  out.emplace_back("crackfx:plugin", instance.plugin()->id());
  out.emplace_back("crackfx:pluginVersion", instance.plugin()->version());
  out.emplace_back("crackfx:context", host::contextLabel(instance.context()));
  for (const auto& param : instance.params().params()) {
    if (param->info().kind == host::ValueKind::None) continue;
    host::ParamValue value = param->info().kind == host::ValueKind::Text
                                 ? host::ParamValue{{}, param->textAt(time)}
                                 : param->valueAt(time);
    out.emplace_back("crackfx:param:" + param->name(), formatParamValue(*param, value));
  }
  return out;
}

Status checkOutputPattern(const std::string& path, const std::vector<int>& frames) {
  OutputPattern pattern;
  Status status = parseOutputPattern(path, &pattern);
  if (!status.ok()) return status;
  if (!pattern.hasFrame && frames.size() > 1) {
    return Status::error("output '" + path + "' has no frame number but " +
                         std::to_string(frames.size()) +
                         " frames were asked; put #### or %04d in the file name");
  }
  return Status::success();
}

namespace {

// The file at `path`, as its device and inode; false when there is none.
bool fileIdentity(const std::string& path, std::pair<dev_t, ino_t>* identity) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
  *identity = {st.st_dev, st.st_ino};
  return true;
}

}  // namespace

Status checkOutputSparesInputs(const std::string& path, const std::vector<int>& frames,
                               const std::vector<InputFile>& inputs) {
  OutputPattern out;
  if (!parseOutputPattern(path, &out).ok()) return Status::success();  // checkOutput says why
  std::vector<OutputPattern> patterns(inputs.size());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (!parseFramePattern(inputs[i].path, &patterns[i]).ok()) patterns[i] = OutputPattern();
  }
  for (int frame : frames) {
    const std::string written = out.hasFrame ? out.pathFor(frame) : path;
    std::pair<dev_t, ino_t> target;
    if (!fileIdentity(written, &target)) continue;  // a new file replaces nothing
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const std::string read = patterns[i].hasFrame ? patterns[i].pathFor(frame) : inputs[i].path;
      std::pair<dev_t, ino_t> source;
      if (fileIdentity(read, &source) && source == target) {
        return Status::error("--out frame " + std::to_string(frame) + " ('" + written +
                             "') is the file of clip " + inputs[i].clip + " ('" + read +
                             "'): the render would overwrite its input; choose another --out");
      }
    }
  }
  return Status::success();
}

namespace {

// A frame's file name, and the longer name of the temporary file it is written through, must
// fit the file system (usually 255 bytes a name, 4096 a path): checked before any work, not
// met as "File name too long" when the first frame is written.
Status checkNameLengths(const OutputPattern& pattern, const std::vector<int>& frames) {
  if (frames.empty()) return Status::success();
  const std::string folder = io::folderOf(pattern.pathFor(frames.front()));
  long nameMax = ::pathconf(folder.c_str(), _PC_NAME_MAX);
  if (nameMax <= 0) nameMax = 255;
  const auto [least, most] = std::minmax_element(frames.begin(), frames.end());
  for (int frame : {*least, *most}) {  // the widest frame numbers
    const std::string path = pattern.pathFor(frame);
    const std::string temp = io::tempPathFor(path);
    const std::string name = temp.substr(temp.rfind('/') + 1);
    if (long(name.size()) <= nameMax && temp.size() < PATH_MAX) continue;
    return Status::error("output '" + path +
                         "' is too long for the file system: it is written through the "
                         "temporary file '" +
                         name + "' (" + std::to_string(name.size()) +
                         " bytes in a name of at most " + std::to_string(nameMax) + ", " +
                         std::to_string(temp.size()) + " in a path of at most " +
                         std::to_string(PATH_MAX - 1) + "); choose a shorter --out");
  }
  return Status::success();
}

}  // namespace

Status checkOutput(const OutputOptions& output, const std::vector<int>& frames) {
  if (Status s = checkOutputPattern(output.pattern, frames); !s) return s;
  if (output.tiles < 1) return Status::error("--tiles must be at least 1");
  if (Status s = io::checkWritableFolder(io::folderOf(output.pattern)); !s) return s;
  OutputPattern pattern;
  if (Status s = parseOutputPattern(output.pattern, &pattern); !s) return s;
  return checkNameLengths(pattern, frames);
}

namespace {

// Frames rendered but not yet written: the one being written. A sequence holds it and the frame
// being rendered (1080p: 33 MB of float RGBA each; 91 MB of half and float channels with every
// --passes output).
constexpr int kPendingWrites = 1;

// Frames of up to this many pixels (2K, 2048 x 1080) are written while the next one renders; a
// larger one is written before the next renders, so that a sequence holds one frame, not two:
// a UHD frame is 133 MB of float RGBA (600 MB with every --passes output), and with its inputs
// and the effect's buffers two of them would take a 4K render over 1 GiB.
constexpr std::int64_t kPipelinedPixels = 2048 * 1080;

bool pipelined(const host::Instance& instance) {
  const auto& project = instance.project();
  return std::int64_t(project.width) * project.height <= kPipelinedPixels;
}

// Renders one frame and gives, in *write, what writes it to `path` (run on the writer thread:
// it must not touch the instance).
using FrameRender =
    std::function<Status(int frame, const std::string& path, FrameWriter::Write* write)>;

// Renders `requested` in order inside one Begin/EndSequenceRender, each frame's write running
// while the next renders (frame_writer.h). Stops at the first failure, in frame order: a failed
// write wins over the render of a later frame; `written` counts the frames written.
Status renderSequence(host::Instance& instance, const std::vector<int>& requested,
                      const OutputOptions& output, FrameObserver* observer, int* written,
                      const FrameRender& render) {
  *written = 0;
  Status status = checkOutput(output, requested);
  if (!status.ok()) return status;
  if (requested.empty()) return Status::error("no frames to render");
  // A plug-in that needs its frames in order (kOfxImageEffectInstancePropSequentialRender) gets
  // them in increasing order; others in the order asked.
  std::vector<int> frames = requested;
  if (instance.props().intAt(kOfxImageEffectInstancePropSequentialRender) == 1) {
    std::sort(frames.begin(), frames.end());
  }
  OutputPattern pattern;
  parseOutputPattern(output.pattern, &pattern);

  // One sequence over the whole list; its step is the common spacing when there is one.
  int first = *std::min_element(frames.begin(), frames.end());
  int last = *std::max_element(frames.begin(), frames.end());
  int step = 0;
  for (std::size_t i = 1; i < frames.size(); ++i)
    step = std::gcd(step, std::abs(frames[i] - frames[i - 1]));
  status = instance.beginSequence(first, last, step > 0 ? step : 1);
  if (!status.ok()) return status;
  const InputHashesAhead hashesAhead(instance, frames.front());
  const int count = int(frames.size());
  int done = 0;  // counted on the writer thread, read after finish()
  FrameWriter writer(kPendingWrites);
  const bool overlap = pipelined(instance);
  for (int i = 0; i < count && status.ok(); ++i) {
    const int number = frames[std::size_t(i)];
    if (observer) observer->frameStarted(i, count, number);
    const std::string path = pattern.pathFor(number);
    FrameWriter::Write write;
    status = render(number, path, &write);
    if (!status.ok()) break;
    status = writer.submit([=, &done, write = std::move(write)] {
      Status wrote = write();
      if (!wrote.ok()) return wrote;
      ++done;
      if (observer) observer->frameWritten(i, count, number, path);
      return wrote;
    });
    if (status.ok() && !overlap) status = writer.finish();
  }
  Status wrote = writer.finish();
  *written = done;
  Status ended = instance.endSequence();
  if (!wrote.ok()) return wrote;  // the earlier frame: submitted before the one that failed
  return status.ok() ? ended : status;
}

// Frame images handed round a sequence: a frame's image comes back once written, for a later
// frame to render into. Its pages are the process's already, where a fresh 1080p RGBA float
// frame is 33 MB for the kernel to fault in and zero (and the host zero-fills it again). It
// holds at most the frames the writer holds, and what a render writes into a used image is
// what it writes into a fresh one (Instance::renderFrame fills its image first).
class ImagePool : public std::enable_shared_from_this<ImagePool> {
 public:
  std::shared_ptr<Image> take() {
    std::unique_ptr<Image> item;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!free_.empty()) {
        item = std::move(free_.back());
        free_.pop_back();
      }
    }
    if (!item) item = std::make_unique<Image>();
    std::weak_ptr<ImagePool> pool = weak_from_this();
    return std::shared_ptr<Image>(item.release(), [pool](Image* used) {
      std::unique_ptr<Image> back(used);
      if (auto owner = pool.lock()) owner->give(std::move(back));
    });
  }

 private:
  static constexpr std::size_t kMaxFree = 4;

  void give(std::unique_ptr<Image> item) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (free_.size() < kMaxFree) free_.push_back(std::move(item));
  }

  std::mutex mutex_;
  std::vector<std::unique_ptr<Image>> free_;
};

// The channels of one --passes frame until written, each as the file stores it: a half channel
// rounded to half at once (a quarter of its float RGBA render), a float one as a one-channel
// image, or the RGBA render itself when the pass writes all four of its channels in float.
// With every output a frame holds 14 half and 4 float channels: 365 MB at 3840x2160 instead of
// 930 MB of RGBA renders.
struct PassImages {
  std::vector<std::unique_ptr<Image>> images;
  std::vector<std::unique_ptr<io::HalfSamples>> halves;
  std::vector<io::ExrChannel> channels;

  // Keeps the channels `pass` writes from `rgba` (swapping memory with it when the pass writes
  // it whole). With `findOver`, returns the first sample of a channel rounded to half that is
  // over the half range (io::overHalfRange), as an index into the samples of `rgba`; kNone when
  // there is none or it was not looked for.
  static constexpr std::size_t kNone = SIZE_MAX;
  std::size_t keep(const Pass& pass, Image& rgba, bool floatPixels, bool findOver) {
    auto isFloat = [&](const PassChannel& c) { return floatPixels || c.alwaysFloat; };
    const bool whole = pass.channels.size() == std::size_t(rgba.channels) &&
                       std::all_of(pass.channels.begin(), pass.channels.end(), isFloat);
    if (whole) {
      images.push_back(std::make_unique<Image>());
      std::swap(*images.back(), rgba);
    }
    std::vector<std::pair<io::HalfSamples*, int>> rounded;  // (samples, component)
    for (const PassChannel& c : pass.channels) {
      io::ExrChannel channel{c.name, nullptr, 0, isFloat(c)};
      if (whole) {
        channel.image = images.back().get();
        channel.component = c.component;
      } else if (channel.floatPixels) {
        images.push_back(std::make_unique<Image>(channelOf(rgba, c.component)));
        channel.image = images.back().get();
      } else {
        halves.push_back(std::make_unique<io::HalfSamples>());
        channel.half = halves.back().get();
        rounded.emplace_back(halves.back().get(), c.component);
      }
      channels.push_back(channel);
    }
    return rounded.empty() ? kNone : roundToHalf(rgba, rounded, findOver);
  }

  static Image channelOf(const Image& rgba, int component) {
    Image one(rgba.width, rgba.height, 1);
    const std::size_t count = std::size_t(rgba.width) * std::size_t(rgba.height);
    const float* in = rgba.data() + component;
    for (std::size_t i = 0; i < count; ++i) one.pixels[i] = in[i * std::size_t(rgba.channels)];
    return one;
  }

  // Components of `rgba` rounded as the EXR writer rounds a float channel it writes as half (each
  // sample alone, so the bits do not depend on how they are grouped): row by row, an RGBA row
  // rounded whole and taken apart when the pass keeps two or more of its components, else each
  // component gathered into a row of its own and rounded; the rounding tells whether the row has
  // samples over the half range (see keep).
  static std::size_t roundToHalf(const Image& rgba,
                                 const std::vector<std::pair<io::HalfSamples*, int>>& components,
                                 bool findOver) {
    const std::size_t width = std::size_t(rgba.width), step = std::size_t(rgba.channels);
    for (const auto& [half, component] : components) {
      half->width = rgba.width;
      half->height = rgba.height;
      half->bits.resize(width * std::size_t(rgba.height));
    }
    std::size_t over = kNone;
    if (step == 4 && components.size() >= 2) {
      std::vector<std::uint16_t> interleaved(4 * width), planes(4 * width);
      for (int y = 0; y < rgba.height; ++y) {
        const float* in = rgba.row(y);
        const bool rowOver = io::floatsToHalves(in, 4 * width, interleaved.data());
        io::deinterleaveFour(interleaved.data(), width, planes.data());
        for (const auto& [half, component] : components) {
          std::copy_n(planes.data() + std::size_t(component) * width, width,
                      half->bits.data() + std::size_t(y) * width);
          if (!findOver || !rowOver) continue;  // over the range maybe in a component not kept
          const std::size_t x = io::firstOverHalfRange(in + component, width, 4);
          if (x < width) over = std::min(over, (std::size_t(y) * width + x) * 4 + component);
        }
        if (over != kNone) findOver = false;  // a later row's samples all come after it
      }
      return over;
    }
    std::vector<float> row(width);
    for (int y = 0; y < rgba.height; ++y) {
      const float* in = rgba.row(y);
      for (const auto& [half, component] : components) {
        const std::size_t c = std::size_t(component);
        for (std::size_t x = 0; x < width; ++x) row[x] = in[x * step + c];
        const bool rowOver =
            io::floatsToHalves(row.data(), width, half->bits.data() + std::size_t(y) * width);
        if (!findOver || !rowOver) continue;
        const std::size_t x = io::firstOverHalfRange(row.data(), width);
        if (x < width) over = std::min(over, (std::size_t(y) * width + x) * step + c);
      }
      if (over != kNone) findOver = false;  // a later row's samples all come after it
    }
    return over;
  }
};

// Half channels hold values up to 65504: a finite value over it (a very bright plate or
// Background, a Depth in big units) is written as 65504 (io/half_convert.h). Said once a render,
// at the first frame that has one.
class HalfRangeWarning {
 public:
  explicit HalfRangeWarning(FrameObserver* observer) : observer_(observer) {}

  // `channels`: the name each component of `rgba` is written under, empty for a component not
  // written as half. `layer`: the pass's label, or empty.
  void check(const Image& rgba, int frame, const std::string& layer,
             const std::vector<std::string>& channels) {
    if (observer_ == nullptr || warned_) return;
    // One pass over the samples in memory order (vectorised); when a hit is in a channel not
    // written as half (a float Depth), channel by channel.
    const std::size_t n = std::size_t(rgba.channels);
    const std::size_t pixels = std::size_t(rgba.width) * std::size_t(rgba.height);
    const float* data = rgba.data();
    const auto half = [&](std::size_t c) { return c < channels.size() && !channels[c].empty(); };
    std::size_t at = io::firstOverHalfRange(data, pixels * n);
    if (at < pixels * n && !half(at % n)) {
      at = pixels * n;
      for (std::size_t c = 0; c < n; ++c) {
        if (!half(c)) continue;
        const std::size_t p = io::firstOverHalfRange(data + c, pixels, n);
        if (p < pixels && p * n + c < at) at = p * n + c;
      }
    }
    if (at < pixels * n) say(rgba, at, data[at], frame, layer, channels[at % n]);
  }

  // Whether a sample over the half range is still to be told (a pass looks for it itself).
  bool pending() const { return observer_ != nullptr && !warned_; }

  // Tells of sample `at` of an image of `rgba`'s size (`value`, in channel `channel`).
  void say(const Image& rgba, std::size_t at, float value, int frame, const std::string& layer,
           const std::string& channel) {
    warned_ = true;
    const std::size_t pixel = at / std::size_t(rgba.channels);
    const int x = int(pixel % std::size_t(rgba.width)), y = int(pixel / std::size_t(rgba.width));
    char text[32];
    std::snprintf(text, sizeof text, "%g", double(value));
    observer_->warning("frame " + std::to_string(frame) + " has " + text + " in channel " +
                       channel + (layer.empty() ? "" : " (layer " + layer + ")") + " at pixel x " +
                       std::to_string(x) + ", y " + std::to_string(rgba.height - 1 - y) +
                       " from the top, more than a half float holds: such values are written "
                       "as 65504; render with --float to keep them");
  }

 private:
  FrameObserver* observer_;
  bool warned_ = false;
};

}  // namespace

Status frameWriteOptions(const host::Instance& instance, const OutputOptions& output,
                         const PassPlan* plan, int frame, io::ExrWriteOptions* options) {
  *options = io::ExrWriteOptions();
  options->floatPixels = output.floatPixels;
  options->compression = output.compression;
  options->attributes = frameMetadata(instance, frame);
  options->frame = frame;
  options->pixelAspectRatio = instance.project().pixelAspectRatio;
  if (plan != nullptr) {
    const std::string own = "crackfx:param:" + plan->param;  // one value per pass: named below
    options->attributes.erase(
        std::remove_if(options->attributes.begin(), options->attributes.end(),
                       [&](const auto& attribute) { return attribute.first == own; }),
        options->attributes.end());
    options->attributes.emplace_back("crackfx:layers", describePasses(*plan));
  }
  // A proxy is another picture of the shot: named, and so keyed apart from the full frames.
  if (instance.renderScale() != 1.0) {
    char scale[32];
    std::snprintf(scale, sizeof scale, "%.17g", instance.renderScale());
    options->attributes.emplace_back("crackfx:renderScale", scale);
  }
  Status status = inputAttributes(instance, frame, &options->attributes);
  if (!status.ok()) return status;
  options->attributes.emplace_back(
      kShotKeyAttribute,
      shotKey(options->attributes, frame, instance.project().frameRate, output.floatPixels));
  return Status::success();
}

Status renderToFiles(host::Instance& instance, const std::vector<int>& requested,
                     const OutputOptions& output, FrameObserver* observer, int* written) {
  const auto repeats = std::make_shared<io::ExrRepeats>();
  const auto pool = std::make_shared<ImagePool>();
  HalfRangeWarning halfRange(output.floatPixels ? nullptr : observer);
  return renderSequence(
      instance, requested, output, observer, written,
      [&](int frame, const std::string& path, FrameWriter::Write* write) {
        std::shared_ptr<Image> rgba = pool->take();
        {
          const profile::Scope timer("render frame");
          Status status = instance.renderFrame(frame, output.tiles, rgba.get());
          if (!status.ok()) return status;
        }
        io::ExrWriteOptions options;
        Status status = frameWriteOptions(instance, output, nullptr, frame, &options);
        if (!status.ok()) return status;
        options.repeats = repeats;
        // The writer rounds every sample to half: it says whether one was over the range, and
        // only then are the samples searched (the writes run one at a time in the order the
        // frames render, so the first such frame written is the one named; a frame whose write
        // fails stops the render with that error instead).
        *write = [path, rgba, options = std::move(options), frame, &halfRange]() mutable {
          const profile::Scope timer("write EXR");
          bool over = false;
          options.overHalfRange = halfRange.pending() ? &over : nullptr;
          Status wrote = io::writeExrAtomic(path, *rgba, options);
          if (wrote.ok() && over) {
            halfRange.check(*rgba, frame, "", {"R", "G", "B", "A"});
          }
          return wrote;
        };
        return Status::success();
      });
}

Status renderPassesToFiles(host::Instance& instance, const std::vector<int>& requested,
                           const OutputOptions& output, const PassPlan& plan,
                           FrameObserver* observer, int* written) {
  *written = 0;
  host::Param* param = instance.param(plan.param);
  if (!param || plan.passes.empty()) {
    return Status::error("--passes: nothing to render for parameter '" + plan.param + "'");
  }
  if (!param->curve().empty()) {
    return Status::error("--passes renders parameter " + plan.param +
                         " once per option; give it no keys");
  }
  std::vector<std::string> slaves =
      instance.props().strings(kOfxImageEffectPropClipPreferencesSlaveParam);
  bool slave = std::find(slaves.begin(), slaves.end(), plan.param) != slaves.end();
  host::ParamValue original = param->valueAt(instance.project().firstFrame);

  const auto repeats = std::make_shared<io::ExrRepeats>();
  HalfRangeWarning halfRange(observer);
  Image rgba;  // each pass's render, in the same memory from pass to pass and frame to frame
  Status status = renderSequence(
      instance, requested, output, observer, written,
      [&](int frame, const std::string& path, FrameWriter::Write* write) {
        // The host sets the parameter itself, so no instance-changed action (nothing
        // was edited); the plug-in reads the value when it renders.
        auto images = std::make_shared<PassImages>();
        for (const Pass& pass : plan.passes) {
          param->setStaticValue({{double(pass.option)}, ""});
          if (slave) {
            if (Status s = instance.refreshClipPreferences(); !s.ok()) return s;
          }
          Status s = [&] {
            const profile::Scope timer("render frame (" + pass.label + ")");
            return instance.renderFrame(frame, output.tiles, &rgba);
          }();
          if (!s.ok()) return Status::error(s.message() + " (layer " + pass.label + ")");
          // A pass with a half channel leaves `rgba` as it rendered it.
          const std::size_t at = images->keep(pass, rgba, output.floatPixels, halfRange.pending());
          if (at != PassImages::kNone) {
            const int component = int(at % std::size_t(rgba.channels));
            for (const PassChannel& c : pass.channels) {
              if (c.component != component) continue;
              halfRange.say(rgba, at, rgba.data()[at], frame, pass.label, c.name);
              break;
            }
          }
        }
        io::ExrWriteOptions options;
        Status s = frameWriteOptions(instance, output, &plan, frame, &options);
        if (!s.ok()) return s;
        options.repeats = repeats;
        *write = [path, images, options = std::move(options)] {
          const profile::Scope timer("write EXR (layers)");
          return io::writeChannelsExrAtomic(path, images->channels, options);
        };
        return Status::success();
      });
  param->setStaticValue(original);
  if (slave && status.ok()) status = instance.refreshClipPreferences();
  return status;
}

}  // namespace crackfx::job
