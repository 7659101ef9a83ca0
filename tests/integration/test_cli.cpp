// The crackfx CLI end to end: describe and render on the raw-C test plug-ins and on
// CrackFX.ofx.bundle; output EXRs checked pixel by pixel; keyframes, tiles, reproducible files,
// bad inputs (exit code and message), and outputs that are complete or absent.
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sched.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <tuple>

#include "cli_runner.h"

namespace crackfx::test {
namespace {

const std::string kPlugins = CRACKFX_TEST_PLUGIN_DIR;
const std::string kGain = kPlugins + "/GainInvert.ofx.bundle";
const std::string kChecker = kPlugins + "/Checkerboard.ofx.bundle";
// Our effect: every test of it fails, never skips, when the build has no bundle.
const std::string kBundle = std::string(CRACKFX_BUNDLE_DIR) + "/CrackFX.ofx.bundle";

double srgbToLinear(int v) {
  double s = v / 255.0;
  return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
}

// Half floats keep 11 significant bits: a relative error of 2^-11 at most.
void expectHalfNear(float actual, double expected, const std::string& where) {
  EXPECT_NEAR(actual, expected, std::fabs(expected) * 0.0005 + 1e-6) << where;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = makeTempDir();
    ASSERT_FALSE(dir.empty());
    // A 6x4 plate whose pixel (x, y from top) has R = 40x, G = 60y, B = 200.
    std::vector<int> plate;
    for (int y = 0; y < 4; ++y) {
      for (int x = 0; x < 6; ++x) plate.insert(plate.end(), {40 * x, 60 * y, 200});
    }
    writePng(dir + "/plate.png", 6, 4, 3, plate);
    ::mkdir((dir + "/out").c_str(), 0755);
  }
  void TearDown() override { removeTree(dir); }

