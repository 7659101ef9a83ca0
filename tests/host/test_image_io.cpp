// Reading clip images (colour conversion to scene-linear with the shipped OCIO config, alpha,
// orientation, errors) and writing frames (EXR layout, metadata, reproducible bytes, atomic).
#include <Imath/half.h>
#include <OpenImageIO/imageio.h>
#include <dirent.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

#include "files_in.h"
#include "io/colour.h"
#include "io/exr_layers.h"
#include "io/exr_repeat.h"
#include "io/exr_write.h"
#include "io/exr_zip_chunks.h"
#include "io/half_convert.h"
#include "io/image_read.h"
#include "io/temp_files.h"

namespace crackfx::io {
namespace {

// The sRGB decoding curve (IEC 61966-2-1), the reference the config must reproduce.
double srgbToLinear(double s) {
  return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
}

class ImageIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ::unsetenv("OCIO");
    char pattern[] = "/tmp/crackfx_io_XXXXXX";
    ASSERT_NE(::mkdtemp(pattern), nullptr);
    dir = pattern;
    ASSERT_TRUE(ColourConfig::loadDefault("", &colour).ok());
  }
  void TearDown() override { std::system(("rm -rf '" + dir + "'").c_str()); }

  // Writes `values` (rows top first, as files store them) with OIIO.
  void writeFile(const std::string& name, int w, int h, int channels, OIIO::TypeDesc type,
                 const std::vector<float>& values) {
    auto out = OIIO::ImageOutput::create(name);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(w, h, channels, type);
    if (channels == 4) spec.attribute("oiio:UnassociatedAlpha", 1);
    ASSERT_TRUE(out->open(dir + "/" + name, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, values.data()));
    out->close();
  }

  ReadResult read(const std::string& name, bool matte = false, const std::string& space = "",
                  bool alphaOnly = false) {
    ReadRequest request;
    request.path = dir + "/" + name;
    request.what = "clip Test";
    request.matte = matte;
    request.colourSpace = space;
    request.alphaOnly = alphaOnly;
    ReadResult result;
    Status status = readImage(*colour, request, &result);
    EXPECT_TRUE(status.ok()) << status.message();
    return result;
  }

  std::string dir;
  std::unique_ptr<ColourConfig> colour;
};

TEST_F(ImageIoTest, BuiltInConfigHasTheSpacesWeNeed) {
  EXPECT_EQ(colour->origin(), "built-in");
  for (const char* name : {"linear", "scene-linear", "sRGB", "Rec.709", "raw", "data"}) {
    EXPECT_TRUE(colour->hasColourSpace(name)) << name;
  }
  EXPECT_TRUE(colour->isData("raw"));
  EXPECT_FALSE(colour->hasColourSpace("ACEScg"));
}

TEST_F(ImageIoTest, Srgb8BitBecomesLinearWithKnownValues) {
  // One row of grey levels on top, black below: the top file row is the last canonical row.
  std::vector<float> top = {0, 0, 0, 64, 64, 64, 128, 128, 128, 255, 255, 255};
  std::vector<float> values;
  for (float v : top) values.push_back(v / 255.0f);
  values.resize(values.size() * 2, 0.0f);
  writeFile("grey.png", 4, 2, 3, OIIO::TypeDesc::UINT8, values);
  ReadResult r = read("grey.png");
  EXPECT_EQ(r.colourSpace, "sRGB");
  ASSERT_EQ(r.image.width, 4);
  ASSERT_EQ(r.image.height, 2);
  const int levels[] = {0, 64, 128, 255};
  for (int x = 0; x < 4; ++x) {
    double expected = srgbToLinear(levels[x] / 255.0);
    const float* p = r.image.at(x, 1);  // canonical row 1 = top of the file
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], expected, 2e-5) << "level " << levels[x];
    EXPECT_EQ(p[3], 1.0f);
    EXPECT_EQ(r.image.at(x, 0)[0], 0.0f);  // the bottom row is the black one
  }
  // 128/255 is 0.2158605 in linear light.
  EXPECT_NEAR(r.image.at(2, 1)[0], 0.2158605, 2e-5);
}

TEST_F(ImageIoTest, StraightAlphaIsConvertedThenPremultiplied) {
  writeFile("alpha.png", 1, 1, 4, OIIO::TypeDesc::UINT8,
            {128 / 255.f, 128 / 255.f, 128 / 255.f, 128 / 255.f});
  ReadResult r = read("alpha.png");
  double alpha = 128 / 255.0;
  EXPECT_NEAR(r.image.at(0, 0)[0], srgbToLinear(alpha) * alpha, 2e-5);
  EXPECT_NEAR(r.image.at(0, 0)[3], alpha, 1e-6);
}

