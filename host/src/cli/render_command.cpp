// `crackfx render`: one effect, its clips from files, parameters from --set and --params,
// frames to EXR files (the shot itself is built by RenderSetup, render_setup.h).

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <thread>
#include <vector>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/console.h"
#include "cli/process_limits.h"
#include "cli/render_setup.h"
#include "io/colour.h"
#include "io/cpus.h"
#include "io/exr_header_check.h"
#include "io/exr_write.h"
#include "io/image_read.h"
#include "io/temp_files.h"
#include "job/clip_files.h"
#include "job/frame_range.h"
#include "job/params_file.h"
#include "job/profile.h"
#include "job/proxy.h"
#include "job/render_job.h"
#include "job/resume.h"
#include "job/session.h"
#include "ofx/effect.h"

namespace crackfx::cli {
namespace {

const std::vector<OptionSpec> kOptions = {
    {"plugin", true, true},         {"effect", true, false},
    {"clip", true, true},           {"set", true, true},
    {"params", true, false},        {"frames", true, false},
    {"out", true, false},           {"threads", true, false},
    {"fps", true, false},           {"float", false, false},
    {"tiles", true, false},         {"context", true, false},
    {"colorspace", true, true},     {"size", true, false},
    {"quiet", false, false},        {"verbose", false, false},
    {"help", false, false},         {"par", true, false},
    {"passes", false, false, true}, {"resume", false, false},
    {"layers", false, false, true}, {"compression", true, false},
    {"render-scale", true, false},
};

void help() {
  std::fputs(
      "usage: crackfx render [options]\n"
      "\n"
      "Renders an OpenFX effect (default org.crackfx.CartoonCrackShatter) to EXR files.\n"
      "\n",
      stdout);
  printRenderOptions();
  std::fputs(
      "\n"
      "example:\n"
      "  crackfx render --clip Source=plate.exr --clip FrontMatte=fh.exr --clip BackMatte=bh.exr "
      "\\\n"
      "      --set impact1Position=960,620 --set crackWidth@1=2 --set crackWidth@48=6 \\\n"
      "      --frames 1-96 --out out/shot.####.exr\n",
      stdout);
}

}  // namespace

void printRenderOptions() {
  std::fputs(
      "  --clip NAME=FILE        an input clip; FILE is any image OpenImageIO reads (of a\n"
      "                          file of several parts or pages, the first; not a deep\n"
      "                          EXR), or a sequence such as plate.####.png (repeat for\n"
      "                          each clip)\n"
      "  --set NAME=VALUE        a parameter value; NAME@FRAME=VALUE sets a key at FRAME\n"
      "                          (keys interpolate linearly; booleans, choices, strings step).\n"
      "                          Choices take the option label or index; booleans true/false/1/0;\n"
      "                          2D/3D/colours comma-separated numbers: --set "
      "impact1Position=960,620\n"
      "  --params FILE.json      parameter values, e.g. {\"frontCellCount\": 40,\n"
      "                          \"impact1Position\": [960, 620], \"output\": \"Beauty\",\n"
      "                          \"crackWidth\": {\"1\": 2, \"48\": 6}} (an object of FRAME: "
      "VALUE\n"
      "                          keys animates); --set wins over the file\n"
      "  --frames LIST           frames to render: 1-96, 1-96x2, 1,5,9 or a mix (default 1;\n"
      "                          at most 100000 frames)\n"
      "  --out PATH              output EXR: out/shot.####.exr or out/shot.%04d.exr\n"
      "  --float                 32-bit float channels (default half)\n"
      "  --compression NAME      EXR compression: zip (default), zips, piz, rle, none (all\n"
      "                          lossless), dwaa, dwab (lossy for half R, G, B, Y channels)\n"
      "  --passes [PARAM[=OPTIONS]]\n"
      "                          one multi-channel EXR per frame: the frame is rendered once per\n"
      "                          option of the choice parameter PARAM (default output), in\n"
      "                          option order; OPTIONS (labels or indices, comma-separated)\n"
      "                          picks some, e.g. --passes output=Beauty,Shadow. Channels:\n"
      "                          Beauty R,G,B,A; Fragments fragments.R,G,B,A; Shadow shadow.Y\n"
      "                          (red); Crack Matte crack.A (alpha); Fragment ID id.R,G,B,A;\n"
      "                          Depth Z, piece.id (red, green); Motion motion.X,Y (red,\n"
      "                          green); other labels LABEL.R,G,B,A (lower case, no spaces), or\n"
      "                          R,G,B,A for the first of them when there is no Beauty. Z,\n"
      "                          piece.id and motion are always float. --layers is its older\n"
      "                          name and does the same\n"
      "  --render-scale S        render a proxy, as a compositor in proxy mode does: every OFX\n"
      "                          action gets render scale S (0 < S <= 1, default 1), the inputs\n"
      "                          are resized to S times their size (box filter: each pixel the\n"
      "                          mean of the area it covers) and the frames are written at S\n"
      "                          times the project's size, e.g. 960x540 for 0.5 of 1920x1080.\n"
      "                          Positions in --set stay in full-size pixels; Motion (and\n"
      "                          motion.X,Y) is in pixels of the proxy. crackfx bake bakes\n"
      "                          the simulation renders at this scale read\n"
      "  --threads N             CPUs the plug-in may use (default, and at most: all this\n"
      "                          process may run on, its CPU affinity, cgroup quota or\n"
      "                          $SLURM_CPUS_PER_TASK)\n"
      "  --tiles N               render each frame as N horizontal strips\n"
      "  --fps FPS               frame rate of the project (default 24)\n"
      "  --size WxH              project size when no clip gives one (default 1920x1080)\n"
      "  --par RATIO             pixel aspect ratio (pixel width / height) of the project and\n"
      "                          of every clip (default: the clip files', else 1); canonical\n"
      "                          x (positions in --set) = pixel x * RATIO\n"
      "  --context NAME          filter, general or generator (default: from the clips given)\n"
      "  --colorspace CLIP=NAME  the colour space a clip's file is in (default: sRGB for 8/16-bit\n"
      "                          files, linear for EXR/HDR/float, raw for clips named *Matte*);\n"
      "                          $OCIO selects another OpenColorIO config\n"
      "  --plugin PATH           a NAME.ofx.bundle or a folder of bundles, searched first\n"
      "  --effect ID             the plug-in identifier to run\n"
      "  --resume                leave the frames already finished (a whole EXR whose shot key\n"
      "                          is this render's for that frame) and render the rest; half-\n"
      "                          written, foreign or stale files are rendered again\n"
      "  --quiet                 only errors\n"
      "  --verbose               also the bundle that renders, what the plug-in search passed\n"
      "                          over, and plug-in log messages\n",
      stdout);
}

const std::vector<OptionSpec>& renderOptionSpecs() {
  return kOptions;
}

namespace {

struct NameValue {
  std::string name, path;
};

Status parseNameValue(const std::string& option, const std::string& arg, NameValue* out) {
  auto equals = arg.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == arg.size()) {
    return Status::error("--" + option + " '" + arg + "' needs the form NAME=" +
                         (option == "clip" ? "FILE, e.g. --clip Source=plate.png"
                                           : "VALUE, e.g. --colorspace Source=sRGB"));
  }
  out->name = arg.substr(0, equals);
  out->path = arg.substr(equals + 1);
  return Status::success();
}

Status parseSize(const std::string& text, int* w, int* h) {
  int width = 0, height = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &x, &height, &extra) != 3 ||
      (x != 'x' && x != 'X') || width <= 0 || height <= 0 || width > 65536 || height > 65536) {
    return Status::error("--size '" + text + "' must be WIDTHxHEIGHT in pixels, e.g. 1920x1080");
  }
  *w = width;
  *h = height;
  return Status::success();
}

}  // namespace

