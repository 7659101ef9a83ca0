// The files a pipeline hands the host, written as other programs write them: luminance-chroma
// EXRs (OpenEXR's RgbaOutputFile), deep EXRs, a renderer's depth channel infinite where no
// surface is, multi-part EXRs and TIFFs of several pages.
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfDeepFrameBuffer.h>
#include <OpenEXR/ImfDeepScanLineOutputFile.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfMultiPartOutputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfOutputPart.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfRgbaFile.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <vector>

#include "io/colour.h"
#include "io/image_read.h"

namespace crackfx::io {
namespace {

constexpr int kW = 16, kH = 8;

// The test picture at file pixel (x, y), rows from the top: premultiplied colour and alpha
// that vary smoothly (luminance-chroma halves the chroma's resolution).
Imf::Rgba pixelAt(int x, int y) {
  const float a = 0.5f + 0.5f * float(x) / float(kW - 1);
  return Imf::Rgba((0.2f + 0.04f * float(x)) * a, 0.5f * a, (0.1f + 0.02f * float(y)) * a, a);
}

class PipelineFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ::unsetenv("OCIO");
    char pattern[] = "/tmp/crackfx_pipeline_XXXXXX";
    ASSERT_NE(::mkdtemp(pattern), nullptr);
    dir = pattern;
    ASSERT_TRUE(ColourConfig::loadDefault("", &colour).ok());
  }
  void TearDown() override { std::system(("rm -rf '" + dir + "'").c_str()); }

  Status read(const std::string& name, ReadResult* result) {
    ReadRequest request;
    request.path = dir + "/" + name;
    request.what = "clip Source";
    return readImage(*colour, request, result);
  }

  // A scan-line EXR of half R, G, B, A (the test picture) and a float Z of value `z`.
  void writeRgbaz(const std::string& name, float z) {
    Imf::Header header(kW, kH);
    for (const char* c : {"R", "G", "B", "A"}) header.channels().insert(c, Imf::Channel(Imf::HALF));
    header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
    std::vector<Imf::Rgba> rgba(kW * kH);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) rgba[y * kW + x] = pixelAt(x, y);
    std::vector<float> depth(kW * kH, z);
    Imf::FrameBuffer frame;
    const std::size_t xs = sizeof(Imf::Rgba), ys = xs * kW;
    char* base = reinterpret_cast<char*>(rgba.data());
    frame.insert("R", Imf::Slice(Imf::HALF, base + offsetof(Imf::Rgba, r), xs, ys));
    frame.insert("G", Imf::Slice(Imf::HALF, base + offsetof(Imf::Rgba, g), xs, ys));
    frame.insert("B", Imf::Slice(Imf::HALF, base + offsetof(Imf::Rgba, b), xs, ys));
    frame.insert("A", Imf::Slice(Imf::HALF, base + offsetof(Imf::Rgba, a), xs, ys));
    frame.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(depth.data()), sizeof(float),
                                 sizeof(float) * kW));
    Imf::OutputFile file((dir + "/" + name).c_str(), header);
    file.setFrameBuffer(frame);
    file.writePixels(kH);
  }

  std::string dir;
  std::unique_ptr<ColourConfig> colour;
};

// Y, RY, BY (the chroma at half resolution) and A: read as the colour they store, not refused
// for their subsampled channels. Luminance-chroma is lossy: each pixel within 2% of the picture,
// the alpha exact (it is stored as is).
TEST_F(PipelineFilesTest, ALuminanceChromaExrReadsAsTheColourItStores) {
  {
    Imf::RgbaOutputFile file((dir + "/yc.exr").c_str(), kW, kH, Imf::WRITE_YCA);
    std::vector<Imf::Rgba> pixels(kW * kH);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) pixels[y * kW + x] = pixelAt(x, y);
    file.setFrameBuffer(pixels.data(), 1, kW);
    file.writePixels(kH);
  }
  ReadResult result;
  Status status = read("yc.exr", &result);
  ASSERT_TRUE(status.ok()) << status.message();
  ASSERT_EQ(result.image.width, kW);
  ASSERT_EQ(result.image.height, kH);
  ASSERT_EQ(result.image.channels, 4);
  float worst = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const Imf::Rgba want = pixelAt(x, y);
      const float* got = result.image.at(x, kH - 1 - y);  // rows bottom first
      worst = std::max({worst, std::abs(got[0] - float(want.r)), std::abs(got[1] - float(want.g)),
                        std::abs(got[2] - float(want.b))});
      EXPECT_EQ(got[3], float(want.a)) << x << "," << y;
    }
  }
  EXPECT_LT(worst, 0.02);
}

