// The grid sites are placed on (cells.h, placeSites): square blocks, kSiteBlocksPerFrameHeight
// rows per frame height, anchored at the frame's bottom-left corner, and how much of each block
// a matte covers. In frame-height units, so the same art at any resolution has the same grid.
#pragma once

#include <cstddef>
#include <vector>

#include "crackfx/image.h"

namespace crackfx {

constexpr int kSiteBlocksPerFrameHeight = 64;

struct BlockCover {
  int columns = 0, rows = 0;
  std::vector<float> cover;  // mean matte value over each block, rows from the bottom
  bool empty() const { return cover.empty(); }
  // The cover of global block (i, j); 0 outside the frame.
  float at(int i, int j) const {
    if (i < 0 || j < 0 || i >= columns || j >= rows) return 0.0f;
    return cover[std::size_t(j) * std::size_t(columns) + std::size_t(i)];
  }
};
// The mean of a 1-channel matte (the frame's size at its render scale) over each block of the
// site grid: an area average of the pixels, so the same art at another resolution, or a proxy
// of it box-filtered by the host, gives the same covers up to float rounding.
BlockCover blockCover(const Image& matte);
// The same over a frame `frameRows` image pixels high (its canonical height x the render
// scale), which a proxy's matte, whole pixels high, may not be exactly: 1080 lines at a scale
// of 0.333 are 359.64 rows of a 360-row matte. blockCover(matte) is blockCover(matte,
// matte.height).
BlockCover blockCover(const Image& matte, double frameRows);

}  // namespace crackfx