TEST_F(ImageIoTest, ExrIsLinearAndUnchanged) {
  writeFile("linear.exr", 2, 1, 4, OIIO::TypeDesc::FLOAT,
            {0.5f, 2.0f, 0.25f, 1.0f, 0.1f, 0.2f, 0.3f, 0.5f});
  ReadResult r = read("linear.exr");
  EXPECT_EQ(r.colourSpace, "linear");
  EXPECT_EQ(r.image.at(0, 0)[1], 2.0f);
  EXPECT_EQ(r.image.at(1, 0)[2], 0.3f);
  EXPECT_EQ(r.image.at(1, 0)[3], 0.5f);
}

TEST_F(ImageIoTest, DataWindowSitsInsideTheDisplayWindow) {
  // A 2x1 data window at (1, 1) of a 4x3 display window: the rest is transparent.
  auto out = OIIO::ImageOutput::create("openexr");
  OIIO::ImageSpec spec(2, 1, 4, OIIO::TypeDesc::FLOAT);
  spec.x = 1;
  spec.y = 1;
  spec.full_x = 0;
  spec.full_y = 0;
  spec.full_width = 4;
  spec.full_height = 3;
  std::vector<float> values = {0.5f, 0, 0, 1, 0.25f, 0, 0, 1};
  ASSERT_TRUE(out->open(dir + "/window.exr", spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, values.data()));
  out->close();
  ReadResult r = read("window.exr");
  ASSERT_EQ(r.image.width, 4);
  ASSERT_EQ(r.image.height, 3);
  // File row 1 of 3 (from the top) is canonical row 1; x stays.
  EXPECT_EQ(r.image.at(1, 1)[0], 0.5f);
  EXPECT_EQ(r.image.at(2, 1)[0], 0.25f);
  EXPECT_EQ(r.image.at(0, 1)[3], 0.0f);
  EXPECT_EQ(r.image.at(1, 0)[3], 0.0f);
  EXPECT_EQ(r.image.at(1, 2)[3], 0.0f);
}

// An EXR whose data window is its display window is read in one buffer; one with a larger
// display window by the general path. Both must give the same bits for every channel set and
// sample type (alpha 0, partial and 1 included, so the unpremultiply round trip is exercised).
TEST_F(ImageIoTest, PlainExrsReadAsTheGeneralPathDoes) {
  const int w = 5, h = 3;
  const std::vector<std::vector<std::string>> sets = {
      {"R", "G", "B", "A"}, {"R", "G", "B"}, {"Y"}, {"Y", "A"}, {"A"}};
  for (const auto& names : sets) {
    for (OIIO::TypeDesc type : {OIIO::TypeDesc::HALF, OIIO::TypeDesc::FLOAT}) {
      const int n = int(names.size());
      std::vector<float> values(std::size_t(w * h * n));
      for (std::size_t i = 0; i < values.size(); ++i) {
        values[i] = float((i * 7919) % 101) / 97.0f;  // 0 to a little over 1
      }
      for (bool framed : {false, true}) {
        auto out = OIIO::ImageOutput::create("openexr");
        ASSERT_TRUE(out);
        OIIO::ImageSpec spec(w, h, n, type);
        spec.channelnames = names;
        spec.alpha_channel = names.back() == "A" ? n - 1 : -1;
        if (framed) {  // the same samples at the top left of a larger display window
          spec.full_width = w + 1;
          spec.full_height = h + 1;
        }
        ASSERT_TRUE(out->open(dir + (framed ? "/framed.exr" : "/plain.exr"), spec));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, values.data()));
        out->close();
      }
      for (bool matte : {false, true}) {
        const ReadResult plain = read("plain.exr", matte);
        const ReadResult framed = read("framed.exr", matte);
        ASSERT_EQ(plain.image.width, w);
        ASSERT_EQ(framed.image.width, w + 1);
        for (int y = 0; y < h; ++y) {
          for (int x = 0; x < w; ++x) {
            // Framed rows sit one higher: the extra display row is at the bottom.
            EXPECT_EQ(std::memcmp(plain.image.at(x, y), framed.image.at(x, y + 1), 16), 0)
                << names.size() << " channels, " << type.c_str() << ", pixel " << x << "," << y
                << (matte ? " (matte)" : "");
          }
        }
      }
      // The alpha alone (a matte clip taking Alpha images): the RGBA read's alpha, bit for bit,
      // from either path.
      const ReadResult rgba = read("plain.exr", true);
      for (const char* file : {"plain.exr", "framed.exr"}) {
        const ReadResult alpha = read(file, true, "", true);
        ASSERT_EQ(alpha.image.channels, 1) << file;
        const int dy = std::string(file) == "framed.exr" ? 1 : 0;
        for (int y = 0; y < h; ++y) {
          for (int x = 0; x < w; ++x) {
            EXPECT_EQ(std::memcmp(&rgba.image.at(x, y)[3], alpha.image.at(x, y + dy), 4), 0)
                << file << ", " << names.size() << " channels, " << type.c_str() << ", pixel " << x
                << "," << y;
          }
        }
      }
    }
  }
}