TEST_F(PipelineFilesTest, ADeepExrIsRefusedByNameWithTheWayToFlattenIt) {
  Imf::Header header(kW, kH);
  header.channels().insert("A", Imf::Channel(Imf::HALF));
  header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
  header.setType(Imf::DEEPSCANLINE);
  header.compression() = Imf::ZIPS_COMPRESSION;
  {
    Imf::DeepScanLineOutputFile file((dir + "/deep.exr").c_str(), header);
    std::vector<unsigned> counts(kW * kH, 1);
    std::vector<half> a(kW * kH, half(1.0f));
    std::vector<float> z(kW * kH, 1.0f);
    std::vector<half*> ap(kW * kH);
    std::vector<float*> zp(kW * kH);
    for (int i = 0; i < kW * kH; ++i) {
      ap[i] = &a[i];
      zp[i] = &z[i];
    }
    Imf::DeepFrameBuffer frame;
    frame.insertSampleCountSlice(Imf::Slice(Imf::UINT, reinterpret_cast<char*>(counts.data()),
                                            sizeof(unsigned), sizeof(unsigned) * kW));
    frame.insert("A", Imf::DeepSlice(Imf::HALF, reinterpret_cast<char*>(ap.data()), sizeof(half*),
                                     sizeof(half*) * kW, sizeof(half)));
    frame.insert("Z", Imf::DeepSlice(Imf::FLOAT, reinterpret_cast<char*>(zp.data()), sizeof(float*),
                                     sizeof(float*) * kW, sizeof(float)));
    file.setFrameBuffer(frame);
    file.writePixels(kH);
  }
  ReadResult result;
  Status status = read("deep.exr", &result);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("clip Source image"), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("is a deep EXR"), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("--flatten"), std::string::npos) << status.message();
}

// A renderer writes its depth infinite (or NaN) where no surface is: the channel is not the
// picture, so the picture reads (a non-finite colour is refused: BadFilesGiveOneClearSentence).
TEST_F(PipelineFilesTest, AnInfiniteDepthChannelIsNotThePicture) {
  writeRgbaz("depth.exr", std::numeric_limits<float>::infinity());
  ReadResult result;
  Status status = read("depth.exr", &result);
  ASSERT_TRUE(status.ok()) << status.message();
  const Imf::Rgba want = pixelAt(3, 2);
  const float* got = result.image.at(3, kH - 1 - 2);
  EXPECT_EQ(got[0], float(want.r));
  EXPECT_EQ(got[3], float(want.a));

  writeRgbaz("nan-depth.exr", std::nanf(""));
  EXPECT_TRUE(read("nan-depth.exr", &result).ok());
}

// A multi-part EXR (a layer a part, as Nuke and renderers write them): the first part is read,
// and the note names it and the others.
TEST_F(PipelineFilesTest, AMultiPartExrSaysWhichPartIsRead) {
  std::vector<Imf::Header> headers;
  for (const char* name : {"beauty", "depth"}) {
    Imf::Header header(kW, kH);
    header.setName(name);
    header.setType(Imf::SCANLINEIMAGE);
    header.channels().insert(std::string(name) == "beauty" ? "R" : "Z", Imf::Channel(Imf::FLOAT));
    headers.push_back(header);
  }
  {
    Imf::MultiPartOutputFile file((dir + "/parts.exr").c_str(), headers.data(), 2);
    std::vector<float> values[2] = {std::vector<float>(kW * kH, 0.25f),
                                    std::vector<float>(kW * kH, 7.0f)};
    for (int part = 0; part < 2; ++part) {
      Imf::OutputPart out(file, part);
      Imf::FrameBuffer frame;
      frame.insert(part == 0 ? "R" : "Z",
                   Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(values[part].data()),
                              sizeof(float), sizeof(float) * kW));
      out.setFrameBuffer(frame);
      out.writePixels(kH);
    }
  }
  std::string note;
  ASSERT_TRUE(imagesBeyondTheFirst(dir + "/parts.exr", &note));
  EXPECT_NE(note.find("2 parts"), std::string::npos) << note;
  EXPECT_NE(note.find("'beauty', is read"), std::string::npos) << note;
  EXPECT_NE(note.find("'depth'"), std::string::npos) << note;
  ReadResult result;
  Status status = read("parts.exr", &result);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(result.image.at(0, 0)[0], 0.25f);  // grey from the first part's one channel

  writeRgbaz("single.exr", 1.0f);
  EXPECT_FALSE(imagesBeyondTheFirst(dir + "/single.exr", &note));
  EXPECT_FALSE(imagesBeyondTheFirst(dir + "/missing.exr", &note));
}

TEST_F(PipelineFilesTest, ATiffOfSeveralPagesSaysOnlyTheFirstIsRead) {
  const std::string path = dir + "/pages.tif";
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->supports("multiimage"));
  const OIIO::ImageSpec spec(kW, kH, 3, OIIO::TypeDesc::UINT8);
  const OIIO::ImageSpec specs[2] = {spec, spec};
  ASSERT_TRUE(out->open(path, 2, specs));
  std::vector<unsigned char> pixels(kW * kH * 3, 128);
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
  ASSERT_TRUE(out->open(path, spec, OIIO::ImageOutput::AppendSubimage));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
  ASSERT_TRUE(out->close());
  std::string note;
  ASSERT_TRUE(imagesBeyondTheFirst(path, &note));
  EXPECT_NE(note.find("2 subimages"), std::string::npos) << note;
  EXPECT_NE(note.find("only the first is read"), std::string::npos) << note;
}

}  // namespace
}  // namespace crackfx::io
