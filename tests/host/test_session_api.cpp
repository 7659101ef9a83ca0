// The C++ API commands use (job/session.h), on the test plug-ins loaded in process: finding a
// plug-in, choosing a context, an instance with in-memory clips, parameters, frames, tiles,
// identity, failures, and the default region of definition of a generator.
#include <gtest/gtest.h>

#include <memory>

#include "job/render_job.h"
#include "job/session.h"

namespace crackfx::job {
namespace {

class RecordingUi : public host::HostUi {
 public:
  void message(const std::string&, const std::string& type, const std::string& text) override {
    messages.push_back(type + ": " + text);
  }
  std::vector<std::string> messages;
};

std::shared_ptr<const Image> plate() {
  auto image = std::make_shared<Image>(5, 4, 4, 0.0f);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 5; ++x) {
      float* p = image->at(x, y);
      p[0] = 0.1f * float(x);
      p[1] = 0.2f * float(y);
      p[2] = 0.05f;
      p[3] = 1.0f;
    }
  }
  return image;
}

class SessionTest : public ::testing::Test {
 protected:
  void open(const std::string& bundle, int threads = 2) {
    SessionOptions options;
    options.threads = threads;
    options.pluginPaths = {std::string(CRACKFX_TEST_PLUGIN_DIR) + "/" + bundle};
    options.standardPaths = false;
    options.ui = &ui;
    ASSERT_TRUE(Session::open(options, &session).ok());
    ASSERT_TRUE(session->findPlugin("", &plugin).ok());
  }
  void createFilter(std::shared_ptr<const Image> sourceImage = plate()) {
    std::string context;
    ASSERT_TRUE(session->chooseContext(*plugin, "", {"Source"}, &context).ok());
    EXPECT_EQ(context, kOfxImageEffectContextFilter);
    host::ProjectSettings project;
    project.width = 5;
    project.height = 4;
    project.lastFrame = 10;
    source = std::move(sourceImage);
    Status status = host::Instance::create(
        *plugin, context, project,
        {{"Source", std::make_shared<host::StillSource>(source, "plate")}}, &instance);
    ASSERT_TRUE(status.ok()) << status.message();
  }
  void set(const std::vector<std::string>& args) {
    std::vector<ParamSetting> settings;
    for (const auto& arg : args) {
      ParamSetting s;
      ASSERT_TRUE(parseSetting(arg, &s).ok());
      settings.push_back(s);
    }
    Status status = applySettings(*instance, settings, 1.0);
    ASSERT_TRUE(status.ok()) << status.message();
  }
  Image render(double time, int tiles = 1) {
    Image out;
    Status status = instance->renderFrame(time, tiles, &out);
    EXPECT_TRUE(status.ok()) << status.message();
    return out;
  }

  RecordingUi ui;
  std::unique_ptr<Session> session;
  host::Plugin* plugin = nullptr;
  std::shared_ptr<const Image> source;
  std::unique_ptr<host::Instance> instance;  // destroyed before the session (declared after)
};

TEST_F(SessionTest, FindsTheOnlyPluginOfTheGivenBundle) {
  open("GainInvert.ofx.bundle");
  EXPECT_EQ(plugin->id(), "org.crackfx.test.GainInvert");
  EXPECT_EQ(plugin->version(), "1.0");
  host::Plugin* other = nullptr;
  Status missing = session->findPlugin("org.crackfx.test.GainInvrt", &other);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("did you mean 'org.crackfx.test.GainInvert'"),
            std::string::npos);
}

TEST_F(SessionTest, GainMultipliesAndInvertInverts) {
  open("GainInvert.ofx.bundle");
  createFilter();
  set({"gain=2"});
  Image out = render(1);
  EXPECT_FALSE(instance->lastFrameWasIdentity());
  EXPECT_FLOAT_EQ(out.at(3, 2)[0], 2.0f * source->at(3, 2)[0]);
  EXPECT_FLOAT_EQ(out.at(3, 2)[1], 2.0f * source->at(3, 2)[1]);
  EXPECT_FLOAT_EQ(out.at(3, 2)[3], 1.0f);
  set({"invert=true"});
  out = render(1);
  EXPECT_FLOAT_EQ(out.at(1, 1)[0], 1.0f - 2.0f * source->at(1, 1)[0]);
  EXPECT_EQ(instance->leakedImages(), 0);
}