// The alpha alone of a file OpenImageIO reads (a luma matte from a grey PNG) and the error for
// a NaN in the channel that becomes alpha.
TEST_F(ImageIoTest, AlphaOnlyReadsKeepTheMatte) {
  writeFile("matte.png", 2, 1, 1, OIIO::TypeDesc::UINT8, {128 / 255.f, 1.0f});
  const ReadResult r = read("matte.png", true, "", true);
  ASSERT_EQ(r.image.channels, 1);
  EXPECT_NEAR(r.image.at(0, 0)[0], 128 / 255.0, 1e-6);
  EXPECT_EQ(r.image.at(1, 0)[0], 1.0f);

  writeFile("nan.exr", 2, 2, 1, OIIO::TypeDesc::FLOAT, {0.5f, 0.5f, 0.5f, std::nanf("")});
  ReadRequest request;
  request.path = dir + "/nan.exr";
  request.what = "clip FrontMatte";
  request.matte = request.alphaOnly = true;
  ReadResult bad;
  const Status status = readImage(*colour, request, &bad);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("NaN or infinite value (pixel x 1, y 1 from the top)"),
            std::string::npos)
      << status.message();
}

// Finite samples that the conversion to scene-linear makes infinite are refused by name, as a
// NaN in the file is: a huge Radiance value through the sRGB curve (OpenImageIO's path) and a
// colour over an alpha near zero, unpremultiplied (OpenEXR's own path, for a linear file).
TEST_F(ImageIoTest, ValuesTheConversionMakesInfiniteAreRefused) {
  writeFile("huge.hdr", 2, 1, 3, OIIO::TypeDesc::FLOAT, {1, 1, 1, 1e35f, 1, 1});
  writeFile("tiny_alpha.exr", 2, 1, 4, OIIO::TypeDesc::FLOAT, {1, 1, 1, 1, 1, 1, 1, 1e-40f});
  for (const auto& [file, space, why] :
       {std::tuple<const char*, const char*, const char*>{"huge.hdr", "sRGB",
                                                          "the conversion from 'sRGB'"},
        {"tiny_alpha.exr", "linear", "unpremultiplying by its alpha"}}) {
    ReadRequest request;
    request.path = dir + "/" + file;
    request.what = "clip Source";
    request.colourSpace = space;
    ReadResult result;
    const Status status = readImage(*colour, request, &result);
    ASSERT_FALSE(status.ok()) << file;
    EXPECT_NE(status.message().find("clip Source image '" + request.path +
                                    "' has a value too large to convert (pixel x 1, y 0 from "
                                    "the top)"),
              std::string::npos)
        << status.message();
    EXPECT_NE(status.message().find(why), std::string::npos) << status.message();
  }
  // The Radiance file read as it is (no curve) keeps its value.
  EXPECT_NEAR(read("huge.hdr", false, "raw").image.at(1, 0)[0] / 1e35f, 1.0, 0.01);
}

TEST_F(ImageIoTest, MattesAreRawDataAndLumaMattesGetAlpha) {
  writeFile("matte.png", 1, 1, 1, OIIO::TypeDesc::UINT8, {128 / 255.f});
  ReadResult r = read("matte.png", true);
  EXPECT_EQ(r.colourSpace, "raw");
  EXPECT_NEAR(r.image.at(0, 0)[3], 128 / 255.0, 1e-6);
  EXPECT_NEAR(r.image.at(0, 0)[0], (128 / 255.0) * (128 / 255.0), 1e-6);  // premultiplied grey
}

// An alpha-only file (`oiiotool in.exr --ch A`) is black with its alpha, pixel by pixel: no
// colour taken from a neighbour, nothing read past the last pixel (ASan checks that).
TEST_F(ImageIoTest, AlphaOnlyFilesAreBlackWithTheirAlpha) {
  auto out = OIIO::ImageOutput::create("openexr");
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(3, 2, 1, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"A"};
  spec.alpha_channel = 0;
  std::vector<float> alphas = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 1.0f};  // rows top first
  ASSERT_TRUE(out->open(dir + "/a.exr", spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, alphas.data()));
  out->close();
  for (bool matte : {false, true}) {
    ReadResult r = read("a.exr", matte);
    ASSERT_EQ(r.image.width, 3);
    ASSERT_EQ(r.image.height, 2);
    for (int i = 0; i < 6; ++i) {
      const float* p = r.image.at(i % 3, 1 - i / 3);
      EXPECT_EQ(p[0], 0.0f) << "pixel " << i << (matte ? " (matte)" : "");
      EXPECT_EQ(p[1], 0.0f) << "pixel " << i;
      EXPECT_EQ(p[2], 0.0f) << "pixel " << i;
      EXPECT_EQ(p[3], alphas[std::size_t(i)]) << "pixel " << i;
    }
  }
}

