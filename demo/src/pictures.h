// Pictures for people from the demo's scene-linear frames: area-averaged thumbnails, 8-bit sRGB,
// contact sheets whose cells are labelled with their frame numbers. No file I/O here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace crackfx::demo {

// Opaque scene-linear RGB, top row first (as files and viewers order rows).
struct LinearRgb {
  int width = 0, height = 0;  // pixels
  std::vector<float> rgb;     // 3 floats a pixel

  LinearRgb() = default;
  LinearRgb(int w, int h) : width(w), height(h), rgb(std::size_t(w) * std::size_t(h) * 3, 0.0f) {}
  float* at(int x, int y) { return rgb.data() + (std::size_t(y) * width + x) * 3; }
  const float* at(int x, int y) const { return rgb.data() + (std::size_t(y) * width + x) * 3; }
};

// 8-bit sRGB-encoded RGB, top row first.
struct Picture {
  int width = 0, height = 0;        // pixels
  std::vector<std::uint8_t> bytes;  // 3 bytes a pixel

  Picture() = default;
  Picture(int w, int h, std::uint8_t fill = 0)
      : width(w), height(h), bytes(std::size_t(w) * std::size_t(h) * 3, fill) {}
  std::uint8_t* at(int x, int y) { return bytes.data() + (std::size_t(y) * width + x) * 3; }
  const std::uint8_t* at(int x, int y) const {
    return bytes.data() + (std::size_t(y) * width + x) * 3;
  }
};

// The sRGB transfer function (IEC 61966-2-1) of a scene-linear value, clamped to [0, 1],
// rounded to 8 bits.
std::uint8_t encodeSrgb(float linear);
Picture encodeSrgb(const LinearRgb& image);

// Every output pixel the average of the source area it covers (exact fractional weights), so
// thin ink lines fade instead of flickering between frames. Sizes >= 1.
LinearRgb resample(const LinearRgb& image, int width, int height);

// The size of a picture at most `maxWidth` wide with the aspect of width x height (no upscale).
void fitWidth(int width, int height, int maxWidth, int* outWidth, int* outHeight);

// Frame numbers drawn with a 5x7 pixel font scaled by `scale`, white on a dark box whose
// top-left corner is (x, y). Only digits and '-' are drawn; other characters leave a space.
void drawLabel(Picture& picture, int x, int y, int scale, const std::string& text);

// A grid of equal cells with a gutter between them and around them.
struct SheetLayout {
  int columns = 0, rows = 0;
  int cellWidth = 0, cellHeight = 0;  // pixels, the frames' aspect
  int gutter = 0;                     // pixels
  int width = 0, height = 0;          // the whole sheet
  int cellX(int index) const { return gutter + (index % columns) * (cellWidth + gutter); }
  int cellY(int index) const { return gutter + (index / columns) * (cellHeight + gutter); }
};

// Up to 3 frames in one row; more in rows of ceil(sqrt(count)) (9 frames: 3 x 3, like the
// paper's strips folded). The sheet is `sheetWidth` pixels wide.
SheetLayout layoutSheet(int count, int frameWidth, int frameHeight, int sheetWidth);

// The contact sheet of `frames` (any sizes; each is resampled to a cell), each labelled with
// its number from `labels`.
Picture contactSheet(const std::vector<LinearRgb>& frames, const std::vector<int>& labels,
                     int sheetWidth);

}  // namespace crackfx::demo