TEST_F(SessionTest, IdentityCopiesTheSource) {
  open("GainInvert.ofx.bundle");
  createFilter();
  Image out = render(3);
  EXPECT_TRUE(instance->lastFrameWasIdentity());
  EXPECT_EQ(out.pixels, source->pixels);
}

// A clip whose frames are an alpha alone (a matte file read for a clip that takes Alpha) is
// given as Alpha to a plug-in that takes it, and as R = G = B = A to one that does not.
std::shared_ptr<const Image> alphaPlate() {
  auto image = std::make_shared<Image>(5, 4, 1);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 5; ++x) image->at(x, y)[0] = 0.1f * float(x) + 0.05f * float(y);
  }
  return image;
}

TEST_F(SessionTest, AlphaFramesGoAsAlphaWhereTheClipTakesIt) {
  open("GainInvert.ofx.bundle");  // its Source takes RGBA and Alpha
  createFilter(alphaPlate());
  const host::PropertySet& clip = instance->clip("Source")->props();
  EXPECT_EQ(clip.stringAt(kOfxImageEffectPropComponents), kOfxImageComponentAlpha);
  EXPECT_EQ(clip.stringAt(kOfxImageClipPropUnmappedComponents), kOfxImageComponentAlpha);
  set({"gain=2"});
  Image out = render(1);
  const float v = source->at(3, 2)[0];
  EXPECT_FLOAT_EQ(out.at(3, 2)[0], 2.0f * v);
  EXPECT_FLOAT_EQ(out.at(3, 2)[2], 2.0f * v);
  EXPECT_FLOAT_EQ(out.at(3, 2)[3], v);
  set({"gain=1"});  // an identity: the host copies the alpha into every channel
  out = render(1);
  EXPECT_TRUE(instance->lastFrameWasIdentity());
  for (int c = 0; c < 4; ++c) EXPECT_EQ(out.at(4, 3)[c], source->at(4, 3)[0]) << c;
}

TEST_F(SessionTest, AlphaFramesGoAsRgbaWhereTheClipTakesOnlyRgba) {
  open("Passes.ofx.bundle");  // its Source takes RGBA only
  createFilter(alphaPlate());
  const host::PropertySet& clip = instance->clip("Source")->props();
  EXPECT_EQ(clip.stringAt(kOfxImageEffectPropComponents), kOfxImageComponentRGBA);
  EXPECT_EQ(clip.stringAt(kOfxImageClipPropUnmappedComponents), kOfxImageComponentAlpha);
  render(1);
  EXPECT_EQ(instance->leakedImages(), 0);
}

TEST_F(SessionTest, KeyframesInterpolate) {
  open("GainInvert.ofx.bundle");
  createFilter();
  set({"gain@1=0", "gain@5=4"});
  EXPECT_EQ(render(1).at(4, 0)[0], 0.0f);
  EXPECT_FLOAT_EQ(render(2).at(4, 0)[0], 1.0f * source->at(4, 0)[0]);  // gain 1: identity
  EXPECT_FLOAT_EQ(render(4).at(4, 0)[0], 3.0f * source->at(4, 0)[0]);
  EXPECT_FLOAT_EQ(render(9).at(4, 0)[0], 4.0f * source->at(4, 0)[0]);  // held after the last key
}

TEST_F(SessionTest, TilesAndThreadCountsGiveTheSameBits) {
  open("GainInvert.ofx.bundle", 3);
  createFilter();
  set({"gain=1.7", "invert=1"});
  Image whole = render(1, 1);
  for (int tiles : {2, 3, 4, 100}) {
    Image tiled = render(1, tiles);
    EXPECT_EQ(tiled.pixels, whole.pixels) << tiles << " tiles";
  }
  EXPECT_EQ(instance->lastTiles(), 4);  // at most one strip per row
}

TEST_F(SessionTest, AFailingRenderSaysWhatThePluginSaid) {
  open("GainInvert.ofx.bundle");
  createFilter();
  set({"failAtFrame=2"});
  render(1);
  Image out;
  Status status = instance->renderFrame(2, 1, &out);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("asked to fail at frame 2"), std::string::npos)
      << status.message();
  EXPECT_NE(status.message().find("org.crackfx.test.GainInvert"), std::string::npos);
}