namespace {

std::string counted(int n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

// Which copy of the effect renders, on how many threads, and what the plug-in search passed
// over.
void reportPlugin(Console& console, job::Session& session, const host::Plugin& plugin) {
  console.info("rendering " + plugin.id() + " " + plugin.version() + " from '" +
               plugin.bundlePath() + "' on " + counted(session.host().threads(), "thread") +
               " (this process may use " + counted(io::usableCpus().cpus, "CPU") + ", by " +
               io::usableCpus().reason + ")");
  for (const auto& problem : session.library().problems()) console.warning(problem);
  for (const auto& copy : session.library().ignoredCopies()) console.info(copy);
}

}  // namespace

RenderSetup::RenderSetup(const Args& args, Console& console) : args_(args), console_(console) {}

RenderSetup::~RenderSetup() {
  close();
}

Status RenderSetup::open(Purpose purpose) {
  Status status = parseOptions(purpose);
  if (!status.ok()) return status;
  // Before any clip is opened: opening one starts reader threads and may load OpenImageIO's
  // module, either of which fails outright under too low an address-space limit.
  status = checkProcessLimits({io::usableCpus().cpus, 0, 0, loadsImageModule()});
  if (!status.ok()) return status;
  job::SessionOptions options;
  options.threads = threads_;
  options.pluginPaths = args_.values("plugin");
  options.exeDir = executableDir();
  options.ui = &console_;
  {
    const job::profile::Scope timer("plug-in load");
    status = job::Session::open(options, &session_);
    if (!status.ok()) return status;
    status = session_->findPlugin(args_.value("effect"), &plugin_);
    if (!status.ok()) return status;
  }
  if (args_.has("verbose")) reportPlugin(console_, *session_, *plugin_);

  std::vector<std::string> clipNames;
  for (const auto& clip : clips_) clipNames.push_back(clip.name);
  std::string context;
  status = session_->chooseContext(*plugin_, args_.value("context"), clipNames, &context);
  if (!status.ok()) return status;
  host::Effect* descriptor = nullptr;
  {
    const job::profile::Scope timer("plug-in describe");
    status = plugin_->describeInContext(context, &descriptor);
    if (!status.ok()) return status;
  }
  if (multiPass_) {  // before any file is read: a bad --passes fails at once
    status = job::planPasses(descriptor->params(), plugin_->id(), passRequest_, &passes_);
    if (!status.ok()) return status;
    for (const auto& setting : settings_) {
      if (setting.name == passes_.param) {
        return Status::error("--passes renders parameter " + passes_.param +
                             " once per option; do not also set it (" + setting.origin + ")");
      }
    }
  }

  {
    const job::profile::Scope timer("colour config");
    status = io::ColourConfig::loadDefault(executableDir(), &colour_);
    if (!status.ok()) return status;
  }
  if (args_.has("verbose"))
    console_.info("colour conversion: OpenColorIO config " + colour_->origin());
  std::map<std::string, std::shared_ptr<host::ClipSource>> sources;
  status = openClips(*descriptor, &sources);
  if (!status.ok()) return status;

  host::ProjectSettings project;
  status = projectFor(sources, &project);
  if (!status.ok()) return status;
  status = checkProcessLimits({io::usableCpus().cpus, int(std::ceil(project.width * renderScale_)),
                               int(std::ceil(project.height * renderScale_)), loadsImageModule()});
  if (!status.ok()) return status;
  if (purpose == Purpose::Render) {
    status = job::checkOutput(output_, frames_);  // fail before any work
    if (!status.ok()) return status;
    std::vector<job::InputFile> inputs;
    for (const auto& clip : clips_) inputs.push_back({clip.name, clip.path});
    status = job::checkOutputSparesInputs(output_.pattern, frames_, inputs);
    if (!status.ok()) return status;
    removeTempFilesOfDeadRenders();
  }

  const job::profile::Scope timer("plug-in instance");
  status = host::Instance::create(*plugin_, context, project, sources, &instance_);
  if (!status.ok()) return status;
  // Also for a bake: a proxy's pieces may not be the full size's, so it bakes the proxy's own
  // simulation, the one renders at this scale read.
  if (renderScale_ != 1.0) {
    status = instance_->setRenderScale(renderScale_, job::resizeForProxy);
    if (!status.ok()) return status;
  }
  return job::applySettings(*instance_, settings_, project.firstFrame);
}

Status RenderSetup::render(int* written) {
  *written = 0;
  Status status = multiPass_ ? job::renderPassesToFiles(*instance_, frames_, output_, passes_,
                                                        &console_, written)
                             : job::renderToFiles(*instance_, frames_, output_, &console_, written);
  if (status.ok() && instance_->lastTiles() < output_.tiles) {
    console_.warning("plug-in " + plugin_->id() +
                     " does not render tiles; --tiles was ignored and whole frames rendered");
  }
  return status;
}

void RenderSetup::close() {
  if (!instance_ && !session_) return;
  const job::profile::Scope timer("plug-in teardown");
  instance_.reset();
  session_.reset();
}

Status RenderSetup::parseOptions(Purpose purpose) {
  Status status = intOption(args_, "threads", 0, 1, 1024, &threads_);
  if (!status.ok()) return status;
  status = intOption(args_, "tiles", 1, 1, 4096, &output_.tiles);
  if (!status.ok()) return status;
  status = doubleOption(args_, "fps", 24.0, 0.001, 1000.0, &fps_);
  if (!status.ok()) return status;
  status = doubleOption(args_, "par", 0.0, 0.01, 100.0, &par_);
  if (!status.ok()) return status;
  if (args_.has("render-scale")) {
    status = job::parseRenderScale(args_.value("render-scale"), &renderScale_);
    if (!status.ok()) return status;
  }
  output_.pattern = args_.value("out");
  output_.floatPixels = args_.has("float");
  const std::string compression = args_.value("compression", "zip");
  if (!io::parseExrCompression(compression, &output_.compression)) {
    return Status::error("--compression '" + compression + "' is not an EXR compression; use " +
                         io::exrCompressionNames());
  }
  if (output_.pattern.empty() && purpose == Purpose::Render) {
    return Status::error("no output: give --out out/shot.####.exr");
  }
  status = job::parseFrameList(args_.value("frames", "1"), &frames_);
  if (!status.ok()) return status;
  if (args_.has("passes") && args_.has("layers")) {
    return Status::error(
        "--passes and --layers are one option (--layers is its older name): give one");
  }
  multiPass_ = args_.has("passes") || args_.has("layers");
  if (multiPass_) {
    status = job::parsePassRequest(args_.value(args_.has("passes") ? "passes" : "layers"),
                                   &passRequest_);
    if (!status.ok()) return status;
  }
  if (args_.has("size")) {
    status = parseSize(args_.value("size"), &sizeW_, &sizeH_);
    if (!status.ok()) return status;
  }
  for (const auto& arg : args_.values("clip")) {
    NameValue parsed;
    status = parseNameValue("clip", arg, &parsed);
    if (!status.ok()) return status;
    const ClipArg clip{parsed.name, parsed.path};
    for (const auto& other : clips_) {
      if (other.name == clip.name)
        return Status::error("clip " + clip.name + " is given twice; give each clip once");
    }
    clips_.push_back(clip);
  }
  for (const auto& arg : args_.values("colorspace")) {
    NameValue space;
    status = parseNameValue("colorspace", arg, &space);
    if (!status.ok()) return status;
    bool known = false;
    for (const auto& clip : clips_) known = known || clip.name == space.name;
    if (!known) {
      return Status::error("--colorspace names clip '" + space.name +
                           "', which no --clip gives; give --clip " + space.name + "=FILE");
    }
    colourSpaces_[space.name] = space.path;
  }
  if (args_.has("params")) {
    status = job::loadParamsFile(args_.value("params"), &settings_);
    if (!status.ok()) return status;
  }
  for (const auto& arg : args_.values("set")) {
    job::ParamSetting setting;
    status = job::parseSetting(arg, &setting);
    if (!status.ok()) return status;
    settings_.push_back(setting);
  }
  return Status::success();
}

// Temporary frames of renders killed outright (SIGKILL, a dead node) are removed; those of
// renders still running, on this host or another, stay (io/temp_files.h).
void RenderSetup::removeTempFilesOfDeadRenders() {
  std::vector<std::string> removed;
  io::removeDeadTempFiles(io::folderOf(output_.pattern), &removed);
  for (const auto& name : removed) {
    console_.info("removed " + name + ", the temporary file of a render that no longer runs");
  }
}

Status RenderSetup::openClips(const host::Effect& descriptor,
                              std::map<std::string, std::shared_ptr<host::ClipSource>>* sources) {
  std::vector<job::ClipFile> files;
  Status spaceProblem = Status::success();  // reported after the clips before it are read
  for (const auto& clip : clips_) {
    host::Clip* ofxClip = descriptor.clip(clip.name);
    job::ClipFile file;
    file.clip = clip.name;
    file.path = clip.path;
    file.matte = clip.name.find("Matte") != std::string::npos || (ofxClip && ofxClip->isMask());
    // A matte clip that takes Alpha images gets the alpha alone: a quarter of the memory.
    if (file.matte && ofxClip != nullptr) {
      const std::vector<std::string> taken = ofxClip->supportedComponents();
      file.alphaOnly =
          std::find(taken.begin(), taken.end(), kOfxImageComponentAlpha) != taken.end();
    }
    auto space = colourSpaces_.find(clip.name);
    if (space != colourSpaces_.end()) {
      if (!colour_->hasColourSpace(space->second)) {
        std::string known;
        for (const auto& name : colour_->colourSpaceNames())
          known += (known.empty() ? "" : ", ") + name;
        spaceProblem = Status::error("--colorspace " + clip.name + "=" + space->second +
                                     ": no such colour space in the OpenColorIO config " +
                                     colour_->origin() + "; use one of: " + known);
        break;
      }
      file.colourSpace = space->second;
    }
    files.push_back(file);
  }
  // The files at once (decoding is most of a render's start); the first failure in clip
  // order is the one reported, as when they were read one by one.
  std::vector<std::shared_ptr<host::ClipSource>> opened(files.size());
  std::vector<Status> results(files.size(), Status::success());
  std::vector<std::thread> readers;
  for (std::size_t i = 0; i < files.size(); ++i) {
    readers.emplace_back([&, i] {
      const job::profile::Scope timer("read clip " + files[i].clip);
      results[i] = job::openClipFile(*colour_, files[i], frames_.front(), &opened[i]);
    });
  }
  for (auto& reader : readers) reader.join();
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (!results[i].ok()) return results[i];
    (*sources)[files[i].clip] = opened[i];
  }
  return spaceProblem;
}

