// Stage 5 (paper §5): when each point of the crack graph cracks, in closed form. A front leaves
// each activating seed along every edge with length L = L0 + dL * age; a reached vertex fires
// further edges; fronts stop at the contour and where they meet. Arrival times come from one
// shortest-path pass per seed, so the crack state at any time t is a pure function of t.
#pragma once

#include <limits>
#include <vector>

#include "crackfx/cells.h"
#include "crackfx/geometry.h"
#include "crackfx/key.h"
#include "crackfx/status.h"

namespace crackfx {

constexpr double kNever = std::numeric_limits<double>::infinity();

struct ImpactPoint {
  bool enabled = false;
  Vec2 position;           // canonical pixels
  double startTime = 0.0;  // seconds of effect time
};
inline void hashFields(KeyBuilder& key, const ImpactPoint& p) {
  key.add(p.enabled).add(p.position).add(p.startTime);
}

enum class BackStart { AfterFront, Delay };

struct CrackTimingParams {
  double initialLength = 15.0;  // L0, canonical pixels: the crack burst at the impact
  double speed = 1800.0;        // dL, canonical pixels per second; 0: Auto, from crackTime
  BackStart backStart = BackStart::AfterFront;
  double backDelay = 0.1;  // seconds: after the front half completes, or after each impact
  // Auto speed (speed 0): seconds the fronts take from the impact seeds (past their burst) to
  // the farthest point of the graph they reach, so a half cracks through in about this time
  // whatever its size on the frame or where it is hit.
  double crackTime = 0.35;
};
CrackTimingParams defaultCrackTimingParams();
Status validate(const CrackTimingParams& params);
inline void hashFields(KeyBuilder& key, const CrackTimingParams& p) {
  key.add(p.initialLength).add(p.speed).add(p.backStart).add(p.backDelay).add(p.crackTime);
}

struct CrackSeed {
  int node = -1;             // activating vertex
  double start = 0.0;        // seconds
  double initialLength = 0;  // L0 of this seed, canonical pixels (0 for a jump)
  int impact = -1;           // index into the impacts it comes from
  // A part of the graph no front can reach (a concave outline or a hole cuts the Voronoi edges
  // into pieces) is lit by a jump from the nearest cracked node, `from`, at the crack speed.
  int from = -1;  // -1: an impact seed
};

// arrival(x) = max(start, offset + x / speed) at distance x along an edge from one of its ends:
// one seed's front seen from that end (constant within the seed's burst, then moving on).
struct Front {
  double start = 0.0;   // seconds
  double offset = 0.0;  // seconds
};

struct CrackTiming {
  std::vector<CrackSeed> seeds;
  std::vector<std::vector<double>> distance;  // [seed][node]: graph distance, canonical pixels
  std::vector<double> nodeTime;               // [node]: arrival, seconds (kNever: never)
  std::vector<std::vector<Front>> frontsFromA, frontsFromB;  // [edge]: the fronts that matter
  std::vector<int> impactIsland;  // [impact]: island containing it; -1 outside or disabled
  double speed = 1;               // dL, canonical pixels per second (Auto: as chosen)
  double start = kNever;          // first crack (seconds)
  double complete = kNever;       // every edge cracked end to end (seconds)

  double nodeArrival(int node) const { return nodeTime[node]; }
  // Arrival time of the point at arc length s (canonical pixels from node a) along edge e.
  double arrival(const CrackGraph& graph, int edge, double s) const;
  double edgeComplete(const CrackGraph& graph, int edge) const;
  // How far the cracks have run into edge e at time t from either end (canonical pixels, each in
  // [0, length]; together at least the length once the fronts have met).
  void reach(const CrackGraph& graph, int edge, double t, double& fromA, double& fromB) const;
};

// Each enabled impact (offset by `startOffset` seconds) becomes a seed at the nearest vertex of
// the island it hits (interior Voronoi vertices preferred); an impact outside every island goes
// to the nearest island (impactIsland says -1: the caller warns). An island no impact hits gets a
// seed at the vertex nearest to the nearest impact, at that impact's time, so every island
// cracks. Fails without an enabled impact.
Status computeCrackTiming(const CrackGraph& graph, const std::vector<Polygon>& islands,
                          const std::vector<ImpactPoint>& impacts, double startOffset,
                          const CrackTimingParams& params, CrackTiming& out);

}  // namespace crackfx
