#include "crackfx/layers.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "crackfx/parallel.h"
#include "crackfx/profile.h"
#include "layers/matte_gap.h"
#include "layers/outline_band.h"
#include "layers/partial_cover.h"
#include "layers/pinholes.h"
#include "layers/push_pull.h"
#include "layers/row_fill.h"
#include "layers/texture_fill.h"

namespace crackfx {
namespace {

std::string sizeText(const Image& image) {
  return std::to_string(image.width) + "x" + std::to_string(image.height);
}

// First non-finite value of `image` in row-major order (bottom row first), if any. Each row is
// searched on its own (on `threads`), then the first row with one is taken.
bool findNonFinite(const Image& image, int threads, int& px, int& py) {
  std::vector<int> firstInRow(std::size_t(image.height), -1);  // sample index, -1: none
  detail::forRows(image.height, threads, [&](int y) {
    const float* row = image.row(y);
    for (int i = 0; i < image.width * image.channels; ++i) {
      if (!std::isfinite(row[i])) {
        firstInRow[std::size_t(y)] = i;
        return;
      }
    }
  });
  for (int y = 0; y < image.height; ++y) {
    if (firstInRow[std::size_t(y)] < 0) continue;
    px = firstInRow[std::size_t(y)] / image.channels;
    py = y;
    return true;
  }
  return false;
}

// A matte runs from 0 to 1 (a grade may push it a little past either end, and mattes merged with
// a Plus add up where they overlap; such values are clamped). Values far over 1 are integer code
// values stored as floats (0 to 255 from an 8-bit file converted without scaling).
constexpr float kMaxMatteValue = 8.0f;

// The largest value of the matte's channel (matteChannel) and its first pixel, in row-major order
// from the bottom row.
float largestMatteValue(const Image& image, int threads, int& px, int& py) {
  const int channel = matteChannel(image);
  std::vector<float> largest(std::size_t(image.height), 0.0f);
  std::vector<int> at(std::size_t(image.height), 0);
  detail::forRows(image.height, threads, [&](int y) {
    const float* row = image.row(y) + channel;
    for (int x = 0; x < image.width; ++x) {
      const float v = row[std::size_t(x) * std::size_t(image.channels)];
      if (v > largest[std::size_t(y)]) {
        largest[std::size_t(y)] = v;
        at[std::size_t(y)] = x;
      }
    }
  });
  float best = 0.0f;
  for (int y = 0; y < image.height; ++y) {
    if (largest[std::size_t(y)] <= best) continue;
    best = largest[std::size_t(y)];
    px = at[std::size_t(y)];
    py = y;
  }
  return best;
}

std::string codeValueText(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", double(v));
  return text;
}

Status checkMatteRange(const Image& image, const char* clip, int threads) {
  int x = 0, y = 0;
  const float largest = largestMatteValue(image, threads, x, y);
  if (!(largest > kMaxMatteValue)) return Status::success();
  const int scale = largest <= 255.5f ? 255 : largest <= 1023.5f ? 1023 : 65535;
  return Status::error(
      std::string(clip) + " has values up to " + codeValueText(largest) + " (first at pixel " +
      std::to_string(x) + ", " + std::to_string(y) +
      ") where a matte runs from 0 to 1: they look like integer code values (0 to " +
      std::to_string(scale) + ") stored as floats; divide " + clip + " by " +
      std::to_string(scale) + " (a Multiply node by 1/" + std::to_string(scale) +
      "; oiiotool FILE --mulc " + codeValueText(1.0f / float(scale)) + " -o FILE)");
}

Status checkClip(const Image& image, const char* clip, const Image& plate, bool rgba, int threads) {
  if (image.empty() || image.width != plate.width || image.height != plate.height) {
    return Status::error(std::string(clip) + " is " + sizeText(image) + " but Source is " +
                         sizeText(plate) + ": give every input the plate's size (reformat " + clip +
                         " to the plate)");
  }
  if (rgba && image.channels != 3 && image.channels != 4) {
    return Status::error(std::string(clip) + " has " + std::to_string(image.channels) +
                         " channels: connect an RGB or RGBA image");
  }
  int x = 0, y = 0;
  if (findNonFinite(image, threads, x, y)) {
    return Status::error(std::string(clip) + " has NaN or infinite values (first at pixel " +
                         std::to_string(x) + ", " + std::to_string(y) +
                         "): clamp or fix it upstream");
  }
  return rgba ? Status::success() : checkMatteRange(image, clip, threads);
}

// RGBA copy (RGB gets alpha 1), so every texture below has four channels.
Image toRgba(const Image& image) {
  if (image.channels == 4) return image;
  Image out(image.width, image.height, 4, 1.0f);
  const std::size_t n = std::size_t(image.width) * image.height;
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) out.pixels[i * 4 + c] = image.data()[i * image.channels + c];
  }
  return out;
}

