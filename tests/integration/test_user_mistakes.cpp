// Mistakes a user makes, through the crackfx executable: each is said once, in a line naming
// the thing and the fix, and none crashes or loses a file. tests/cli/user_mistakes.sh makes
// many more, as a shell session.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdio>

#include "cli_runner.h"

namespace crackfx::test {
namespace {

const std::string kPlugins = CRACKFX_TEST_PLUGIN_DIR;
const std::string kChecker = kPlugins + "/Checkerboard.ofx.bundle";
const std::string kBundle = std::string(CRACKFX_BUNDLE_DIR) + "/CrackFX.ofx.bundle";

int count(const std::string& text, const std::string& part) {
  int n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) {
    ++n;
  }
  return n;
}

// A float RGBA EXR of `w` x `h` whose data window starts at (x0, y0), every pixel `rgba`.
// Its display window is (0, 0) to (fullW, fullH), by default the data window's size.
void writeExr(const std::string& path, int w, int h, const float rgba[4], int x0 = 0, int y0 = 0,
              int fullW = 0, int fullH = 0) {
  OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::FLOAT);
  spec.x = x0;
  spec.y = y0;
  spec.full_x = spec.full_y = 0;
  spec.full_width = fullW > 0 ? fullW : w;
  spec.full_height = fullH > 0 ? fullH : h;
  // Row by row: a child forked from this process counts this process's pages in its peak.
  std::vector<float> row(std::size_t(w) * 4);
  for (std::size_t i = 0; i < row.size(); ++i) row[i] = rgba[i % 4];
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out && out->open(path, spec)) << path;
  for (int y = y0; y < y0 + h; ++y) {
    ASSERT_TRUE(out->write_scanline(y, 0, OIIO::TypeDesc::FLOAT, row.data()));
  }
  out->close();
}

class UserMistakeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = makeTempDir();
    ASSERT_FALSE(dir.empty());
    ::mkdir((dir + "/out").c_str(), 0755);
  }
  void TearDown() override { removeTree(dir); }

  // A 96x64 plate: a sky over green ground (its horizon 40% up), a brown disc standing on
  // the ground, and the disc's halves as mattes.
  void writeShot() {
    constexpr int w = 96, h = 64;
    std::vector<int> plate, front, back;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const double dx = x - 48.0, dy = y - 40.0;
        const bool inside = dx * dx + dy * dy < 14.0 * 14.0;
        const bool sky = y < 38;
        if (inside) {
          plate.insert(plate.end(), {150, 90, 40});
        } else if (sky) {
          plate.insert(plate.end(), {110, 170, 240});
        } else {
          plate.insert(plate.end(), {70, 130, 50});
        }
        front.push_back(inside && dx < 0 ? 255 : 0);
        back.push_back(inside ? 255 : 0);
      }
    }
    writePng(dir + "/plate.png", w, h, 3, plate);
    writePng(dir + "/fh.png", w, h, 1, front);
    writePng(dir + "/bh.png", w, h, 1, back);
  }

  RunResult render(std::vector<std::string> extra, const std::vector<std::string>& env = {}) {
    std::vector<std::string> args = {
        "render", "--plugin", kBundle, "--clip", "FrontMatte=fh.png", "--clip", "BackMatte=bh.png"};
    args.insert(args.end(), extra.begin(), extra.end());
    return runCrackfx(args, dir, env);
  }

  std::string dir;
};

