#include "effect/small_pieces.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace crackfx {
namespace {

std::string pixels(double v) {
  char text[32];
  std::snprintf(text, sizeof text, v < 10 ? "%.1f" : "%.0f", v);
  return text;
}

}  // namespace

std::string smallPiecesWarning(const std::string& half, const std::string& countParam, int sites,
                               double area, double widestLine, int frameHeight) {
  if (sites < 2 || !(area > 0) || !(widestLine > 0) || frameHeight <= 0) return "";
  const double across = std::sqrt(area / sites);  // a square piece of the mean area
  if (across > 2.0 * widestLine) return "";
  const double to1080 = 1080.0 / frameHeight;
  // The count whose pieces are three lines wide (two thirds of each piece left to its colour).
  const int fits = std::max(1, int(area / (9.0 * widestLine * widestLine)));
  return "the " + half + " half's " + std::to_string(sites) + " pieces are about " +
         pixels(across * to1080) + " px across (at 1080 lines), no more than twice the cracks' " +
         "widest line (Max Width, crackMaxWidth: " + pixels(widestLine * to1080) +
         " px): the ink will cover most of them; lower " + countParam + " to about " +
         std::to_string(fits) + ", or lower Max Width";
}

void warnSmallPieces(const scene::Scene& scene, const EffectParams& params,
                     Diagnostics* diagnostics) {
  if (diagnostics == nullptr) return;
  const char* halves[kLayerCount] = {"front", "back"};
  const char* counts[kLayerCount] = {"Front Cell Count (frontCellCount)",
                                     "Back Cell Count (backCellCount)"};
  for (int layer = 0; layer < scene.layerCount && layer < kLayerCount; ++layer) {
    const LayerCells& cells = scene.layer[layer].cells;
    double area = 0;
    for (const Cell& c : cells.cells) area += c.area;
    std::string w = smallPiecesWarning(halves[layer], counts[layer], int(cells.sites.size()), area,
                                       params.drawing.widthMax, scene.frameHeight);
    if (!w.empty()) diagnostics->warn(std::move(w));
  }
}

}  // namespace crackfx