// Grey and alpha (two channels): grey premultiplied by its own alpha, not by the neighbour's.
TEST_F(ImageIoTest, GreyAndAlphaFilesKeepEachPixel) {
  auto out = OIIO::ImageOutput::create("openexr");
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(2, 1, 2, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"Y", "A"};
  spec.alpha_channel = 1;
  std::vector<float> values = {0.25f, 0.5f, 0.75f, 1.0f};
  ASSERT_TRUE(out->open(dir + "/ya.exr", spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, values.data()));
  out->close();
  ReadResult r = read("ya.exr");
  EXPECT_EQ(r.image.at(0, 0)[0], 0.25f);  // EXR colour is associated already: kept as is
  EXPECT_EQ(r.image.at(0, 0)[2], 0.25f);
  EXPECT_EQ(r.image.at(0, 0)[3], 0.5f);
  EXPECT_EQ(r.image.at(1, 0)[1], 0.75f);
  EXPECT_EQ(r.image.at(1, 0)[3], 1.0f);
}

// A matte painted white on black and saved as RGBA (or grey and alpha) with its alpha left at
// 255 everywhere, as paint programs save it: its alpha would make the matte the whole frame, so
// it is read from its colour (the first channel), by OpenImageIO's path and by OpenEXR's, alone
// or as RGBA. A matte whose alpha varies keeps its alpha, whatever its colour; a plate keeps
// its opaque alpha.
TEST_F(ImageIoTest, AMatteWhoseAlphaIsOpaqueEverywhereIsReadFromItsColour) {
  writeFile("rgba.png", 2, 1, 4, OIIO::TypeDesc::UINT8, {0, 0, 0, 1, 1, 1, 1, 1});
  writeFile("ya.png", 2, 1, 2, OIIO::TypeDesc::UINT8, {1, 1, 128 / 255.f, 1});
  writeFile("rgba.exr", 2, 1, 4, OIIO::TypeDesc::HALF, {0, 0, 0, 1, 1, 1, 1, 1});
  for (const char* name : {"rgba.png", "rgba.exr"}) {
    for (bool alphaOnly : {false, true}) {
      const ReadResult r = read(name, true, "", alphaOnly);
      const int a = alphaOnly ? 0 : 3;
      EXPECT_EQ(r.image.at(0, 0)[a], 0.0f) << name << (alphaOnly ? " alone" : "");
      EXPECT_EQ(r.image.at(1, 0)[a], 1.0f) << name << (alphaOnly ? " alone" : "");
    }
    EXPECT_EQ(read(name).image.at(0, 0)[3], 1.0f) << name << " as a plate";
  }
  EXPECT_EQ(read("ya.png", true, "", true).image.at(0, 0)[0], 1.0f);
  EXPECT_NEAR(read("ya.png", true, "", true).image.at(1, 0)[0], 128 / 255.0, 1e-6);

  writeFile("varied.png", 2, 1, 4, OIIO::TypeDesc::UINT8, {1, 1, 1, 0, 1, 1, 1, 1});
  EXPECT_EQ(read("varied.png", true, "", true).image.at(0, 0)[0], 0.0f);
  EXPECT_EQ(read("varied.png", true, "", true).image.at(1, 0)[0], 1.0f);
}

TEST_F(ImageIoTest, ColourSpaceOverrideAndRec709) {
  writeFile("v.png", 1, 1, 3, OIIO::TypeDesc::UINT8, {128 / 255.f, 128 / 255.f, 128 / 255.f});
  EXPECT_NEAR(read("v.png", false, "raw").image.at(0, 0)[0], 128 / 255.0, 1e-6);
  // BT.709 inverse OETF above the linear toe: ((V + 0.099) / 1.099) ^ (1 / 0.45).
  double v = 128 / 255.0;
  EXPECT_NEAR(read("v.png", false, "Rec.709").image.at(0, 0)[0],
              std::pow((v + 0.099) / 1.099, 1.0 / 0.45), 1e-4);
}

TEST_F(ImageIoTest, BadFilesGiveOneClearSentence) {
  ReadRequest request;
  request.what = "clip Source";
  ReadResult result;
  request.path = dir + "/missing.png";
  Status status = readImage(*colour, request, &result);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("missing.png"), std::string::npos);
  EXPECT_NE(status.message().find("check the path"), std::string::npos);

  std::ofstream(dir + "/corrupt.png") << "this is not a PNG file at all";
  request.path = dir + "/corrupt.png";
  status = readImage(*colour, request, &result);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("corrupt"), std::string::npos) << status.message();
  EXPECT_EQ(status.message().find('\n'), std::string::npos);

  writeFile("nan.exr", 2, 1, 3, OIIO::TypeDesc::FLOAT, {0, 0, 0, 0, std::nanf(""), 0});
  request.path = dir + "/nan.exr";
  status = readImage(*colour, request, &result);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("NaN"), std::string::npos);

  writeFile("ok.png", 1, 1, 3, OIIO::TypeDesc::UINT8, {0, 0, 0});
  request.path = dir + "/ok.png";
  request.colourSpace = "NoSuchSpace";
  status = readImage(*colour, request, &result);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("NoSuchSpace"), std::string::npos);
}

