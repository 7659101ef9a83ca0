// `crackfx demo`: draws the built-in scenes, renders each through the OFX plugin, and makes
// the pictures people look at (a contact sheet and an animated GIF per scene).
#include "demo_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "cli/args.h"
#include "cli/console.h"
#include "cli/process_limits.h"
#include "demo_inputs.h"
#include "demo_render.h"
#include "demo_scenes.h"
#include "io/cpus.h"
#include "io/executable_dir.h"
#include "job/frame_range.h"
#include "picture_files.h"

namespace crackfx::demo {
namespace {

const std::vector<cli::OptionSpec> kOptions = {
    {"out", true, false},         {"size", true, false},      {"frames", true, false},
    {"threads", true, false},     {"tiles", true, false},     {"set", true, true},
    {"sheet-width", true, false}, {"gif-width", true, false}, {"gif-step", true, false},
    {"plugin", true, true},       {"quiet", false, false},    {"verbose", false, false},
    {"help", false, false},
};

void help() {
  std::fputs(
      "usage: crackfx demo [NAME...] --out DIR [options]\n"
      "\n"
      "Renders the built-in example scenes (bowl, house, statue: all of them when no NAME is\n"
      "given) through the Cartoon Crack & Shatter plug-in. For each scene NAME it writes\n"
      "  DIR/NAME/inputs/      plate, background and FH/BH/shadow mattes (.png to look at, float\n"
      "                        .exr to render from), params.json, and render.sh, which renders\n"
      "                        the same frames from those files with `crackfx render` (this\n"
      "                        crackfx, else $CRACKFX or crackfx on the PATH)\n"
      "  DIR/NAME/frames/      NAME.####.exr, the frames (RGBA half float, scene-linear)\n"
      "  DIR/NAME/NAME_sheet.png   a contact sheet of the key frames, labelled with their numbers\n"
      "  DIR/NAME/NAME.gif     the animation, looping\n"
      "\n"
      "  --out DIR           the folder to write into (created if missing)\n"
      "  --size WxH          frame size in pixels (default 960x540)\n"
      "  --frames LIST       frames to render, e.g. 0-108, 0-108x2, 20,74,108 (default: the\n"
      "                      scene's range, 0-108 at 24 fps); the sheet shows the scene's key\n"
      "                      frames when they were all rendered, else up to 9 of those rendered\n"
      "  --set NAME=VALUE    a parameter value over the scene's tuned one (NAME@FRAME=VALUE: a\n"
      "                      key); `crackfx describe org.crackfx.CartoonCrackShatter` lists them\n"
      "  --threads N         CPUs the plug-in may use (default all)\n"
      "  --tiles N           render each frame as N horizontal strips (the same bits)\n"
      "  --sheet-width W     contact sheet width in pixels (default 1.5 x the frame width)\n"
      "  --gif-width W       animated GIF width in pixels (default half the frame width)\n"
      "  --gif-step N        every Nth rendered frame goes into the GIF, which plays at\n"
      "                      24/N fps (default 2)\n"
      "  --plugin PATH       a CrackFX.ofx.bundle (or a folder of bundles), searched first\n"
      "  --quiet             only errors      --verbose  also plug-in log messages\n",
      stdout);
}

struct DemoOptions {
  std::vector<std::string> scenes;
  std::string out;
  int width = 960, height = 540;
  std::vector<int> frames;  // empty: each scene's range
  int threads = 0, tiles = 1;
  int sheetWidth = 0, gifWidth = 0, gifStep = 2;  // 0: from the frame size
  std::vector<job::ParamSetting> settings;
  std::vector<std::string> plugins;
};

Status parseSize(const std::string& text, int* w, int* h) {
  int width = 0, height = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &x, &height, &extra) != 3 ||
      (x != 'x' && x != 'X') || width < 16 || height < 16 || width > 16384 || height > 16384) {
    return Status::error("--size '" + text +
                         "' must be WIDTHxHEIGHT, 16 to 16384 pixels each, e.g. 960x540");
  }
  *w = width;
  *h = height;
  return Status::success();
}

