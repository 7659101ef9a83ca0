#include "layers/partial_cover.h"

#include <cmath>
#include <cstdint>

namespace crackfx::detail {
namespace {

constexpr float kLeast = 0.1f, kMost = 0.9f;  // partial cover
constexpr float kFlat = 0.01f;                // a plateau's largest step to a neighbour

bool onPlateau(const Image& m, int x, int y) {
  const float v = m.at(x, y)[0];
  if (v < kLeast || v > kMost || x == 0 || y == 0 || x + 1 == m.width || y + 1 == m.height) {
    return false;
  }
  for (const float n :
       {m.at(x - 1, y)[0], m.at(x + 1, y)[0], m.at(x, y - 1)[0], m.at(x, y + 1)[0]}) {
    if (std::fabs(n - v) > kFlat) return false;
  }
  return true;
}

}  // namespace

double partialCoverShare(const Image& matte) {
  if (matte.empty() || matte.channels != 1) return 0.0;
  std::int64_t covered = 0, plateau = 0;
  for (int y = 0; y < matte.height; ++y) {
    const float* row = matte.row(y);
    for (int x = 0; x < matte.width; ++x) {
      if (row[x] < kLeast) continue;
      ++covered;
      plateau += onPlateau(matte, x, y);
    }
  }
  return covered > 0 ? double(plateau) / double(covered) : 0.0;
}

}  // namespace crackfx::detail
