#include "effect/see_through.h"

#include "common/number_text.h"
#include "layers/partial_cover.h"

namespace crackfx {
namespace {

constexpr double kPlateauShare = 0.05;  // of the pixels of 0.1 and over

}  // namespace

std::string seeThroughWarning(double share, const std::string& clip) {
  if (!(share >= kPlateauShare)) return "";
  return clip + " is partly transparent over " + percentText(share, 0) +
         " of the object (flat between 0.1 and 0.9, as a keyer gives glass or smoke); the "
         "object is traced where its matte is over one half, so those parts are cut at random "
         "or left out of the pieces; make " +
         clip +
         " 1 over the whole object (its pieces keep the plate's see-through look), with a soft "
         "edge only where its outline is";
}

std::string seeThroughWarning(const Image& matte, const std::string& clip) {
  return seeThroughWarning(detail::partialCoverShare(matte), clip);
}

void warnSeeThroughMattes(const scene::Scene& scene, Diagnostics* diagnostics,
                          const std::string& frontClip) {
  if (diagnostics == nullptr || !scene.layers) return;
  const std::string clips[kLayerCount] = {frontClip, "BackMatte"};
  for (int layer = 0; layer < kLayerCount; ++layer) {
    std::string w = seeThroughWarning(scene.layers->partialCover[layer], clips[layer]);
    if (!w.empty()) diagnostics->warn(std::move(w));
  }
}

}  // namespace crackfx
