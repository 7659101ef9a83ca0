// computeReleaseSchedule: the crack model's timing turned into per-edge completion times.
#include "crackfx/crack_timing.h"
#include "fragments/release.h"

namespace crackfx {

Status computeReleaseSchedule(const std::vector<Fragment>& fragments, const LayerCracks cracks[2],
                              const Camera& camera, const std::vector<ImpactPoint>& impacts,
                              const ReleaseParams& params, ReleaseSchedule& out) {
  LayerEdgeTimes layers[2];
  for (int l = 0; l < 2; ++l) {
    if (cracks[l].graph == nullptr || cracks[l].timing == nullptr) continue;
    layers[l].graph = cracks[l].graph;
    const int edges = int(cracks[l].graph->edges.size());
    layers[l].complete.resize(edges);
    for (int e = 0; e < edges; ++e) {
      layers[l].complete[e] = cracks[l].timing->edgeComplete(*cracks[l].graph, e);
    }
  }
  return scheduleFromEdgeTimes(fragments, layers, camera, impacts, params, out);
}

}  // namespace crackfx
