// The scan-line EXR reader (io/exr_scanline_read.h) against OpenEXR's own decode: the same bits
// for every compression it takes, half and float, odd sizes and data windows anywhere; the
// files it does not take, and damaged ones, left to OpenEXR (false), never read otherwise.
#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "io/exr_scanline_read.h"

namespace crackfx::io {
namespace {

struct Case {
  Imf::Compression compression;
  int width, height;
  Imath::Box2i display;  // the data window is (left, top) on, width x height
  int left = 0, top = 0;
  bool half[5];          // per channel of "A B G R Y" (the ones written)
  const char* channels;  // e.g. "RGBA", "Y", "A", "RGB"
  Imf::LineOrder order = Imf::INCREASING_Y;
};

class ScanlineReadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/crackfx_scanline_XXXXXX";
    ASSERT_NE(::mkdtemp(pattern), nullptr);
    dir = pattern;
  }
  void TearDown() override { std::system(("rm -rf '" + dir + "'").c_str()); }

  // Samples with flat runs, ramps, noise, negatives, denormal halves and 0, so that every
  // compression has runs and literals to store.
  static float sample(std::mt19937& rng, int x, int y, int c) {
    switch ((x / 7 + y / 3 + c) % 5) {
      case 0:
        return 0.25f;
      case 1:
        return float(x) * 0.01f - float(y) * 0.003f;
      case 2:
        return std::uniform_real_distribution<float>(-4.0f, 4.0f)(rng);
      case 3: {
        Imath::half h;  // any finite half, either sign
        h.setBits(std::uint16_t(rng() % 0x7c00 | (rng() & 1) << 15));
        return float(h);
      }
      default:
        return 0.0f;
    }
  }

  // Writes the case with OpenEXR; the channels' values are the sample() stream.
  std::string write(const Case& k, const std::string& name) {
    const std::string path = dir + "/" + name;
    Imath::Box2i data(Imath::V2i(k.left, k.top),
                      Imath::V2i(k.left + k.width - 1, k.top + k.height - 1));
    Imf::Header header(k.display, data, 1.0f, Imath::V2f(0, 0), 1.0f, k.order, k.compression);
    const std::string names = k.channels;
    // OpenEXR writes a channel from samples of its own type.
    std::vector<std::vector<float>> planes(names.size());
    std::vector<std::vector<Imath::half>> halves(names.size());
    std::mt19937 rng(std::uint32_t(k.width * 131 + k.height * 7 + int(k.compression)));
    Imf::FrameBuffer frame;
    for (std::size_t c = 0; c < names.size(); ++c) {
      const std::string channel(1, names[c]);
      const bool half = k.half[std::string("ABGRY").find(names[c])];
      header.channels().insert(channel, Imf::Channel(half ? Imf::HALF : Imf::FLOAT));
      const std::size_t count = std::size_t(k.width) * std::size_t(k.height);
      planes[c].resize(count);
      for (int y = 0; y < k.height; ++y) {
        for (int x = 0; x < k.width; ++x) {
          planes[c][std::size_t(y) * std::size_t(k.width) + std::size_t(x)] =
              sample(rng, x, y, int(c));
        }
      }
      halves[c].assign(planes[c].begin(), planes[c].end());
      const std::size_t bytes = half ? 2 : 4;
      char* start = half ? reinterpret_cast<char*>(halves[c].data())
                         : reinterpret_cast<char*>(planes[c].data());
      char* origin = start - (std::ptrdiff_t(k.left) + std::ptrdiff_t(k.top) * k.width) *
                                 std::ptrdiff_t(bytes);
      frame.insert(channel, Imf::Slice(half ? Imf::HALF : Imf::FLOAT, origin, bytes,
                                       std::size_t(k.width) * bytes));
    }
    Imf::OutputFile out(path.c_str(), header);
    out.setFrameBuffer(frame);
    out.writePixels(k.height);
    return path;
  }

  // Every channel of the file as floats, interleaved in channel-list order, rows top first.
  struct Decoded {
    std::vector<std::string> names;
    std::vector<float> pixels;
    bool ok = false;
  };

  static std::vector<ExrFloatSlice> slicesFor(const Imf::Header& header, Decoded& out) {
    for (auto c = header.channels().begin(); c != header.channels().end(); ++c) {
      out.names.push_back(c.name());
    }
    const Imath::Box2i& data = header.dataWindow();
    const std::ptrdiff_t w = data.max.x - data.min.x + 1, h = data.max.y - data.min.y + 1;
    const std::ptrdiff_t n = std::ptrdiff_t(out.names.size());
    out.pixels.assign(std::size_t(w * h * n), -12345.0f);
    std::vector<ExrFloatSlice> slices;
    for (std::ptrdiff_t c = 0; c < n; ++c) {
      slices.push_back({out.names[std::size_t(c)], out.pixels.data() + c, n, n * w});
    }
    return slices;
  }