// A clip file that is not an EXR, or a proxy's resize, loads OpenImageIO's module.
bool RenderSetup::loadsImageModule() const {
  if (renderScale_ != 1.0) return true;
  for (const ClipArg& clip : clips_) {
    const std::string extension = io::lowerExtension(clip.path);
    if (extension != "exr" && extension != "sxr") return true;
  }
  return false;
}

Status RenderSetup::projectFor(
    const std::map<std::string, std::shared_ptr<host::ClipSource>>& sources,
    host::ProjectSettings* project) {
  const host::ClipSource* reference = nullptr;
  std::string referenceName;
  auto source = sources.find(kOfxImageEffectSimpleSourceClipName);
  if (source != sources.end()) {
    reference = source->second.get();
    referenceName = source->first;
  } else if (!clips_.empty()) {
    reference = sources.at(clips_.front().name).get();
    referenceName = clips_.front().name;
  }
  project->width = sizeW_ > 0 ? sizeW_ : reference ? reference->width() : 1920;
  project->height = sizeH_ > 0 ? sizeH_ : reference ? reference->height() : 1080;
  for (const auto& [name, clip] : sources) {
    if (reference &&
        (clip->width() != reference->width() || clip->height() != reference->height())) {
      console_.warning("clip " + name + " is " + std::to_string(clip->width()) + "x" +
                       std::to_string(clip->height()) + " but " + referenceName + " is " +
                       std::to_string(reference->width()) + "x" +
                       std::to_string(reference->height()) +
                       "; its region starts at the frame's bottom left (pixel 0, 0), and a plug-in "
                       "that places inputs by their regions crops or pads it with transparent "
                       "black: give images of one size if that is not meant");
    }
  }
  for (const ClipArg& clip : clips_) {
    std::string windows;
    if (io::exrDataOutsideDisplay(clip.path, &windows)) {
      console_.warning("clip " + clip.name + " image '" + clip.path + "' has its pixels outside " +
                       "its display window (" + windows + "): it reads as transparent black; " +
                       "fix the file's windows (e.g. oiiotool --origin +0+0)");
    }
    std::string note;
    if (io::imagesBeyondTheFirst(clip.path, &note)) {
      console_.warning("clip " + clip.name + " image '" + clip.path + "' " + note +
                       "; to render another, give it alone (oiiotool '" + clip.path +
                       "' --subimage N -o FILE)");
    }
  }
  // One pixel aspect ratio for every clip (the host does not resample): --par, else the files'.
  project->pixelAspectRatio = par_ > 0.0 ? par_ : reference ? reference->pixelAspectRatio() : 1.0;
  for (const auto& [name, clip] : sources) {
    if (par_ == 0.0 && clip->pixelAspectRatio() != project->pixelAspectRatio) {
      char text[160];
      std::snprintf(text, sizeof text, "clip %s has pixel aspect ratio %g but %s has %g",
                    name.c_str(), clip->pixelAspectRatio(), referenceName.c_str(),
                    project->pixelAspectRatio);
      return Status::error(std::string(text) +
                           "; give images of one pixel aspect ratio, or choose one with --par");
    }
  }
  project->frameRate = fps_;
  project->firstFrame = *std::min_element(frames_.begin(), frames_.end());
  project->lastFrame = *std::max_element(frames_.begin(), frames_.end());
  return Status::success();
}

