// Proxy renders end to end: `crackfx render --render-scale S` through the real bundle, on the
// demo's house and the vase of tests/art (960x540 frames, so 0.5 and 0.25 give 480x270 and
// 240x135 proxies).
//
// Two references. The full render of the same inputs made small by the host's own filter
// (job::resizeForProxy) is what the plug-in is given in proxy mode: a proxy must be that render,
// in the proxy's pixels (cells, crack timing, picture, Motion in its pixels). The full-size render
// downscaled is what the farm renders: a proxy shows its cells at its frames (the last test
// below and its figures).
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "job/proxy.h"

namespace crackfx::test {
namespace {

constexpr int kWidth = 960, kHeight = 540;  // the full frames
const double kScales[] = {0.5, 0.25};
const std::vector<std::string> kRgba = {"R", "G", "B", "A"};

// One plate and how it is rendered: its clips, its parameters and the frames that matter.
struct Plate {
  std::string name;
  std::vector<std::string> clips;     // CLIP=FILE
  std::vector<std::string> settings;  // --params / --set arguments
  int lastFrame = 0;                  // the timing sweep: frames 0..lastFrame
  int midCrackFrame = 0;              // cracks running, nothing released
  int fractureFrame = 0;              // pieces moving
};

std::string gDir;  // the suite's folder: the plates' files and every render

Plate housePlate() {
  const std::string in = gDir + "/house/inputs/";
  return {"house",
          {"Source=" + in + "plate.exr", "Background=" + in + "background.exr",
           "FrontMatte=" + in + "fh.exr", "BackMatte=" + in + "bh.exr",
           "ShadowMatte=" + in + "shadow.exr"},
          {"--params", in + "params.json", "--fps", "24"},
          30,
          12,
          30};
}

// The vase at the effect's defaults (positions are fractions of the frame), its files in
// `folder`.
Plate vasePlate(const std::string& folder, const std::string& name = "vase") {
  return {name,
          {"Source=" + folder + "/plate.exr", "FrontMatte=" + folder + "/fh.exr",
           "BackMatte=" + folder + "/bh.exr"},
          {"--fps", "24"},
          28,
          6,
          22};
}

std::string scaleName(double scale) {
  char text[16];
  std::snprintf(text, sizeof text, "%g", scale);
  return text;
}

int proxySize(int full, double scale) {
  return int(std::ceil(full * scale - 1e-9));
}

// Renders `plate` at `scale` into gDir/NAME-TAG-SCALE/f.####.exr; gives the file pattern.
std::string render(const Plate& plate, double scale, const std::string& tag,
                   const std::vector<std::string>& extra, const std::string& frames) {
  const std::string folder = gDir + "/" + plate.name + "-" + tag + "-" + scaleName(scale);
  ::mkdir(folder.c_str(), 0755);
  const std::string pattern = folder + "/f.####.exr";
  std::vector<std::string> args = {"render", "--frames", frames, "--out", pattern, "--quiet"};
  for (const auto& clip : plate.clips) args.insert(args.end(), {"--clip", clip});
  args.insert(args.end(), plate.settings.begin(), plate.settings.end());
  args.insert(args.end(), extra.begin(), extra.end());
  if (scale != 1.0) args.insert(args.end(), {"--render-scale", scaleName(scale)});
  RunResult r = runCrackfx(args, gDir);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return pattern;
}

std::string framePath(const std::string& pattern, int frame) {
  char number[8];
  std::snprintf(number, sizeof number, "%04d", frame);
  std::string path = pattern;
  return path.replace(path.find("####"), 4, number);
}

// Channels of an EXR as an Image of 4 channels (missing ones 0), rows bottom first as the host
// has them, so that job::resizeForProxy treats them as the host does.
Image readPlanes(const std::string& path, const std::vector<std::string>& names) {
  ExrChannels file;
  EXPECT_TRUE(readExrChannels(path, &file)) << path;
  Image image(file.width, file.height, 4, 0.0f);
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (file.values.count(names[c]) == 0) {
      ADD_FAILURE() << path << " has no channel " << names[c];
      continue;
    }
    for (int y = 0; y < file.height; ++y) {
      for (int x = 0; x < file.width; ++x) {
        image.at(x, file.height - 1 - y)[c] = file.at(names[c], x, y);
      }
    }
  }
  return image;
}

// The first `names.size()` channels of `image` as a float EXR, top row first.
void writePlanes(const std::string& path, const Image& image,
                 const std::vector<std::string>& names) {
  const int n = int(names.size());
  std::vector<float> rows(std::size_t(image.width) * std::size_t(image.height) * std::size_t(n));
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.at(x, image.height - 1 - y);
      std::copy_n(p, n, &rows[(std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * n]);
    }
  }
  OIIO::ImageSpec spec(image.width, image.height, n, OIIO::TypeDesc::FLOAT);
  spec.channelnames = names;
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out && out->open(path, spec) &&
              out->write_image(OIIO::TypeDesc::FLOAT, rows.data()) && out->close())
      << path;
}