Status parseOptions(const cli::Args& args, DemoOptions* o) {
  const std::vector<std::string> known = demoSceneNames();
  for (const std::string& name : args.positional) {
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      return Status::error("unknown demo scene '" + name + "'; choose from bowl, house, statue");
    }
    if (std::find(o->scenes.begin(), o->scenes.end(), name) == o->scenes.end()) {
      o->scenes.push_back(name);
    }
  }
  if (o->scenes.empty()) o->scenes = known;
  o->out = args.value("out");
  if (o->out.empty()) return Status::error("no output folder: give --out DIR, e.g. --out out/demo");
  Status status =
      args.has("size") ? parseSize(args.value("size"), &o->width, &o->height) : Status::success();
  if (status.ok() && args.has("frames")) {
    status = job::parseFrameList(args.value("frames"), &o->frames);
  }
  if (status.ok()) status = cli::intOption(args, "threads", 0, 1, 1024, &o->threads);
  if (status.ok()) status = cli::intOption(args, "tiles", 1, 1, 4096, &o->tiles);
  if (status.ok()) {
    status = cli::intOption(args, "sheet-width", o->width * 3 / 2, 64, 16384, &o->sheetWidth);
  }
  if (status.ok()) status = cli::intOption(args, "gif-width", o->width / 2, 16, 4096, &o->gifWidth);
  if (status.ok()) status = cli::intOption(args, "gif-step", 2, 1, 24, &o->gifStep);
  for (const std::string& arg : args.values("set")) {
    if (!status.ok()) break;
    job::ParamSetting setting;
    status = job::parseSetting(arg, &setting);
    o->settings.push_back(setting);
  }
  o->plugins = args.values("plugin");
  return status;
}

Status makeFolder(const std::string& path) {
  std::error_code error;
  std::filesystem::create_directories(path, error);
  if (error) {
    return Status::error("could not create the folder '" + path + "': " + error.message() +
                         "; choose another --out");
  }
  return Status::success();
}