// Coverage in [0, 1] from a matte (its matteChannel): mattes may overshoot (filtered edges)
// and are clamped.
Image coverageOf(const Image& image, int threads) {
  Image m(image.width, image.height, 1);
  const int channel = matteChannel(image);
  detail::forRows(image.height, threads, [&](int y) {
    const float* in = image.row(y) + channel;
    float* out = m.row(y);
    for (int x = 0; x < image.width; ++x) {
      out[x] = std::clamp(in[std::size_t(x) * std::size_t(image.channels)], 0.0f, 1.0f);
    }
  });
  return m;
}

// True when no pixel is above 0 (rows searched on `threads`).
bool allZero(const Image& matte, int threads) {
  std::vector<char> covered(std::size_t(matte.height), 0);
  detail::forRows(matte.height, threads, [&](int y) {
    const float* row = matte.row(y);
    covered[std::size_t(y)] = std::any_of(row, row + matte.width, [](float v) { return v > 0.0f; });
  });
  return std::none_of(covered.begin(), covered.end(), [](char c) { return c != 0; });
}

// The box of the pixels a matte covers (> 0).
PixelRect coveredBox(const Image& matte, int threads) {
  return detail::boxWhere(matte, threads, [](float v) { return v > 0.0f; });
}

// The areas of the given mattes and of the part of each beyond the other (its coverage over the
// other's: 0 along an antialiased edge the two share).
Layers::Overlap overlapOf(const Image& front, const Image& back, int threads) {
  std::vector<Layers::Overlap> rows(std::size_t(front.height));
  detail::forRows(front.height, threads, [&](int y) {
    const float* f = front.row(y);
    const float* b = back.row(y);
    Layers::Overlap& o = rows[std::size_t(y)];
    for (int x = 0; x < front.width; ++x) {
      o.front += f[x];
      o.back += b[x];
      o.frontAlone += std::max(f[x] - b[x], 0.0f);
      o.backAlone += std::max(b[x] - f[x], 0.0f);
    }
  });
  Layers::Overlap sum;
  for (const Layers::Overlap& o : rows) {  // in row order: the same sums on any thread count
    sum.front += o.front;
    sum.back += o.back;
    sum.frontAlone += o.frontAlone;
    sum.backAlone += o.backAlone;
  }
  return sum;
}

// The plate times the matte over `window`.
Image multiply(const Image& rgba, const Image& matte, const PixelRect& window, int threads) {
  Image out(window, 4);
  detail::forRows(window.height(), threads, [&](int y) {
    const float* m = matte.row(window.y1 + y) + window.x1;
    const float* in = rgba.row(window.y1 + y) + std::size_t(window.x1) * 4;
    float* o = out.row(y);
    for (int x = 0; x < window.width(); ++x) {
      for (int c = 0; c < 4; ++c) o[4 * x + c] = in[4 * x + c] * m[x];
    }
  });
  return out;
}

// Weight of the plate's pixels as evidence of the back half's colour, over `window`: only
// pixels where it shows (almost) fully, since antialiased edge pixels mix in the front half or
// the background. Without any such pixel, the plate inside BH is the only evidence.
Image backFillWeight(const Layers& l, const PixelRect& window) {
  Image w(window, 1);
  double total = 0;
  for (int y = 0; y < window.height(); ++y) {
    const float* visible = l.backVisible.row(window.y1 + y) + window.x1;
    float* o = w.row(y);
    for (int x = 0; x < window.width(); ++x) {
      o[x] = std::clamp((visible[x] - 0.9f) * 10.0f, 0.0f, 1.0f);
      total += o[x];
    }
  }
  if (total < 1.0) {
    for (int y = 0; y < window.height(); ++y) {
      const float* back = l.matte[kBackLayer].row(window.y1 + y) + window.x1;
      std::copy(back, back + window.width(), w.row(y));
    }
  }
  return w;
}

