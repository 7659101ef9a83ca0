#include "pictures.h"

#include <algorithm>
#include <cmath>

namespace crackfx::demo {
namespace {

// Source pixels and weights that one output pixel of a 1D area resample covers.
struct Tap {
  int first = 0;
  std::vector<float> weights;  // sum to 1
};

std::vector<Tap> areaTaps(int from, int to) {
  std::vector<Tap> taps(static_cast<std::size_t>(to));
  const double scale = double(from) / double(to);
  for (int i = 0; i < to; ++i) {
    const double a = i * scale, b = (i + 1) * scale;
    Tap& tap = taps[std::size_t(i)];
    tap.first = std::min(from - 1, int(std::floor(a)));
    const int last = std::min(from - 1, std::max(tap.first, int(std::ceil(b)) - 1));
    for (int s = tap.first; s <= last; ++s) {
      const double overlap = std::min(b, s + 1.0) - std::max(a, double(s));
      tap.weights.push_back(float(std::max(0.0, overlap) / (b - a)));
    }
  }
  return taps;
}

// 5x7 glyphs, one row a byte (bit 4 is the left column), top row first.
const std::uint8_t* glyph(char c) {
  static const std::uint8_t kDigits[10][7] = {
      {0x0e, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0e}, {0x04, 0x0c, 0x04, 0x04, 0x04, 0x04, 0x0e},
      {0x0e, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1f}, {0x1f, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0e},
      {0x02, 0x06, 0x0a, 0x12, 0x1f, 0x02, 0x02}, {0x1f, 0x10, 0x1e, 0x01, 0x01, 0x11, 0x0e},
      {0x06, 0x08, 0x10, 0x1e, 0x11, 0x11, 0x0e}, {0x1f, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08},
      {0x0e, 0x11, 0x11, 0x0e, 0x11, 0x11, 0x0e}, {0x0e, 0x11, 0x11, 0x0f, 0x01, 0x02, 0x0c}};
  static const std::uint8_t kMinus[7] = {0, 0, 0, 0x1f, 0, 0, 0};
  if (c >= '0' && c <= '9') return kDigits[c - '0'];
  if (c == '-') return kMinus;
  return nullptr;
}

void fillRect(Picture& picture, int x0, int y0, int x1, int y1, std::uint8_t r, std::uint8_t g,
              std::uint8_t b) {
  for (int y = std::max(0, y0); y < std::min(picture.height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(picture.width, x1); ++x) {
      std::uint8_t* p = picture.at(x, y);
      p[0] = r;
      p[1] = g;
      p[2] = b;
    }
  }
}

}  // namespace

std::uint8_t encodeSrgb(float linear) {
  const double c = std::clamp(double(linear), 0.0, 1.0);
  const double v = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(v * 255.0));
}

Picture encodeSrgb(const LinearRgb& image) {
  Picture out(image.width, image.height);
  for (std::size_t i = 0; i < image.rgb.size(); ++i) out.bytes[i] = encodeSrgb(image.rgb[i]);
  return out;
}

LinearRgb resample(const LinearRgb& image, int width, int height) {
  const std::vector<Tap> across = areaTaps(image.width, width);
  const std::vector<Tap> down = areaTaps(image.height, height);
  LinearRgb rows(width, image.height);  // resampled across first
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < width; ++x) {
      const Tap& tap = across[std::size_t(x)];
      float* d = rows.at(x, y);
      for (std::size_t k = 0; k < tap.weights.size(); ++k) {
        const float* s = image.at(tap.first + int(k), y);
        for (int c = 0; c < 3; ++c) d[c] += tap.weights[k] * s[c];
      }
    }
  }
  LinearRgb out(width, height);
  for (int y = 0; y < height; ++y) {
    const Tap& tap = down[std::size_t(y)];
    for (std::size_t k = 0; k < tap.weights.size(); ++k) {
      const float w = tap.weights[k];
      for (int x = 0; x < width; ++x) {
        const float* s = rows.at(x, tap.first + int(k));
        float* d = out.at(x, y);
        for (int c = 0; c < 3; ++c) d[c] += w * s[c];
      }
    }
  }
  return out;
}

void fitWidth(int width, int height, int maxWidth, int* outWidth, int* outHeight) {
  const int w = std::max(1, std::min(width, maxWidth));
  *outWidth = w;
  *outHeight = std::max(1, int(std::lround(double(height) * w / width)));
}

void drawLabel(Picture& picture, int x, int y, int scale, const std::string& text) {
  const int pad = scale, advance = 6 * scale;
  const int boxW = int(text.size()) * advance - scale + 2 * pad, boxH = 7 * scale + 2 * pad;
  fillRect(picture, x, y, x + boxW, y + boxH, 0x1f, 0x1a, 0x1c);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const std::uint8_t* rows = glyph(text[i]);
    if (!rows) continue;
    const int gx = x + pad + int(i) * advance, gy = y + pad;
    for (int r = 0; r < 7; ++r) {
      for (int c = 0; c < 5; ++c) {
        if (!(rows[r] & (0x10 >> c))) continue;
        fillRect(picture, gx + c * scale, gy + r * scale, gx + (c + 1) * scale,
                 gy + (r + 1) * scale, 0xff, 0xff, 0xff);
      }
    }
  }
}

SheetLayout layoutSheet(int count, int frameWidth, int frameHeight, int sheetWidth) {
  SheetLayout l;
  count = std::max(1, count);
  l.columns = count <= 3 ? count : int(std::ceil(std::sqrt(double(count))));
  l.rows = (count + l.columns - 1) / l.columns;
  l.gutter = std::max(2, sheetWidth / 240);
  l.cellWidth = std::max(1, (sheetWidth - (l.columns + 1) * l.gutter) / l.columns);
  l.cellHeight = std::max(1, int(std::lround(double(frameHeight) * l.cellWidth / frameWidth)));
  l.width = l.columns * l.cellWidth + (l.columns + 1) * l.gutter;
  l.height = l.rows * l.cellHeight + (l.rows + 1) * l.gutter;
  return l;
}

Picture contactSheet(const std::vector<LinearRgb>& frames, const std::vector<int>& labels,
                     int sheetWidth) {
  if (frames.empty()) return {};
  const SheetLayout l =
      layoutSheet(int(frames.size()), frames[0].width, frames[0].height, sheetWidth);
  Picture sheet(l.width, l.height, 0x1f);  // the ink colour between the cells
  const int scale = std::max(1, int(std::lround(l.cellHeight / 80.0)));  // digits ~1/11 of a cell
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Picture cell = encodeSrgb(resample(frames[i], l.cellWidth, l.cellHeight));
    const int x0 = l.cellX(int(i)), y0 = l.cellY(int(i));
    for (int y = 0; y < cell.height; ++y) {
      std::copy(cell.at(0, y), cell.at(0, y) + 3 * cell.width, sheet.at(x0, y0 + y));
    }
    if (i < labels.size()) drawLabel(sheet, x0, y0, scale, std::to_string(labels[i]));
  }
  return sheet;
}

}  // namespace crackfx::demo
