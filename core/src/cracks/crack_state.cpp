#include <algorithm>
#include <cmath>
#include <string>

#include "common/number_text.h"
#include "scene/scene.h"

namespace crackfx::scene {

Status computeCracks(const Scene& scene, const EffectParams& p, Cracks& out,
                     Diagnostics* diagnostics) {
  out = Cracks();
  const LayerGeometry& front = scene.layer[kFrontLayer];
  if (Status s = computeCrackTiming(front.cells.graph, front.islands, p.impacts, 0.0, p.timing,
                                    out.timing[kFrontLayer]);
      !s) {
    return s;
  }
  double firstImpact = kNever;
  for (const ImpactPoint& i : p.impacts) {
    if (i.enabled) firstImpact = std::min(firstImpact, i.startTime);
  }
  out.start = out.timing[kFrontLayer].start;
  out.release = out.timing[kFrontLayer].complete;
  if (scene.layerCount > 1) {
    // AfterFront: the back half starts when the front half has cracked through, keeping the
    // impacts' relative timing; Delay: a fixed delay after each impact.
    const double offset = p.timing.backStart == BackStart::AfterFront
                              ? out.timing[kFrontLayer].complete + p.timing.backDelay - firstImpact
                              : p.timing.backDelay;
    const LayerGeometry& back = scene.layer[kBackLayer];
    if (Status s = computeCrackTiming(back.cells.graph, back.islands, p.impacts, offset, p.timing,
                                      out.timing[kBackLayer]);
        !s) {
      return s;
    }
    out.start = std::min(out.start, out.timing[kBackLayer].start);
    out.release = std::max(out.release, out.timing[kBackLayer].complete);
  }
  for (int l = 0; l < scene.layerCount; ++l) {
    out.paths[l] = buildCrackPaths(scene.layer[l].cells.graph, p.drawing, l);
  }
  if (diagnostics == nullptr) return Status::success();
  for (std::size_t i = 0; i < p.impacts.size(); ++i) {
    if (!p.impacts[i].enabled) continue;
    bool inside = false;
    for (int l = 0; l < scene.layerCount; ++l)
      inside = inside || out.timing[l].impactIsland[i] >= 0;
    if (inside) continue;
    std::string where;
    for (const CrackSeed& seed : out.timing[kFrontLayer].seeds) {
      if (seed.impact == int(i) && seed.from < 0) {
        const Vec2 v = front.cells.graph.nodes[seed.node].position;
        where = " (" + numberText(std::round(v.x)) + ", " + numberText(std::round(v.y)) + ")";
        break;
      }
    }
    const Vec2 at = p.impacts[i].position;
    diagnostics->warn("Impact " + std::to_string(i + 1) + " at (" + numberText(std::round(at.x)) +
                      ", " + numberText(std::round(at.y)) +
                      ") is outside the object: the crack starts from the nearest crack vertex" +
                      where + "; move the impact onto the object");
  }
  return Status::success();
}

}  // namespace crackfx::scene
