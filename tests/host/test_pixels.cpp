// Conversions between the host's RGBA float frames and the components and depths a plug-in
// asks for in its clip preferences.
#include <gtest/gtest.h>

#include <cstring>

#include "ofx/clip.h"

namespace crackfx::host {
namespace {

Image frame() {
  Image image(3, 2, 4, 0.0f);
  float values[] = {0.0f, 0.25f, 0.5f, 1.0f, 1.5f, -0.5f};
  for (int i = 0; i < 6; ++i) {
    float* p = image.at(i % 3, i / 3);
    p[0] = values[i];
    p[1] = 0.5f;
    p[2] = 1.0f - values[i];
    p[3] = 0.75f;
  }
  return image;
}

TEST(Pixels, SizesOfComponentsAndDepths) {
  EXPECT_EQ(componentCount(kOfxImageComponentRGBA), 4);
  EXPECT_EQ(componentCount(kOfxImageComponentRGB), 3);
  EXPECT_EQ(componentCount(kOfxImageComponentAlpha), 1);
  EXPECT_EQ(componentCount(kOfxImageComponentYUVA), 0);  // not provided by this host
  EXPECT_EQ(bytesPerComponent(kOfxBitDepthFloat), 4);
  EXPECT_EQ(bytesPerComponent(kOfxBitDepthShort), 2);
  EXPECT_EQ(bytesPerComponent(kOfxBitDepthByte), 1);
  EXPECT_EQ(bytesPerComponent(kOfxBitDepthHalf), 0);
}

TEST(Pixels, FloatRgbaRoundTripsExactly) {
  Image src = frame();
  std::vector<unsigned char> packed;
  packPixels(src, src.rect(), kOfxImageComponentRGBA, kOfxBitDepthFloat, &packed);
  ASSERT_EQ(packed.size(), src.pixels.size() * sizeof(float));
  EXPECT_EQ(std::memcmp(packed.data(), src.pixels.data(), packed.size()), 0);
  Image back(3, 2, 4, 9.0f);
  unpackPixels(packed.data(), src.rect(), kOfxImageComponentRGBA, kOfxBitDepthFloat, &back);
  EXPECT_EQ(back.pixels, src.pixels);
}

TEST(Pixels, IntegerDepthsClampAndRound) {
  Image src = frame();
  std::vector<unsigned char> packed;
  packPixels(src, src.rect(), kOfxImageComponentRGBA, kOfxBitDepthByte, &packed);
  ASSERT_EQ(packed.size(), 3u * 2u * 4u);
  EXPECT_EQ(packed[4 * 1 + 0], 64);   // 0.25 * 255 = 63.75
  EXPECT_EQ(packed[4 * 4 + 0], 255);  // 1.5 clamps
  EXPECT_EQ(packed[4 * 5 + 0], 0);    // -0.5 clamps
  EXPECT_EQ(packed[4 * 0 + 3], 191);  // 0.75 * 255 = 191.25
  Image back(3, 2, 4, 0.0f);
  unpackPixels(packed.data(), src.rect(), kOfxImageComponentRGBA, kOfxBitDepthByte, &back);
  EXPECT_NEAR(back.at(1, 0)[0], 0.25f, 0.5f / 255.0f);
  packPixels(src, src.rect(), kOfxImageComponentRGBA, kOfxBitDepthShort, &packed);
  unpackPixels(packed.data(), src.rect(), kOfxImageComponentRGBA, kOfxBitDepthShort, &back);
  EXPECT_NEAR(back.at(2, 0)[0], 0.5f, 0.5f / 65535.0f);
  EXPECT_EQ(back.at(1, 1)[0], 1.0f);
}

TEST(Pixels, AlphaAndRgbImages) {
  Image src = frame();
  std::vector<unsigned char> packed;
  packPixels(src, src.rect(), kOfxImageComponentAlpha, kOfxBitDepthFloat, &packed);
  ASSERT_EQ(packed.size(), 6u * sizeof(float));
  float alpha = 0.0f;
  std::memcpy(&alpha, packed.data(), sizeof alpha);
  EXPECT_EQ(alpha, 0.75f);
  Image back(3, 2, 4, 0.0f);
  unpackPixels(packed.data(), src.rect(), kOfxImageComponentAlpha, kOfxBitDepthFloat, &back);
  EXPECT_EQ(back.at(0, 0)[0], 0.75f);  // an alpha image becomes a grey premultiplied matte
  EXPECT_EQ(back.at(0, 0)[3], 0.75f);
  packPixels(src, src.rect(), kOfxImageComponentRGB, kOfxBitDepthFloat, &packed);
  ASSERT_EQ(packed.size(), 6u * 3u * sizeof(float));
  unpackPixels(packed.data(), src.rect(), kOfxImageComponentRGB, kOfxBitDepthFloat, &back);
  EXPECT_EQ(back.at(2, 0)[2], 0.5f);
  EXPECT_EQ(back.at(2, 0)[3], 1.0f);  // RGB is opaque
}

TEST(Pixels, PackingASubRectangle) {
  Image src = frame();
  std::vector<unsigned char> packed;
  PixelRect rect{1, 1, 3, 2};
  packPixels(src, rect, kOfxImageComponentRGBA, kOfxBitDepthFloat, &packed);
  ASSERT_EQ(packed.size(), 2u * 4u * sizeof(float));
  float first = 0.0f;
  std::memcpy(&first, packed.data(), sizeof first);
  EXPECT_EQ(first, src.at(1, 1)[0]);
}

}  // namespace
}  // namespace crackfx::host