  RunResult run(std::vector<std::string> args) { return runCrackfx(args, dir); }
  RunResult gain(std::vector<std::string> extra) {
    std::vector<std::string> args = {"render", "--plugin", kGain, "--clip", "Source=plate.png"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
  }
  ExrImage exr(const std::string& name) {
    ExrImage image;
    EXPECT_TRUE(readExr(dir + "/" + name, &image)) << name;
    return image;
  }
  std::vector<std::string> outputs() { return listDir(dir + "/out"); }

  std::string dir;
};

// ---- describe ----

TEST_F(CliTest, DescribeListsEveryTestPlugin) {
  RunResult r = run({"describe", kPlugins});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("org.crackfx.test.GainInvert  1.0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("context Filter"), std::string::npos);
  EXPECT_NE(r.out.find("param gain  double  \"Gain\"  default 1  range [0, 10]"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("org.crackfx.test.Checkerboard"), std::string::npos);
  EXPECT_NE(r.out.find("options: 0=Checker, 1=Ramp"), std::string::npos) << r.out;
}

TEST_F(CliTest, DescribeJsonIsMachineReadable) {
  RunResult r = run({"describe", "--plugin", kChecker, "org.crackfx.test.Checkerboard", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto root = nlohmann::ordered_json::parse(r.out);  // throws (fails) when invalid
  const auto& plugin = root.at("plugins").at(0);
  EXPECT_EQ(plugin.at("id"), "org.crackfx.test.Checkerboard");
  const auto& generator = plugin.at("contexts").at(0);
  EXPECT_EQ(generator.at("name"), "Generator");
  const auto& params = generator.at("params");
  ASSERT_EQ(params.size(), 6u);
  std::vector<std::string> names, types;
  for (const auto& p : params) {
    names.push_back(p.at("name"));
    types.push_back(p.at("type"));
  }
  EXPECT_EQ(names,
            (std::vector<std::string>{"pattern", "size", "origin", "extent", "centre", "colour"}));
  EXPECT_EQ(types, (std::vector<std::string>{"choice", "double", "2D double", "double", "2D double",
                                             "RGB colour"}));
}

TEST_F(CliTest, DescribeFindsOurBundleNextToTheExecutable) {
  ASSERT_TRUE(exists(kBundle)) << "no " << kBundle << ": build the CrackFX target";
  RunResult r = run({"describe"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("org.crackfx.CartoonCrackShatter"), std::string::npos) << r.out;
}

TEST_F(CliTest, PluginsAreFoundOnOfxPluginPath) {
  RunResult r = runCrackfx({"describe", "org.crackfx.test.Checkerboard"}, dir,
                           {"OFX_PLUGIN_PATH=/nonexistent:" + kPlugins});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("org.crackfx.test.Checkerboard  1.0"), std::string::npos) << r.out;
  r = run({"describe", "org.crackfx.test.Checkerboard"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("no OFX plug-in with identifier 'org.crackfx.test.Checkerboard'"),
            std::string::npos)
      << r.err;
}

// A plug-in written for an image effect API version this host does not run is skipped with a
// note, never loaded: describe does not list it and render --plugin without --effect picks the
// bundle's other effect.
TEST_F(CliTest, PluginsOfAnotherApiVersionAreSkippedWithANote) {
  const std::string bundle = kPlugins + "/ApiVersions.ofx.bundle";
  const std::string note = "skipped plug-in org.crackfx.test.FutureApi of '" + bundle +
                           "': it is written for OFX image effect API version 2, and this host "
                           "runs version 1";
  RunResult r = run({"describe", bundle});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("org.crackfx.test.Grey"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("FutureApi"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find(note), std::string::npos) << r.err;
  r = run({"render", "--plugin", bundle, "--size", "4x2", "--float", "--verbose", "--out",
           "out/g.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find(note), std::string::npos) << r.err;
  EXPECT_EQ(exr("out/g.exr").at(3, 1)[0], 0.25f);
  r = run({"render", "--plugin", bundle, "--effect", "org.crackfx.test.FutureApi", "--out",
           "out/f.exr"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("no OFX plug-in with identifier 'org.crackfx.test.FutureApi'"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("also: " + note), std::string::npos) << r.err;
  EXPECT_FALSE(exists(dir + "/out/f.exr"));
}

// The same bundle in two folders of the search path: the first found renders, describe lists
// it once and names both copies, render --verbose says which copy renders.
TEST_F(CliTest, OfTwoCopiesOfABundleTheFirstFoundWins) {
  for (const char* folder : {"first", "second"}) {
    ASSERT_EQ(std::system(("mkdir -p '" + dir + "/" + folder + "' && cp -r '" + kGain + "' '" +
                           dir + "/" + folder + "/'")
                              .c_str()),
              0);
  }
  const std::string first = dir + "/first/GainInvert.ofx.bundle";
  const std::string second = dir + "/second/GainInvert.ofx.bundle";
  const std::vector<std::string> env = {"OFX_PLUGIN_PATH=" + dir + "/first:" + dir + "/second"};
  RunResult r = runCrackfx({"describe"}, dir, env);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::size_t at = r.out.find("org.crackfx.test.GainInvert");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("org.crackfx.test.GainInvert", at + 1), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(first), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find(second), std::string::npos) << r.out;
  const std::string note = "org.crackfx.test.GainInvert: the copy in '" + first +
                           "' is used (the first found on the search path); the one in '" + second +
                           "' is ignored";
  EXPECT_NE(r.err.find(note), std::string::npos) << r.err;
  r = runCrackfx({"render", "--effect", "org.crackfx.test.GainInvert", "--clip", "Source=plate.png",
                  "--verbose", "--out", "out/x.exr"},
                 dir, env);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("rendering org.crackfx.test.GainInvert 1.0 from '" + first + "'"),
            std::string::npos)
      << r.err;
}

// describe PATH fails as render --plugin PATH does when the path is no bundle.
TEST_F(CliTest, DescribeOfABadPathSaysWhatRenderSays) {
  const std::string binary = kGain + "/Contents/Linux-x86-64/GainInvert.ofx";
  for (const std::string& path : {dir + "/missing/Foo.ofx.bundle", binary}) {
    RunResult described = run({"describe", path});
    RunResult rendered = run({"render", "--plugin", path, "--out", "out/x.exr"});
    EXPECT_EQ(described.exitCode, 1) << described.err;
    EXPECT_EQ(rendered.exitCode, 1) << rendered.err;
    EXPECT_EQ(described.err, rendered.err) << path;
    EXPECT_NE(described.err.find("plug-in path '" + path + "'"), std::string::npos)
        << described.err;
  }
  EXPECT_NE(run({"describe", binary}).err.find("is a plug-in binary, not its bundle"),
            std::string::npos);
}

// ---- render: pixels ----

TEST_F(CliTest, FilterOutputMatchesTheFormulaPixelByPixel) {
  RunResult r = gain({"--set", "gain=0.5", "--out", "out/g.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ExrImage image = exr("out/g.exr");
  ASSERT_EQ(image.width, 6);
  ASSERT_EQ(image.height, 4);
  EXPECT_EQ(image.pixelType, "half");
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 6; ++x) {
      const float* p = image.at(x, y);
      std::string where = "x " + std::to_string(x) + " y " + std::to_string(y);
      expectHalfNear(p[0], 0.5 * srgbToLinear(40 * x), where);
      expectHalfNear(p[1], 0.5 * srgbToLinear(60 * y), where);
      expectHalfNear(p[2], 0.5 * srgbToLinear(200), where);
      EXPECT_EQ(p[3], 1.0f) << where;
    }
  }
}

TEST_F(CliTest, FloatOutputIsExactAndIdentityCopiesTheInput) {
  RunResult r = gain({"--float", "--out", "out/id.exr"});  // gain 1: the plug-in says identity
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ExrImage image = exr("out/id.exr");
  EXPECT_EQ(image.pixelType, "float");
  EXPECT_NEAR(image.at(5, 3)[0], srgbToLinear(200), 2e-5);
  EXPECT_NEAR(image.at(5, 3)[1], srgbToLinear(180), 2e-5);
}

TEST_F(CliTest, GeneratorDrawsTheProjectWithItsParameters) {
  RunResult r = run({"render", "--plugin", kChecker, "--size", "8x6", "--set", "size=2", "--set",
                     "origin=1,0", "--set", "colour=1,0.5,0.25", "--out", "out/c.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ExrImage image = exr("out/c.exr");
  ASSERT_EQ(image.width, 8);
  ASSERT_EQ(image.height, 6);
  // Canonical y is up: the bottom file row (y from top 5) is canonical row 0.
  for (int x = 0; x < 8; ++x) {
    for (int row = 0; row < 6; ++row) {
      bool lit = ((int(std::floor((x + 0.5 - 1.0) / 2.0)) + row / 2) & 1) == 0;
      const float* p = image.at(x, 5 - row);
      EXPECT_EQ(p[0], lit ? 1.0f : 0.0f) << x << "," << row;
      EXPECT_EQ(p[2], lit ? 0.25f : 0.0f) << x << "," << row;
      EXPECT_EQ(p[3], 1.0f);
    }
  }
}

TEST_F(CliTest, ChoicesTakeLabelOrIndex) {
  ASSERT_EQ(run({"render", "--plugin", kChecker, "--size", "8x4", "--set", "pattern=Ramp", "--out",
                 "out/label.exr"})
                .exitCode,
            0);
  ASSERT_EQ(run({"render", "--plugin", kChecker, "--size", "8x4", "--set", "pattern=1", "--out",
                 "out/index.exr"})
                .exitCode,
            0);
  EXPECT_EQ(readFile(dir + "/out/label.exr"), readFile(dir + "/out/index.exr"));
  EXPECT_NEAR(exr("out/label.exr").at(3, 0)[0], 3.5 / 8.0, 1e-3);
}

TEST_F(CliTest, OcioEnvironmentChoosesTheConfig) {
  // A config in which "sRGB" is data: the plate is then read without conversion.
  std::ofstream(dir + "/raw.ocio")
      << "ocio_profile_version: 2\n"
         "roles: {default: sRGB, scene_linear: sRGB, data: sRGB}\n"
         "file_rules:\n  - !<Rule> {name: Default, colorspace: default}\n"
         "displays: {d: [!<View> {name: v, colorspace: sRGB}]}\n"
         "colorspaces:\n  - !<ColorSpace> {name: sRGB, isdata: true}\n";
  RunResult r = runCrackfx({"render", "--plugin", kGain, "--clip", "Source=plate.png", "--float",
                            "--out", "out/raw.exr"},
                           dir, {"OCIO=" + dir + "/raw.ocio"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NEAR(exr("out/raw.exr").at(5, 0)[0], 200 / 255.0, 1e-6);
  r = runCrackfx({"render", "--plugin", kGain, "--clip", "Source=plate.png", "--out", "out/x.exr"},
                 dir, {"OCIO=" + dir + "/missing.ocio"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("cannot use the OpenColorIO config"), std::string::npos) << r.err;
}

TEST_F(CliTest, ImageSequencesAreReadFramePerFrame) {
  for (int frame = 1; frame <= 3; ++frame) {
    char name[64];
    std::snprintf(name, sizeof name, "/seq.%04d.png", frame);
    writePng(dir + name, 2, 2, 3, std::vector<int>(12, 50 * frame));
  }
  RunResult r =
      gain({"--frames", "1-3", "--float", "--out", "out/s.####.exr"});  // Source=plate.png
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = run({"render", "--plugin", kGain, "--clip", "Source=seq.####.png", "--set", "gain=2",
           "--frames", "1-3", "--float", "--out", "out/q.####.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (int frame = 1; frame <= 3; ++frame) {
    char name[64];
    std::snprintf(name, sizeof name, "out/q.%04d.exr", frame);
    EXPECT_NEAR(exr(name).at(1, 1)[0], 2.0 * srgbToLinear(50 * frame), 1e-5) << name;
  }
  r = run({"render", "--plugin", kGain, "--clip", "Source=seq.####.png", "--set", "gain=2",
           "--frames", "2-4", "--out", "out/m.####.exr"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("seq.0004.png"), std::string::npos) << r.err;
  EXPECT_EQ(listDir(dir + "/out").size(), 6u + 2u);  // s.* and q.*, then m.0002 and m.0003 only
}

// ---- keyframes ----

TEST_F(CliTest, KeyframesInterpolateNumbersAndStepBooleans) {
  RunResult r = gain({"--set", "gain@1=0", "--set", "gain@5=2", "--set", "invert@1=false", "--set",
                      "invert@4=true", "--frames", "1-5", "--float", "--out", "out/k.####.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(outputs(), (std::vector<std::string>{"k.0001.exr", "k.0002.exr", "k.0003.exr",
                                                 "k.0004.exr", "k.0005.exr"}));
  double source = srgbToLinear(200);  // blue channel everywhere
  for (int frame = 1; frame <= 5; ++frame) {
    double g = 0.5 * (frame - 1);
    bool invert = frame >= 4;
    double expected = invert ? 1.0 - g * source : g * source;
    char name[32];
    std::snprintf(name, sizeof name, "out/k.%04d.exr", frame);
    EXPECT_NEAR(exr(name).at(2, 2)[2], expected, 1e-6) << "frame " << frame;
  }
  std::string gainAt3;
  ExrImage image;
  ASSERT_TRUE(readExr(dir + "/out/k.0003.exr", &image, &gainAt3, "crackfx:param:gain"));
  EXPECT_EQ(gainAt3, "1");  // every parameter's value at that frame is in the metadata
}

// Checkerboard's "pattern" choice does not say it animates: by the specification it does not.
TEST_F(CliTest, ChoicesThatDoNotSayTheyAnimateRefuseKeys) {
  RunResult r = run({"render", "--plugin", kChecker, "--size", "4x4", "--set", "pattern@1=Checker",
                     "--set", "pattern@3=Ramp", "--frames", "1-3", "--out", "out/p.####.exr"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("parameter pattern of org.crackfx.test.Checkerboard does not animate"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(outputs().empty());
}

TEST_F(CliTest, ParamsFileMatchesTheSameSettingsOnTheCommandLine) {
  std::ofstream(dir + "/params.json")
      << "{\n  \"size\": {\"1\": 2, \"3\": 6},\n  \"pattern\": \"Checker\",\n"
         "  \"origin\": [1, 2],\n  \"colour\": [0.5, 1, 0.25]\n}\n";
  RunResult a = run({"render", "--plugin", kChecker, "--size", "16x8", "--params", "params.json",
                     "--frames", "1-3", "--out", "out/a.####.exr"});
  ASSERT_EQ(a.exitCode, 0) << a.err;
  RunResult b = run({"render", "--plugin", kChecker, "--size", "16x8", "--set", "size@1=2", "--set",
                     "size@3=6", "--set", "pattern=0", "--set", "origin=1,2", "--set",
                     "colour=0.5,1,0.25", "--frames", "1-3", "--out", "out/b.####.exr"});
  ASSERT_EQ(b.exitCode, 0) << b.err;
  for (const char* frame : {"0001", "0002", "0003"}) {
    EXPECT_EQ(readFile(dir + "/out/a." + frame + ".exr"),
              readFile(dir + "/out/b." + frame + ".exr"))
        << frame;
  }
  // Frame 2 is halfway: squares of 4 from (1, 2). Canonical (4, 2) is in square (0, 0), lit;
  // (0, 2) in square (-1, 0) and (4, 6) in square (0, 1) are dark. Squares of 2 or 6 differ.
  ExrImage image = exr("out/a.0002.exr");
  EXPECT_EQ(image.at(4, 7 - 2)[1], 1.0f);
  EXPECT_EQ(image.at(0, 7 - 2)[1], 0.0f);
  EXPECT_EQ(image.at(4, 7 - 6)[1], 0.0f);
}

// ---- pixel aspect ratio ----

// Writes a linear RGB EXR whose every pixel is `value`, with a pixel aspect ratio.
void writeFlatExr(const std::string& path, int width, int height, float value, float par) {
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::FLOAT);
  spec.attribute("PixelAspectRatio", par);
  std::vector<float> values(std::size_t(width) * height * 3, value);
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out && out->open(path, spec));
  out->write_image(OIIO::TypeDesc::FLOAT, values.data());
  out->close();
}

float fileParOf(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  return in ? in->spec().get_float_attribute("PixelAspectRatio", -1.0f) : -2.0f;
}

TEST_F(CliTest, PixelAspectRatioComesFromTheSourceFileOrPar) {
  writeFlatExr(dir + "/wide.exr", 6, 4, 0.25f, 2.0f);
  RunResult r = run({"render", "--plugin", kGain, "--clip", "Source=wide.exr", "--set", "gain=2",
                     "--float", "--out", "out/w.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(fileParOf(dir + "/out/w.exr"), 2.0f);
  ExrImage image = exr("out/w.exr");
  EXPECT_EQ(image.width, 6);  // pixels, not canonical units
  EXPECT_EQ(image.at(5, 3)[0], 0.5f);
  r = run({"render", "--plugin", kGain, "--clip", "Source=wide.exr", "--par", "0.5", "--out",
           "out/n.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(fileParOf(dir + "/out/n.exr"), 0.5f);
  r = run({"render", "--plugin", kGain, "--clip", "Source=plate.png", "--out", "out/p.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(fileParOf(dir + "/out/p.exr"), 1.0f);
  r = run({"render", "--plugin", kGain, "--clip", "Source=plate.png", "--par", "0", "--out",
           "out/z.exr"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("--par '0' must be a number from 0.01 to 100"), std::string::npos) << r.err;
}

// A generator's squares are in canonical units: with --par 2 a square of 4 is 2 pixels wide.
TEST_F(CliTest, ParMakesGeneratorsDrawInCanonicalUnits) {
  RunResult r = run({"render", "--plugin", kChecker, "--size", "8x2", "--par", "2", "--set",
                     "size=4", "--out", "out/c.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ExrImage image = exr("out/c.exr");
  ASSERT_EQ(image.width, 8);
  for (int x = 0; x < 8; ++x) EXPECT_EQ(image.at(x, 1)[1], (x / 2) % 2 == 0 ? 1.0f : 0.0f) << x;
  EXPECT_EQ(fileParOf(dir + "/out/c.exr"), 2.0f);
}

TEST_F(CliTest, TheCompressionIsChosenByNameAndZipByDefault) {
  auto compressionOf = [&](const std::string& name) {
    return Imf::InputFile((dir + "/out/" + name).c_str()).header().compression();
  };
  ASSERT_EQ(gain({"--set", "gain=2", "--out", "out/zip.exr"}).exitCode, 0);
  EXPECT_EQ(compressionOf("zip.exr"), Imf::ZIP_COMPRESSION);
  RunResult r = gain({"--set", "gain=2", "--compression", "piz", "--out", "out/piz.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(compressionOf("piz.exr"), Imf::PIZ_COMPRESSION);
  ExrImage zip, piz;
  ASSERT_TRUE(readExr(dir + "/out/zip.exr", &zip));
  ASSERT_TRUE(readExr(dir + "/out/piz.exr", &piz));
  EXPECT_EQ(piz.rgba, zip.rgba);  // lossless: the same samples
  r = gain({"--compression", "lzma", "--out", "out/bad.exr"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("--compression 'lzma' is not an EXR compression; use none, rle, zips, zip, "
                       "piz, dwaa, dwab"),
            std::string::npos)
      << r.err;
}

// ---- passes ----

const std::string kPasses = kPlugins + "/Passes.ofx.bundle";
const std::vector<std::string> kPassLabels = {"Beauty",      "Fragments", "Shadow", "Crack Matte",
                                              "Fragment ID", "Depth",     "Motion", "Edge Glow"};

// The channels OpenEXR itself lists (its header keeps them sorted by name), with their types.
std::vector<std::string> exrHeaderChannels(const std::string& path) {
  std::vector<std::string> out;
  Imf::InputFile file(path.c_str());
  for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
    out.push_back(std::string(it.name()) + (it.channel().type == Imf::FLOAT ? ":float" : ":half"));
  }
  return out;
}

class PassesTest : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    // A 6x4 float source with distinct values everywhere.
    OIIO::ImageSpec spec(6, 4, 4, OIIO::TypeDesc::FLOAT);
    std::vector<float> values;
    for (int i = 0; i < 24; ++i) {
      values.insert(values.end(), {0.01f * i, 0.5f - 0.013f * i, 0.3f + 0.007f * i, 1.0f});
    }
    auto out = OIIO::ImageOutput::create(dir + "/src.exr");
    ASSERT_TRUE(out && out->open(dir + "/src.exr", spec));
    out->write_image(OIIO::TypeDesc::FLOAT, values.data());
    out->close();
  }
  RunResult passes(std::vector<std::string> extra) {
    std::vector<std::string> args = {"render", "--plugin", kPasses, "--clip", "Source=src.exr"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
  }
  // The single-output render of option `label` at `frame` (float or half); frames 1 and 2 are
  // rendered at the first call.
  ExrImage single(const std::string& label, int frame, bool floatPixels) {
    std::string name = "single/" + std::string(floatPixels ? "f" : "h") + label;
    for (char& c : name) c = c == ' ' ? '_' : c;
    if (!exists(dir + "/" + name + ".0001.exr")) {
      ::mkdir((dir + "/single").c_str(), 0755);
      std::vector<std::string> args = {"--set", "output=" + label, "--frames",
                                       "1-2",   "--out",           name + ".####.exr"};
      if (floatPixels) args.push_back("--float");
      RunResult r = passes(args);
      EXPECT_EQ(r.exitCode, 0) << r.err;
    }
    return exr(name + ".000" + std::to_string(frame) + ".exr");
  }
};

// Each pass's channels are the single-output render's, bit for bit, half and float; depth and
// motion are 32-bit float even in a half file and equal the float render.
TEST_F(PassesTest, EveryPassIsItsSingleOutputRenderBitForBit) {
  struct Expect {
    std::string label, channel;
    int component;
    bool alwaysFloat;
  };
  std::vector<Expect> expected = {
      {"Beauty", "R", 0, false},
      {"Beauty", "G", 1, false},
      {"Beauty", "B", 2, false},
      {"Beauty", "A", 3, false},
      {"Fragments", "fragments.R", 0, false},
      {"Fragments", "fragments.G", 1, false},
      {"Fragments", "fragments.B", 2, false},
      {"Fragments", "fragments.A", 3, false},
      {"Shadow", "shadow.Y", 0, false},
      {"Crack Matte", "crack.A", 3, false},
      {"Fragment ID", "id.R", 0, false},
      {"Fragment ID", "id.G", 1, false},
      {"Fragment ID", "id.B", 2, false},
      {"Fragment ID", "id.A", 3, false},
      {"Depth", "Z", 0, true},
      {"Depth", "piece.id", 1, true},
      {"Motion", "motion.X", 0, true},
      {"Motion", "motion.Y", 1, true},
      {"Edge Glow", "edgeglow.R", 0, false},
      {"Edge Glow", "edgeglow.G", 1, false},
      {"Edge Glow", "edgeglow.B", 2, false},
      {"Edge Glow", "edgeglow.A", 3, false},
  };
  for (bool floatPixels : {false, true}) {
    std::vector<std::string> args = {"--passes", "--frames", "1-2", "--out", "out/l.####.exr"};
    if (floatPixels) args.push_back("--float");
    RunResult r = passes(args);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (int frame : {1, 2}) {
      std::string path = dir + "/out/l.000" + std::to_string(frame) + ".exr";
      ExrChannels file;
      ASSERT_TRUE(readExrChannels(path, &file)) << path;
      ASSERT_EQ(file.width, 6);
      ASSERT_EQ(file.names.size(), expected.size());
      std::map<std::string, ExrImage> singles;
      for (const auto& e : expected) {
        std::string key = e.label + (floatPixels || e.alwaysFloat ? "f" : "h");
        if (!singles.count(key))
          singles[key] = single(e.label, frame, floatPixels || e.alwaysFloat);
        const ExrImage& one = singles[key];
        EXPECT_EQ(file.types.at(e.channel), floatPixels || e.alwaysFloat ? "float" : "half")
            << e.channel;
        for (int y = 0; y < 4; ++y) {
          for (int x = 0; x < 6; ++x) {
            ASSERT_EQ(file.at(e.channel, x, y), one.at(x, y)[e.component])
                << e.channel << " at " << x << "," << y << " frame " << frame;
          }
        }
      }
    }
  }
  // Depth needs the float: 1000.123 + x + ... is not a half.
  ExrChannels file;
  ASSERT_TRUE(readExrChannels(dir + "/out/l.0002.exr", &file));
  EXPECT_FLOAT_EQ(file.at("Z", 1, 3), float(1000.123 + 1 + 0.001 * 0 + 2));
}

// --layers, the option's older name, renders the same file; both at once is refused.
TEST_F(PassesTest, LayersIsTheOlderNameOfPasses) {
  ASSERT_EQ(passes({"--passes", "output=Beauty,Shadow", "--out", "out/p.exr"}).exitCode, 0);
  ASSERT_EQ(passes({"--layers", "output=Beauty,Shadow", "--out", "out/l.exr"}).exitCode, 0);
  EXPECT_EQ(readFile(dir + "/out/p.exr"), readFile(dir + "/out/l.exr"));
  const RunResult both = passes({"--passes", "--layers", "--out", "out/b.exr"});
  EXPECT_NE(both.exitCode, 0);
  EXPECT_NE(both.err.find("--passes and --layers are one option"), std::string::npos) << both.err;
  EXPECT_FALSE(exists(dir + "/out/b.exr"));
}

TEST_F(PassesTest, TheFileListsItsChannelsSortedWithDeterministicMetadata) {
  ASSERT_EQ(passes({"--passes", "--out", "out/a.exr"}).exitCode, 0);
  ASSERT_EQ(passes({"--passes", "--threads", "1", "--tiles", "3", "--out", "out/b.exr"}).exitCode,
            0);
  EXPECT_EQ(readFile(dir + "/out/a.exr"), readFile(dir + "/out/b.exr"));
  EXPECT_EQ(outputs(), (std::vector<std::string>{"a.exr", "b.exr"}));  // no temporary files
  EXPECT_EQ(exrHeaderChannels(dir + "/out/a.exr"),
            (std::vector<std::string>{
                "A:half",           "B:half",           "G:half",           "R:half",
                "Z:float",          "crack.A:half",     "edgeglow.A:half",  "edgeglow.B:half",
                "edgeglow.G:half",  "edgeglow.R:half",  "fragments.A:half", "fragments.B:half",
                "fragments.G:half", "fragments.R:half", "id.A:half",        "id.B:half",
                "id.G:half",        "id.R:half",        "motion.X:float",   "motion.Y:float",
                "piece.id:float",   "shadow.Y:half"}));
  auto in = OIIO::ImageInput::open(dir + "/out/a.exr");
  ASSERT_TRUE(in);
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.get_string_attribute("compression"), "zip");
  EXPECT_EQ(spec.get_string_attribute("crackfx:plugin"), "org.crackfx.test.Passes");
  EXPECT_EQ(spec.get_string_attribute("crackfx:param:look"), "Warm");
  EXPECT_EQ(spec.find_attribute("crackfx:param:output"), nullptr);  // one value per pass
  EXPECT_EQ(spec.get_string_attribute("crackfx:layers"),
            "output: Beauty=R,G,B,A; Fragments=fragments.R,fragments.G,fragments.B,fragments.A; "
            "Shadow=shadow.Y; Crack Matte=crack.A; Fragment ID=id.R,id.G,id.B,id.A; "
            "Depth=Z,piece.id; Motion=motion.X,motion.Y; "
            "Edge Glow=edgeglow.R,edgeglow.G,edgeglow.B,edgeglow.A");
  EXPECT_EQ(spec.get_int_attribute("crackfx:frame"), 1);
}

TEST_F(PassesTest, SomeOptionsOrAnotherChoiceParameter) {
  // Typed out of order, rendered and listed in option order.
  RunResult r = passes({"--passes", "output=Shadow,0", "--out", "out/s.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(exrHeaderChannels(dir + "/out/s.exr"),
            (std::vector<std::string>{"A:half", "B:half", "G:half", "R:half", "shadow.Y:half"}));
  // Without Beauty, known labels keep their names and the first other label is R,G,B,A.
  r = passes({"--passes=output=Depth,Edge Glow", "--out", "out/d.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(exrHeaderChannels(dir + "/out/d.exr"),
            (std::vector<std::string>{"A:half", "B:half", "G:half", "R:half", "Z:float",
                                      "piece.id:float"}));
  // Another choice: Warm is R,G,B,A, "Cool Blue" coolblue.*, both of the Beauty output.
  r = passes({"--passes", "look", "--set", "output=Beauty", "--float", "--out", "out/k.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ExrChannels file;
  ASSERT_TRUE(readExrChannels(dir + "/out/k.exr", &file));
  EXPECT_EQ(
      exrHeaderChannels(dir + "/out/k.exr"),
      (std::vector<std::string>{"A:float", "B:float", "G:float", "R:float", "coolblue.A:float",
                                "coolblue.B:float", "coolblue.G:float", "coolblue.R:float"}));
  ASSERT_EQ(passes({"--set", "look=Cool Blue", "--float", "--out", "out/cool.exr"}).exitCode, 0);
  ExrImage cool = exr("out/cool.exr");
  EXPECT_EQ(file.at("coolblue.B", 2, 1), cool.at(2, 1)[2]);
  EXPECT_NE(file.at("B", 2, 1), cool.at(2, 1)[2]);
}

TEST_F(PassesTest, BadPassRequestsFailClearlyAndWriteNothing) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  std::vector<Case> cases = {
      {{"--passes", "outpt"}, "has no parameter 'outpt'; did you mean 'output'?"},
      {{"--passes", "amount"},
       "parameter amount of org.crackfx.test.Passes is a double, not a "
       "choice; name a choice parameter (output, look)"},
      {{"--passes", "output=Beauty,Shadw"}, "'Shadw' is not an option of parameter output"},
      {{"--passes", "output=Shadow,2"}, "option 'Shadow' is given twice"},
      {{"--passes", "output=Beauty,"}, "has an empty option"},
      {{"--passes", "=Beauty"}, "names no parameter"},
      {{"--passes", "--set", "output=Depth"}, "do not also set it (--set output=Depth)"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = c.args;
    args.insert(args.end(), {"--out", "out/x.exr"});
    RunResult r = passes(args);
    EXPECT_EQ(r.exitCode, 1) << c.message;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one line
  }
  // An effect without an "output" parameter: --passes says which choices it has.
  RunResult r = gain({"--passes", "--out", "out/x.exr"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("org.crackfx.test.GainInvert has no parameter 'output'"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("it has none"), std::string::npos) << r.err;
  EXPECT_TRUE(outputs().empty());
}

TEST_F(PassesTest, HelpDocumentsTheChannelNames) {
  RunResult r = run({"render", "--help"});
  ASSERT_EQ(r.exitCode, 0);
  for (const char* text :
       {"--passes [PARAM[=OPTIONS]]", "Shadow shadow.Y", "Depth Z, piece.id (red, green)",
        "Crack Matte crack.A (alpha)", "motion.X,Y"}) {
    EXPECT_NE(r.out.find(text), std::string::npos) << text;
  }
}

// ---- determinism ----

TEST_F(CliTest, TilesThreadsAndReRendersGiveIdenticalFiles) {
  ASSERT_EQ(gain({"--set", "gain=1.3", "--set", "invert=1", "--frames", "1-2", "--threads", "1",
                  "--out", "out/whole.####.exr"})
                .exitCode,
            0);
  ASSERT_EQ(gain({"--set", "gain=1.3", "--set", "invert=1", "--frames", "1-2", "--threads", "3",
                  "--tiles", "3", "--out", "out/tiles.####.exr"})
                .exitCode,
            0);
  ASSERT_EQ(gain({"--set", "gain=1.3", "--set", "invert=1", "--frames", "1-2", "--out",
                  "out/again.####.exr"})
                .exitCode,
            0);
  for (const char* frame : {"0001", "0002"}) {
    std::string whole = readFile(dir + "/out/whole." + std::string(frame) + ".exr");
    ASSERT_FALSE(whole.empty());
    EXPECT_EQ(whole, readFile(dir + "/out/tiles." + std::string(frame) + ".exr")) << frame;
    EXPECT_EQ(whole, readFile(dir + "/out/again." + std::string(frame) + ".exr")) << frame;
  }
}

// Checkerboard leaves frame threading to the host (one Render per thread on its own rows).
TEST_F(CliTest, HostFrameThreadingGivesTheSameFileAsOneThread) {
  std::vector<std::string> common = {"render", "--plugin", kChecker, "--size",        "37x23",
                                     "--set",  "size=3",   "--set",  "origin=0.5,1.5"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = common;
    args.insert(args.end(), extra.begin(), extra.end());
    RunResult r = run(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
  };
  with({"--threads", "1", "--out", "out/one.exr"});
  with({"--threads", "4", "--out", "out/four.exr"});
  with({"--threads", "3", "--tiles", "5", "--out", "out/tiles.exr"});
  std::string one = readFile(dir + "/out/one.exr");
  ASSERT_FALSE(one.empty());
  EXPECT_EQ(one, readFile(dir + "/out/four.exr"));
  EXPECT_EQ(one, readFile(dir + "/out/tiles.exr"));
}

// ---- our effect ----

class CrackfxBundleTest : public CliTest {
 protected:
  void SetUp() override {
    ASSERT_TRUE(exists(kBundle)) << "no " << kBundle << ": build the CrackFX target";
    CliTest::SetUp();
    // A 32x24 plate with an object in the middle: the front and back mattes cover it.
    std::vector<int> plate, front, back;
    for (int y = 0; y < 24; ++y) {
      for (int x = 0; x < 32; ++x) {
        bool inside = x >= 8 && x < 24 && y >= 6 && y < 18;
        plate.insert(plate.end(), {inside ? 220 : 30, inside ? 120 : 90, inside ? 40 : 160});
        front.push_back(inside && x < 16 ? 255 : 0);
        back.push_back(inside && x >= 16 ? 255 : 0);
      }
    }
    writePng(dir + "/plate.png", 32, 24, 3, plate);
    writePng(dir + "/fh.png", 32, 24, 1, front);
    writePng(dir + "/bh.png", 32, 24, 1, back);
  }
  // big.png, 128x96, with an object that bigmatte.png covers: large enough for cracks.
  void writeBigObject() {
    std::vector<int> plate, matte;
    for (int y = 0; y < 96; ++y) {
      for (int x = 0; x < 128; ++x) {
        bool inside = x >= 24 && x < 104 && y >= 16 && y < 80;
        plate.insert(plate.end(), {inside ? 240 : 80, inside ? 200 : 140, inside ? 60 : 200});
        matte.push_back(inside ? 255 : 0);
      }
    }
    writePng(dir + "/big.png", 128, 96, 3, plate);
    writePng(dir + "/bigmatte.png", 128, 96, 1, matte);
  }
  // `crackfx render` of the big object's frames, then `extra`.
  static std::vector<std::string> renderBigObject(const std::string& frames,
                                                  const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"render",
                                     "--clip",
                                     "Source=big.png",
                                     "--clip",
                                     "FrontMatte=bigmatte.png",
                                     "--clip",
                                     "BackMatte=bigmatte.png",
                                     "--frames",
                                     frames};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }
};

TEST_F(CrackfxBundleTest, DescribesOurEffect) {
  RunResult r = run({"describe", "org.crackfx.CartoonCrackShatter"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("clip FrontMatte"), std::string::npos) << r.out;
}

// Before any crack has started the output is the plate (design.md): the impact is put far in
// the future so that frame 1 is before it whatever the crack defaults are.
TEST_F(CrackfxBundleTest, PassesThePlateThroughBeforeAnyCrack) {
  RunResult r =
      run({"render", "--clip", "Source=plate.png", "--clip", "FrontMatte=fh.png", "--clip",
           "BackMatte=bh.png", "--set", "impact1Start=100", "--out", "out/f.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ExrImage image = exr("out/f.exr");
  ASSERT_EQ(image.width, 32);
  for (int y = 0; y < 24; y += 5) {  // rows top first in both files
    for (int x = 0; x < 32; x += 3) {
      bool inside = x >= 8 && x < 24 && y >= 6 && y < 18;
      expectHalfNear(image.at(x, y)[0], srgbToLinear(inside ? 220 : 30), "R " + std::to_string(x));
      expectHalfNear(image.at(x, y)[2], srgbToLinear(inside ? 40 : 160), "B " + std::to_string(x));
      EXPECT_EQ(image.at(x, y)[3], 1.0f);
    }
  }
  std::string plugin;
  readExr(dir + "/out/f.exr", &image, &plugin, "crackfx:plugin");
  EXPECT_EQ(plugin, "org.crackfx.CartoonCrackShatter");
}

TEST_F(CrackfxBundleTest, ParametersThatDoNotAnimateRefuseKeys) {
  RunResult r = run({"render", "--clip", "Source=plate.png", "--clip", "FrontMatte=fh.png",
                     "--clip", "BackMatte=bh.png", "--set", "frontSeed@1=3", "--set",
                     "frontSeed@5=4", "--out", "out/f.exr"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("parameter frontSeed of org.crackfx.CartoonCrackShatter does not animate"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(outputs().empty());
}

// A frame with cracks drawn: the same file whole, in tiles, on more threads, and re-rendered.
TEST_F(CrackfxBundleTest, CrackedFramesAreTheSameBitsInTilesAndThreads) {
  writeBigObject();
  const std::vector<std::string> common = renderBigObject("12", {});
  auto render = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = common;
    args.insert(args.end(), extra.begin(), extra.end());
    RunResult r = run(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
  };
  render({"--threads", "1", "--out", "out/whole.exr"});
  render({"--threads", "2", "--tiles", "5", "--out", "out/tiles.exr"});
  render({"--out", "out/again.exr"});
  std::string whole = readFile(dir + "/out/whole.exr");
  ASSERT_FALSE(whole.empty());
  EXPECT_EQ(whole, readFile(dir + "/out/tiles.exr"));
  EXPECT_EQ(whole, readFile(dir + "/out/again.exr"));
  // The frame is not the plate any more (ink is drawn inside the object, whose red is 0.87:
  // thin, as lengths are in pixels at 1080 lines and this plate has 96).
  ExrImage image = exr("out/whole.exr");
  int dark = 0;
  for (int y = 16; y < 80; ++y) {
    for (int x = 24; x < 104; ++x) dark += image.at(x, y)[0] < 0.7f;
  }
  EXPECT_GT(dark, 0);
}

// A one-channel float EXR matte of a 128x96 display window: 1 over the big object, 0 elsewhere,
// stored over `data` only (x, y, width, height in the file's pixels, top row first), which may
// reach beyond the display window; `outside` is the value stored beyond the display window.
void writeMatteExr(const std::string& path, const OIIO::ROI& data, float outside) {
  OIIO::ImageSpec spec(data.width(), data.height(), 1, OIIO::TypeDesc::FLOAT);
  spec.x = data.xbegin;
  spec.y = data.ybegin;
  spec.full_x = 0;
  spec.full_y = 0;
  spec.full_width = 128;
  spec.full_height = 96;
  spec.channelnames = {"A"};
  spec.alpha_channel = 0;
  std::vector<float> values;
  for (int y = data.ybegin; y < data.yend; ++y) {
    for (int x = data.xbegin; x < data.xend; ++x) {
      const bool display = x >= 0 && x < 128 && y >= 0 && y < 96;
      const bool inside = x >= 24 && x < 104 && y >= 16 && y < 80;
      values.push_back(!display ? outside : inside ? 1.0f : 0.0f);
    }
  }
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out && out->open(path, spec)) << path;
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, values.data()));
  out->close();
}

// A matte autocropped to its bounding box (as Nuke writes them), or with a data window beyond
// the display window (overscan), is placed in the display window: the frame is the full-size
// matte's, pixel for pixel.
TEST_F(CrackfxBundleTest, MattesOfAnyDataWindowRenderTheFullSizeMattesFrame) {
  writeBigObject();
  writeMatteExr(dir + "/full.exr", OIIO::ROI(0, 128, 0, 96), 0.0f);
  writeMatteExr(dir + "/autocrop.exr", OIIO::ROI(24, 104, 16, 80), 0.0f);
  writeMatteExr(dir + "/overscan.exr", OIIO::ROI(-12, 140, -9, 105), 1.0f);
  writeMatteExr(dir + "/offset.exr", OIIO::ROI(20, 150, 10, 120), 1.0f);
  {  // the files hold the windows asked for
    auto in = OIIO::ImageInput::open(dir + "/autocrop.exr");
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().x, 24);
    EXPECT_EQ(in->spec().width, 80);
    EXPECT_EQ(in->spec().full_width, 128);
  }
  auto render = [&](const std::string& matte, const std::string& out) {
    RunResult r = run({"render", "--clip", "Source=big.png", "--clip", "FrontMatte=" + matte,
                       "--clip", "BackMatte=" + matte, "--frames", "12", "--out", out});
    EXPECT_EQ(r.exitCode, 0) << matte << ": " << r.err;
    return exr(out);
  };
  const ExrImage full = render("full.exr", "out/full.exr");
  ASSERT_EQ(full.width, 128);
  ASSERT_EQ(full.height, 96);
  for (const char* matte : {"autocrop", "overscan", "offset"}) {
    const ExrImage image =
        render(std::string(matte) + ".exr", std::string("out/") + matte + ".exr");
    ASSERT_EQ(image.width, full.width) << matte;
    ASSERT_EQ(image.height, full.height) << matte;
    EXPECT_TRUE(image.rgba == full.rgba) << matte << " renders another frame";
  }
}

// Offered more threads than the process may run on (here one CPU), the plug-in asks TBB for no
// more than it allows, so TBB prints nothing on the host's stderr.
TEST_F(CrackfxBundleTest, MoreThreadsThanCpusLeaveStderrQuiet) {
  writeBigObject();
  cpu_set_t all, one;
  ASSERT_EQ(::sched_getaffinity(0, sizeof all, &all), 0);
  CPU_ZERO(&one);
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (CPU_ISSET(cpu, &all)) {
      CPU_SET(cpu, &one);
      break;
    }
  }
  ASSERT_EQ(::sched_setaffinity(0, sizeof one, &one), 0);  // the child inherits it
  RunResult r = run({"render", "--clip", "Source=big.png", "--clip", "FrontMatte=bigmatte.png",
                     "--clip", "BackMatte=bigmatte.png", "--frames", "6,12,40", "--threads", "4",
                     "--quiet", "--out", "out/f.####.exr"});
  ::sched_setaffinity(0, sizeof all, &all);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

TEST_F(CrackfxBundleTest, ClipsOfDifferentPixelAspectRatiosAreRefused) {
  writeFlatExr(dir + "/wide.exr", 32, 24, 0.5f, 2.0f);
  RunResult r = run({"render", "--clip", "Source=wide.exr", "--clip", "FrontMatte=fh.png", "--clip",
                     "BackMatte=bh.png", "--out", "out/f.exr"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("clip BackMatte has pixel aspect ratio 1 but Source has 2"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("--par"), std::string::npos) << r.err;
  EXPECT_TRUE(outputs().empty());
}

// Our effect's "output" choice through --passes: every pass of a shattering frame, each channel
// the single-output render's bits (depth and motion from float renders).
TEST_F(CrackfxBundleTest, PassesHoldEveryOutputOfTheEffect) {
  writeBigObject();
  const std::vector<std::string> common = renderBigObject("24", {});
  auto render = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = common;
    args.insert(args.end(), extra.begin(), extra.end());
    RunResult r = run(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
  };
  render({"--passes", "--out", "out/layers.exr"});
  ExrChannels file;
  ASSERT_TRUE(readExrChannels(dir + "/out/layers.exr", &file));
  EXPECT_EQ(exrHeaderChannels(dir + "/out/layers.exr"),
            (std::vector<std::string>{"A:half", "B:half", "G:half", "R:half", "Z:float",
                                      "crack.A:half", "fragments.A:half", "fragments.B:half",
                                      "fragments.G:half", "fragments.R:half", "id.A:half",
                                      "id.B:half", "id.G:half", "id.R:half", "motion.X:float",
                                      "motion.Y:float", "piece.id:float", "shadow.Y:half"}));
  struct Expect {
    std::string label, channel;
    int component;
    bool floatRender;
  };
  std::vector<Expect> expected = {
      {"Beauty", "R", 0, false},
      {"Beauty", "A", 3, false},
      {"Fragments", "fragments.G", 1, false},
      {"Fragments", "fragments.A", 3, false},
      {"Shadow", "shadow.Y", 0, false},
      {"Crack Matte", "crack.A", 3, false},
      {"Fragment ID", "id.B", 2, false},
      {"Depth", "Z", 0, true},
      {"Depth", "piece.id", 1, true},
      {"Motion", "motion.X", 0, true},
      {"Motion", "motion.Y", 1, true},
  };
  std::map<std::string, ExrImage> singles;
  int moving = 0, pieces = 0;
  for (const auto& e : expected) {
    std::string name = "out/" + std::string(e.floatRender ? "f" : "h") + e.label + ".exr";
    for (char& c : name) c = c == ' ' ? '_' : c;
    if (!singles.count(name)) {
      std::vector<std::string> extra = {"--set", "output=" + e.label, "--out", name};
      if (e.floatRender) extra.push_back("--float");
      render(extra);
      singles[name] = exr(name);
    }
    const ExrImage& one = singles[name];
    ASSERT_EQ(one.width, 128) << name;
    for (int y = 0; y < 96; ++y) {
      for (int x = 0; x < 128; ++x) {
        ASSERT_EQ(file.at(e.channel, x, y), one.at(x, y)[e.component])
            << e.channel << " at " << x << "," << y;
        if (e.channel == "motion.X") moving += one.at(x, y)[0] != 0.0f;
        if (e.channel == "piece.id") {
          const float id = file.at(e.channel, x, y);
          EXPECT_TRUE(id == std::floor(id) && id >= -1.0f) << id << " at " << x << "," << y;
          pieces += id >= 0.0f;
        }
      }
    }
  }
  EXPECT_GT(moving, 0);  // frame 24 has pieces in motion: the passes are not all empty
  EXPECT_GT(pieces, 0);
}

// The sides and backs of the pieces take the SideTexture's colour (a flat green here) instead
// of the darker tone of the object's yellow; the fronts and the crack frames do not change, a
// half set to Colour ignores the texture, and Texture without the clip is refused by name.
TEST_F(CrackfxBundleTest, SideTextureColoursTheSidesAndBacksOfThePieces) {
  writeBigObject();
  std::vector<int> green;
  for (int i = 0; i < 128 * 96; ++i) green.insert(green.end(), {0, 255, 0, 255});
  writePng(dir + "/side.png", 128, 96, 4, green);
  auto render = [&](const std::string& out, std::vector<std::string> extra) {
    extra.insert(extra.end(), {"--out", "out/" + out + ".####.exr"});
    const RunResult r = run(renderBigObject("12,40", extra));
    EXPECT_EQ(r.exitCode, 0) << r.err;
  };
  const std::vector<std::string> side = {"--clip", "SideTexture=side.png"};
  const std::vector<std::string> colour = {"--set", "frontSides=Colour", "--set",
                                           "backSides=Colour"};
  render("plain", {});
  render("side", side);
  std::vector<std::string> both = side;
  both.insert(both.end(), colour.begin(), colour.end());
  render("colour", colour);
  render("colourSide", both);
  auto same = [](const ExrImage& a, const ExrImage& b) { return a.rgba == b.rgba; };
  EXPECT_TRUE(same(exr("out/plain.0012.exr"), exr("out/side.0012.exr")));  // cracking: no sides
  EXPECT_TRUE(same(exr("out/colour.0040.exr"), exr("out/colourSide.0040.exr")));
  const ExrImage plain = exr("out/plain.0040.exr"), textured = exr("out/side.0040.exr");
  ASSERT_EQ(plain.rgba.size(), textured.rgba.size());
  int changed = 0;
  for (std::size_t i = 0; i < plain.rgba.size(); i += 4) {
    if (std::equal(&plain.rgba[i], &plain.rgba[i] + 4, &textured.rgba[i])) continue;
    ++changed;  // greener and less red than the yellow's darker tone
    EXPECT_GE(textured.rgba[i + 1], plain.rgba[i + 1]) << "pixel " << i / 4;
    EXPECT_LE(textured.rgba[i], plain.rgba[i]) << "pixel " << i / 4;
  }
  EXPECT_GT(changed, 20);

  const RunResult refused =
      run(renderBigObject("40", {"--set", "backSides=Texture", "--out", "out/refused.exr"}));
  EXPECT_EQ(refused.exitCode, 1);
  EXPECT_NE(refused.err.find("Back Sides is Texture but the SideTexture input is not connected"),
            std::string::npos)
      << refused.err;
  EXPECT_FALSE(exists(dir + "/out/refused.exr"));
}

// A flat object has no back half: FrontMatte alone cracks one layer, as the refusal of an empty
// BackMatte advises ("disconnect BackMatte for a one-layer crack").
TEST_F(CrackfxBundleTest, AFrontMatteAloneCracksOneLayer) {
  writeBigObject();
  const RunResult r =
      run({"render", "--clip", "Source=big.png", "--clip", "FrontMatte=bigmatte.png", "--frames",
           "1,40", "--out", "out/f.####.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const ExrImage before = exr("out/f.0001.exr"), after = exr("out/f.0040.exr");
  ASSERT_EQ(before.rgba.size(), after.rgba.size());
  int changed = 0;
  for (std::size_t i = 0; i < before.rgba.size(); i += 4) {
    changed += !std::equal(&before.rgba[i], &before.rgba[i] + 4, &after.rgba[i]);
  }
  EXPECT_GT(changed, 500);  // the object (80x64) has shattered by frame 40
}

TEST_F(CrackfxBundleTest, MissingRequiredClipIsNamed) {
  RunResult r =
      run({"render", "--context", "general", "--clip", "Source=plate.png", "--out", "out/f.exr"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("FrontMatte"), std::string::npos) << r.err;
  EXPECT_TRUE(outputs().empty());
}

// A render that fails at once, just after TBB started its worker threads in the background
// (EXR inputs of this size did, 4 times in 5): the host unloads the plug-in on the way out,
// which crashed the host (SIGSEGV) under the threads while the plug-in could be unmapped.
TEST_F(CrackfxBundleTest, ARenderThatFailsAtOnceExitsWithItsMessage) {
  const int w = 240, h = 136;
  std::vector<float> plate(std::size_t(w) * h * 4), matte(std::size_t(w) * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool inside = x > w / 4 && x < 3 * w / 4 && y > h / 4 && y < 3 * h / 4;
      float* p = &plate[(std::size_t(y) * w + x) * 4];
      p[0] = inside ? 0.8f : 0.1f, p[1] = float(x) / w, p[2] = float(y) / h, p[3] = 1.0f;
      matte[std::size_t(y) * w + x] = inside ? 1.0f : 0.0f;
    }
  }
  for (const auto& [name, pixels, channels] :
       {std::make_tuple("plate.exr", &plate, 4), std::make_tuple("fh.exr", &matte, 1)}) {
    auto out = OIIO::ImageOutput::create(name);
    ASSERT_TRUE(
        out && out->open(dir + "/" + name, OIIO::ImageSpec(w, h, channels, OIIO::TypeDesc::FLOAT)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels->data()));
    out->close();
  }
  for (int attempt = 0; attempt < 5; ++attempt) {
    RunResult r = run({"render", "--clip", "Source=plate.exr", "--clip", "FrontMatte=fh.exr",
                       "--clip", "BackMatte=fh.exr", "--set", "frontSides=Texture", "--frames",
                       "30", "--out", "out/f.####.exr"});
    ASSERT_EQ(r.exitCode, 1) << "attempt " << attempt << ": " << r.err;
    EXPECT_NE(r.err.find("Front Sides is Texture but the SideTexture input is not connected"),
              std::string::npos)
        << r.err;
  }
  EXPECT_TRUE(outputs().empty());
}

// A render that simulates, with a Cache Folder it cannot write, renders and says that the
// simulation is not kept; with one it can write, it keeps it and says nothing.
TEST_F(CrackfxBundleTest, ACacheFolderThatCannotKeepTheSimulationIsAWarning) {
  writeBigObject();
  std::ofstream(dir + "/afile") << "a file where the cache folder's parent should be";
  std::vector<std::string> args = renderBigObject("40", {"--set", "cacheFolder=afile/cache"});
  args.insert(args.end(), {"--out", "out/f.####.exr"});
  RunResult r = run(args);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("warning: Cache Folder 'afile/cache' cannot keep this render's simulation "
                       "('afile' is a file, not a folder), so each new process simulates it "
                       "again"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(outputs(), std::vector<std::string>{"f.0040.exr"});
  args = renderBigObject("40", {"--set", "cacheFolder=cache"});
  args.insert(args.end(), {"--out", "out/g.####.exr"});
  r = run(args);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_FALSE(listDir(dir + "/cache").empty()) << "the simulation was kept";
}

// A submit host whose Slurm does not answer: its tools' lines of reasons become one line, with
// what to check.
TEST_F(CrackfxBundleTest, ASlurmThatDoesNotAnswerIsReportedInOneLineWithTheFix) {
  ASSERT_EQ(::mkdir((dir + "/bin").c_str(), 0755), 0);
  std::ofstream(dir + "/bin/squeue") << "#!/bin/sh\n"
                                        "echo 'squeue: error: DNS SRV lookup failed' >&2\n"
                                        "echo 'squeue: error: failed to fetch config' >&2\n"
                                        "exit 1\n";
  ASSERT_EQ(::chmod((dir + "/bin/squeue").c_str(), 0755), 0);
  const char* path = std::getenv("PATH");
  RunResult r = runCrackfx({"farm", "slurm", "--cache", "cache", "--", "--clip", "Source=plate.png",
                            "--clip", "FrontMatte=fh.png", "--clip", "BackMatte=bh.png", "--frames",
                            "1-4", "--out", "out/f.####.exr"},
                           dir, {"PATH=" + dir + "/bin:" + (path ? path : "/usr/bin:/bin")});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("squeue failed (exit status 1): squeue: error: DNS SRV lookup failed / "
                       "squeue: error: failed to fetch config; check that Slurm answers on this "
                       "host (sinfo)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(outputs().empty());
}

TEST_F(CrackfxBundleTest, MismatchedClipSizesAreReported) {
  writePng(dir + "/small.png", 16, 12, 1, std::vector<int>(16 * 12, 255));
  RunResult r = run({"render", "--clip", "Source=plate.png", "--clip", "FrontMatte=small.png",
                     "--out", "out/f.exr"});
  EXPECT_NE(r.err.find("FrontMatte is 16x12 but Source is 32x24"), std::string::npos) << r.err;
}

// The largest cell counts the plug-in offers, read from its description, render: on the demo
// house (whose concave outline cuts cells into more pieces than sites) at a small size, at the
// first frames of the fall (simulating 5000 pieces to rest would take about a minute and a
// half; to frame 30 it takes about 10 s of CPU time).
TEST_F(CrackfxBundleTest, TheLargestCellCountsAllowedRender) {
  RunResult r = run({"describe", "org.crackfx.CartoonCrackShatter", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json description = nlohmann::json::parse(r.out);
  std::map<std::string, std::string> maxima;
  for (const auto& param : description["plugins"][0]["contexts"][0]["params"]) {
    maxima[param["name"].get<std::string>()] = param.value("max", "");
  }
  ASSERT_FALSE(maxima["frontCellCount"].empty());
  ASSERT_FALSE(maxima["backCellCount"].empty());
  r = run({"demo", "house", "--size", "480x270", "--frames", "0", "--out", "demo", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string in = "demo/house/inputs/";
  r = run({"render", "--clip", "Source=" + in + "plate.exr", "--clip",
           "FrontMatte=" + in + "fh.exr", "--clip", "BackMatte=" + in + "bh.exr", "--params",
           in + "params.json", "--fps", "24", "--set", "frontCellCount=" + maxima["frontCellCount"],
           "--set", "backCellCount=" + maxima["backCellCount"], "--frames", "30", "--out",
           "out/h.####.exr"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(outputs(), std::vector<std::string>{"h.0030.exr"});
}

// ---- bad input: exit code, one clear line, nothing written ----

struct BadCase {
  std::vector<std::string> args;
  int exitCode;
  std::string message;
};

TEST_F(CliTest, BadInputsFailClearlyAndWriteNothing) {
  std::ofstream(dir + "/corrupt.png") << "not an image";
  std::ofstream(dir + "/bad.json") << "{\"gain\": }";
  std::ofstream(dir + "/nokeys.json") << "{\"gian\": {}}";
  ::mkdir((dir + "/folder.json").c_str(), 0755);
  std::vector<BadCase> cases = {
      {{"--clip", "Source=missing.png"},
       1,
       "missing.png': No such file or directory; check the path"},
      {{"--clip", "Source=corrupt.png"}, 1, "corrupt.png"},
      {{"--clip", "Sorce=plate.png"}, 1, "did you mean 'Source'"},
      {{"--clip", "Source=plate.png", "--clip", "Source=plate.png"},
       1,
       "clip Source is given twice; give each clip once"},
      {{"--clip", "Source=plate.png", "--set", "gian=2"}, 1, "unknown parameter 'gian'"},
      {{"--clip", "Source=plate.png", "--set", "gian=2"}, 1, "did you mean 'gain'"},
      {{"--clip", "Source=plate.png", "--set", "gain=20"},
       1,
       "out of range; give a value from 0 to 10"},
      {{"--clip", "Source=plate.png", "--set", "gain=big"},
       1,
       "'big' is not a number for parameter gain"},
      {{"--clip", "Source=plate.png", "--set", "invert=maybe"}, 1, "give true or false"},
      {{"--clip", "Source=plate.png", "--frames", "5-1"}, 1, "bad frame range '5-1'"},
      {{"--clip", "Source=plate.png", "--frames", "1-3"}, 1, "has no frame number"},
      {{"--clip", "Source=plate.png", "--params", "bad.json"}, 1, "not valid JSON"},
      {{"--clip", "Source=plate.png", "--params", "nokeys.json"}, 1, "gian has no keys ({})"},
      {{"--clip", "Source=plate.png", "--params", "folder.json"},
       1,
       "the parameters file 'folder.json' is a folder; give a JSON file"},
      {{"--clip", "Source=plate.png", "--params", "none.json"},
       1,
       "cannot read the parameters file 'none.json': No such file or directory; check the path"},
      {{"--clip", "Source=plate.png", "--frames", "2147483647", "--out", "out/x.####.exr"},
       1,
       "frame 2147483647 is out of range"},
      {{"--clip", "Source=plate.png", "--context", "generator"}, 1, "has no context 'generator'"},
      {{"--clip", "Source=plate.png", "--colorspace", "Source=NoSuch"}, 1, "no such colour space"},
      {{"--clip", "Source=plate.png", "--effect", "org.example.Nothing"}, 1, "no OFX plug-in"},
      {{"--clip", "Source=plate.png", "--threads", "0"}, 1, "--threads '0' must be"},
      {{"--clip", "Source=plate.png", "--bogus"}, 2, "unknown option --bogus"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = {"render", "--plugin", kGain};
    args.insert(args.end(), c.args.begin(), c.args.end());
    bool hasOut = false;
    for (const auto& a : c.args) hasOut = hasOut || a == "--out";
    if (!hasOut) args.insert(args.end(), {"--out", "out/x.exr"});
    RunResult r = run(args);
    std::string shown;
    for (const auto& a : c.args) shown += a + " ";
    EXPECT_EQ(r.exitCode, c.exitCode) << shown << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << shown << "\n" << r.err;
    EXPECT_EQ(r.err.find("crackfx: error:"), 0u) << shown << "\n" << r.err;
    EXPECT_TRUE(outputs().empty()) << shown;
  }
}

// The program's usage: every command, the demo's --out as required, and where the options are.
TEST_F(CliTest, HelpShowsEveryCommandAndPointsToTheirOwnHelp) {
  RunResult r = run({"--help"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* text : {"crackfx render --clip", "crackfx describe [PLUGIN-ID",
                           "crackfx demo [bowl|house|statue...] --out DIR", "crackfx demo --help",
                           "crackfx render --help", "crackfx describe --help"}) {
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
  }
  EXPECT_EQ(r.out.find("[--out"), std::string::npos) << "--out is not optional\n" << r.out;
  r = run({"demo"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("give --out DIR"), std::string::npos) << r.err;
  r = run({"shatter"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("unknown command 'shatter'; use render, describe, bake, farm or demo"),
            std::string::npos)
      << r.err;
}

TEST_F(CliTest, OutputFolderProblemsAreNamed) {
  RunResult r = gain({"--out", "nowhere/x.exr"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("output folder 'nowhere' does not exist"), std::string::npos) << r.err;
  r = gain({"--out", "out/x.png"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("not an .exr file"), std::string::npos) << r.err;
  std::ofstream(dir + "/afile") << "x";
  r = gain({"--out", "afile/x.exr"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("is not a folder"), std::string::npos) << r.err;
}

// An --out that names an input (the same file, however spelt) is refused before any frame is
// written: the plate stays.
TEST_F(CliTest, AnOutputThatWouldOverwriteAnInputIsRefused) {
  const std::string plate = readFile(dir + "/plate.png");
  ASSERT_EQ(::symlink((dir + "/out").c_str(), (dir + "/link").c_str()), 0);
  RunResult r = gain({"--out", "out/p.exr"});  // a frame to read back as an input
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const std::string& out : {std::string("out/p.exr"), std::string("link/p.exr")}) {
    r = run({"render", "--plugin", kGain, "--clip", "Source=out/p.exr", "--out", out});
    EXPECT_EQ(r.exitCode, 1) << out;
    EXPECT_NE(r.err.find("') is the file of clip Source ('out/p.exr'): the render would "
                         "overwrite its input; choose another --out"),
              std::string::npos)
        << r.err;
  }
  ::mkdir((dir + "/seq").c_str(), 0755);
  for (const char* name : {"seq/s.0001.png", "seq/s.0002.png"}) {
    std::ofstream(dir + "/" + name, std::ios::binary) << plate;
  }
  r = run({"render", "--plugin", kGain, "--clip", "Source=seq/s.####.png", "--frames", "1-2",
           "--out", "seq/s.####.exr"});
  EXPECT_EQ(r.exitCode, 0) << "another file of the same name but .exr: " << r.err;
  r = run({"render", "--plugin", kGain, "--clip", "Source=seq/s.####.exr", "--frames", "1-2",
           "--out", "seq/s.####.exr"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("--out frame 1 ('seq/s.0001.exr') is the file of clip Source"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(readFile(dir + "/plate.png"), plate);
}

TEST_F(CliTest, APluginThatFailsToLoadIsReported) {
  std::string bundle = dir + "/Broken.ofx.bundle/Contents/Linux-x86-64";
  std::system(("mkdir -p '" + bundle + "'").c_str());
  std::ofstream(bundle + "/Broken.ofx") << "not a shared object";
  RunResult r = run({"render", "--plugin", dir + "/Broken.ofx.bundle", "--out", "out/x.exr"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("cannot load plug-in"), std::string::npos) << r.err;
  EXPECT_TRUE(outputs().empty());
}

TEST_F(CliTest, BundlesAreOpenedOnlyWhenASearchReachesThem) {
  std::string broken = dir + "/more/Broken.ofx.bundle/Contents/Linux-x86-64";
  std::system(("mkdir -p '" + broken + "'").c_str());
  std::ofstream(broken + "/Broken.ofx") << "not a shared object";
  std::vector<std::string> env = {"OFX_PLUGIN_PATH=" + kPlugins + ":" + dir + "/more"};
  RunResult r = runCrackfx({"render", "--effect", "org.crackfx.test.GainInvert", "--clip",
                            "Source=plate.png", "--out", "out/x.exr"},
                           dir, env);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err.find("Broken"), std::string::npos) << r.err;  // found before reaching it
  r = runCrackfx({"describe"}, dir, env);  // listing everything opens everything
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("cannot load plug-in"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("org.crackfx.test.GainInvert"), std::string::npos) << r.out;
}

// ---- atomic output ----

TEST_F(CliTest, AFailingFrameStopsTheRenderAndLeavesOnlyCompleteFrames) {
  RunResult r = gain(
      {"--set", "gain=2", "--set", "failAtFrame=3", "--frames", "1-4", "--out", "out/f.####.exr"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("Gain Invert was asked to fail at frame 3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("failed to render frame 3"), std::string::npos) << r.err;
  EXPECT_EQ(outputs(), (std::vector<std::string>{"f.0001.exr", "f.0002.exr"}));
  ExrImage image;
  EXPECT_TRUE(readExr(dir + "/out/f.0002.exr", &image));
}

TEST_F(CliTest, AFailedWriteStopsTheRenderAtThatFrame) {
  // A folder where frame 3 should go: its rename fails, while frames 4 and 5 would render.
  ASSERT_EQ(::mkdir((dir + "/out/w.0003.exr").c_str(), 0755), 0);
  RunResult r = gain({"--set", "gain=2", "--frames", "1-5", "--out", "out/w.####.exr"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("cannot write 'out/w.0003.exr': Is a directory; a folder has the file's "
                       "name: remove it or write elsewhere"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("stopped after 2 frames"), std::string::npos) << r.err;
  EXPECT_EQ(outputs(), (std::vector<std::string>{"w.0001.exr", "w.0002.exr", "w.0003.exr"}));
  ExrImage image;
  EXPECT_TRUE(readExr(dir + "/out/w.0002.exr", &image));
}

TEST_F(CliTest, AnInterruptedRenderLeavesNoPartialFile) {
  std::string command =
      "cd '" + dir + "' && exec env -u OFX_PLUGIN_PATH '" CRACKFX_EXE "' render --plugin '" +
      kGain +
      "' --clip Source=plate.png --set delay=0.3 --frames 1-20 --out out/s.####.exr "
      "2>/dev/null";
  pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::usleep(1000 * 1000);  // a few frames in
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) != 0));
  std::vector<std::string> files = outputs();
  EXPECT_LT(files.size(), 20u);
  for (const auto& name : files) {
    EXPECT_EQ(name[0], 's') << "a temporary file was left: " << name;
    ExrImage image;
    EXPECT_TRUE(readExr(dir + "/out/" + name, &image)) << name << " is not a complete EXR";
  }
}

TEST_F(CliTest, SummaryAndQuiet) {
  RunResult r = gain({"--frames", "1-2", "--out", "out/q.####.exr"});
  ASSERT_EQ(r.exitCode, 0);
  EXPECT_NE(r.err.find("crackfx: wrote 2 frames to out/q.####.exr"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("frame 1 (1/2)"), std::string::npos);  // no progress line off a terminal
  r = gain({"--quiet", "--frames", "1-2", "--out", "out/q2.####.exr"});
  ASSERT_EQ(r.exitCode, 0);
  EXPECT_TRUE(r.err.empty()) << r.err;
}

}  // namespace
}  // namespace crackfx::test
