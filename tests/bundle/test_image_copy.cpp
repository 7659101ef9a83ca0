// OFX image memory to crackfx::Image: bounds, offsets, negative row bytes, components.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "image_copy.h"
#include "ofxImageEffect.h"

namespace crackfx::ofx {
namespace {

// An OFX-style buffer: `bounds` pixels, `channels` floats each, rows `pad` floats longer than
// needed, value of pixel (x, y), channel c = 1000 y + 10 x + c.
struct Buffer {
  std::vector<float> data;
  OfxPixels px;

  Buffer(OfxRectI bounds, OfxRectI rod, int channels, int pad, bool topFirst) {
    const int w = bounds.x2 - bounds.x1, h = bounds.y2 - bounds.y1;
    const int stride = w * channels + pad;
    data.assign(std::size_t(stride) * h, -1.0f);
    for (int y = bounds.y1; y < bounds.y2; ++y) {
      const int row = topFirst ? bounds.y2 - 1 - y : y - bounds.y1;
      for (int x = bounds.x1; x < bounds.x2; ++x) {
        for (int c = 0; c < channels; ++c) {
          data[std::size_t(row) * stride + std::size_t(x - bounds.x1) * channels + c] =
              float(1000 * y + 10 * x + c);
        }
      }
    }
    px.bounds = bounds;
    px.rod = rod;
    px.components = channels;
    const std::ptrdiff_t rowBytes = std::ptrdiff_t(stride) * std::ptrdiff_t(sizeof(float));
    if (topFirst) {
      px.data = data.data() + std::size_t(h - 1) * stride;  // bottom row is stored last
      px.rowBytes = -rowBytes;
    } else {
      px.data = data.data();
      px.rowBytes = rowBytes;
    }
  }
};

TEST(ImageCopy, RgbaFullFrameWithPaddedRows) {
  Buffer b({0, 0, 4, 3}, {0, 0, 4, 3}, 4, 3, false);
  Image out;
  ASSERT_TRUE(copyToImage(b.px, "Source", regionFrame(b.px), out));
  ASSERT_EQ(out.width, 4);
  ASSERT_EQ(out.height, 3);
  ASSERT_EQ(out.channels, 4);
  EXPECT_EQ(out.at(3, 2)[1], 2031.0f);
  EXPECT_EQ(out.at(0, 0)[3], 3.0f);
}

// An image of any region is placed in the frame by its bounds: pixel (x, y) of the host's image
// is pixel (x, y) of the frame, outside its bounds the frame is transparent black, and what
// lies beyond the frame is left out.
TEST(ImageCopy, AnImageIsPlacedInTheFrameByItsBounds) {
  Buffer b({-2, 1, 3, 5}, {-2, 1, 3, 5}, 4, 0, true);
  Image out;
  ASSERT_TRUE(copyToImage(b.px, "FrontMatte", FrameSize{4, 3}, out));
  ASSERT_EQ(out.width, 4);
  ASSERT_EQ(out.height, 3);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) {
      const bool supplied = x < 3 && y >= 1;
      for (int c = 0; c < 4; ++c) {
        EXPECT_EQ(out.at(x, y)[c], supplied ? float(1000 * y + 10 * x + c) : 0.0f)
            << x << "," << y << " channel " << c;
      }
    }
  }
  Image borrowed;
  EXPECT_FALSE(borrowFrameImage(b.px, FrameSize{4, 3}, borrowed));
}

// The same image is borrowed in place only in a frame its bounds cover exactly.
TEST(ImageCopy, AnImageIsBorrowedOnlyInAFrameOfItsBounds) {
  Buffer b({0, 0, 4, 3}, {0, 0, 4, 3}, 4, 0, false);
  Image out;
  EXPECT_TRUE(borrowFrameImage(b.px, FrameSize{4, 3}, out));
  EXPECT_FALSE(borrowFrameImage(b.px, FrameSize{5, 3}, out));
  EXPECT_FALSE(borrowFrameImage(b.px, FrameSize{4, 2}, out));
}

// A host's image whose region of definition is absurd (a few pixels of data in a frame of
// 2^31 - 1 pixels a side): refused with its size and the memory it needs, nothing allocated.
TEST(ImageCopy, AnAbsurdRegionOfDefinitionIsRefusedBeforeTheFrameIsMade) {
  Buffer b({0, 0, 4, 3}, {0, 0, 2147483647, 2147483647}, 4, 0, false);
  Image out;
  Status status = copyToImage(b.px, "Source", regionFrame(b.px), out);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("Source: the host's image is 2147483647 x 2147483647 pixels"),
            std::string::npos)
      << status.message();
  EXPECT_NE(status.message().find("EiB of memory"), std::string::npos) << status.message();
  EXPECT_TRUE(out.empty());
}