TEST_F(SessionTest, ImagesNeverReleasedAreCountedAndFreed) {
  open("GainInvert.ofx.bundle");
  createFilter();
  set({"leakSource=true"});
  render(1);
  render(2);
  EXPECT_EQ(instance->leakedImages(), 2);
  set({"leakSource=false", "gain=3"});
  render(3);
  EXPECT_EQ(instance->leakedImages(), 2);
}

TEST_F(SessionTest, UnknownParametersSuggestTheClosest) {
  open("GainInvert.ofx.bundle");
  createFilter();
  ParamSetting s;
  parseSetting("gian=2", &s);
  Status status = applySettings(*instance, {s}, 1.0);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("did you mean 'gain'"), std::string::npos) << status.message();
  parseSetting("gain=11", &s);
  status = applySettings(*instance, {s}, 1.0);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("out of range"), std::string::npos);
}

TEST_F(SessionTest, UnknownClipsSuggestTheClosest) {
  open("GainInvert.ofx.bundle");
  std::string context;
  Status status = session->chooseContext(*plugin, "", {"Sorce"}, &context);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("did you mean 'Source'"), std::string::npos) << status.message();
  status = session->chooseContext(*plugin, "generator", {"Source"}, &context);
  EXPECT_FALSE(status.ok());
  EXPECT_TRUE(session->chooseContext(*plugin, "general", {"Source"}, &context).ok());
  EXPECT_EQ(context, kOfxImageEffectContextGeneral);
}

TEST_F(SessionTest, GeneratorFillsTheProjectByDefault) {
  open("Checkerboard.ofx.bundle");
  std::string context;
  ASSERT_TRUE(session->chooseContext(*plugin, "", {}, &context).ok());
  EXPECT_EQ(context, kOfxImageEffectContextGenerator);
  host::ProjectSettings project;
  project.width = 8;
  project.height = 6;
  ASSERT_TRUE(host::Instance::create(*plugin, context, project, {}, &instance).ok());
  set({"size=2", "colour=1,0.5,0.25", "origin=1,0"});
  Image out = render(1);
  ASSERT_EQ(out.width, 8);
  for (float* p = out.pixels.data(); p < out.pixels.data() + out.pixels.size(); p += 4) {
    EXPECT_EQ(p[3], 1.0f);  // the whole project is rendered and opaque
  }
  // Squares of 2 from x = 1: pixel 0 is in square -1 (dark), pixels 1 and 2 in square 0 (lit).
  EXPECT_EQ(out.at(0, 0)[0], 0.0f);
  EXPECT_EQ(out.at(1, 0)[0], 1.0f);
  EXPECT_EQ(out.at(2, 0)[1], 0.5f);
  EXPECT_EQ(out.at(2, 0)[2], 0.25f);
  EXPECT_EQ(out.at(1, 2)[0], 0.0f);  // one square up: dark
  set({"pattern=Ramp"});
  out = render(1);
  EXPECT_FLOAT_EQ(out.at(0, 0)[0], 0.5f / 8.0f);
}