// BH texture over `window`: the plate where BH shows, the fill where FH hides it, plate x
// visible + fill x hidden. The fill (push-pull from the visible part over the window, or the
// given back texture) is only computed where FH hides something.
Image backTexture(const Layers& l, const Image& plate, const Image* given, const PixelRect& window,
                  int threads) {
  const Image weight = backFillWeight(l, window);
  Image above;
  const bool pyramid = given == nullptr && (window.width() > 1 || window.height() > 1);
  if (pyramid) above = detail::pushPullAbove(plate, weight, threads);
  Image out(window, 4);
  detail::forRows(window.height(), threads, [&](int wy) {
    const int y = window.y1 + wy;
    const float* visible = l.backVisible.row(y);
    const float* back = l.matte[kBackLayer].row(y);
    const float* front = l.matte[kFrontLayer].row(y);
    for (int wx = 0; wx < window.width(); ++wx) {
      const int x = window.x1 + wx;
      const float* p = plate.at(x, y);
      float* o = out.at(wx, wy);
      for (int c = 0; c < 4; ++c) o[c] = p[c] * visible[x];
      const float hidden = back[x] * front[x];
      if (hidden == 0.0f) continue;
      float fill[4];
      if (given != nullptr) {
        const float* g = given->at(x, y);
        for (int c = 0; c < 4; ++c) fill[c] = given->channels == 4 ? g[c] : c < 3 ? g[c] : 1.0f;
      } else if (pyramid) {
        detail::pushPullPixel(plate, weight, above, wx, wy, fill);
      } else {  // a single pixel: the fill is its own weighted colour
        for (int c = 0; c < 4; ++c) fill[c] = p[c] * std::clamp(weight.pixels[0], 0.0f, 1.0f);
      }
      for (int c = 0; c < 4; ++c) o[c] += fill[c] * hidden;
    }
  });
  return out;
}

constexpr float kNoCoverage = 1.0f / 512.0f;  // less of the object than this: none, invisible

// Weight of the plate as evidence of the background, 0 or 1: 0 on everything painted by the
// object (its mattes with the outline band, and its shadow with `withShadow`) grown by one
// pixel, 1 elsewhere. Hard, since a pixel partly covered by the object is best replaced whole
// by the fill: a share of its colour kept would keep a share of the object (the clean
// background has none), and the rows' sides are then clean background only.
Image backgroundWeight(const Layers& l, bool withShadow, int threads) {
  const bool shadow = withShadow && !l.shadowMatte.empty();
  auto coverage = [&](int x, int y) {
    const std::size_t i = std::size_t(y) * l.width + x;
    float v = l.matte[kFrontLayer].data()[i];
    if (l.hasBack()) v = std::max(v, l.matte[kBackLayer].data()[i]);
    if (shadow) v = std::max(v, l.shadowMatte.data()[i]);
    return v;
  };
  Image known(l.width, l.height, 1);
  // The 3x3 maximum as a column maximum then a row maximum.
  detail::forRows(l.height, threads, [&](int y) {
    std::vector<float> column(std::size_t(l.width), 0.0f);
    for (int sy = std::max(0, y - 1); sy <= std::min(l.height - 1, y + 1); ++sy) {
      for (int x = 0; x < l.width; ++x) column[x] = std::max(column[x], coverage(x, sy));
    }
    for (int x = 0; x < l.width; ++x) {
      float v = 0;
      for (int sx = std::max(0, x - 1); sx <= std::min(l.width - 1, x + 1); ++sx) {
        v = std::max(v, column[sx]);
      }
      known.at(x, y)[0] = v > kNoCoverage ? 0.0f : 1.0f;
    }
  });
  return known;
}

constexpr int kMaxFrameAspect = 32;  // width / height

// The plate matters only to the textures (the crack frame passes its pixels through), so its
// values are checked where the textures are built.
Status checkPlateValues(const Image& plate, int threads) {
  int x = 0, y = 0;
  if (findNonFinite(plate, std::max(1, threads), x, y)) {
    return Status::error("Source has NaN or infinite values (first at pixel " + std::to_string(x) +
                         ", " + std::to_string(y) + "): clamp or fix the plate upstream");
  }
  return Status::success();
}