// A file cut short is refused, whatever its format: OpenImageIO's TIFF reader reports the strips
// it could not read only in its error text and leaves them black.
TEST_F(ImageIoTest, AFileCutShortIsRefusedNotReadWithBlackRows) {
  std::vector<float> ramp(64 * 128 * 4);
  for (std::size_t i = 0; i < ramp.size(); ++i) ramp[i] = float(i % 997) / 997.0f;
  for (const char* name : {"cut.tif", "cut.png", "cut.exr"}) {
    writeFile(name, 64, 128, 4,
              std::string(name) == "cut.png" ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT, ramp);
    const std::string path = dir + "/" + name;
    struct stat st;
    ASSERT_EQ(::stat(path.c_str(), &st), 0);
    ASSERT_EQ(::truncate(path.c_str(), st.st_size / 2), 0);
    ReadRequest request;
    request.what = "clip Source";
    request.path = path;
    ReadResult result;
    const Status status = readImage(*colour, request, &result);
    ASSERT_FALSE(status.ok()) << name;
    EXPECT_NE(status.message().find(std::string("'") + path + "'"), std::string::npos)
        << status.message();
    EXPECT_NE(status.message().find("corrupt or truncated"), std::string::npos) << status.message();
    EXPECT_EQ(status.message().find('\n'), std::string::npos) << status.message();
  }
}

TEST_F(ImageIoTest, PixelAspectRatioIsReadFromTheFile) {
  writeFile("square.exr", 1, 1, 3, OIIO::TypeDesc::FLOAT, {0, 0, 0});
  EXPECT_EQ(read("square.exr").pixelAspectRatio, 1.0);
  for (float par : {2.0f, 0.9f}) {
    auto out = OIIO::ImageOutput::create("openexr");
    OIIO::ImageSpec spec(2, 1, 3, OIIO::TypeDesc::FLOAT);
    spec.attribute("PixelAspectRatio", par);
    std::vector<float> values(6, 0.5f);
    ASSERT_TRUE(out->open(dir + "/wide.exr", spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, values.data()));
    out->close();
    EXPECT_EQ(read("wide.exr").pixelAspectRatio, double(par));
  }
  auto out = OIIO::ImageOutput::create("openexr");
  OIIO::ImageSpec spec(1, 1, 3, OIIO::TypeDesc::FLOAT);
  spec.attribute("PixelAspectRatio", 1000.0f);  // a corrupt header: no such pixels
  std::vector<float> values(3, 0.5f);
  ASSERT_TRUE(out->open(dir + "/flat.exr", spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, values.data()));
  out->close();
  ReadRequest request;
  request.path = dir + "/flat.exr";
  request.what = "clip Source";
  ReadResult result;
  Status status = readImage(*colour, request, &result);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("pixel aspect ratio"), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("--par"), std::string::npos) << status.message();
}

TEST(DefaultColourSpace, FollowsTheFileKind) {
  EXPECT_EQ(defaultColourSpace("png", false, false), "sRGB");
  EXPECT_EQ(defaultColourSpace("tiff", false, false), "sRGB");
  EXPECT_EQ(defaultColourSpace("tiff", true, false), "linear");
  EXPECT_EQ(defaultColourSpace("openexr", false, false), "linear");
  EXPECT_EQ(defaultColourSpace("hdr", true, false), "linear");
  EXPECT_EQ(defaultColourSpace("png", false, true), "raw");
}

// ---- writing ----

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

using test::filesIn;

TEST_F(ImageIoTest, ExrHasRowsTopFirstHalfZipAndMetadata) {
  Image image(3, 2, 4, 0.0f);
  image.at(0, 0)[0] = 0.25f;  // bottom-left
  image.at(2, 1)[1] = 0.5f;   // top-right
  ExrWriteOptions options;
  options.attributes = {{"crackfx:plugin", "org.example.effect"}, {"crackfx:param:gain", "2"}};
  options.frame = 12;
  std::string path = dir + "/frame.exr";
  ASSERT_TRUE(writeExrAtomic(path, image, options).ok());
  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in);
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.format, OIIO::TypeDesc::HALF);
  EXPECT_EQ(spec.get_string_attribute("compression"), "zip");
  EXPECT_EQ(spec.get_float_attribute("PixelAspectRatio", 0.0f), 1.0f);
  EXPECT_EQ(spec.get_string_attribute("crackfx:plugin"), "org.example.effect");
  EXPECT_EQ(spec.get_string_attribute("crackfx:param:gain"), "2");
  EXPECT_EQ(spec.get_int_attribute("crackfx:frame"), 12);
  std::vector<float> px(3 * 2 * 4);
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, px.data()));
  EXPECT_EQ(px[(1 * 3 + 0) * 4 + 0], 0.25f);  // file row 1 (bottom), x 0
  EXPECT_EQ(px[(0 * 3 + 2) * 4 + 1], 0.5f);   // file row 0 (top), x 2
}

