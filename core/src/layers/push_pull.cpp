#include "layers/push_pull.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

#include "crackfx/parallel.h"

namespace crackfx::detail {
namespace {

// One pyramid level above the image: colour premultiplied by weight, the weight clamped to 1.
// The full-resolution level is never copied (it is read from the inputs), which keeps the memory
// traffic of a 1080p fill to the pyramid (a third of the image) plus the output.
struct Level {
  Image colour;  // c * w
  Image weight;
};

// Sum of the (up to) four children given by `child(x, y, c, w)`; normalised so w <= 1.
template <class Child>
Level pushDown(int fineW, int fineH, int nc, int threads, const Child& child) {
  const int w = (fineW + 1) / 2, h = (fineH + 1) / 2;
  Level coarse{Image(w, h, nc), Image(w, h, 1)};
  forRows(h, threads, [&](int y) {
    float c[8], sum[8];
    for (int x = 0; x < w; ++x) {
      std::fill(sum, sum + nc, 0.0f);
      float wsum = 0;
      for (int dy = 0; dy < 2; ++dy) {
        for (int dx = 0; dx < 2; ++dx) {
          const int fx = 2 * x + dx, fy = 2 * y + dy;
          if (fx >= fineW || fy >= fineH) continue;
          wsum += child(fx, fy, c);
          for (int k = 0; k < nc; ++k) sum[k] += c[k];
        }
      }
      const float norm = wsum > 1.0f ? 1.0f / wsum : 1.0f;
      coarse.weight.at(x, y)[0] = std::min(wsum, 1.0f);
      for (int k = 0; k < nc; ++k) coarse.colour.at(x, y)[k] = sum[k] * norm;
    }
  });
  return coarse;
}

// Bilinear sample of a complete (weight 1) level at the centre of fine pixel (x, y).
void upsample(const Image& coarse, int x, int y, float* out) {
  const float cx = (float(x) + 0.5f) * 0.5f - 0.5f, cy = (float(y) + 0.5f) * 0.5f - 0.5f;
  const int x0 = int(std::floor(cx)), y0 = int(std::floor(cy));
  const float fx = cx - float(x0), fy = cy - float(y0);
  const int xa = std::clamp(x0, 0, coarse.width - 1), xb = std::clamp(x0 + 1, 0, coarse.width - 1);
  const int ya = std::clamp(y0, 0, coarse.height - 1),
            yb = std::clamp(y0 + 1, 0, coarse.height - 1);
  for (int c = 0; c < coarse.channels; ++c) {
    const float bottom = coarse.at(xa, ya)[c] * (1 - fx) + coarse.at(xb, ya)[c] * fx;
    const float top = coarse.at(xa, yb)[c] * (1 - fx) + coarse.at(xb, yb)[c] * fx;
    out[c] = bottom * (1 - fy) + top * fy;
  }
}

// Completes `fine` in place from the complete level above it: c + (1 - w) * coarse.
void pullUp(Level& fine, const Image& coarseComplete, int threads) {
  const int nc = fine.colour.channels;
  forRows(fine.colour.height, threads, [&](int y) {
    float up[8];
    for (int x = 0; x < fine.colour.width; ++x) {
      const float w = fine.weight.at(x, y)[0];
      if (w >= 1.0f) continue;
      upsample(coarseComplete, x, y, up);
      float* c = fine.colour.at(x, y);
      for (int k = 0; k < nc; ++k) c[k] = c[k] + (1.0f - w) * up[k];
    }
  });
}

}  // namespace

void forRows(int height, int threads, const std::function<void(int)>& row) {
  constexpr int kRowsPerItem = 16;
  const int items = (height + kRowsPerItem - 1) / kRowsPerItem;
  parallelFor(items, threads, [&](int item) {
    const int end = std::min(height, (item + 1) * kRowsPerItem);
    for (int y = item * kRowsPerItem; y < end; ++y) row(y);
  });
}

Image pushPullAbove(const Image& colour, const Image& weight, int threads) {
  const int x0 = weight.x0, y0 = weight.y0;
  assert(x0 >= 0 && y0 >= 0 && x0 + weight.width <= colour.width &&
         y0 + weight.height <= colour.height);
  assert(colour.channels <= 8 && weight.channels == 1);
  assert(weight.width > 1 || weight.height > 1);
  const int nc = colour.channels;
  std::vector<Level> levels;
  levels.push_back(pushDown(weight.width, weight.height, nc, threads, [&](int x, int y, float* c) {
    const float w = std::clamp(weight.at(x, y)[0], 0.0f, 1.0f);
    const float* in = colour.at(x + x0, y + y0);
    for (int k = 0; k < nc; ++k) c[k] = in[k] * w;
    return w;
  }));
  while (levels.back().colour.width > 1 || levels.back().colour.height > 1) {
    const Level& f = levels.back();
    levels.push_back(
        pushDown(f.colour.width, f.colour.height, nc, threads, [&](int x, int y, float* c) {
          for (int k = 0; k < nc; ++k) c[k] = f.colour.at(x, y)[k];
          return f.weight.at(x, y)[0];
        }));
  }
  // The 1x1 top: its colour divided by its weight is the mean of everything known.
  Level& top = levels.back();
  const float tw = top.weight.pixels[0];
  for (float& c : top.colour.pixels) c = tw > 0 ? c / tw : 0.0f;
  for (int k = int(levels.size()) - 2; k >= 0; --k)
    pullUp(levels[k], levels[k + 1].colour, threads);
  return std::move(levels.front().colour);
}

void pushPullPixel(const Image& colour, const Image& weight, const Image& above, int x, int y,
                   float* out) {
  const int nc = colour.channels;
  const float* c = colour.at(x + weight.x0, y + weight.y0);
  const float w = std::clamp(weight.at(x, y)[0], 0.0f, 1.0f);
  if (w >= 1.0f) {
    std::copy(c, c + nc, out);
    return;
  }
  float up[8];
  upsample(above, x, y, up);
  for (int k = 0; k < nc; ++k) out[k] = c[k] * w + (1.0f - w) * up[k];
}

Image pushPullFill(const Image& colour, const Image& weight, int threads) {
  assert(colour.width == weight.width && colour.height == weight.height);
  assert(colour.channels <= 8 && weight.channels == 1);
  if (colour.empty()) return colour;
  if (colour.width == 1 && colour.height == 1) {
    Image out = colour;
    for (float& c : out.pixels) c *= std::clamp(weight.pixels[0], 0.0f, 1.0f);
    return out;
  }
  const Image above = pushPullAbove(colour, weight, threads);
  // Full resolution, written once: known pixels keep their bits.
  Image out = colour;
  forRows(colour.height, threads, [&](int y) {
    for (int x = 0; x < colour.width; ++x) {
      if (std::clamp(weight.at(x, y)[0], 0.0f, 1.0f) >= 1.0f) continue;
      pushPullPixel(colour, weight, above, x, y, out.at(x, y));
    }
  });
  return out;
}

}  // namespace crackfx::detail