// Horizon From Plate warns that a moved Horizon handle is not used: the same sentence on every
// frame, shown once for the render, as a compositor shows its persistent message once.
TEST_F(UserMistakeTest, AWarningTheEffectGivesOnEveryFrameIsShownOnce) {
  writeShot();
  RunResult r =
      render({"--clip", "Source=plate.png", "--set", "horizon=48,50", "--set", "frontCellCount=6",
              "--set", "backCellCount=6", "--frames", "0-3", "--out", "out/h.####.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(count(r.err, "Horizon From Plate found the horizon"), 1) << r.err;
  EXPECT_EQ(listDir(dir + "/out").size(), 4u);
}

// A plate brighter than a half float holds (65504) is written as 65504, not as infinity, with
// one warning naming the frame, the channel and --float; --float keeps the value.
TEST_F(UserMistakeTest, AValueOverTheHalfRangeIsWrittenAs65504AndSaidOnce) {
  writeShot();
  const float bright[4] = {1e5f, 0.5f, 0.25f, 1.0f};
  writeExr(dir + "/bright.exr", 96, 64, bright);
  RunResult r =
      render({"--clip", "Source=bright.exr", "--frames", "0-1", "--out", "out/b.####.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(count(r.err, "more than a half float holds"), 1) << r.err;
  EXPECT_NE(r.err.find("frame 0 has 100000 in channel R"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--float"), std::string::npos) << r.err;
  ExrImage half;
  ASSERT_TRUE(readExr(dir + "/out/b.0000.exr", &half));
  EXPECT_EQ(half.at(0, 0)[0], 65504.0f);  // before the first crack the frame is the plate

  r = render(
      {"--clip", "Source=bright.exr", "--frames", "0", "--float", "--out", "out/f.####.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err.find("half float"), std::string::npos) << r.err;
  ExrImage full;
  ASSERT_TRUE(readExr(dir + "/out/f.0000.exr", &full));
  EXPECT_EQ(full.at(0, 0)[0], 1e5f);
}

// A 96x64 float RGBA plate of (0.5, 0.25, 0.125, 1) but for one sample: `channel` of pixel
// (x, yFromTop) is `value`.
bool writeHotPlate(const std::string& path, int hotX, int hotTop, int channel, float value) {
  const int w = 96, h = 64;
  OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::FLOAT);
  auto out = OIIO::ImageOutput::create(path);
  if (!out || !out->open(path, spec)) return false;
  std::vector<float> row(std::size_t(w) * 4);
  for (int y = 0; y < h; ++y) {  // OIIO's rows run top to bottom
    for (int x = 0; x < w; ++x) {
      float pixel[4] = {0.5f, 0.25f, 0.125f, 1.0f};
      if (x == hotX && y == hotTop) pixel[channel] = value;
      std::copy(pixel, pixel + 4, row.begin() + std::ptrdiff_t(x) * 4);
    }
    if (!out->write_scanline(y, 0, OIIO::TypeDesc::FLOAT, row.data())) return false;
  }
  return out->close();
}

// With every output in each file (--passes) the warning is the same, once for all the layers
// and frames, and names the first such sample of the first layer that has one: one pixel of
// the plate's G, away from the corners and the vector lanes' edges.
TEST_F(UserMistakeTest, AValueOverTheHalfRangeInOneLayerIsSaidOnceWithItsPlace) {
  writeShot();
  ASSERT_TRUE(writeHotPlate(dir + "/hot.exr", 37, 20, 1, 7e4f));
  RunResult r = render(
      {"--clip", "Source=hot.exr", "--passes", "--frames", "0-1", "--out", "out/p.####.exr"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(count(r.err, "more than a half float holds"), 1) << r.err;
  EXPECT_NE(r.err.find("frame 0 has 70000 in channel G (layer Beauty) at pixel x 37, y 20 from "
                       "the top"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(listDir(dir + "/out").size(), 2u);
}

// Beauty's warning comes from the writer, which rounds every sample to half: the same place is
// named whichever path writes the file (ZIP chunk by chunk, OpenEXR's own writer for the others),
// and the file holds 65504 there.
TEST_F(UserMistakeTest, AValueOverTheHalfRangeInBeautyIsNamedWithItsPlaceByEveryWriter) {
  writeShot();
  const int hotX = 61, hotTop = 43;
  ASSERT_TRUE(writeHotPlate(dir + "/hot.exr", hotX, hotTop, 2, -8e4f));
  for (const char* compression : {"zip", "zips", "piz", "none"}) {
    const std::string file = std::string("out/") + compression + ".####.exr";
    RunResult r = render({"--clip", "Source=hot.exr", "--compression", compression, "--frames",
                          "0-2", "--out", file});
    ASSERT_EQ(r.exitCode, 0) << compression << ": " << r.err;
    EXPECT_EQ(count(r.err, "more than a half float holds"), 1) << compression << ": " << r.err;
    EXPECT_NE(r.err.find("frame 0 has -80000 in channel B at pixel x 61, y 43 from the top"),
              std::string::npos)
        << compression << ": " << r.err;
    ExrImage half;
    ASSERT_TRUE(readExr(dir + "/out/" + compression + ".0001.exr", &half)) << compression;
    EXPECT_EQ(half.at(hotX, hotTop)[2], -65504.0f) << compression;
  }
}

// A frame bigger than the memory is refused with its size by the host before it makes the
// frame's image: a generator asked for 30000 x 30000 pixels (14 GB of RGBA float).
TEST_F(UserMistakeTest, AFrameTooBigForTheHostIsRefusedWithItsSizeNotAborted) {
  RunResult r =
      runCrackfx({"render", "--plugin", kChecker, "--size", "30000x30000", "--out", "out/c.exr"},
                 dir, {"CRACKFX_MEMORY_LIMIT=1G"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("frame 1 is 30000 x 30000 pixels and needs 13.4 GiB of memory"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(listDir(dir + "/out").empty());
}

// The effect refuses a frame too big for its buffers when the render begins, before the host
// has made (and zero-filled) an output image of the frame's size: a plate of 6000 x 6000
// pixels (a 576 MB output image; the file holds 16 x 16 of them, placed in its display window)
// under a 1 GB limit never costs the process that memory.
TEST_F(UserMistakeTest, AFrameTooBigForTheEffectIsRefusedBeforeTheHostMakesItsImage) {
  writeShot();
  const float grey[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  writeExr(dir + "/big.exr", 16, 16, grey, 0, 0, 6000, 6000);
  RunResult r =
      render({"--clip", "Source=big.exr", "--out", "out/big.exr"}, {"CRACKFX_MEMORY_LIMIT=1G"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("failed to begin rendering frames 1-1: the frame is 6000 x 6000 pixels"),
            std::string::npos)
      << r.err;
  rusage usage{};
  ASSERT_EQ(::getrusage(RUSAGE_CHILDREN, &usage), 0);
  EXPECT_LT(usage.ru_maxrss, 300L * 1024) << "KB at the peak of the largest child";
  EXPECT_TRUE(listDir(dir + "/out").empty());
}

// An EXR whose pixels all lie outside its display window reads as transparent black: said,
// naming the clip, the file and both windows.
TEST_F(UserMistakeTest, AnExrWhosePixelsAreOutsideItsDisplayWindowIsSaid) {
  writeShot();
  const float grey[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  writeExr(dir + "/away.exr", 96, 64, grey, 5000, 5000);
  RunResult r = render({"--clip", "Source=away.exr", "--out", "out/a.exr"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("clip Source image 'away.exr' has its pixels outside its display window "
                       "(data window (5000, 5000)-(5095, 5063), display window (0, 0)-(95, 63))"),
            std::string::npos)
      << r.err;
}

// A front matte drawn black on white (an inverted Roto) is said, naming the clip and the fix.
TEST_F(UserMistakeTest, AnInvertedMatteIsSaidWithItsClipAndTheFix) {
  writeShot();
  std::vector<int> inverted;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 96; ++x) {
      const double dx = x - 48.0, dy = y - 40.0;
      inverted.push_back(dx * dx + dy * dy < 14.0 * 14.0 && dx < 0 ? 0 : 255);
    }
  }
  writePng(dir + "/inverted.png", 96, 64, 1, inverted);
  RunResult r = runCrackfx({"render", "--plugin", kBundle, "--clip", "Source=plate.png", "--clip",
                            "FrontMatte=inverted.png", "--clip", "BackMatte=bh.png", "--set",
                            "frontCellCount=6", "--set", "backCellCount=6", "--out", "out/i.exr"},
                           dir);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("FrontMatte covers 100% of the frame's border"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("invert it"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("BackMatte covers"), std::string::npos) << r.err;
}

// A plate file cut short is said as such, and the plug-in's words that follow do not send the
// user to connect a clip that is connected.
TEST_F(UserMistakeTest, ATruncatedPlateIsSaidAsSuchWithoutAskingToConnectIt) {
  writeShot();
  const float grey[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  writeExr(dir + "/whole.exr", 96, 64, grey);
  std::FILE* in = std::fopen((dir + "/whole.exr").c_str(), "rb");
  ASSERT_NE(in, nullptr);
  std::vector<char> bytes(1 << 16);
  bytes.resize(std::fread(bytes.data(), 1, bytes.size(), in));
  std::fclose(in);
  ASSERT_GT(bytes.size(), 600u);
  std::FILE* out = std::fopen((dir + "/cut.exr").c_str(), "wb");
  ASSERT_NE(out, nullptr);
  std::fwrite(bytes.data(), 1, bytes.size() - bytes.size() / 4, out);  // its last chunks
  std::fclose(out);
  RunResult r = render({"--clip", "Source=cut.exr", "--out", "out/c.####.exr", "--frames", "1"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("clip Source image 'cut.exr'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the file is corrupt or truncated"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("connect the plate"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(".;"), std::string::npos) << r.err;
  EXPECT_TRUE(listDir(dir + "/out").empty());
}

// In the Filter context the front matte is the plate's alpha: an inverted one is said by that
// name, not as a FrontMatte clip the user never connected.
TEST_F(UserMistakeTest, AnInvertedAlphaInTheFilterContextIsSaidAsTheSourcesAlpha) {
  std::vector<int> plate;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 96; ++x) {
      const double dx = x - 48.0, dy = y - 40.0;
      const bool inside = dx * dx + dy * dy < 14.0 * 14.0;
      plate.insert(plate.end(), {150, 90, 40, inside ? 0 : 255});
    }
  }
  writePng(dir + "/rgba.png", 96, 64, 4, plate);
  RunResult r = runCrackfx({"render", "--plugin", kBundle, "--context", "filter", "--clip",
                            "Source=rgba.png", "--set", "frontCellCount=6", "--out", "out/f.exr"},
                           dir);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("Source's alpha covers 100% of the frame's border"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("FrontMatte covers"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace crackfx::test
