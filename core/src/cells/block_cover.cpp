// The site grid's block covers (cells.h): an exact box integral of the matte's pixels over each
// block, in double, so that where blocks fall on pixel boundaries (a frame height a multiple of
// 64 pixels) two resolutions of the same box-filtered art give the same sums to the last bit
// of their own samples.
#include <algorithm>
#include <cmath>
#include <vector>

#include "crackfx/site_grid.h"

namespace crackfx {
namespace {

// Splits the pixel [p, p + 1) among the blocks of `size` pixels it overlaps: calls
// add(block, share of the pixel).
template <typename Add>
void splitPixel(int p, double size, int blocks, Add add) {
  double from = p;
  const double to = p + 1.0;
  while (from < to) {
    const int b = int(std::floor(from / size));
    const double end = std::min(to, (b + 1) * size);
    if (b >= 0 && b < blocks) add(b, end - from);
    if (!(end > from)) break;  // a block boundary within rounding of `from`
    from = end;
  }
}

}  // namespace

BlockCover blockCover(const Image& matte) {
  BlockCover out;
  if (matte.empty() || matte.channels < 1) return out;
  const double size = double(matte.height) / kSiteBlocksPerFrameHeight;  // pixels a block side
  out.rows = kSiteBlocksPerFrameHeight;
  out.columns = int(std::ceil((matte.x0 + matte.width) / size));
  std::vector<double> sums(std::size_t(out.columns) * out.rows, 0.0);
  std::vector<double> row(std::size_t(out.columns), 0.0);
  for (int y = 0; y < matte.height; ++y) {
    std::fill(row.begin(), row.end(), 0.0);
    const float* in = matte.row(y);
    for (int x = 0; x < matte.width; ++x) {
      const double v = in[std::size_t(x) * matte.channels];
      if (v == 0.0) continue;
      splitPixel(matte.x0 + x, size, out.columns, [&](int i, double w) { row[i] += w * v; });
    }
    splitPixel(matte.y0 + y, size, out.rows, [&](int j, double w) {
      double* dst = sums.data() + std::size_t(j) * out.columns;
      for (int i = 0; i < out.columns; ++i) dst[i] += w * row[i];
    });
  }
  out.cover.resize(sums.size());
  for (std::size_t k = 0; k < sums.size(); ++k) out.cover[k] = float(sums[k] / (size * size));
  return out;
}

}  // namespace crackfx
