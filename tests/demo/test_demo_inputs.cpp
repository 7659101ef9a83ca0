// Unit tests of the demo's reusable inputs: params.json reads back as the same settings, frame
// lists print as --frames takes them, and a scene's settings put the user's values last.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>

#include "demo_inputs.h"
#include "demo_render.h"
#include "io/colour.h"
#include "io/image_read.h"
#include "job/frame_range.h"
#include "job/params_file.h"
#include "picture_files.h"

namespace crackfx::demo {
namespace {

job::ParamSetting setting(const std::string& name, const std::string& text, bool keyed = false,
                          double frame = 0) {
  job::ParamSetting s;
  s.name = name;
  s.text = text;
  s.keyed = keyed;
  s.frame = frame;
  return s;
}

TEST(DemoInputs, ParamsJsonReadsBackAsTheSameSettings) {
  const std::vector<job::ParamSetting> settings = {setting("objectType", "Hollow"),
                                                   setting("impact1", "true"),
                                                   setting("impact1Position", "442.2,183.6"),
                                                   setting("crackSpeed", "216.0"),
                                                   setting("inkColour", "0.0137,0.0103,0.0116"),
                                                   setting("frontSeed", "7"),
                                                   setting("crackWidth", "1", true, 0),
                                                   setting("crackWidth", "3.5", true, 24),
                                                   setting("label", "a \"quoted\", text")};
  const std::string path = "demo_inputs_test_" + std::to_string(::getpid()) + ".json";
  {
    std::ofstream file(path);
    file << paramsJson(settings);
  }
  std::vector<job::ParamSetting> back;
  ASSERT_TRUE(job::loadParamsFile(path, &back).ok());
  std::remove(path.c_str());
  ASSERT_EQ(back.size(), settings.size());
  for (std::size_t i = 0; i < settings.size(); ++i) {
    SCOPED_TRACE(settings[i].name);
    EXPECT_EQ(back[i].name, settings[i].name);
    EXPECT_EQ(back[i].keyed, settings[i].keyed);
    EXPECT_EQ(back[i].frame, settings[i].frame);
    // Numbers come back in their shortest exact form.
    EXPECT_EQ(std::strtod(back[i].text.c_str(), nullptr),
              std::strtod(settings[i].text.c_str(), nullptr));
    if (std::strtod(settings[i].text.c_str(), nullptr) == 0.0) {
      EXPECT_EQ(back[i].text, settings[i].text);
    }
  }
  EXPECT_EQ(back[2].text, "442.2,183.6");
}

// The demo's EXR inputs (RGBA and 1-channel mattes) hold the samples bit for bit and no time
// stamp, so two demo runs write the same input files.
TEST(DemoInputs, ExrInputsHoldTheSamplesAndNoTimeStamp) {
  DemoImage rgba(3, 2, 4), matte(3, 2, 1);
  for (std::size_t i = 0; i < rgba.pixels.size(); ++i) rgba.pixels[i] = 0.1f * float(i) + 0.013f;
  for (std::size_t i = 0; i < matte.pixels.size(); ++i) matte.pixels[i] = 0.2f * float(i);
  const std::string base = "demo_inputs_test_" + std::to_string(::getpid());
  ASSERT_TRUE(writeDemoImage(base + "_rgba.exr", rgba).ok());
  ASSERT_TRUE(writeDemoImage(base + "_matte.exr", matte).ok());
  std::unique_ptr<io::ColourConfig> colour;
  ASSERT_TRUE(io::ColourConfig::loadDefault("", &colour).ok());
  for (const DemoImage* image : {&rgba, &matte}) {
    const bool isMatte = image == &matte;
    const std::string path = base + (isMatte ? "_matte.exr" : "_rgba.exr");
    std::ifstream in(path, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    EXPECT_EQ(bytes.find("capDate"), std::string::npos) << path;
    io::ReadRequest request;
    request.path = path;
    request.what = "clip Test";
    request.colourSpace = "raw";  // the samples as stored
    request.matte = request.alphaOnly = isMatte;
    io::ReadResult result;
    ASSERT_TRUE(io::readImage(*colour, request, &result).ok()) << path;
    ASSERT_EQ(result.image.channels, image->channels);
    for (int y = 0; y < 2; ++y) {
      for (int x = 0; x < 3; ++x) {
        for (int c = 0; c < image->channels; ++c) {
          EXPECT_EQ(result.image.at(x, y)[c], image->at(x, y)[c]) << path << " " << x << "," << y;
        }
      }
    }
    std::remove(path.c_str());
  }
}

TEST(DemoInputs, FrameListsPrintAsFramesTakesThem) {
  for (const std::vector<int>& frames : std::vector<std::vector<int>>{
           {0, 1, 2, 3}, {20, 74, 108}, {108, 74, 20}, {5}, {0, 1, 2, 10, 11, 40}, {-3, -2, 7}}) {
    std::vector<int> parsed;
    ASSERT_TRUE(job::parseFrameList(frameListText(frames), &parsed).ok()) << frameListText(frames);
    EXPECT_EQ(parsed, frames);
  }
  EXPECT_EQ(frameListText({0, 1, 2, 3, 4}), "0-4");
  EXPECT_EQ(frameListText({20, 74, 108}), "20,74,108");
}

// render.sh runs the crackfx that wrote it when none is on the PATH, $CRACKFX before it, and
// says how to name one when neither exists. A stand-in program records how it was called.
class RenderScript : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = "render_script_test_" + std::to_string(::getpid());
    ASSERT_EQ(::mkdir(dir.c_str(), 0755), 0);
  }
  void TearDown() override { std::system(("rm -rf '" + dir + "'").c_str()); }