// Bounds without columns (or outside the frame) supply no pixel, and a host may give no data
// for them: the frame is transparent, nothing is read.
TEST(ImageCopy, BoundsWithoutPixelsGiveATransparentFrameWithoutReadingData) {
  OfxPixels px;
  px.bounds = {3, 0, 3, 2};  // two rows of no columns
  px.rod = {0, 0, 4, 2};
  px.components = 4;
  px.rowBytes = 64;
  Image out;
  ASSERT_TRUE(copyToImage(px, "Source", regionFrame(px), out));
  EXPECT_EQ(out.width, 4);
  EXPECT_EQ(out.at(3, 1)[3], 0.0f);
}

// Float RGBA or Alpha covering the frame, bottom row first, unpadded: used in place. Any other
// layout is copied (copyToImage).
TEST(ImageCopy, FrameImagesAreBorrowedOnlyWhenTheirLayoutIsAnImages) {
  for (int channels : {4, 1}) {
    Buffer b({0, 0, 4, 3}, {0, 0, 4, 3}, channels, 0, false);
    Image out;
    ASSERT_TRUE(borrowFrameImage(b.px, regionFrame(b.px), out)) << channels;
    const Image& in = out;  // a borrowed image is read through const access only
    EXPECT_TRUE(in.borrowed());
    EXPECT_EQ(in.data(), b.data.data());
    EXPECT_EQ(in.channels, channels);
    EXPECT_EQ(in.at(3, 2)[0], 2030.0f);
    Image copied;
    ASSERT_TRUE(copyToImage(b.px, "FrontMatte", regionFrame(b.px), copied));
    EXPECT_EQ(copied.pixels, std::vector<float>(out.data(), out.data() + out.sampleCount()));
  }
  const Buffer padded({0, 0, 4, 3}, {0, 0, 4, 3}, 4, 1, false);
  const Buffer topFirst({0, 0, 4, 3}, {0, 0, 4, 3}, 4, 0, true);
  const Buffer part({0, 0, 4, 2}, {0, 0, 4, 3}, 4, 0, false);
  const Buffer rgb({0, 0, 4, 3}, {0, 0, 4, 3}, 3, 0, false);
  for (const Buffer* b : {&padded, &topFirst, &part, &rgb}) {
    Image out;
    EXPECT_FALSE(borrowFrameImage(b->px, regionFrame(b->px), out));
    EXPECT_TRUE(out.empty());
  }
  Buffer shorts({0, 0, 4, 3}, {0, 0, 4, 3}, 4, 0, false);
  shorts.px.bytesPerSample = 2;
  Image out;
  EXPECT_FALSE(borrowFrameImage(shorts.px, regionFrame(shorts.px), out));
}

TEST(ImageCopy, NegativeRowBytesAndOffsetBoundsLandInFramePixels) {
  // The host supplies only x in [2, 5), y in [1, 3) of a 6 x 4 frame, stored top row first.
  Buffer b({2, 1, 5, 3}, {0, 0, 6, 4}, 4, 0, true);
  Image out;
  ASSERT_TRUE(copyToImage(b.px, "Source", regionFrame(b.px), out));
  ASSERT_EQ(out.width, 6);
  ASSERT_EQ(out.height, 4);
  EXPECT_EQ(out.at(2, 1)[0], 1020.0f);
  EXPECT_EQ(out.at(4, 2)[2], 2042.0f);
  EXPECT_EQ(out.at(1, 1)[0], 0.0f);  // not supplied: transparent black
  EXPECT_EQ(out.at(5, 3)[3], 0.0f);
}

TEST(ImageCopy, PixelsOutsideTheFrameAreDropped) {
  Buffer b({-2, -1, 3, 2}, {-2, -1, 3, 2}, 1, 1, false);
  Image out;
  ASSERT_TRUE(copyToImage(b.px, "FrontMatte", regionFrame(b.px), out));
  ASSERT_EQ(out.width, 3);
  ASSERT_EQ(out.height, 2);
  ASSERT_EQ(out.channels, 1);
  EXPECT_EQ(out.at(0, 0)[0], 0.0f);
  EXPECT_EQ(out.at(2, 1)[0], 1020.0f);
}

TEST(ImageCopy, RgbGetsOpaqueAlpha) {
  Buffer b({0, 0, 2, 2}, {0, 0, 2, 2}, 3, 0, false);
  Image out;
  ASSERT_TRUE(copyToImage(b.px, "Background", regionFrame(b.px), out));
  ASSERT_EQ(out.channels, 4);
  EXPECT_EQ(out.at(1, 1)[2], 1012.0f);
  EXPECT_EQ(out.at(1, 1)[3], 1.0f);
}

TEST(ImageCopy, EmptyOrStrangeImagesFailNamingTheClip) {
  Buffer b({0, 0, 2, 2}, {0, 0, 0, 0}, 4, 0, false);
  Image out;
  Status s = copyToImage(b.px, "Back Matte", regionFrame(b.px), out);
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("Back Matte"), std::string::npos);
  b.px.rod = {0, 0, 2, 2};
  b.px.components = 2;
  s = copyToImage(b.px, "Shadow Matte", regionFrame(b.px), out);
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("Shadow Matte"), std::string::npos);
}

