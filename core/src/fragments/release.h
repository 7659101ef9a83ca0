// Private to the release stage: the schedule from per-edge crack completion times, so it can be
// computed (and tested) from any source of crack timing.
#pragma once

#include <vector>

#include "crackfx/simulation.h"

namespace crackfx {

// One layer's crack edges and when each has cracked end to end (seconds; kNever: never).
struct LayerEdgeTimes {
  const CrackGraph* graph = nullptr;  // null: the layer has no cracks
  std::vector<double> complete;       // indexed like graph->edges
};

Status scheduleFromEdgeTimes(const std::vector<Fragment>& fragments, const LayerEdgeTimes layers[2],
                             const Camera& camera, const std::vector<ImpactPoint>& impacts,
                             const ReleaseParams& params, ReleaseSchedule& out);

}  // namespace crackfx