Image downscaled(const Image& full, double scale) {
  Image small;
  Status status = job::resizeForProxy(full, scale, proxySize(full.width, scale),
                                      proxySize(full.height, scale), &small);
  EXPECT_TRUE(status.ok()) << status.message();
  return small;
}

// The vase's files made small by the host's proxy filter: the inputs a proxy render gets.
std::string downscaledVase(double scale) {
  const std::string folder = gDir + "/vase-inputs-" + scaleName(scale);
  ::mkdir(folder.c_str(), 0755);
  writePlanes(folder + "/plate.exr", downscaled(readPlanes(gDir + "/vase/plate.exr", kRgba), scale),
              kRgba);
  for (const char* matte : {"fh", "bh"}) {
    const std::string name = std::string("/") + matte + ".exr";
    writePlanes(folder + name, downscaled(readPlanes(gDir + "/vase" + name, {"Y"}), scale), {"Y"});
  }
  return folder;
}

// The object at an image's size: where FrontMatte or BackMatte covers the pixel whole.
Image objectOf(const std::string& folder, double scale) {
  Image object = readPlanes(folder + "/fh.exr", {"Y"});
  const Image back = readPlanes(folder + "/bh.exr", {"Y"});
  for (std::size_t i = 0; i < object.pixels.size(); i += 4) {
    object.pixels[i] = std::max(object.pixels[i], back.pixels[i]);
  }
  return scale == 1.0 ? object : downscaled(object, scale);
}

// The share of the object's pixels where two Fragment ID outputs show the same colour (within
// 0.03 in R, G and B): the same pieces in the same places (before the release, the pieces at
// rest are the cells; a piece's id, hence its colour, comes from its site).
double cellAgreement(const Image& a, const Image& b, const Image& object) {
  int inside = 0, same = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (object.at(x, y)[0] < 0.999f) continue;
      ++inside;
      float worst = 0.0f;
      for (int c = 0; c < 3; ++c) {
        worst = std::max(worst, std::fabs(a.at(x, y)[c] - b.at(x, y)[c]));
      }
      same += worst < 0.03f ? 1 : 0;
    }
  }
  EXPECT_GT(inside, 100);
  return inside > 0 ? double(same) / inside : 0.0;
}

double meanAbsDifference(const Image& a, const Image& b) {
  EXPECT_EQ(a.pixels.size(), b.pixels.size());
  if (a.pixels.size() != b.pixels.size()) return 1e9;
  double sum = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) sum += std::fabs(a.pixels[i] - b.pixels[i]);
  return sum / double(a.pixels.size());
}

// The first frame of the sweep where one of `channels` is nonzero somewhere; -1: none.
int firstFrameWith(const std::string& pattern, int lastFrame,
                   const std::vector<std::string>& channels) {
  for (int frame = 0; frame <= lastFrame; ++frame) {
    const Image image = readPlanes(framePath(pattern, frame), channels);
    for (float v : image.pixels) {
      if (v != 0.0f) return frame;
    }
  }
  return -1;
}