TEST_F(ImageIoTest, ExrCarriesThePixelAspectRatio) {
  Image image(2, 2, 4, 0.5f);
  ExrWriteOptions options;
  options.pixelAspectRatio = 2.0;
  ASSERT_TRUE(writeExrAtomic(dir + "/wide.exr", image, options).ok());
  auto in = OIIO::ImageInput::open(dir + "/wide.exr");
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().get_float_attribute("PixelAspectRatio", 0.0f), 2.0f);
  in->close();
  EXPECT_EQ(read("wide.exr").pixelAspectRatio, 2.0);  // and is read back
}

TEST_F(ImageIoTest, TwoWritesAreByteIdenticalAndLeaveNoTemporaryFiles) {
  Image image(16, 8, 4, 0.125f);
  ExrWriteOptions options;
  options.floatPixels = true;
  options.attributes = {{"crackfx:plugin", "x"}};
  ASSERT_TRUE(writeExrAtomic(dir + "/a.exr", image, options).ok());
  ::sleep(1);  // a clock-stamped header would differ now
  ASSERT_TRUE(writeExrAtomic(dir + "/b.exr", image, options).ok());
  std::string a = slurp(dir + "/a.exr"), b = slurp(dir + "/b.exr");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_EQ(filesIn(dir), 2);
}

// Imath's half bits for `f`, but a finite float too big for a half: the largest half, +-65504.
std::uint16_t expectedHalf(float f) {
  const std::uint16_t bits = Imath::half(f).bits();
  return overHalfRange(f) ? std::uint16_t((bits & 0x8000) | 0x7bff) : bits;
}

// Every 4099th float bit pattern (a prime step: every exponent, sign and low mantissa bits), and
// the edges of half's range, convert to the bits Imath::half gives, but finite floats too big
// for a half, which become +-65504; NaNs too, wherever they sit in a run of eight. (All 2^32
// floats were checked once by the same comparison: 17 s.)
TEST(HalfConversion, GivesImathsBitsButKeepsBigFloatsFinite) {
  std::vector<float> in;
  for (std::uint64_t b = 0; b < (1ull << 32); b += 4099) {
    const std::uint32_t u = std::uint32_t(b);
    float f;
    std::memcpy(&f, &u, sizeof f);
    in.push_back(f);
  }
  for (float f : {65504.0f, 65519.99f, 65520.0f, 6.0e-8f, 2.9e-8f, 3.0e-8f, 5.96e-8f, -0.0f,
                  std::numeric_limits<float>::infinity(), std::nanf("0x12345"), -std::nanf("")}) {
    in.push_back(f);
  }
  std::vector<std::uint16_t> out(in.size());
  for (std::size_t offset = 0; offset < 8; ++offset) {  // every place in a run of eight
    floatsToHalves(in.data() + offset, in.size() - offset, out.data());
    for (std::size_t i = offset; i < in.size(); ++i) {
      ASSERT_EQ(out[i - offset], expectedHalf(in[i])) << "float bits " << std::hex << [&] {
        std::uint32_t u;
        std::memcpy(&u, &in[i], 4);
        return u;
      }();
    }
  }
}

// A very bright pixel or a far Depth is written as the largest half, not as an infinity that
// would spread through a blur or a grade; infinities stay, and the first such value is found.
TEST(HalfConversion, AFloatTooBigForAHalfBecomes65504AndInfinityStays) {
  const float inf = std::numeric_limits<float>::infinity();
  // Nine values: eight through the CPU's conversion where it has one, the last alone.
  const std::vector<float> in = {1.0f, 65504.0f, 65519.0f, 65520.0f, 1e5f, -3e38f, inf, -inf, 7e4f};
  std::vector<std::uint16_t> out(in.size());
  EXPECT_TRUE(floatsToHalves(in.data(), in.size(), out.data()));
  const std::vector<std::uint16_t> want = {0x3c00, 0x7bff, 0x7bff, 0x7bff, 0x7bff,
                                           0xfbff, 0x7c00, 0xfc00, 0x7bff};
  EXPECT_EQ(out, want);
  // Whether some float was too big is told, on a vector lane or in the tail alone; 65519 rounds
  // to 65504 and infinities and NaNs stay what they are, so none of them counts.
  EXPECT_FALSE(floatsToHalves(in.data(), 3, out.data()));
  EXPECT_TRUE(floatsToHalves(in.data() + 3, 1, out.data()));
  EXPECT_TRUE(floatsToHalves(in.data() + 1, 8, out.data()));  // 7e4 on the last of eight lanes
  const std::vector<float> inRange = {0.5f,  -65504.0f,     65519.0f, inf,     -inf,
                                      1e-9f, std::nanf(""), 3.0f,     65000.0f};
  EXPECT_FALSE(floatsToHalves(inRange.data(), inRange.size(), out.data()));
  EXPECT_FALSE(floatsToHalves(inRange.data() + 1, 8, out.data()));
  EXPECT_EQ(firstOverHalfRange(in.data(), in.size()), 3u);
  EXPECT_EQ(firstOverHalfRange(in.data() + 1, 4, 2), 1u);  // 65504, 65520, -3e38, -inf
  const std::vector<float> small = {0.0f, -65504.0f, inf, std::nanf("")};
  EXPECT_EQ(firstOverHalfRange(small.data(), small.size()), small.size());
}

