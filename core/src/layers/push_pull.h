// Push-pull (pyramid) fill: colours known with a weight in [0, 1] spread smoothly into the pixels
// where they are unknown. Used for the hidden part of the back half, and for rows of the clean
// background the row fill cannot fill (layers/row_fill.h).
#pragma once

#include <algorithm>
#include <functional>
#include <vector>

#include "crackfx/image.h"

namespace crackfx::detail {

// `colour`: any channel count; `weight`: 1 channel, same size, in [0, 1]. Pixels of weight 1 keep
// their colour exactly; weight 0 are filled from the weighted neighbourhood at the coarsest scale
// that has data; in between they blend. Pixels are independent of `threads` (each output pixel is
// one fixed expression). Without any weight at all the result is all zero.
Image pushPullFill(const Image& colour, const Image& weight, int threads);

// The same fill one pixel at a time, for callers that need it at a few pixels only: `above` is
// the completed pyramid level above full resolution (pushPullAbove; images larger than 1x1),
// and pushPullPixel writes pixel (x, y) of pushPullFill's result, the same bits.
// The fill may cover a rectangle of `colour` alone (which covers the frame from pixel (0, 0)):
// the one `weight` covers; (x, y) in pushPullPixel are the weight's own pixel indices.
Image pushPullAbove(const Image& colour, const Image& weight, int threads);
void pushPullPixel(const Image& colour, const Image& weight, const Image& above, int x, int y,
                   float* out);

// Runs row(y) for every y in [0, height), rows in chunks on up to `threads` threads. For loops
// whose rows write disjoint pixels: the result cannot depend on the thread count.
void forRows(int height, int threads, const std::function<void(int)>& row);

// The smallest rectangle holding every pixel of the 1-channel `image` whose value `keep`
// accepts (rows in parallel: the result cannot depend on `threads`); a 1x1 rectangle at the
// origin when there is none.
template <class Keep>
PixelRect boxWhere(const Image& image, int threads, const Keep& keep) {
  std::vector<PixelRect> rows(std::size_t(image.height));  // empty: nothing in that row
  forRows(image.height, threads, [&](int y) {
    const float* row = image.row(y);
    int first = -1, last = -1;
    for (int x = 0; x < image.width; ++x) {
      if (!keep(row[x])) continue;
      if (first < 0) first = x;
      last = x;
    }
    if (first >= 0) rows[std::size_t(y)] = {first, y, last + 1, y + 1};
  });
  PixelRect box;
  for (const PixelRect& r : rows) {
    if (r.empty()) continue;
    box = box.empty() ? r
                      : PixelRect{std::min(box.x1, r.x1), std::min(box.y1, r.y1),
                                  std::max(box.x2, r.x2), std::max(box.y2, r.y2)};
  }
  return box.empty() ? PixelRect{0, 0, 1, 1} : box;
}

}  // namespace crackfx::detail