Status checkInputs(const LayerInputs& in) {
  if (in.plate == nullptr || in.plate->empty()) {
    return Status::error("Source has no image: connect the plate to the Source input");
  }
  if (in.frontMatte == nullptr) {
    return Status::error(
        "FrontMatte is not connected: connect a matte of the front half of the object");
  }
  if (!(in.scale > 0) || !std::isfinite(in.scale)) {
    return Status::error("the render scale must be a positive number");
  }
  const Image& plate = *in.plate;
  if (plate.channels != 3 && plate.channels != 4) {
    return Status::error("Source has " + std::to_string(plate.channels) +
                         " channels: connect an RGB or RGBA plate");
  }
  // Cells are placed on a grid of the frame's height (site_grid.h): a strip far wider than tall
  // would need millions of grid blocks for a few rows of pixels.
  if (plate.width > kMaxFrameAspect * plate.height) {
    return Status::error("Source is " + std::to_string(plate.width) + "x" +
                         std::to_string(plate.height) + ": more than " +
                         std::to_string(kMaxFrameAspect) +
                         " times wider than tall; pad the plate to a taller frame or crop it");
  }
  if (in.withTextures) {
    if (Status s = checkPlateValues(plate, in.threads); !s) return s;
  }
  struct Clip {
    const Image* image;
    const char* name;
    bool rgba;
  };
  for (const Clip& c :
       {Clip{in.frontMatte, "FrontMatte", false}, Clip{in.backMatte, "BackMatte", false},
        Clip{in.backTexture, "BackTexture", true}, Clip{in.background, "Background", true},
        Clip{in.shadowMatte, "ShadowMatte", false}}) {
    if (c.image == nullptr) continue;
    if (Status s = checkClip(*c.image, c.name, plate, c.rgba, std::max(1, in.threads)); !s) {
      return s;
    }
  }
  return Status::success();
}

// The plate's drawn outline added to the mattes (kept in `outline` for the Mattes view).
void addOutline(const Image& plate, const InkOutlineParams& params, int threads, Layers& l) {
  if (params.mode == OutlineMode::Off) return;
  const profile::Scope timer("outline band");
  InkOutlineParams inPixels = params;  // canonical pixels to the plate's own
  inPixels.width = params.width * l.scale;
  detail::OutlineBand band = detail::findOutlineBand(
      plate, l.matte[kFrontLayer], l.matte[kBackLayer], l.shadowMatte, inPixels, threads);
  detail::addOutlineBand(band, l.matte[kFrontLayer], l.matte[kBackLayer], threads);
  l.outline = std::move(band.coverage);
}

}  // namespace

Status validate(const InkOutlineParams& p) {
  if (!(p.width >= 0.0 && p.width <= 1e4)) {
    return Status::error("Ink Outline Width must be between 0 and 200 pixels at 1080 lines");
  }
  return Status::success();
}

const char* layerName(int layer) {
  return layer == kBackLayer ? "back half" : "front half";
}

Status buildLayers(const LayerInputs& in, Layers& out) {
  if (Status s = checkInputs(in); !s) return s;
  const int threads = std::max(1, in.threads);
  Layers l;
  l.width = in.plate->width;
  l.height = in.plate->height;
  l.scale = in.scale;
  l.frameWidth = in.frameWidth > 0 ? in.frameWidth : l.width / in.scale;
  l.frameHeight = in.frameHeight > 0 ? in.frameHeight : l.height / in.scale;
  l.matte[kFrontLayer] = coverageOf(*in.frontMatte, threads);
  if (allZero(l.matte[kFrontLayer], threads)) {
    return Status::error(
        "FrontMatte is empty: it covers no pixel; connect a matte that is white over the front "
        "half of the object");
  }
  if (in.backMatte != nullptr) {
    l.matte[kBackLayer] = coverageOf(*in.backMatte, threads);
    if (allZero(l.matte[kBackLayer], threads)) {
      return Status::error(
          "BackMatte is connected but empty: paint the back half of the object into it, or "
          "disconnect BackMatte for a one-layer crack");
    }
  }
  if (in.shadowMatte != nullptr) l.shadowMatte = coverageOf(*in.shadowMatte, threads);
  if (in.pinholeArea > 0) {
    const profile::Scope timer("pinholes");
    const double pixels = in.pinholeArea * in.scale * in.scale;
    // Those under the threshold with their rims, then the faint ones left inside full cover
    // (under a pixel wide at a proxy scale, a pinhole never falls to the threshold). The two
    // mattes are filled side by side: each is its own flood, on the cold frame's path.
    parallelFor(kLayerCount, threads, [&](int layer) {
      detail::fillPinholes(l.matte[layer], in.pinholeThreshold, pixels);
      detail::fillPinholes(l.matte[layer], 1.0f, pixels);
    });
  }
  parallelFor(kLayerCount, threads, [&](int layer) {
    l.siteCover[layer] = blockCover(l.matte[layer], l.frameHeight * in.scale);
  });
  if (l.hasBack()) l.overlap = overlapOf(l.matte[kFrontLayer], l.matte[kBackLayer], threads);
  if (l.hasBack()) {  // after the site covers, as the outline band: its width is in pixels
    const profile::Scope timer("matte gaps");
    detail::closeMatteGaps(l.matte[kFrontLayer], l.matte[kBackLayer],
                           detail::matteGapPixels(in.scale, l.height), threads);
  }
  addOutline(*in.plate, in.outline, threads, l);
  if (l.hasBack()) {
    l.backVisible = Image(l.width, l.height, 1);
    detail::forRows(l.height, threads, [&](int y) {
      const float* back = l.matte[kBackLayer].row(y);
      const float* front = l.matte[kFrontLayer].row(y);
      float* visible = l.backVisible.row(y);
      for (int x = 0; x < l.width; ++x) visible[x] = back[x] * (1.0f - front[x]);
    });
  }
  parallelFor(kLayerCount, threads, [&](int layer) {
    l.partialCover[layer] = detail::partialCoverShare(l.matte[layer]);
  });
  out = std::move(l);
  return in.withTextures ? buildLayerTextures(in, out) : Status::success();
}