struct Timing {
  int firstCrack = -1;  // the first frame with crack ink
  int release = -1;     // the first frame with moving pieces
};

Timing timingOf(const Plate& plate, double scale, const std::string& tag) {
  const std::string sweep = render(plate, scale, tag, {"--passes", "output=Crack Matte,Motion"},
                                   "0-" + std::to_string(plate.lastFrame));
  return {firstFrameWith(sweep, plate.lastFrame, {"crack.A"}),
          firstFrameWith(sweep, plate.lastFrame, {"motion.X", "motion.Y"})};
}

Image renderFrame(const Plate& plate, double scale, const std::string& tag,
                  std::vector<std::string> extra, int frame,
                  const std::vector<std::string>& channels = kRgba) {
  extra.push_back("--float");
  return readPlanes(framePath(render(plate, scale, tag, extra, std::to_string(frame)), frame),
                    channels);
}

// Sum of the Motion vectors' lengths over the pixels that move in both, divided by the
// reference's, and how many pixels that is.
double motionRatio(const Image& motion, const Image& reference, int* pixels) {
  double sum = 0.0, referenceSum = 0.0;
  *pixels = 0;
  for (int y = 0; y < motion.height; ++y) {
    for (int x = 0; x < motion.width; ++x) {
      const double a = std::hypot(motion.at(x, y)[0], motion.at(x, y)[1]);
      const double b = std::hypot(reference.at(x, y)[0], reference.at(x, y)[1]);
      if (a < 0.25 || b < 0.25) continue;  // off the pieces, or barely moving
      sum += a;
      referenceSum += b;
      ++*pixels;
    }
  }
  return referenceSum > 0 ? sum / referenceSum : 0.0;
}

