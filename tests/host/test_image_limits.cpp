// Clip images too big to read: a header that declares more pixels than the process can hold is
// refused, naming the size and the memory it needs, before anything of that size is allocated;
// and the same file reads once the memory is there.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "io/colour.h"
#include "io/image_read.h"

namespace crackfx::io {
namespace {

// A scanline EXR header (R, G, B, A half, ZIP) with these windows and a zeroed line offset
// table: what a few-KB file declaring any size looks like.
std::string exrHeader(int dx0, int dy0, int dx1, int dy1, int fx0, int fy0, int fx1, int fy1,
                      std::int32_t commentBytes = -1) {
  std::string out;
  auto i32 = [&](std::int32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  auto attribute = [&](const char* name, const char* type, int size) {
    out.append(name).push_back('\0');
    out.append(type).push_back('\0');
    i32(size);
  };
  i32(20000630);
  i32(2);
  attribute("channels", "chlist", 4 * 18 + 1);
  for (const char* channel : {"A", "B", "G", "R"}) {
    out.append(channel).push_back('\0');
    for (std::int32_t v : {1, 0, 1, 1}) i32(v);  // half; pLinear and reserved; sampling 1, 1
  }
  out.push_back('\0');
  attribute("compression", "compression", 1);
  out.push_back('\3');  // ZIP, 16 lines a chunk
  attribute("dataWindow", "box2i", 16);
  for (int v : {dx0, dy0, dx1, dy1}) i32(v);
  attribute("displayWindow", "box2i", 16);
  for (int v : {fx0, fy0, fx1, fy1}) i32(v);
  attribute("lineOrder", "lineOrder", 1);
  out.push_back('\0');
  attribute("pixelAspectRatio", "float", 4);
  const float one = 1.0f;
  out.append(reinterpret_cast<const char*>(&one), 4);
  attribute("screenWindowCenter", "v2f", 8);
  out.append(8, '\0');
  attribute("screenWindowWidth", "float", 4);
  out.append(reinterpret_cast<const char*>(&one), 4);
  if (commentBytes >= 0) {  // a string attribute that says it is this long, followed by little
    attribute("comments", "string", commentBytes);
    out.append("a short comment");
  }
  out.push_back('\0');
  const std::int64_t chunks = (std::int64_t(dy1) - dy0 + 16) / 16;
  out.append(std::size_t(chunks > 0 && chunks < 100000 ? chunks : 1) * 8, '\0');
  return out;
}

class ImageLimitsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ::unsetenv("OCIO");
    ::unsetenv("CRACKFX_MEMORY_LIMIT");
    char pattern[] = "/tmp/crackfx_limits_XXXXXX";
    ASSERT_NE(::mkdtemp(pattern), nullptr);
    dir = pattern;
    ASSERT_TRUE(ColourConfig::loadDefault("", &colour).ok());
  }
  void TearDown() override {
    ::unsetenv("CRACKFX_MEMORY_LIMIT");
    std::system(("rm -rf '" + dir + "'").c_str());
  }
  std::string file(const std::string& name, const std::string& bytes) {
    std::ofstream(dir + "/" + name, std::ios::binary) << bytes;
    return dir + "/" + name;
  }
  std::string image(const std::string& name, int width, int height) {
    auto out = OIIO::ImageOutput::create(name);
    OIIO::ImageSpec spec(width, height, 4, OIIO::TypeDesc::UINT8);
    std::vector<unsigned char> pixels(std::size_t(width) * height * 4, 200);
    EXPECT_TRUE(out && out->open(dir + "/" + name, spec) &&
                out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) && out->close());
    return dir + "/" + name;
  }
  Status read(const std::string& path, bool matte = false) {
    ReadRequest request;
    request.path = path;
    request.what = "clip Source";
    request.matte = matte;
    request.alphaOnly = matte;
    ReadResult result;
    return readImage(*colour, request, &result);
  }
  long peakKilobytes() {
    struct rusage usage;
    ::getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
  }

  std::string dir;
  std::unique_ptr<ColourConfig> colour;
};

TEST_F(ImageLimitsTest, AHeaderOf60000By60000PixelsIsRefusedWithItsSizeBeforeAllocating) {
  const std::string path = file("huge.exr", exrHeader(0, 0, 59999, 59999, 0, 0, 59999, 59999));
  const long before = peakKilobytes();
  for (bool matte : {false, true}) {
    Status status = read(path, matte);
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.message().find("'" + path + "' is 60000 x 60000 pixels"), std::string::npos)
        << status.message();
    EXPECT_NE(status.message().find("GiB of memory"), std::string::npos) << status.message();
    EXPECT_EQ(status.message().find("bad_alloc"), std::string::npos) << status.message();
  }
  EXPECT_LT(peakKilobytes() - before, 100 * 1024);  // nothing near the declared size was made
}

TEST_F(ImageLimitsTest, AnAttributeLongerThanTheFileIsRefusedAtOnce) {
  const std::string path = file("comment.exr", exrHeader(0, 0, 7, 7, 0, 0, 7, 7, 1694498884));
  const long before = peakKilobytes();
  Status status = read(path);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("Invalid size 1694498884"), std::string::npos)
      << status.message();
  EXPECT_LT(peakKilobytes() - before, 100 * 1024);  // OpenEXR's C++ reader would make 1.6 GB
}

TEST_F(ImageLimitsTest, WindowsSpanningTheWholeIntRangeAreRefusedNotOverflowed) {
  Status display = read(
      file("display.exr", exrHeader(0, 0, 9, 9, -2147483647, -2147483647, 2147483646, 2147483646)));
  ASSERT_FALSE(display.ok());
  EXPECT_NE(display.message().find("cannot read clip Source"), std::string::npos)
      << display.message();  // OpenEXR refuses such a window itself
  Status wide = read(file("wide.exr", exrHeader(0, 0, 9, 9, 0, 0, 999999, 999999)));
  ASSERT_FALSE(wide.ok());
  EXPECT_NE(wide.message().find("1000000 x 1000000 pixels and needs 14.6 TiB"), std::string::npos)
      << wide.message();
}

TEST_F(ImageLimitsTest, FilesOfEveryReaderAreRefusedOverTheMemoryLimitAndReadUnderIt) {
  const std::string png = image("plate.png", 512, 256);
  const std::string exr = image("plate.exr", 512, 256);
  for (const std::string& path : {png, exr}) {
    EXPECT_TRUE(read(path).ok()) << path;
    ::setenv("CRACKFX_MEMORY_LIMIT", "1M", 1);
    Status status = read(path);
    ASSERT_FALSE(status.ok()) << path;
    EXPECT_NE(status.message().find("is 512 x 256 pixels and needs"), std::string::npos)
        << status.message();
    EXPECT_NE(status.message().find("more than the 1.0 MiB this process may use"),
              std::string::npos)
        << status.message();
    ::setenv("CRACKFX_MEMORY_LIMIT", "64M", 1);
    EXPECT_TRUE(read(path).ok()) << path;
    ::unsetenv("CRACKFX_MEMORY_LIMIT");
  }
}

}  // namespace
}  // namespace crackfx::io
