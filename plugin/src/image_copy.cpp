#include "image_copy.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>

#include "crackfx/memory_limit.h"
#include "ofxImageEffect.h"

namespace crackfx::ofx {

int componentCount(const char* components) {
  if (components == nullptr) return 0;
  if (std::strcmp(components, kOfxImageComponentRGBA) == 0) return 4;
  if (std::strcmp(components, kOfxImageComponentRGB) == 0) return 3;
  if (std::strcmp(components, kOfxImageComponentAlpha) == 0) return 1;
  return 0;
}

int depthBytes(const char* depth) {
  if (depth == nullptr) return 0;
  if (std::strcmp(depth, kOfxBitDepthFloat) == 0) return 4;
  if (std::strcmp(depth, kOfxBitDepthShort) == 0) return 2;
  if (std::strcmp(depth, kOfxBitDepthByte) == 0) return 1;
  return 0;
}

namespace {

const unsigned char* rowAt(const OfxPixels& px, int y) {
  return static_cast<const unsigned char*>(px.data) +
         std::ptrdiff_t(y - px.bounds.y1) * px.rowBytes;
}

// Sample i of a row, as a float. Divided, not multiplied by a rounded reciprocal: k/255 is then
// the float nearest to it, the very float a host gives for the same value at float depth.
float sampleAt(const unsigned char* row, std::ptrdiff_t i, int bytes) {
  switch (bytes) {
    case 1:
      return float(row[i]) / 255.0f;
    case 2: {
      std::uint16_t v;
      std::memcpy(&v, row + 2 * i, sizeof v);
      return float(v) / 65535.0f;
    }
    default: {
      float v;
      std::memcpy(&v, row + 4 * i, sizeof v);
      return v;
    }
  }
}

void storeSample(unsigned char* row, std::ptrdiff_t i, int bytes, float v) {
  if (bytes == 4) {
    std::memcpy(row + 4 * i, &v, sizeof v);
    return;
  }
  const double top = bytes == 1 ? 255.0 : 65535.0;
  const double clamped = v > 0 ? (v < 1 ? v : 1.0) : 0.0;  // NaN -> 0
  // Rounded in double: in float, v * 65535 + 0.5 is off by one near halves.
  const auto q = static_cast<std::uint32_t>(clamped * top + 0.5);
  if (bytes == 1) {
    row[i] = static_cast<unsigned char>(q);
  } else {
    const auto s = static_cast<std::uint16_t>(q);
    std::memcpy(row + 2 * i, &s, sizeof s);
  }
}

void premultiplyRow(float* rgba, int pixels) {
  for (float* p = rgba; p != rgba + std::ptrdiff_t(pixels) * 4; p += 4) {
    for (int c = 0; c < 3; ++c) p[c] *= p[3];
  }
}

}  // namespace

Status checkLayout(OfxPixels& px, const char* clipLabel, std::string& note) {
  const std::ptrdiff_t width = std::ptrdiff_t(px.bounds.x2) - px.bounds.x1;
  if (width <= 0 || px.bounds.y2 <= px.bounds.y1 || px.components == 0) return Status::success();
  const std::ptrdiff_t row = px.rowBytes < 0 ? -px.rowBytes : px.rowBytes;
  if (row >= width * px.components * px.bytesPerSample) return Status::success();
  for (int bytes : {2, 1}) {
    if (bytes < px.bytesPerSample && row == width * px.components * bytes) {
      note = std::string(clipLabel) + ": the host's pixels are " + std::to_string(8 * bytes) +
             "-bit though it says otherwise; they are read as " + std::to_string(8 * bytes) +
             "-bit";
      px.bytesPerSample = bytes;
      return Status::success();
    }
  }
  return Status::error(std::string(clipLabel) +
                       ": the host's image rows are shorter than its pixels need; check the "
                       "node's bit depth and channels");
}

FrameSize regionFrame(const OfxPixels& px) {
  return {px.rod.x2, px.rod.y2};
}

Status copyToImage(const OfxPixels& px, const char* clipLabel, FrameSize frame, Image& out) {
  const std::string clip = clipLabel;
  const int width = frame.width, height = frame.height;
  if (width <= 0 || height <= 0) {
    return Status::error(clip + ": the image is empty; connect a clip with pixels in it");
  }
  if (px.components != 1 && px.components != 3 && px.components != 4) {
    return Status::error(clip + ": unsupported channels; give it an RGBA or Alpha image");
  }
  if (px.bytesPerSample != 1 && px.bytesPerSample != 2 && px.bytesPerSample != 4) {
    return Status::error(clip + ": unsupported bit depth; give it 8-bit, 16-bit or float pixels");
  }
  if (px.data == nullptr && px.bounds.x2 > px.bounds.x1 && px.bounds.y2 > px.bounds.y1) {
    return Status::error(clip + ": the host gave an image without pixel data");
  }
  const int channels = px.components == 1 ? 1 : 4;
  // The frame is as big as the host says: checked against the memory before it is made.
  if (Status s = checkImageSize(clip + ": the host's image", width, height, 4.0 * channels); !s) {
    return s;
  }
  out = Image(width, height, channels, 0.0f);
  // Only pixels both supplied and inside the frame [0, width) x [0, height).
  const int x1 = std::max(px.bounds.x1, 0), x2 = std::min(px.bounds.x2, width);
  const int y1 = std::max(px.bounds.y1, 0), y2 = std::min(px.bounds.y2, height);
  const int n = px.components;
  if (x1 >= x2 || y1 >= y2) return Status::success();  // no pixel supplied (maybe no data)
  for (int y = y1; y < y2; ++y) {
    const unsigned char* row = rowAt(px, y);
    float* dst = out.at(x1, y);
    if (px.bytesPerSample == 4 && n == channels) {  // the common case: a plain copy
      std::memcpy(dst, row + std::ptrdiff_t(x1 - px.bounds.x1) * n * 4,
                  std::size_t(std::max(0, x2 - x1)) * std::size_t(channels) * sizeof(float));
    } else {
      for (int x = x1; x < x2; ++x) {
        const std::ptrdiff_t i = std::ptrdiff_t(x - px.bounds.x1) * n;
        float* p = dst + std::ptrdiff_t(x - x1) * channels;
        for (int c = 0; c < n; ++c) p[c] = sampleAt(row, i + c, px.bytesPerSample);
        if (n == 3) p[3] = 1.0f;
      }
    }
    if (px.unpremultiplied && n == 4) premultiplyRow(dst, x2 - x1);
  }
  return Status::success();
}

bool borrowFrameImage(const OfxPixels& px, FrameSize frame, Image& out) {
  const int width = frame.width, height = frame.height;
  if (width <= 0 || height <= 0 || px.data == nullptr || px.bytesPerSample != 4) return false;
  if (px.unpremultiplied && px.components == 4) return false;
  if (px.components != 1 && px.components != 4) return false;
  if (px.bounds.x1 != 0 || px.bounds.y1 != 0 || px.bounds.x2 != width || px.bounds.y2 != height) {
    return false;
  }
  if (px.rowBytes != std::ptrdiff_t(width) * px.components * std::ptrdiff_t(sizeof(float))) {
    return false;
  }
  out = Image::borrow(static_cast<const float*>(px.data), width, height, px.components);
  return true;
}

void copyFromImage(const Image& src, int originX, int originY, const OfxRectI& window,
                   const OfxPixels& dst) {
  for (int y = window.y1; y < window.y2; ++y) {
    auto* row = const_cast<unsigned char*>(rowAt(dst, y));
    const float* in = src.at(window.x1 - originX, y - originY);
    for (int x = window.x1; x < window.x2; ++x, in += 4) {
      const std::ptrdiff_t i = std::ptrdiff_t(x - dst.bounds.x1) * 4;
      for (int c = 0; c < 4; ++c) storeSample(row, i + c, dst.bytesPerSample, in[c]);
    }
  }
}

}  // namespace crackfx::ofx
