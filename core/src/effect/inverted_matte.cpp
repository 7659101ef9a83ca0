#include "effect/inverted_matte.h"

#include <cmath>
#include <cstdint>

#include "common/number_text.h"

namespace crackfx {
namespace {

constexpr float kCovered = 0.5f;
constexpr double kBorderShare = 0.9;      // of the border's pixels covered
constexpr double kUncoveredShare = 1e-3;  // of the frame's pixels left uncovered

bool covered(const Image& matte, int x, int y) {
  return matte.at(x, y)[0] >= kCovered;
}

// The share of the frame's outermost pixels (its first and last rows and columns) covered.
double borderCovered(const Image& m) {
  std::int64_t count = 0, on = 0;
  for (int x = 0; x < m.width; ++x) {
    on += covered(m, x, 0) + (m.height > 1 ? covered(m, x, m.height - 1) : 0);
    count += m.height > 1 ? 2 : 1;
  }
  for (int y = 1; y + 1 < m.height; ++y) {
    on += covered(m, 0, y) + (m.width > 1 ? covered(m, m.width - 1, y) : 0);
    count += m.width > 1 ? 2 : 1;
  }
  return count > 0 ? double(on) / double(count) : 0.0;
}

double uncovered(const Image& m) {
  std::int64_t off = 0;
  for (int y = 0; y < m.height; ++y) {
    const float* row = m.row(y);
    for (int x = 0; x < m.width; ++x) off += row[x] < kCovered;
  }
  return double(off) / (double(m.width) * double(m.height));
}

// Tenths, but a whole number without its ".0".
std::string percent(double share) {
  const double p = std::round(share * 1000.0) / 10.0;
  return percentText(share, p == std::round(p) ? 0 : 1);
}

}  // namespace

std::string invertedMatteWarning(const Image& matte, const std::string& clip) {
  if (matte.empty() || matte.channels != 1) return "";
  const double border = borderCovered(matte);
  if (border < kBorderShare) return "";
  const double hole = uncovered(matte);
  if (hole < kUncoveredShare) return "";  // a frame-filling object, a pane of glass
  return clip + " covers " + percent(border) + " of the frame's border and leaves " +
         percent(hole) +
         " of the frame uncovered inside it: it looks inverted (the object black on white, as "
         "a Roto's alpha with Invert ticked); invert it (Nuke: an Invert node on its alpha; "
         "oiiotool --invert) so that it is white over the object";
}

void warnInvertedMattes(const scene::Scene& scene, Diagnostics* diagnostics,
                        const std::string& frontClip) {
  if (diagnostics == nullptr || !scene.layers) return;
  const std::string clips[kLayerCount] = {frontClip, "BackMatte"};
  for (int layer = 0; layer < kLayerCount; ++layer) {
    std::string w = invertedMatteWarning(scene.layers->matte[layer], clips[layer]);
    if (!w.empty()) diagnostics->warn(std::move(w));
  }
}

}  // namespace crackfx
