// Stage 5 (paper §5): when each point of the crack graph cracks, in closed form. A front leaves
// each activating seed along every edge with length L = L0 + dL * age; a reached vertex fires
// further edges; fronts stop at the contour and where they meet. Arrival times come from one
// shortest-path pass per seed, so the crack state at any time t is a pure function of t.
#pragma once

#include <limits>
#include <vector>

#include "crackfx/cells.h"
#include "crackfx/geometry.h"
#include "crackfx/status.h"

namespace crackfx {

constexpr double kNever = std::numeric_limits<double>::infinity();

struct ImpactPoint {
  bool enabled = false;
  Vec2 position;           // canonical pixels
  double startTime = 0.0;  // seconds of effect time
};

enum class BackStart { AfterFront, Delay };

struct CrackTimingParams {
  double initialLength = 15.0;  // L0, canonical pixels: the crack burst at the impact
  double speed = 1800.0;        // dL, canonical pixels per second
  BackStart backStart = BackStart::AfterFront;
  double backDelay = 0.1;  // seconds: after the front half completes, or after each impact
};
CrackTimingParams defaultCrackTimingParams();
Status validate(const CrackTimingParams& params);

struct CrackSeed {
  int node = -1;       // activating vertex
  double start = 0.0;  // seconds
};

struct CrackTiming {
  std::vector<CrackSeed> seeds;
  std::vector<std::vector<double>> distance;  // [seed][node]: graph distance, canonical pixels
  double initialLength = 0, speed = 1;
  double start = kNever;     // first crack (seconds)
  double complete = kNever;  // every edge cracked end to end (seconds)

  double nodeArrival(int node) const;
  // Arrival time of the point at arc length s (canonical pixels from node a) along edge e.
  double arrival(const CrackGraph& graph, int edge, double s) const;
  double edgeComplete(const CrackGraph& graph, int edge) const;
};

// Snaps each enabled impact (offset by `startOffset` seconds) to the nearest vertex of each
// island's graph; warns when an impact lies outside the object.
Status computeCrackTiming(const CrackGraph& graph, const std::vector<ImpactPoint>& impacts,
                          double startOffset, const CrackTimingParams& params, CrackTiming& out,
                          Diagnostics& diagnostics);

}  // namespace crackfx