// Pixel aspect ratio 2: canonical x = pixel x * 2 for the project size, normalised defaults,
// the default region of definition and the pixels of a plug-in's own region.
TEST_F(SessionTest, PixelAspectRatioMakesCanonicalCoordinates) {
  open("Checkerboard.ofx.bundle");
  std::string context;
  ASSERT_TRUE(session->chooseContext(*plugin, "", {}, &context).ok());
  host::ProjectSettings project;
  project.width = 8;
  project.height = 4;
  project.pixelAspectRatio = 2.0;
  ASSERT_TRUE(host::Instance::create(*plugin, context, project, {}, &instance).ok());
  EXPECT_EQ(instance->props().doubles(kOfxImageEffectPropProjectSize),
            (std::vector<double>{16.0, 4.0}));
  EXPECT_EQ(instance->props().doubles(kOfxImageEffectPropProjectExtent),
            (std::vector<double>{16.0, 4.0}));
  EXPECT_EQ(instance->props().doubleAt(kOfxImageEffectPropProjectPixelAspectRatio), 2.0);
  EXPECT_EQ(instance->clip("Output")->props().doubleAt(kOfxImagePropPixelAspectRatio), 2.0);
  // The normalised default (0.5, 0.5) is the middle of the canonical project.
  EXPECT_EQ(instance->param("centre")->valueAt(1.0).numbers, (std::vector<double>{8.0, 2.0}));

  // Squares of 4 canonical units are 2 pixels wide: pixels 0-1 lit, 2-3 dark, 4-5 lit.
  set({"size=4"});
  Image out = render(1);
  ASSERT_EQ(out.width, 8);
  for (int x = 0; x < 8; ++x) EXPECT_EQ(out.at(x, 0)[0], (x / 2) % 2 == 0 ? 1.0f : 0.0f) << x;
  // The ramp runs over the canonical project (16 wide): pixel 0's centre is at canonical 1.
  set({"pattern=Ramp"});
  out = render(1);
  EXPECT_FLOAT_EQ(out.at(0, 0)[0], 1.0f / 16.0f);
  EXPECT_FLOAT_EQ(out.at(7, 0)[0], 15.0f / 16.0f);
  // A region of definition up to canonical x 8 is pixels 0-3; the rest stays transparent.
  set({"extent=8"});
  out = render(1);
  for (int x = 0; x < 8; ++x) EXPECT_EQ(out.at(x, 1)[3], x < 4 ? 1.0f : 0.0f) << x;
}

TEST_F(SessionTest, FilterRegionsAreTheSourceInCanonicalCoordinates) {
  open("GainInvert.ofx.bundle");
  std::string context;
  ASSERT_TRUE(session->chooseContext(*plugin, "", {"Source"}, &context).ok());
  host::ProjectSettings project;
  project.width = 5;
  project.height = 4;
  project.pixelAspectRatio = 0.5;
  source = plate();
  ASSERT_TRUE(host::Instance::create(
                  *plugin, context, project,
                  {{"Source", std::make_shared<host::StillSource>(source, "plate", 0.5)}},
                  &instance)
                  .ok());
  host::Clip* clip = instance->clip("Source");
  OfxRectD rod{0, 0, 0, 0};
  ASSERT_EQ(instance->clipRegionOfDefinition(clip, 1.0, &rod), kOfxStatOK);
  EXPECT_EQ(rod.x2, 2.5);  // 5 pixels of aspect 0.5
  EXPECT_EQ(rod.y2, 4.0);
  set({"gain=2"});
  Image out = render(1);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 5; ++x) {
      EXPECT_FLOAT_EQ(out.at(x, y)[0], 2.0f * source->at(x, y)[0]) << x << "," << y;
    }
  }
  host::ProjectSettings bad = project;
  bad.pixelAspectRatio = 0.0;
  std::unique_ptr<host::Instance> other;
  Status status = host::Instance::create(*plugin, context, bad, {}, &other);
  EXPECT_FALSE(status.ok());
}

TEST_F(SessionTest, FramesGoToFilesWithMetadata) {
  open("GainInvert.ofx.bundle");
  createFilter();
  set({"gain=2"});
  char dir[] = "/tmp/crackfx_job_XXXXXX";
  ASSERT_NE(::mkdtemp(dir), nullptr);
  OutputOptions output;
  output.pattern = std::string(dir) + "/f.####.exr";
  int written = 0;
  Status status = renderToFiles(*instance, {1, 2, 3}, output, nullptr, &written);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(written, 3);
  auto meta = frameMetadata(*instance, 2.0);
  EXPECT_EQ(meta[0].first, "crackfx:plugin");
  EXPECT_EQ(meta[0].second, "org.crackfx.test.GainInvert");
  bool sawGain = false;
  for (const auto& [name, value] : meta)
    sawGain = sawGain || (name == "crackfx:param:gain" && value == "2");
  EXPECT_TRUE(sawGain);
  output.pattern = std::string(dir) + "/single.exr";
  status = renderToFiles(*instance, {1, 2}, output, nullptr, &written);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("no frame number"), std::string::npos);
  std::system((std::string("rm -rf ") + dir).c_str());
}

}  // namespace
}  // namespace crackfx::job