bool byFrame(const FrameFile& a, const FrameFile& b) {
  return a.frame < b.frame;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The contact sheet's frames: the scene's key frames when all of them were rendered, else up
// to nine of the rendered frames, evenly spread.
std::vector<FrameFile> sheetFrames(const DemoScene& scene, std::vector<FrameFile> rendered) {
  std::sort(rendered.begin(), rendered.end(), byFrame);
  std::vector<FrameFile> chosen;
  for (int key : scene.keyFrames) {
    for (const FrameFile& f : rendered) {
      if (f.frame == key) chosen.push_back(f);
    }
  }
  if (!scene.keyFrames.empty() && chosen.size() == scene.keyFrames.size()) return chosen;
  chosen.clear();
  const std::size_t n = std::min<std::size_t>(9, rendered.size());
  for (std::size_t i = 0; i < n; ++i) {
    chosen.push_back(rendered[n == 1 ? 0 : i * (rendered.size() - 1) / (n - 1)]);
  }
  return chosen;
}

Status writeSheet(const DemoScene& scene, const std::vector<FrameFile>& rendered, int width,
                  const std::string& path) {
  std::vector<LinearRgb> frames;
  std::vector<int> labels;
  for (const FrameFile& f : sheetFrames(scene, rendered)) {
    frames.emplace_back();
    Status status = readFrameRgb(f.path, &frames.back());
    if (!status.ok()) return status;
    labels.push_back(f.frame);
  }
  return writePicture(path, contactSheet(frames, labels, width));
}

Status writeGif(const DemoScene& scene, std::vector<FrameFile> rendered, int width, int step,
                const std::string& path) {
  std::sort(rendered.begin(), rendered.end(), byFrame);
  std::vector<Picture> pictures;
  for (std::size_t i = 0; i < rendered.size(); i += std::size_t(step)) {
    LinearRgb frame;
    Status status = readFrameRgb(rendered[i].path, &frame);
    if (!status.ok()) return status;
    int w = 0, h = 0;
    fitWidth(frame.width, frame.height, width, &w, &h);
    pictures.push_back(encodeSrgb(resample(frame, w, h)));
  }
  const int fps = std::max(1, int(scene.framesPerSecond / step + 0.5));
  return writeAnimatedGif(path, pictures, fps);
}

// One scene: its inputs, its frames, its pictures. `frames` counts the frames written;
// `progress` ("1/3") is for the line that announces the scene.
Status runScene(job::Session& session, const DemoOptions& o, const std::string& name,
                const std::string& progress, cli::Console& console, int* frames) {
  DemoScene scene;
  std::string error;
  if (!makeDemoScene(name, o.width, o.height, scene, error)) return Status::error(error);
  const std::string dir = o.out + "/" + name;
  for (const std::string& folder : {dir + "/inputs", dir + "/frames"}) {
    Status status = makeFolder(folder);
    if (!status.ok()) return status;
  }
  SceneRenderOptions render;
  render.framePattern = dir + "/frames/" + name + ".####.exr";
  render.frames = o.frames.empty() ? sceneFrames(scene) : o.frames;
  render.tiles = o.tiles;
  render.extra = o.settings;
  console.info(name + " (" + progress + "): " + std::to_string(render.frames.size()) +
               " frames at " + std::to_string(o.width) + "x" + std::to_string(o.height));

  Status status = writeSceneInputs(dir + "/inputs", scene, sceneSettings(scene, o.settings),
                                   render.frames, io::executablePath());
  if (!status.ok()) return status;
  std::vector<FrameFile> written;
  status = renderScene(session, scene, render, &console, &written);
  *frames = int(written.size());
  if (!status.ok()) return status;
  status = writeSheet(scene, written, o.sheetWidth, dir + "/" + name + "_sheet.png");
  if (!status.ok()) return status;
  return writeGif(scene, written, o.gifWidth, o.gifStep, dir + "/" + name + ".gif");
}

Status runDemo(const DemoOptions& o, cli::Console& console, std::vector<std::string>* done,
               int* frames) {
  Status status = cli::checkProcessLimits({io::usableCpus().cpus, o.width, o.height, true});
  if (!status.ok()) return status;
  job::SessionOptions options;
  options.threads = o.threads;
  options.pluginPaths = o.plugins;
  options.exeDir = cli::executableDir();
  options.ui = &console;
  std::unique_ptr<job::Session> session;
  status = job::Session::open(options, &session);
  if (!status.ok()) return status;
  for (std::size_t i = 0; i < o.scenes.size(); ++i) {
    const std::string& name = o.scenes[i];
    const double start = console.elapsedSeconds();
    const std::string progress = std::to_string(i + 1) + "/" + std::to_string(o.scenes.size());
    int count = 0;
    status = runScene(*session, o, name, progress, console, &count);
    *frames += count;
    if (!status.ok()) return Status::error(name + ": " + status.message());
    char line[256];
    std::snprintf(line, sizeof line, "%s: %d frames, contact sheet and GIF in %.1f s", name.c_str(),
                  count, console.elapsedSeconds() - start);
    console.info(line);
    done->push_back(name);
  }
  return Status::success();
}

int runDemoCommand(int argc, char** argv) {
  cli::Args args;
  Status status = cli::parseArgs(argc, argv, 1, kOptions, &args);
  if (!status.ok()) {
    std::fprintf(stderr, "crackfx: error: %s\n", status.message().c_str());
    return 2;
  }
  if (args.has("help")) {
    help();
    return 0;
  }
  DemoOptions options;
  status = parseOptions(args, &options);
  if (!status.ok()) {
    std::fprintf(stderr, "crackfx: error: %s\n", status.message().c_str());
    return 2;
  }
  cli::Console console(args.has("quiet"), args.has("verbose"));
  std::vector<std::string> done;
  int frames = 0;
  status = runDemo(options, console, &done, &frames);
  if (!status.ok()) {
    console.error(status.message());
    if (!done.empty()) {
      console.info("the scenes finished before the error are complete: " + joined(done));
    }
    return 1;
  }
  const std::string names = joined(done);
  char summary[512];
  std::snprintf(summary, sizeof summary,
                "wrote %s to %s/ in %.1f s: %d frames, %zu contact sheet%s and GIF%s, and the "
                "inputs of each",
                names.c_str(), options.out.c_str(), console.elapsedSeconds(), frames, done.size(),
                done.size() == 1 ? "" : "s", done.size() == 1 ? "" : "s");
  console.info(summary);
  return 0;
}

}  // namespace

cli::Command demoCommand() {
  return {"demo", "  crackfx demo [bowl|house|statue...] --out DIR [options]", runDemoCommand};
}

}  // namespace crackfx::demo