// The first such value is found wherever it lies: in a block of 4096 or the next, on a vector
// lane or in the tail, whatever surrounds it (infinities and NaNs are never taken for it).
TEST(HalfConversion, TheFirstFloatTooBigForAHalfIsFoundAnywhere) {
  const float inf = std::numeric_limits<float>::infinity();
  for (std::size_t count : {1u, 3u, 4u, 7u, 4096u, 4099u, 9001u}) {
    std::vector<float> in(count);
    for (std::size_t i = 0; i < count; ++i) in[i] = i % 3 == 0 ? inf : i % 3 == 1 ? 6e4f : -1.0f;
    if (count > 2) in[2] = std::nanf("");
    EXPECT_EQ(firstOverHalfRange(in.data(), count), count) << count;
    for (std::size_t at : {std::size_t(0), count / 2, count - 1}) {
      std::vector<float> hit = in;
      hit[at] = at % 2 == 0 ? 65520.0f : -2e38f;
      if (at + 1 < count) hit[count - 1] = 1e6f;  // a later one does not count
      EXPECT_EQ(firstOverHalfRange(hit.data(), count), at) << count << " " << at;
    }
  }
}

// Samples that ZIP cannot shrink to nothing: a ramp with a hashed wobble, over several blocks.
Image busyImage(int w, int h, float wobble) {
  Image image(w, h, 4);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    image.pixels[i] = float(i % 97) / 97.0f + wobble * float((i * 2654435761u) % 1000) / 1000.0f;
  }
  return image;
}

TEST_F(ImageIoTest, AFrameThatRepeatsTheOneBeforeIsTheFileACompressionGives) {
  const Image a = busyImage(70, 50, 0.01f), b = busyImage(70, 50, 0.02f);
  const Image* frames[] = {&a, &a, &b, &b, &a};
  for (ExrCompression compression :
       {ExrCompression::Zip, ExrCompression::Zips, ExrCompression::Piz, ExrCompression::None}) {
    ExrWriteOptions fresh;
    fresh.compression = compression;
    fresh.attributes = {{"crackfx:plugin", "x"}};
    ExrWriteOptions copying = fresh;
    copying.repeats = std::make_shared<ExrRepeats>();
    for (int f = 0; f < 5; ++f) {
      fresh.frame = copying.frame = f;
      const std::string n = std::to_string(f);
      ASSERT_TRUE(writeExrAtomic(dir + "/fresh" + n + ".exr", *frames[f], fresh).ok());
      ASSERT_TRUE(writeExrAtomic(dir + "/copied" + n + ".exr", *frames[f], copying).ok());
      EXPECT_EQ(slurp(dir + "/fresh" + n + ".exr"), slurp(dir + "/copied" + n + ".exr"))
          << "frame " << f;
    }
    // Frames 1 and 3 repeat the frame before; frame 4 differs from frame 3. ZIP and ZIPS take
    // their chunks from it (of 16 rows, or of 1), the others the whole file.
    if (chunkedZip(compression)) {
      const int chunks = compression == ExrCompression::Zip ? 4 : 50;
      EXPECT_EQ(copying.repeats->reusedChunks(), 2 * chunks);
      EXPECT_EQ(copying.repeats->copies(), 0);
    } else {
      EXPECT_EQ(copying.repeats->copies(), 2);
    }
    std::system(("rm -f '" + dir + "'/*.exr").c_str());
  }
}

