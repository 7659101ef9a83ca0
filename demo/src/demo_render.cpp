#include "demo_render.h"

#include <map>
#include <memory>

#include "ofx/clip.h"
#include "ofx/instance.h"

namespace crackfx::demo {
namespace {

// A clip image as the file reader would make it: RGBA premultiplied; a one-channel matte
// becomes (m, m, m, m), a luma matte read as raw data.
std::shared_ptr<const Image> clipImage(const DemoImage& image) {
  auto out = std::make_shared<Image>(image.width, image.height, 4);
  const std::size_t pixels = std::size_t(image.width) * std::size_t(image.height);
  for (std::size_t i = 0; i < pixels; ++i) {
    const float* s = image.pixels.data() + i * std::size_t(image.channels);
    float* d = out->pixels.data() + i * 4;
    for (int c = 0; c < 4; ++c) d[c] = image.channels == 1 ? s[0] : s[c];
  }
  return out;
}

std::map<std::string, std::shared_ptr<host::ClipSource>> sceneClips(const DemoScene& scene) {
  auto still = [&](const DemoImage& image, const char* what) {
    return std::make_shared<host::StillSource>(clipImage(image), scene.name + " " + what);
  };
  return {{kOfxImageEffectSimpleSourceClipName, still(scene.plate, "plate")},
          {"FrontMatte", still(scene.frontMatte, "front matte")},
          {"BackMatte", still(scene.backMatte, "back matte")},
          {"ShadowMatte", still(scene.shadowMatte, "shadow matte")},
          {"Background", still(scene.background, "background")}};
}

// Forwards to the caller's observer and keeps the list of files written.
class Recorder : public job::FrameObserver {
 public:
  Recorder(job::FrameObserver* next, std::vector<FrameFile>* written)
      : next_(next), written_(written) {}
  void frameStarted(int index, int count, int frame) override {
    if (next_) next_->frameStarted(index, count, frame);
  }
  void frameWritten(int index, int count, int frame, const std::string& path) override {
    written_->push_back({frame, path});
    if (next_) next_->frameWritten(index, count, frame, path);
  }

 private:
  job::FrameObserver* next_;
  std::vector<FrameFile>* written_;
};

}  // namespace

std::vector<job::ParamSetting> sceneSettings(const DemoScene& scene,
                                             const std::vector<job::ParamSetting>& extra) {
  std::vector<job::ParamSetting> settings;
  for (const DemoParam& p : scene.params) {
    job::ParamSetting s;
    s.name = p.name;
    s.text = p.value;
    s.origin = "the " + scene.name + " scene's " + p.name + "=" + p.value;
    settings.push_back(s);
  }
  for (const job::ParamSetting& e : extra) {
    bool replaced = false;
    for (job::ParamSetting& s : settings) {
      if (!e.keyed && s.name == e.name && !s.keyed) {
        s = e;
        replaced = true;
      }
    }
    if (!replaced) settings.push_back(e);
  }
  return settings;
}

std::vector<int> sceneFrames(const DemoScene& scene) {
  std::vector<int> frames;
  for (int f = scene.firstFrame; f <= scene.lastFrame; ++f) frames.push_back(f);
  return frames;
}

Status renderScene(job::Session& session, const DemoScene& scene, const SceneRenderOptions& options,
                   job::FrameObserver* observer, std::vector<FrameFile>* written) {
  host::Plugin* plugin = nullptr;
  Status status = session.findPlugin(job::kCrackfxEffectId, &plugin);
  if (!status.ok()) return status;
  const auto clips = sceneClips(scene);
  std::vector<std::string> clipNames;
  for (const auto& [name, source] : clips) clipNames.push_back(name);
  std::string context;
  status = session.chooseContext(*plugin, "general", clipNames, &context);
  if (!status.ok()) return status;

  host::ProjectSettings project;
  project.width = scene.plate.width;
  project.height = scene.plate.height;
  project.frameRate = scene.framesPerSecond;
  project.firstFrame = scene.firstFrame;
  project.lastFrame = scene.lastFrame;
  std::unique_ptr<host::Instance> instance;
  status = host::Instance::create(*plugin, context, project, clips, &instance);
  if (!status.ok()) return status;
  status = job::applySettings(*instance, sceneSettings(scene, options.extra), project.firstFrame);
  if (!status.ok()) return status;

  job::OutputOptions output;
  output.pattern = options.framePattern;
  output.tiles = options.tiles;
  const std::vector<int> frames = options.frames.empty() ? sceneFrames(scene) : options.frames;
  Recorder recorder(observer, written);
  int count = 0;
  return job::renderToFiles(*instance, frames, output, &recorder, &count);
}

}  // namespace crackfx::demo
