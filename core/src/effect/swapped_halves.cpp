#include "effect/swapped_halves.h"

#include "common/number_text.h"

namespace crackfx {
namespace {

constexpr double kBackShows = 1e-3;    // of the back matte's area: the back half shows
constexpr double kFrontLarger = 1e-2;  // of the front matte's area: more than the same matte

}  // namespace

std::string swappedHalvesWarning(const Layers::Overlap& o) {
  if (!(o.back > 0) || !(o.front > 0)) return "";
  if (o.backAlone > kBackShows * o.back || o.frontAlone < kFrontLarger * o.front) return "";
  return "BackMatte lies inside FrontMatte (FrontMatte reaches " +
         percentText(o.frontAlone / o.front, 1) +
         " beyond it), so the back half shows nowhere: the halves look swapped; BackMatte is the "
         "whole object as seen from behind the front half, FrontMatte the part that faces the "
         "viewer: connect each to the other input (or disconnect BackMatte for a flat object)";
}

void warnSwappedHalves(const scene::Scene& scene, Diagnostics* diagnostics) {
  if (diagnostics == nullptr || !scene.layers || !scene.layers->hasBack()) return;
  std::string w = swappedHalvesWarning(scene.layers->overlap);
  if (!w.empty()) diagnostics->warn(std::move(w));
}

}  // namespace crackfx