  static Decoded withOpenExr(const std::string& path) {
    Decoded out;
    try {
      Imf::InputFile file(path.c_str());
      const std::vector<ExrFloatSlice> slices = slicesFor(file.header(), out);
      const Imath::Box2i& data = file.header().dataWindow();
      Imf::FrameBuffer frame;
      for (const ExrFloatSlice& s : slices) {
        char* origin =
            reinterpret_cast<char*>(s.origin) -
            (std::ptrdiff_t(data.min.x) * s.xStride + std::ptrdiff_t(data.min.y) * s.yStride) * 4;
        frame.insert(s.channel, Imf::Slice(Imf::FLOAT, origin, std::size_t(s.xStride) * 4,
                                           std::size_t(s.yStride) * 4));
      }
      file.setFrameBuffer(frame);
      file.readPixels(data.min.y, data.max.y);
      out.ok = true;
    } catch (const std::exception&) {
      out.ok = false;
    }
    return out;
  }

  // readScanlineExr with the header OpenEXR reads (not ok when OpenEXR cannot open the file).
  static Decoded withReader(const std::string& path, bool* opened = nullptr) {
    Decoded out;
    if (opened != nullptr) *opened = false;
    try {
      Imf::InputFile file(path.c_str());
      if (opened != nullptr) *opened = true;
      const std::vector<ExrFloatSlice> slices = slicesFor(file.header(), out);
      out.ok = readScanlineExr(path, file.header(), slices);
    } catch (const std::exception&) {
      out.ok = false;
    }
    return out;
  }

  static bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * 4) == 0;
  }

  std::string dir;
};

const Imf::Compression kTaken[] = {Imf::NO_COMPRESSION, Imf::RLE_COMPRESSION, Imf::ZIPS_COMPRESSION,
                                   Imf::ZIP_COMPRESSION};

TEST_F(ScanlineReadTest, EveryCompressionItTakesGivesOpenExrsBits) {
  struct Shape {
    int width, height, left, top;
    Imath::Box2i display;
  };
  const Shape shapes[] = {
      {1, 1, 0, 0, Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(0, 0))},
      {37, 1, 0, 0, Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(36, 0))},
      {33, 17, 0, 0, Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(32, 16))},
      {64, 16, 0, 0, Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(63, 15))},
      {101, 35, -7, 12, Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(79, 39))},     // past the display
      {19, 21, 5, -30, Imath::Box2i(Imath::V2i(-40, -40), Imath::V2i(90, 90))},  // inside it
      {200, 49, 3, 3, Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(205, 51))},
  };
  struct Channels {
    const char* names;
    bool half[5];
  };
  const Channels sets[] = {
      {"RGBA", {false, false, false, false, false}}, {"RGBA", {true, true, true, true, true}},
      {"RGBA", {true, false, true, false, true}},  // A and G half
      {"Y", {false, false, false, false, false}},    {"Y", {true, true, true, true, true}},
      {"A", {true, true, true, true, true}},         {"RGB", {false, false, false, false, false}}};
  int files = 0;
  for (Imf::Compression compression : kTaken) {
    for (const Shape& shape : shapes) {
      for (const Channels& set : sets) {
        for (Imf::LineOrder order : {Imf::INCREASING_Y, Imf::DECREASING_Y}) {
          Case k{compression, shape.width, shape.height, shape.display, shape.left,
                 shape.top,   {},          set.names,    order};
          std::memcpy(k.half, set.half, sizeof k.half);
          const std::string path = write(k, "f" + std::to_string(files++) + ".exr");
          const Decoded ours = withReader(path), theirs = withOpenExr(path);
          const std::string what = path + " compression " + std::to_string(int(compression)) + " " +
                                   set.names + " " + std::to_string(shape.width) + "x" +
                                   std::to_string(shape.height);
          ASSERT_TRUE(theirs.ok) << what;
          ASSERT_TRUE(ours.ok) << what << ": not read";
          EXPECT_EQ(ours.names, theirs.names) << what;
          EXPECT_TRUE(sameBits(ours.pixels, theirs.pixels)) << what;
        }
      }
    }
  }
  EXPECT_EQ(files, 4 * 7 * 7 * 2);
}

