#include "effect/see_through.h"

#include <cmath>
#include <cstdint>
#include <cstdio>

namespace crackfx {
namespace {

constexpr float kLeast = 0.1f, kMost = 0.9f;  // partial cover
constexpr float kFlat = 0.01f;                // a plateau's largest step to a neighbour
constexpr double kPlateauShare = 0.05;        // of the pixels of kLeast and over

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

std::string percent(double share) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f%%", std::round(share * 100.0));
  return text;
}

}  // namespace

std::string seeThroughWarning(const Image& matte, const std::string& clip) {
  if (matte.empty() || matte.channels != 1) return "";
  std::int64_t covered = 0, plateau = 0;
  for (int y = 0; y < matte.height; ++y) {
    const float* row = matte.row(y);
    for (int x = 0; x < matte.width; ++x) {
      if (row[x] < kLeast) continue;
      ++covered;
      plateau += onPlateau(matte, x, y);
    }
  }
  if (covered == 0 || double(plateau) < kPlateauShare * double(covered)) return "";
  return clip + " is partly transparent over " + percent(double(plateau) / double(covered)) +
         " of the object (flat between 0.1 and 0.9, as a keyer gives glass or smoke); the "
         "object is traced where its matte is over one half, so those parts are cut at random "
         "or left out of the pieces; make " +
         clip +
         " 1 over the whole object (its pieces keep the plate's see-through look), with a soft "
         "edge only where its outline is";
}

void warnSeeThroughMattes(const scene::Scene& scene, Diagnostics* diagnostics,
                          const std::string& frontClip) {
  if (diagnostics == nullptr || !scene.layers) return;
  const std::string clips[kLayerCount] = {frontClip, "BackMatte"};
  for (int layer = 0; layer < kLayerCount; ++layer) {
    std::string w = seeThroughWarning(scene.layers->matte[layer], clips[layer]);
    if (!w.empty()) diagnostics->warn(std::move(w));
  }
}

}  // namespace crackfx