TEST(ImageCopy, ComponentNames) {
  EXPECT_EQ(componentCount(kOfxImageComponentRGBA), 4);
  EXPECT_EQ(componentCount(kOfxImageComponentRGB), 3);
  EXPECT_EQ(componentCount(kOfxImageComponentAlpha), 1);
  EXPECT_EQ(componentCount(kOfxImageComponentNone), 0);
  EXPECT_EQ(componentCount(nullptr), 0);
}

}  // namespace
}  // namespace crackfx::ofx

namespace crackfx::ofx {
namespace {

TEST(ImageCopy, EightAndSixteenBitSamplesBecomeUnitFloatsAndBack) {
  const unsigned char bytes[8] = {0, 51, 255, 255, 128, 0, 0, 64};
  OfxPixels px;
  px.data = bytes;
  px.bounds = px.rod = {0, 0, 2, 1};
  px.rowBytes = 8;
  px.components = 4;
  px.bytesPerSample = 1;
  Image image;
  ASSERT_TRUE(copyToImage(px, "Source", regionFrame(px), image));
  EXPECT_FLOAT_EQ(image.at(0, 0)[1], 0.2f);
  EXPECT_FLOAT_EQ(image.at(0, 0)[3], 1.0f);
  EXPECT_FLOAT_EQ(image.at(1, 0)[3], 64.0f / 255.0f);

  std::uint16_t shorts[4] = {0, 0, 0, 0};
  OfxPixels out;
  out.data = shorts;
  out.bounds = out.rod = {0, 0, 1, 1};
  out.rowBytes = 8;
  out.components = 4;
  out.bytesPerSample = 2;
  Image src(1, 1, 4);
  src.pixels = {0.5f, 2.0f, -1.0f, 1.0f};
  copyFromImage(src, 0, 0, {0, 0, 1, 1}, out);
  EXPECT_EQ(shorts[0], 32768);  // 0.5 x 65535 rounded
  EXPECT_EQ(shorts[1], 65535);  // clamped
  EXPECT_EQ(shorts[2], 0);
  EXPECT_EQ(shorts[3], 65535);
}

// An unpremultiplied image (the host says so) is premultiplied as it is read, at any depth, and
// never borrowed; its alpha is left as it is, and so is an Alpha image's.
TEST(ImageCopy, UnpremultipliedImagesArePremultipliedAsTheyAreRead) {
  Buffer floats({0, 0, 4, 3}, {0, 0, 4, 3}, 4, 0, false);
  floats.px.unpremultiplied = true;
  Image borrowed;
  EXPECT_FALSE(borrowFrameImage(floats.px, regionFrame(floats.px), borrowed));
  Image image;
  ASSERT_TRUE(copyToImage(floats.px, "Source", regionFrame(floats.px), image));
  EXPECT_EQ(image.at(3, 2)[1], 2031.0f * 2033.0f);
  EXPECT_EQ(image.at(3, 2)[3], 2033.0f);

  const unsigned char bytes[8] = {255, 102, 51, 51, 200, 100, 50, 0};
  OfxPixels px;
  px.data = bytes;
  px.bounds = px.rod = {0, 0, 2, 1};
  px.rowBytes = 8;
  px.components = 4;
  px.bytesPerSample = 1;
  px.unpremultiplied = true;
  ASSERT_TRUE(copyToImage(px, "Background", regionFrame(px), image));
  EXPECT_EQ(image.at(0, 0)[0], 1.0f * (51.0f / 255.0f));
  EXPECT_EQ(image.at(0, 0)[1], (102.0f / 255.0f) * (51.0f / 255.0f));
  EXPECT_EQ(image.at(0, 0)[3], 51.0f / 255.0f);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(image.at(1, 0)[c], 0.0f) << c;

  Buffer alpha({0, 0, 4, 3}, {0, 0, 4, 3}, 1, 0, false);
  alpha.px.unpremultiplied = true;
  ASSERT_TRUE(copyToImage(alpha.px, "FrontMatte", regionFrame(alpha.px), image));
  EXPECT_EQ(image.at(3, 2)[0], 2030.0f);
}

TEST(ImageCopy, RowsTooShortForTheSaidDepthAreReadAtTheDepthTheyShowOrRefused) {
  OfxPixels px;
  px.bounds = px.rod = {0, 0, 720, 576};
  px.components = 4;
  px.bytesPerSample = 4;  // "float", but rows of 8-bit RGBA
  px.rowBytes = 720 * 4;
  std::string note;
  ASSERT_TRUE(checkLayout(px, "Source", note));
  EXPECT_EQ(px.bytesPerSample, 1);
  EXPECT_NE(note.find("8-bit"), std::string::npos);

  px.bytesPerSample = 4;
  px.rowBytes = 720 * 4 * 4;  // consistent: untouched
  note.clear();
  ASSERT_TRUE(checkLayout(px, "Source", note));
  EXPECT_EQ(px.bytesPerSample, 4);
  EXPECT_TRUE(note.empty());

  px.rowBytes = 1000;  // neither: never read past a row
  const Status s = checkLayout(px, "FrontMatte", note);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("FrontMatte"), std::string::npos);
}

}  // namespace
}  // namespace crackfx::ofx