class ProxyTest : public ::testing::Test {
 public:
  static void SetUpTestSuite() {
    gDir = makeTempDir();
    ASSERT_FALSE(gDir.empty());
    RunResult r = runCrackfx({"demo", "house", "--out", gDir, "--frames", "0", "--quiet"}, gDir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string art =
        std::string(CRACKFX_ART_EXE) + " write vase --height 540 --out " + gDir + "/vase";
    ASSERT_EQ(std::system(art.c_str()), 0) << art;
  }
  static void TearDownTestSuite() { removeTree(gDir); }
};

// A proxy is the full render of its inputs made small: the same cells (a different seed fails
// the same threshold), cracks and release at the same frames, nearly the same picture mid-crack,
// and the Motion output in pixels of the image rendered, which are the small render's own.
TEST_F(ProxyTest, ProxyIsTheFullRenderOfItsDownscaledInputs) {
  const Plate vase = vasePlate(gDir + "/vase");
  constexpr double kAgreement = 0.9;
  for (double scale : kScales) {
    const std::string small = downscaledVase(scale);
    const Plate reference = vasePlate(small, "vase-small-" + scaleName(scale));
    const Image object = objectOf(small, 1.0);
    const std::vector<std::string> ids = {"--set", "output=Fragment ID"};
    const Image cells = renderFrame(vase, scale, "cells", ids, vase.midCrackFrame);
    const double same =
        cellAgreement(cells, renderFrame(reference, 1.0, "cells", ids, vase.midCrackFrame), object);
    std::vector<std::string> reseededIds = ids;
    reseededIds.insert(reseededIds.end(), {"--set", "frontSeed=97"});
    const double reseeded = cellAgreement(
        cells, renderFrame(reference, 1.0, "reseeded", reseededIds, vase.midCrackFrame), object);
    const double fractureDifference =
        meanAbsDifference(renderFrame(vase, scale, "fracture", {}, vase.fractureFrame),
                          renderFrame(reference, 1.0, "fracture", {}, vase.fractureFrame));
    const Timing proxy = timingOf(vase, scale, "sweep"), full = timingOf(reference, 1.0, "sweep");
    const double difference =
        meanAbsDifference(renderFrame(vase, scale, "mid", {}, vase.midCrackFrame),
                          renderFrame(reference, 1.0, "mid", {}, vase.midCrackFrame));
    int moving = 0;
    const std::vector<std::string> motion = {"--set", "output=Motion"};
    const double ratio = motionRatio(
        renderFrame(vase, scale, "motion", motion, vase.fractureFrame, {"R", "G"}),
        renderFrame(reference, 1.0, "motion", motion, vase.fractureFrame, {"R", "G"}), &moving);
    std::printf(
        "vase at %g against the full render of its inputs at %dx%d: piece agreement %.4f "
        "(Front Seed 97: %.4f), first cracked frame %d (%d), release frame %d (%d), mean "
        "|difference| at frame %d %.5f (at frame %d %.5f), Motion ratio %.4f over %d pixels\n",
        scale, cells.width, cells.height, same, reseeded, proxy.firstCrack, full.firstCrack,
        proxy.release, full.release, vase.midCrackFrame, difference, vase.fractureFrame,
        fractureDifference, ratio, moving);
    EXPECT_GT(same, kAgreement) << scale;
    EXPECT_LT(reseeded, kAgreement) << scale << ": the agreement check cannot fail";
    EXPECT_GE(proxy.firstCrack, 0) << scale;
    EXPECT_EQ(proxy.firstCrack, full.firstCrack) << scale;
    EXPECT_GT(proxy.release, proxy.firstCrack) << scale;
    EXPECT_EQ(proxy.release, full.release) << scale;
    EXPECT_LT(difference, 0.01) << scale;
    EXPECT_GT(moving, 50) << scale;
    EXPECT_NEAR(ratio, 1.0, 0.05) << scale << ": Motion is not in pixels of the proxy";
  }
}

const std::string kTestPlugins = CRACKFX_TEST_PLUGIN_DIR;

// A generator at 0.5 is asked for its canonical region of definition and draws in the proxy's
// pixels: Checkerboard's squares of 4 canonical pixels are 2 proxy pixels, its region x in
// [0, 12) canonical is the proxy's first 6 columns, the rest transparent.
TEST_F(ProxyTest, GeneratorDrawsCanonicalCoordinatesAtTheScale) {
  RunResult r = runCrackfx({"render", "--plugin", kTestPlugins + "/Checkerboard.ofx.bundle",
                            "--size", "16x8", "--set", "size=4", "--set", "extent=12", "--out",
                            gDir + "/checker.exr", "--render-scale", "0.5", "--float"},
                           gDir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ExrImage image;
  ASSERT_TRUE(readExr(gDir + "/checker.exr", &image));
  ASSERT_EQ(image.width, 8);
  ASSERT_EQ(image.height, 4);
  for (int row = 0; row < 4; ++row) {  // row 0 at the bottom
    for (int x = 0; x < 8; ++x) {
      const float* p = image.at(x, 3 - row);
      const bool inside = x < 6;
      const bool lit = ((x / 2 + row / 2) & 1) == 0;
      EXPECT_EQ(p[0], inside && lit ? 1.0f : 0.0f) << x << "," << row;
      EXPECT_EQ(p[3], inside ? 1.0f : 0.0f) << x << "," << row;
    }
  }
}

// A filter at 0.5 gets its input at half size, each pixel the mean of the 2x2 it covers, both
// when it renders (gain 2) and when the host copies the input for it (gain 1, an identity).
TEST_F(ProxyTest, FilterGetsItsInputAtTheScale) {
  std::vector<int> plate;  // 8x4 RGB, every pixel its own colour
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 8; ++x) plate.insert(plate.end(), {30 * x, 60 * y, 255 - 20 * x});
  }
  writePng(gDir + "/filter.png", 8, 4, 3, plate);
  for (const char* gain : {"2", "1"}) {
    const std::string full = gDir + "/filter-full-" + gain + ".exr";
    const std::string half = gDir + "/filter-half-" + gain + ".exr";
    for (const auto& [out, scale] : {std::pair{full, "1"}, std::pair{half, "0.5"}}) {
      RunResult r =
          runCrackfx({"render", "--plugin", kTestPlugins + "/GainInvert.ofx.bundle", "--clip",
                      "Source=" + gDir + "/filter.png", "--set", std::string("gain=") + gain,
                      "--out", out, "--render-scale", scale, "--float"},
                     gDir);
      ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    ExrImage big, small;
    ASSERT_TRUE(readExr(full, &big));
    ASSERT_TRUE(readExr(half, &small));
    ASSERT_EQ(small.width, 4);
    ASSERT_EQ(small.height, 2);
    for (int y = 0; y < 2; ++y) {
      for (int x = 0; x < 4; ++x) {
        for (int c = 0; c < 4; ++c) {
          const double mean = (big.at(2 * x, 2 * y)[c] + big.at(2 * x + 1, 2 * y)[c] +
                               big.at(2 * x, 2 * y + 1)[c] + big.at(2 * x + 1, 2 * y + 1)[c]) /
                              4.0;
          EXPECT_NEAR(small.at(x, y)[c], mean, 1e-5) << "gain " << gain << " " << x << "," << y;
        }
      }
    }
  }
}

// --resume takes a proxy frame as finished for the same proxy only: a full-size render of the
// shot, or another scale, renders it again.
TEST_F(ProxyTest, ResumeTellsProxiesFromFullFrames) {
  const Plate vase = vasePlate(gDir + "/vase");
  const std::string frame = std::to_string(vase.midCrackFrame);
  const std::string pattern = render(vase, 0.5, "resume", {}, frame);
  const auto again = [&](const std::vector<std::string>& scale) {
    std::vector<std::string> args = {"render", "--frames", frame, "--out", pattern, "--resume"};
    for (const auto& clip : vase.clips) args.insert(args.end(), {"--clip", clip});
    args.insert(args.end(), scale.begin(), scale.end());
    return runCrackfx(args, gDir);
  };
  RunResult r = again({"--render-scale", "0.5"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("already finished"), std::string::npos) << r.err;
  r = again({"--render-scale", "0.25"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("wrote 1 frame"), std::string::npos) << r.err;
  ExrImage image;
  ASSERT_TRUE(readExr(framePath(pattern, vase.midCrackFrame), &image));
  EXPECT_EQ(image.width, 240);
  r = again({});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("wrote 1 frame"), std::string::npos) << r.err;
  ASSERT_TRUE(readExr(framePath(pattern, vase.midCrackFrame), &image));
  EXPECT_EQ(image.width, kWidth);
}

// --render-scale 1 is the full render, byte for byte.
TEST_F(ProxyTest, ScaleOneIsTheFullRender) {
  const Plate vase = vasePlate(gDir + "/vase");
  const std::string frame = std::to_string(vase.midCrackFrame);
  const std::string plain = render(vase, 1.0, "plain", {}, frame);
  const std::string one = render(vase, 1.0, "one", {"--render-scale", "1"}, frame);
  const std::string a = readFile(framePath(plain, vase.midCrackFrame));
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == readFile(framePath(one, vase.midCrackFrame)));
}

// Scales outside (0, 1], and text, fail before any frame with a message naming the option.
TEST_F(ProxyTest, BadScalesAreRefused) {
  const Plate vase = vasePlate(gDir + "/vase");
  const std::string out = gDir + "/refused";
  ::mkdir(out.c_str(), 0755);
  for (const char* bad : {"0", "-0.5", "1.5", "nan", "inf", "half", "", "0.5x"}) {
    std::vector<std::string> args = {"render", "--out", out + "/f.####.exr", "--render-scale", bad};
    for (const auto& clip : vase.clips) args.insert(args.end(), {"--clip", clip});
    RunResult r = runCrackfx(args, gDir);
    EXPECT_EQ(r.exitCode, 1) << bad;
    EXPECT_NE(r.err.find("--render-scale '" + std::string(bad) +
                         "' must be a number above 0 and at most 1"),
              std::string::npos)
        << bad << ": " << r.err;
  }
  // So small that the frame has no pixel: refused with the least scale that has one.
  std::vector<std::string> args = {"render", "--out", out + "/f.####.exr", "--render-scale",
                                   "0.001"};
  for (const auto& clip : vase.clips) args.insert(args.end(), {"--clip", clip});
  RunResult r = runCrackfx(args, gDir);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("makes the 960x540 frame smaller than a pixel; give at least 0.00185185"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(listDir(out).empty());
}

// The same proxy frames from two processes, on all threads whole and on one thread in three
// tiles, are the same files.
TEST_F(ProxyTest, ProxyFramesAreTheSameInEveryProcess) {
  for (const Plate& p : {housePlate(), vasePlate(gDir + "/vase")}) {
    const std::string frames =
        std::to_string(p.midCrackFrame) + "," + std::to_string(p.fractureFrame);
    const std::string first = render(p, 0.25, "repeat-a", {}, frames);
    const std::string second =
        render(p, 0.25, "repeat-b", {"--threads", "1", "--tiles", "3"}, frames);
    for (int frame : {p.midCrackFrame, p.fractureFrame}) {
      const std::string a = readFile(framePath(first, frame));
      ASSERT_FALSE(a.empty());
      EXPECT_TRUE(a == readFile(framePath(second, frame))) << p.name << " frame " << frame;
    }
  }
}

// What a compositor in proxy mode must see: the farm's full frame, made small: the same pieces
// (sites are placed by the mattes' cover of a grid in frame heights, which a box-filtered proxy
// shares, and pieces are named by their sites), the same first cracked and release frames and
// the same Beauty mid-crack. Measured (piece agreement with the full frame downscaled, within
// 0.03: below 1 where the downscaled full frame blends two pieces' colours at their border):
//   house 0.5: 0.973, 4 (4), 24 (24), 0.00026    house 0.25: 0.944, 4 (4), 24 (24), 0.00052
//   vase 0.5:  0.967, 1 (1), 21 (21), 0.00009    vase 0.25:  0.935, 1 (1), 21 (21), 0.00015
TEST_F(ProxyTest, ProxyShowsTheFullRendersCellsAndTiming) {
  for (const Plate& p : {housePlate(), vasePlate(gDir + "/vase")}) {
    const std::vector<std::string> ids = {"--set", "output=Fragment ID"};
    const Image full = renderFrame(p, 1.0, "cells", ids, p.midCrackFrame);
    const Timing fullTiming = timingOf(p, 1.0, "sweep");
    const Image fullMid = renderFrame(p, 1.0, "mid", {}, p.midCrackFrame);
    const std::string matteFolder = p.name == "house" ? gDir + "/house/inputs" : gDir + "/vase";
    for (double scale : kScales) {
      const double same = cellAgreement(renderFrame(p, scale, "cells", ids, p.midCrackFrame),
                                        downscaled(full, scale), objectOf(matteFolder, scale));
      const Timing timing = timingOf(p, scale, "sweep");
      const double difference = meanAbsDifference(renderFrame(p, scale, "mid", {}, p.midCrackFrame),
                                                  downscaled(fullMid, scale));
      std::printf(
          "%s at %g against the full frame downscaled: piece agreement %.4f, first "
          "cracked frame %d (%d), release frame %d (%d), mean |difference| %.5f\n",
          p.name.c_str(), scale, same, timing.firstCrack, fullTiming.firstCrack, timing.release,
          fullTiming.release, difference);
      EXPECT_GT(same, 0.9) << p.name << " at " << scale;
      EXPECT_EQ(timing.firstCrack, fullTiming.firstCrack) << p.name << " at " << scale;
      EXPECT_EQ(timing.release, fullTiming.release) << p.name << " at " << scale;
      EXPECT_LT(difference, 0.01) << p.name << " at " << scale;
    }
  }
}

}  // namespace
}  // namespace crackfx::test