TEST_F(ScanlineReadTest, ChannelsWithoutASliceAreSkippedAndTheRestPlacedByTheirStrides) {
  Case k{Imf::ZIP_COMPRESSION,
         45,
         40,
         Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(44, 39)),
         0,
         0,
         {true, false, true, false, true},
         "RGBA"};
  const std::string path = write(k, "strides.exr");
  const Decoded all = withOpenExr(path);  // A B G R, interleaved
  ASSERT_TRUE(all.ok);
  Imf::InputFile file(path.c_str());
  // G alone, rows flipped (the last file row first), two floats a pixel.
  std::vector<float> g(std::size_t(45 * 40 * 2), 7.0f);
  std::vector<ExrFloatSlice> slices{{"G", g.data() + std::size_t(39 * 45 * 2), 2, -45 * 2}};
  ASSERT_TRUE(readScanlineExr(path, file.header(), slices));
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 45; ++x) {
      const float want = all.pixels[(std::size_t(y) * 45 + std::size_t(x)) * 4 + 2];
      const float got = g[(std::size_t(39 - y) * 45 + std::size_t(x)) * 2];
      ASSERT_EQ(std::memcmp(&want, &got, 4), 0) << x << "," << y;
      ASSERT_EQ(g[(std::size_t(39 - y) * 45 + std::size_t(x)) * 2 + 1], 7.0f);
    }
  }
}

TEST_F(ScanlineReadTest, OtherCompressionsAndTiledFilesAreLeftToOpenExr) {
  for (Imf::Compression compression : {Imf::PIZ_COMPRESSION, Imf::PXR24_COMPRESSION,
                                       Imf::B44_COMPRESSION, Imf::DWAA_COMPRESSION}) {
    Case k{compression,
           40,
           20,
           Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(39, 19)),
           0,
           0,
           {true, true, true, true, true},
           "RGBA"};
    const std::string path = write(k, "other.exr");
    EXPECT_FALSE(withReader(path).ok) << int(compression);
  }
  const std::string tiled = dir + "/tiled.exr";
  ASSERT_EQ(std::system(("oiiotool --pattern checker 64x64 3 --tile 16 16 -d half -o '" + tiled +
                         "' 2>/dev/null")
                            .c_str()),
            0);
  bool opened = false;
  EXPECT_FALSE(withReader(tiled, &opened).ok);
  EXPECT_TRUE(opened);
}

// The last bytes of a ZIP file are its last chunk's Adler-32: a file whose check does not match
// its samples is OpenEXR's to refuse, never read.
TEST_F(ScanlineReadTest, AZipChunkWhoseCheckDoesNotMatchIsDeclined) {
  for (Imf::Compression compression : {Imf::ZIPS_COMPRESSION, Imf::ZIP_COMPRESSION}) {
    Case k{compression,
           50,
           20,
           Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(49, 19)),
           0,
           0,
           {true, true, true, true, true},
           "RGBA"};
    const std::string path = write(k, "check.exr");
    ASSERT_TRUE(withReader(path).ok);
    std::fstream file(path, std::ios::binary | std::ios::in | std::ios::out);
    file.seekg(-1, std::ios::end);
    const char last = char(file.get());
    file.seekp(-1, std::ios::end);
    file.put(char(last ^ 1));
    file.close();
    EXPECT_FALSE(withOpenExr(path).ok);
    EXPECT_FALSE(withReader(path).ok);
  }
}

// Damage anywhere (a byte changed, the file cut short) is never read into something OpenEXR
// would not give: where OpenEXR fails, the reader declines (and the caller's OpenEXR read says
// why); where it declines anyway, OpenEXR reads the file as before.
TEST_F(ScanlineReadTest, DamagedFilesAreDeclinedOrReadAsOpenExrReadsThem) {
  int declined = 0, read = 0;
  for (Imf::Compression compression : kTaken) {
    Case k{compression,
           70,
           40,
           Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(69, 39)),
           0,
           0,
           {true, false, true, false, true},
           "RGBA"};
    const std::string path = write(k, "sound.exr");
    std::ifstream in(path, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
    std::mt19937 rng(11u + unsigned(compression));
    for (int trial = 0; trial < 300; ++trial) {
      std::vector<char> damaged = bytes;
      if (trial % 3 == 0) {
        damaged.resize(rng() % bytes.size());
      } else {
        for (int n = 0; n < 1 + trial % 4; ++n)
          damaged[rng() % damaged.size()] ^= char(1 + rng() % 255);
      }
      const std::string bad = dir + "/bad.exr";
      std::ofstream(bad, std::ios::binary).write(damaged.data(), std::streamsize(damaged.size()));
      const Decoded ours = withReader(bad), theirs = withOpenExr(bad);
      if (!ours.ok) {
        ++declined;
        continue;
      }
      ++read;
      ASSERT_TRUE(theirs.ok) << "read a file OpenEXR refuses, trial " << trial;
      ASSERT_TRUE(sameBits(ours.pixels, theirs.pixels)) << "trial " << trial;
    }
  }
  EXPECT_GT(declined, 0);
  EXPECT_GT(read, 0);  // damage in places no sample depends on
}

}  // namespace
}  // namespace crackfx::io
