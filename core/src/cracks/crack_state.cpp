#include <algorithm>
#include <cmath>
#include <string>

#include "common/build_cache.h"
#include "common/number_text.h"
#include "crackfx/key.h"
#include "scene/scene.h"

namespace crackfx::scene {
namespace {

Status buildCracks(const Scene& scene, const EffectParams& p, Cracks& out) {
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
  return Status::success();
}

// Each enabled impact outside every layer's islands.
void warnImpactsOutside(const Scene& scene, const EffectParams& p, const Cracks& out,
                        Diagnostics* diagnostics) {
  if (diagnostics == nullptr) return;
  const LayerGeometry& front = scene.layer[kFrontLayer];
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
}

// A shot's frames share their crack state (2-3 ms a 300-piece frame on the render's thread).
detail::BuildCache<const Cracks>& crackCache() {
  static detail::BuildCache<const Cracks> cache("the crack timing", 8);
  return cache;
}

}  // namespace

Status computeCracks(const Scene& scene, const EffectParams& p, Cracks& out,
                     Diagnostics* diagnostics) {
  if (Status s = buildCracks(scene, p, out); !s) return s;
  warnImpactsOutside(scene, p, out, diagnostics);
  return Status::success();
}

Status acquireCracks(const Scene& scene, const EffectParams& p, std::shared_ptr<const Cracks>& out,
                     Diagnostics* diagnostics) {
  if (scene.key == 0) {  // not a cached scene: nothing names its geometry
    auto cracks = std::make_shared<Cracks>();
    if (Status s = computeCracks(scene, p, *cracks, diagnostics); !s) return s;
    out = std::move(cracks);
    return Status::success();
  }
  KeyBuilder key(0x637261636b73ull);  // "cracks"
  key.add(scene.key).add(scene.layerCount).add(p.impacts).add(p.timing).add(p.drawing);
  Status s = crackCache().get(
      key.value(),
      [&](std::shared_ptr<const Cracks>& built) {
        auto cracks = std::make_shared<Cracks>();
        if (Status b = buildCracks(scene, p, *cracks); !b) return b;
        built = std::move(cracks);
        return Status::success();
      },
      out);
  if (!s) return s;
  warnImpactsOutside(scene, p, *out, diagnostics);
  return Status::success();
}

void purgeCracks() {
  crackCache().clear();
}

}  // namespace crackfx::scene