namespace {

std::string framesText(std::size_t count) {
  return std::to_string(count) + (count == 1 ? " frame" : " frames");
}

// Opens the shot and renders its frames; with --resume only those not finished yet. `kept`
// counts the frames left as they were.
Status renderShot(const Args& args, Console& console, int* written, std::size_t* kept) {
  *written = 0;
  *kept = 0;
  RenderSetup shot(args, console);
  Status status = shot.open(RenderSetup::Purpose::Render);
  if (!status.ok()) return status;
  if (args.has("resume")) {
    job::FrameSplit split;
    status = job::splitFinishedFrames(shot.instance(), shot.frames(), shot.output(), shot.passes(),
                                      &split);
    if (!status.ok()) return status;
    *kept = split.finished.size();
    if (split.missing.empty()) return Status::success();
    if (*kept > 0) {
      console.info("--resume: " + std::to_string(*kept) + " of " +
                   framesText(shot.frames().size()) + " already finished; rendering " +
                   framesText(split.missing.size()));
    }
    shot.setFrames(split.missing);
  }
  return shot.render(written);
}

}  // namespace

int parseRenderCommandLine(int argc, char** argv, void (*help)(), Args* args) {
  Status status = parseArgs(argc, argv, 1, kOptions, args);
  if (!status.ok()) {
    std::fprintf(stderr, "crackfx: error: %s\n", status.message().c_str());
    return 2;
  }
  if (args->has("help")) {
    help();
    return 0;
  }
  if (!args->positional.empty()) {
    std::fprintf(stderr, "crackfx: error: unexpected argument '%s' (options start with --)\n",
                 args->positional.front().c_str());
    return 2;
  }
  return -1;
}