TEST_F(ImageIoTest, RepeatedChunksAreCopiedAndAChangedOneIsNot) {
  const Image rgba = busyImage(40, 33, 0.01f);
  HalfSamples half;
  half.width = 40, half.height = 33;
  for (int i = 0; i < 40 * 33; ++i) half.bits.push_back(std::uint16_t(i * 7 % 30000));
  std::vector<ExrChannel> channels = {{"A", &rgba, 3},
                                      {"B", &rgba, 2},
                                      {"depth.Z", &rgba, 0, true},
                                      {"id.Y", nullptr, 0, false, &half}};
  ExrWriteOptions copying;
  copying.repeats = std::make_shared<ExrRepeats>();
  ExrWriteOptions fresh;
  ASSERT_TRUE(writeChannelsExrAtomic(dir + "/c0.exr", channels, copying).ok());
  ASSERT_TRUE(writeChannelsExrAtomic(dir + "/c1.exr", channels, copying).ok());
  EXPECT_EQ(copying.repeats->reusedChunks(), 3);  // 33 rows: chunks of 16, 16 and 1
  half.bits[5] ^= 1;                              // the bottom row: the last chunk
  ASSERT_TRUE(writeChannelsExrAtomic(dir + "/c2.exr", channels, copying).ok());
  ASSERT_TRUE(writeChannelsExrAtomic(dir + "/f2.exr", channels, fresh).ok());
  EXPECT_EQ(copying.repeats->reusedChunks(), 5);
  EXPECT_EQ(slurp(dir + "/c0.exr"), slurp(dir + "/c1.exr"));
  EXPECT_EQ(slurp(dir + "/c2.exr"), slurp(dir + "/f2.exr"));
  EXPECT_NE(slurp(dir + "/c1.exr"), slurp(dir + "/c2.exr"));
}

// The ZIP writer of a sequence (each chunk compressed by us, the file around the chunks written
// without OpenEXR's OutputFile) writes the bytes of OpenEXR's own writer: on odd sizes, with
// every channel count from 1 to 6 (half and float, from an image or as half samples), in ZIP
// and ZIPS, with short names and with a name of 32 characters (OpenEXR's long-names flag), for
// a first frame, a repeat and a changed frame.
TEST_F(ImageIoTest, AZipSequenceWritesTheBytesOfOpenExrsWriter) {
  const char* names[] = {"R", "G", "A", "depth.Z", "id.Y", "B"};
  for (const auto& [w, h] : {std::pair{1, 1}, std::pair{3, 17}, std::pair{37, 33}}) {
    const Image a = busyImage(w, h, 0.01f), b = busyImage(w, h, 0.02f);
    HalfSamples half;
    half.width = w, half.height = h;
    for (int i = 0; i < w * h; ++i) half.bits.push_back(std::uint16_t(i * 7 % 30000));
    for (int count = 1; count <= 6; ++count) {
      for (bool allFloat : {false, true}) {
        for (ExrCompression compression : {ExrCompression::Zip, ExrCompression::Zips}) {
          for (bool longName : {false, true}) {
            ExrWriteOptions fresh;
            fresh.compression = compression;
            fresh.attributes = {
                {longName ? "crackfx:param:aNameOfThirtyTwoChars" : "crackfx:x", "value"}};
            ExrWriteOptions copying = fresh;
            copying.repeats = std::make_shared<ExrRepeats>();
            const Image* frames[] = {&a, &a, &b};
            for (int f = 0; f < 3; ++f) {
              std::vector<ExrChannel> channels;
              for (int c = 0; c < count; ++c) {
                const std::string name = names[c];
                if (name == "id.Y" && !allFloat) {
                  channels.push_back({name, nullptr, 0, false, &half});
                } else {
                  channels.push_back({name, frames[f], c % 4, allFloat || name == "depth.Z"});
                }
              }
              fresh.frame = copying.frame = f;
              ASSERT_TRUE(writeChannelsExrAtomic(dir + "/fresh.exr", channels, fresh).ok());
              ASSERT_TRUE(writeChannelsExrAtomic(dir + "/chunks.exr", channels, copying).ok());
              ASSERT_EQ(slurp(dir + "/fresh.exr"), slurp(dir + "/chunks.exr"))
                  << w << "x" << h << ", " << count << " channels, float " << allFloat << ", ZIPS "
                  << (compression == ExrCompression::Zips) << ", long name " << longName
                  << ", frame " << f;
            }
          }
        }
      }
    }
  }
}

TEST_F(ImageIoTest, FailedWritesLeaveNothing) {
  Image image(4, 4, 4, 1.0f);
  Status status = writeExrAtomic(dir + "/no/such/folder/f.exr", image, {});
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("does not exist"), std::string::npos);
  // The temporary file's name is taken by a folder: opening it fails midway.
  std::string path = dir + "/blocked.exr";
  ::mkdir(tempPathFor(path).c_str(), 0755);
  ::mkdir((tempPathFor(path) + "/x").c_str(), 0755);
  status = writeExrAtomic(path, image, {});
  EXPECT_FALSE(status.ok());
  struct stat st;
  EXPECT_NE(::stat(path.c_str(), &st), 0);  // no final file
}

}  // namespace
}  // namespace crackfx::io