  // A program that writes "NAME ARGS..." into DIR/called.
  std::string standIn(const std::string& name) {
    const std::string path = dir + "/" + name;
    std::ofstream(path) << "#!/bin/sh\necho " << name << " \"$@\" > \"$(dirname \"$0\")/called\"\n";
    ::chmod(path.c_str(), 0755);
    return path;
  }
  // Runs render.sh written for `program` with a PATH that holds no crackfx; returns the exit
  // status and what the stand-in recorded (or the script's error output).
  int run(const std::string& program, const std::string& env, std::string* said) {
    DemoScene scene;
    scene.name = "bowl";
    std::ofstream(dir + "/render.sh") << renderScript(scene, {3, 4, 5}, program);
    std::remove((dir + "/called").c_str());
    const int status = std::system(("env -i PATH=/usr/bin:/bin " + env + " sh " + dir +
                                    "/render.sh " + dir + "/out.####.exr 2> " + dir + "/err")
                                       .c_str());
    std::ifstream called(dir + "/called"), err(dir + "/err");
    std::getline(called.good() ? called : err, *said);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string dir;
};

TEST_F(RenderScript, RunsTheProgramThatWroteIt) {
  const std::string writer = standIn("writer");
  std::string said;
  char cwd[4096];
  ASSERT_NE(::getcwd(cwd, sizeof cwd), nullptr);
  ASSERT_EQ(run(std::string(cwd) + "/" + writer, "", &said), 0);
  EXPECT_EQ(said.rfind("writer render --clip Source=", 0), 0u) << said;
  EXPECT_NE(said.find("--frames 3-5 --out " + dir + "/out.####.exr"), std::string::npos) << said;
}

TEST_F(RenderScript, CrackfxEnvironmentComesFirst) {
  const std::string writer = standIn("writer"), chosen = standIn("chosen");
  std::string said;
  ASSERT_EQ(run(writer, "CRACKFX=" + chosen, &said), 0);
  EXPECT_EQ(said.rfind("chosen render ", 0), 0u) << said;
}

TEST_F(RenderScript, WithoutAnyProgramItSaysHowToNameOne) {
  std::string said;
  EXPECT_EQ(run(dir + "/gone/crackfx", "", &said), 127);
  EXPECT_NE(said.find("render.sh: no crackfx: the one that wrote these files (" + dir +
                      "/gone/crackfx) is gone"),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("set CRACKFX=/path/to/crackfx"), std::string::npos) << said;
}

TEST(DemoInputs, UserValuesReplaceTheScenesAndKeysComeLast) {
  DemoScene scene;
  scene.name = "test";
  scene.params = {{"crackSpeed", "216.0"}, {"frontSeed", "7"}};
  const auto settings =
      sceneSettings(scene, {setting("crackSpeed", "226.8"), setting("burst", "0.5"),
                            setting("frontSeed", "9", true, 12)});
  ASSERT_EQ(settings.size(), 4u);
  EXPECT_EQ(settings[0].name, "crackSpeed");
  EXPECT_EQ(settings[0].text, "226.8");
  EXPECT_EQ(settings[1].text, "7");
  EXPECT_EQ(settings[2].name, "burst");
  EXPECT_TRUE(settings[3].keyed);
}

}  // namespace
}  // namespace crackfx::demo