int runRenderCommand(int argc, char** argv) {
  Args args;
  if (int exit = parseRenderCommandLine(argc, argv, help, &args); exit >= 0) return exit;
  job::profile::reportSinceProcessStart("start (to render)");
  io::installTempFileCleanup();  // from the start: a signal during the first frame is told too
  Console console(args.has("quiet"), args.has("verbose"));
  int written = 0;
  std::size_t kept = 0;
  const Status status = renderShot(args, console, &written, &kept);
  if (!status.ok()) {
    console.error(status.message());
    if (written > 0) {
      console.info("stopped after " + framesText(std::size_t(written)) +
                   " (the frames written are complete)");
    }
    return 1;
  }
  if (written == 0 && kept > 0) {
    console.info("all " + framesText(kept) + " of " + args.value("out") +
                 " were already finished (--resume): nothing to render");
    return 0;
  }
  char summary[256];
  std::snprintf(summary, sizeof summary, "wrote %s to %s in %.1f s",
                framesText(std::size_t(written)).c_str(), args.value("out").c_str(),
                console.elapsedSeconds());
  console.info(summary +
               (kept > 0 ? " (" + std::to_string(kept) + " already finished)" : std::string()));
  return 0;
}

Command renderCommand() {
  return {"render",
          "  crackfx render --clip Source=plate.png [--clip NAME=FILE...] [--set NAME=VALUE...]\n"
          "                 [--frames 1-96] --out out/shot.####.exr [options] [--resume]",
          runRenderCommand};
}

}  // namespace crackfx::cli