Layers borrowMattes(const Layers& from) {
  auto borrow = [](const Image& image) {
    return image.empty() ? Image()
                         : Image::borrow(image.data(), image.width, image.height, image.channels);
  };
  Layers l;
  l.width = from.width;
  l.height = from.height;
  l.scale = from.scale;
  l.frameWidth = from.frameWidth;
  l.frameHeight = from.frameHeight;
  for (int layer = 0; layer < kLayerCount; ++layer) {
    l.matte[layer] = borrow(from.matte[layer]);
    l.siteCover[layer] = from.siteCover[layer];
  }
  l.backVisible = borrow(from.backVisible);
  l.outline = borrow(from.outline);
  l.shadowMatte = borrow(from.shadowMatte);
  l.overlap = from.overlap;
  std::copy(from.partialCover, from.partialCover + kLayerCount, l.partialCover);
  return l;
}

Status buildLayerTextures(const LayerInputs& in, Layers& l) {
  if (l.hasTextures()) return Status::success();
  if (in.plate == nullptr || in.plate->width != l.width || in.plate->height != l.height) {
    return Status::error("Source changed size while the layers were built: render again");
  }
  if (Status s = checkPlateValues(*in.plate, in.threads); !s) return s;
  const int threads = std::max(1, in.threads);
  // Checked again here: the layers these textures are added to may come from a cache whose key
  // leaves out the clips only the textures read.
  for (const auto& [image, name] :
       {std::pair{in.backTexture, "BackTexture"}, std::pair{in.background, "Background"}}) {
    if (image == nullptr) continue;
    if (Status s = checkClip(*image, name, *in.plate, true, threads); !s) return s;
  }
  Image converted;  // only an RGB plate needs a converted copy
  if (in.plate->channels != 4) converted = toRgba(*in.plate);
  const Image& plate = in.plate->channels == 4 ? *in.plate : converted;
  // The textures and the backgrounds are independent: on several threads the backgrounds are
  // built beside the textures (each on all the threads it is given), so that the serial parts of
  // either keep the other core busy. Each writes its own fields of `l`.
  auto textures = [&] {
    {
      const profile::Scope timer("front texture");
      l.texture[kFrontLayer] =
          multiply(plate, l.matte[kFrontLayer], coveredBox(l.matte[kFrontLayer], threads), threads);
    }
    if (l.hasBack()) {
      const profile::Scope timer("back texture");
      l.texture[kBackLayer] =
          backTexture(l, plate, in.backTexture, coveredBox(l.matte[kBackLayer], threads), threads);
    }
  };
  // The fills cover the holes' boxes alone, the plate showing around them (the renderer reads
  // an RGBA Source in place; an RGB one is converted here, so its fills cover the frame).
  const bool inPlace = in.plate->channels == 4;
  auto fill = [&](bool withShadow, Image& filled) {
    const Image weight = backgroundWeight(l, withShadow, threads);
    const PixelRect roi = inPlace ? detail::unknownBox(weight, threads) : plate.rect();
    detail::backgroundFill(filled, plate, weight, roi, threads);
  };
  auto backgrounds = [&] {
    {
      const profile::Scope timer("background");
      if (in.background != nullptr) {
        // An RGBA clip is read in place (backgroundBase): a copy would cost a frame of RGBA.
        if (in.background->channels != 4) l.background = toRgba(*in.background);
      } else {
        fill(true, l.background);
      }
    }
    if (in.background != nullptr || !l.shadowMatte.empty()) {
      const profile::Scope timer("painted background");
      fill(false, l.paintedBackground);
    }
  };
  if (threads > 1) {
    std::thread beside(backgrounds);
    textures();
    beside.join();
  } else {
    textures();
    backgrounds();
  }
  return Status::success();
}

}  // namespace crackfx
