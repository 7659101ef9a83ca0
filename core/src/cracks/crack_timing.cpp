#include "crackfx/crack_timing.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <string>

namespace crackfx {
namespace {

double seedArrival(const CrackSeed& s, double d, double speed) {
  if (!std::isfinite(d)) return kNever;
  return s.start + std::max(0.0, d - s.initialLength) / speed;
}

std::vector<double> shortestDistances(const CrackGraph& g, int source) {
  std::vector<double> dist(g.nodes.size(), kNever);
  using Item = std::pair<double, int>;  // ties broken by node index
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[source] = 0;
  queue.push({0.0, source});
  while (!queue.empty()) {
    const auto [d, n] = queue.top();
    queue.pop();
    if (d > dist[n]) continue;
    for (int e : g.adjacency[n]) {
      const CrackEdge& edge = g.edges[e];
      const int m = edge.a == n ? edge.b : edge.a;
      const double nd = d + edge.length;
      if (nd < dist[m]) {
        dist[m] = nd;
        queue.push({nd, m});
      }
    }
  }
  return dist;
}

// Nearest node of `island` to p, interior Voronoi vertices preferred; ties by index. -1: none.
int nearestNode(const CrackGraph& g, int island, Vec2 p) {
  int best = -1;
  bool bestInterior = false;
  double bestDistance = kNever;
  for (std::size_t n = 0; n < g.nodes.size(); ++n) {
    const CrackNode& node = g.nodes[n];
    if (node.island != island) continue;
    const bool interior = !node.onContour;
    const double d = distance(node.position, p);
    if (best < 0 || (interior && !bestInterior) || (interior == bestInterior && d < bestDistance)) {
      best = int(n);
      bestInterior = interior;
      bestDistance = d;
    }
  }
  return best;
}

double distanceToIsland(const Polygon& island, Vec2 p) {
  return contains(island, p) ? 0.0 : distanceToBoundary(island, p);
}

// The island an impact belongs to: the one containing it, else the nearest.
int islandOfImpact(const std::vector<Polygon>& islands, Vec2 p, bool& inside) {
  int best = -1;
  double bestDistance = kNever;
  for (std::size_t k = 0; k < islands.size(); ++k) {
    const double d = distanceToIsland(islands[k], p);
    if (d < bestDistance) {
      best = int(k);
      bestDistance = d;
    }
  }
  inside = bestDistance == 0.0;
  return best;
}

class TimingBuilder {
 public:
  TimingBuilder(const CrackGraph& g, const std::vector<Polygon>& islands,
                const std::vector<ImpactPoint>& impacts, double offset, const CrackTimingParams& p,
                CrackTiming& out)
      : g_(g), islands_(islands), impacts_(impacts), offset_(offset), p_(p), out_(out) {}

  void run() {
    out_ = CrackTiming();
    out_.nodeTime.assign(g_.nodes.size(), kNever);
    out_.impactIsland.assign(impacts_.size(), -1);
    impactSeeds();
    for (std::size_t s = 0; s < out_.seeds.size(); ++s) measureSeed(int(s));
    speed_ = p_.speed > 0 ? p_.speed : autoSpeed();
    const std::size_t impactSeedCount = out_.seeds.size();
    crack();
    // Auto with parts the impacts' fronts do not reach (a ring's cells cut apart by its hole):
    // the cracks that run on to them along the outline count too, or the half would take many
    // times Crack Time. Every time after the impacts scales as 1 / speed: one more pass at the
    // speed that makes the whole take Crack Time.
    const double took = out_.complete - out_.start;
    if (p_.speed > 0 || out_.seeds.size() == impactSeedCount || !(took > p_.crackTime)) return;
    speed_ *= took / p_.crackTime;
    out_.seeds.resize(impactSeedCount);
    out_.distance.resize(impactSeedCount);
    crack();
  }

 private:
  // From the seeds so far at speed_: the nodes' arrivals, the jumps into unreached parts, the
  // edges' fronts, the start and the completion.
  void crack() {
    out_.speed = speed_;
    out_.nodeTime.assign(g_.nodes.size(), kNever);
    out_.start = out_.complete = kNever;
    for (std::size_t s = 0; s < out_.seeds.size(); ++s) lightSeed(int(s));
    jumpToUnreachedParts();
    edgeFronts();
    summary();
  }

  void addSeed(CrackSeed seed) {
    for (CrackSeed& s : out_.seeds) {
      if (s.node == seed.node && s.from < 0) {  // two impacts on one vertex: the earlier wins
        if (seed.start < s.start) s = seed;
        return;
      }
    }
    out_.seeds.push_back(seed);
  }

  void impactSeeds() {
    std::vector<bool> islandHit(islands_.size(), false);
    std::vector<int> assigned(impacts_.size(), -1);
    for (std::size_t i = 0; i < impacts_.size(); ++i) {
      if (!impacts_[i].enabled) continue;
      bool inside = false;
      assigned[i] = islandOfImpact(islands_, impacts_[i].position, inside);
      if (inside) out_.impactIsland[i] = assigned[i];
      if (assigned[i] >= 0) islandHit[assigned[i]] = true;
    }
    for (std::size_t i = 0; i < impacts_.size(); ++i) {
      if (assigned[i] < 0) continue;
      seedAt(assigned[i], int(i));
    }
    // Islands no impact hit: the nearest impact cracks them too, from their nearest vertex.
    for (std::size_t k = 0; k < islands_.size(); ++k) {
      if (islandHit[k]) continue;
      int nearest = -1;
      double best = kNever;
      for (std::size_t i = 0; i < impacts_.size(); ++i) {
        if (!impacts_[i].enabled) continue;
        const double d = distanceToIsland(islands_[k], impacts_[i].position);
        if (d < best) {
          best = d;
          nearest = int(i);
        }
      }
      if (nearest >= 0) seedAt(int(k), nearest);
    }
  }

  void seedAt(int island, int impact) {
    const int node = nearestNode(g_, island, impacts_[impact].position);
    if (node < 0) return;  // an island with no crack edge: one cell, nothing to crack
    CrackSeed seed;
    seed.node = node;
    seed.start = impacts_[impact].startTime + offset_;
    seed.initialLength = p_.initialLength;
    seed.impact = impact;
    addSeed(seed);
  }

  void measureSeed(int s) {
    if (int(out_.distance.size()) <= s) out_.distance.resize(s + 1);
    if (out_.distance[s].empty()) out_.distance[s] = shortestDistances(g_, out_.seeds[s].node);
  }

  // Auto: the speed at which the impact seeds' fronts reach the farthest point they reach in
  // crackTime (each point by its nearest seed, past the seed's burst; the farthest point of an
  // edge is where the fronts from its ends meet). Scales with the graph, so a half takes the
  // same time at any size, resolution or impact place; a graph inside the burst takes its
  // longest edge as its span.
  double autoSpeed() const {
    std::vector<double> reach(g_.nodes.size(), kNever);
    for (std::size_t n = 0; n < g_.nodes.size(); ++n) {
      for (std::size_t s = 0; s < out_.seeds.size(); ++s) {
        const double d = out_.distance[s][n];
        if (std::isfinite(d))
          reach[n] = std::min(reach[n], std::max(0.0, d - out_.seeds[s].initialLength));
      }
    }
    double span = 0, longestEdge = 0;
    for (const CrackEdge& e : g_.edges) {
      longestEdge = std::max(longestEdge, e.length);
      const double a = reach[e.a], b = reach[e.b];
      if (!std::isfinite(a) || !std::isfinite(b)) continue;
      span = std::max({span, a, b, 0.5 * (a + b + e.length)});
    }
    const double path = span > 0 ? span : longestEdge;
    return std::max(path, 1e-9) / p_.crackTime;
  }

  void lightSeed(int s) {
    measureSeed(s);
    for (std::size_t n = 0; n < g_.nodes.size(); ++n) {
      out_.nodeTime[n] =
          std::min(out_.nodeTime[n], seedArrival(out_.seeds[s], out_.distance[s][n], speed_));
    }
  }

  // Where each outline node sits: its ring (numbered over all islands) and arc length along it.
  struct RingPlace {
    int ring = -1;
    double along = 0, ringLength = 0;
  };
  std::vector<RingPlace> ringPlaces() const {
    std::vector<RingPlace> places(g_.nodes.size());
    std::vector<const Ring*> rings;
    std::vector<int> ringIsland;
    for (std::size_t k = 0; k < islands_.size(); ++k) {
      rings.push_back(&islands_[k].outer);
      ringIsland.push_back(int(k));
      for (const Ring& h : islands_[k].holes) {
        rings.push_back(&h);
        ringIsland.push_back(int(k));
      }
    }
    for (std::size_t n = 0; n < g_.nodes.size(); ++n) {
      if (!g_.nodes[n].onContour) continue;
      const Vec2 p = g_.nodes[n].position;
      double bestDistance = kNever;
      for (std::size_t r = 0; r < rings.size(); ++r) {
        if (ringIsland[r] != g_.nodes[n].island) continue;
        const Ring& ring = *rings[r];
        double along = 0;
        for (std::size_t i = 0; i < ring.size(); ++i) {
          const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
          const Vec2 ab = b - a;
          const double len = length(ab);
          const double u = len > 0 ? std::clamp(dot(p - a, ab) / (len * len), 0.0, 1.0) : 0.0;
          const double d = distance(p, a + ab * u);
          if (d < bestDistance) {
            bestDistance = d;
            places[n].ring = int(r);
            places[n].along = along + u * len;
          }
          along += len;
        }
        if (places[n].ring == int(r)) places[n].ringLength = along;
      }
    }
    return places;
  }

  // Parts of an island's graph that no front reaches (Voronoi edges cut apart by a concave
  // outline or a hole) are lit one after another, earliest first, by a crack that runs on along
  // the outline from a cracked outline node at the crack speed. Only a part that touches no
  // outline a crack reached is lit by a straight jump from the nearest cracked node.
  void jumpToUnreachedParts() {
    const auto& times = out_.nodeTime;
    if (std::all_of(times.begin(), times.end(), [](double t) { return std::isfinite(t); })) return;
    std::vector<int> component;
    graphComponents(g_, component);
    const std::vector<RingPlace> place = ringPlaces();
    const std::size_t n = g_.nodes.size();
    std::vector<double> best(n, kNever);
    std::vector<int> bestFrom(n, -1);
    bool straight = false;
    auto offer = [&](std::size_t m, int from, double t) {
      if (t < best[m] || (t == best[m] && from < bestFrom[m])) {
        best[m] = t;
        bestFrom[m] = from;
      }
    };
    auto relaxFrom = [&](int from) {
      const RingPlace& pf = place[from];
      for (std::size_t m = 0; m < n; ++m) {
        if (std::isfinite(out_.nodeTime[m]) || g_.nodes[m].island != g_.nodes[from].island)
          continue;
        if (pf.ring >= 0 && place[m].ring == pf.ring) {
          const double d = std::fabs(place[m].along - pf.along);
          offer(m, from, out_.nodeTime[from] + std::min(d, pf.ringLength - d) / speed_);
        } else if (straight) {
          const double d = distance(g_.nodes[m].position, g_.nodes[from].position);
          offer(m, from, out_.nodeTime[from] + d / speed_);
        }
      }
    };
    auto relaxAllTimed = [&] {
      for (std::size_t k = 0; k < n; ++k) {
        if (std::isfinite(out_.nodeTime[k])) relaxFrom(int(k));
      }
    };
    relaxAllTimed();
    for (;;) {
      int target = -1;
      for (std::size_t m = 0; m < n; ++m) {
        if (std::isfinite(out_.nodeTime[m]) || !std::isfinite(best[m])) continue;
        if (target < 0 || best[m] < best[target]) target = int(m);
      }
      if (target < 0) {
        const bool left =
            std::any_of(times.begin(), times.end(), [](double t) { return !std::isfinite(t); });
        if (!left || straight) return;
        straight = true;  // the outline leads nowhere new: allow straight jumps
        relaxAllTimed();
        continue;
      }
      CrackSeed seed;
      seed.node = target;
      seed.start = best[target];
      seed.from = bestFrom[target];
      out_.seeds.push_back(seed);
      lightSeed(int(out_.seeds.size()) - 1);
      for (std::size_t k = 0; k < n; ++k) {
        if (component[k] == component[target]) relaxFrom(int(k));
      }
    }
  }

  // Per edge end, the seeds' fronts as seen from that end, without the dominated ones.
  static std::vector<Front> prune(std::vector<Front> fronts) {
    std::sort(fronts.begin(), fronts.end(), [](const Front& x, const Front& y) {
      return x.start != y.start ? x.start < y.start : x.offset < y.offset;
    });
    std::vector<Front> kept;
    for (const Front& f : fronts) {
      if (kept.empty() || f.offset < kept.back().offset) kept.push_back(f);
    }
    return kept;
  }

  void edgeFronts() {
    out_.frontsFromA.resize(g_.edges.size());
    out_.frontsFromB.resize(g_.edges.size());
    for (std::size_t e = 0; e < g_.edges.size(); ++e) {
      std::vector<Front> fa, fb;
      for (std::size_t s = 0; s < out_.seeds.size(); ++s) {
        const CrackSeed& seed = out_.seeds[s];
        auto front = [&](int node) {
          return Front{seed.start,
                       seed.start + (out_.distance[s][node] - seed.initialLength) / speed_};
        };
        if (std::isfinite(out_.distance[s][g_.edges[e].a])) fa.push_back(front(g_.edges[e].a));
        if (std::isfinite(out_.distance[s][g_.edges[e].b])) fb.push_back(front(g_.edges[e].b));
      }
      out_.frontsFromA[e] = prune(std::move(fa));
      out_.frontsFromB[e] = prune(std::move(fb));
    }
  }

  void summary() {
    for (const CrackSeed& s : out_.seeds) out_.start = std::min(out_.start, s.start);
    if (out_.seeds.empty()) {  // no crack edge anywhere: nothing to crack, done at the impact
      for (const ImpactPoint& i : impacts_) {
        if (i.enabled) out_.start = std::min(out_.start, i.startTime + offset_);
      }
    }
    out_.complete = out_.start;
    for (std::size_t e = 0; e < g_.edges.size(); ++e) {
      out_.complete = std::max(out_.complete, out_.edgeComplete(g_, int(e)));
    }
  }

  const CrackGraph& g_;
  const std::vector<Polygon>& islands_;
  const std::vector<ImpactPoint>& impacts_;
  double offset_;
  const CrackTimingParams& p_;
  CrackTiming& out_;
  double speed_ = 1;  // dL: the parameter's, or Auto's
};

double frontArrival(const std::vector<Front>& fronts, double x, double speed) {
  double t = kNever;
  for (const Front& f : fronts) t = std::min(t, std::max(f.start, f.offset + x / speed));
  return t;
}

double frontReach(const std::vector<Front>& fronts, double t, double speed) {
  double r = 0;
  for (const Front& f : fronts) {
    if (t >= f.start) r = std::max(r, (t - f.offset) * speed);
  }
  return r;
}

}  // namespace

CrackTimingParams defaultCrackTimingParams() {
  return CrackTimingParams();
}

Status validate(const CrackTimingParams& p) {
  if (!std::isfinite(p.initialLength) || p.initialLength < 0) {
    return Status::error("Initial Crack Length must be 0 or more pixels");
  }
  if (!std::isfinite(p.speed) || p.speed < 0) {
    return Status::error(
        "Crack Speed must be a positive number of pixels per second, or 0 for Auto (Crack "
        "Time)");
  }
  if (p.speed == 0 && (!std::isfinite(p.crackTime) || p.crackTime <= 0)) {
    return Status::error(
        "Crack Time must be a positive number of seconds (with Speed 0, Auto): set it, or set "
        "a Speed");
  }
  if (!std::isfinite(p.backDelay) || p.backDelay < 0) {
    return Status::error("Back Half Delay must be 0 or more seconds");
  }
  return Status::success();
}

double CrackTiming::arrival(const CrackGraph& graph, int edge, double s) const {
  const double len = graph.edges[edge].length;
  return std::min(frontArrival(frontsFromA[edge], s, speed),
                  frontArrival(frontsFromB[edge], len - s, speed));
}

// The latest point of an edge is where the front from a meets the front from b (the first is
// non-decreasing along the edge, the second non-increasing): found by bisection.
double CrackTiming::edgeComplete(const CrackGraph& graph, int edge) const {
  const double len = graph.edges[edge].length;
  auto fromA = [&](double s) { return frontArrival(frontsFromA[edge], s, speed); };
  auto fromB = [&](double s) { return frontArrival(frontsFromB[edge], len - s, speed); };
  if (fromA(len) <= fromB(len)) return fromA(len);
  if (fromB(0) <= fromA(0)) return fromB(0);
  double lo = 0, hi = len;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (fromA(mid) < fromB(mid) ? lo : hi) = mid;
  }
  return std::max(fromA(lo), fromB(hi));
}

void CrackTiming::reach(const CrackGraph& graph, int edge, double t, double& fromA,
                        double& fromB) const {
  const double len = graph.edges[edge].length;
  fromA = std::min(len, frontReach(frontsFromA[edge], t, speed));
  fromB = std::min(len, frontReach(frontsFromB[edge], t, speed));
}

Status computeCrackTiming(const CrackGraph& graph, const std::vector<Polygon>& islands,
                          const std::vector<ImpactPoint>& impacts, double startOffset,
                          const CrackTimingParams& params, CrackTiming& out) {
  if (Status s = validate(params); !s) return s;
  bool anyEnabled = false;
  for (std::size_t i = 0; i < impacts.size(); ++i) {
    if (!impacts[i].enabled) continue;
    anyEnabled = true;
    const ImpactPoint& p = impacts[i];
    if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y) ||
        !std::isfinite(p.startTime)) {
      return Status::error("Impact " + std::to_string(i + 1) +
                           " has a position or start time that is not a number");
    }
  }
  if (!anyEnabled) {
    return Status::error("no impact point is enabled: enable at least one impact point");
  }
  if (!std::isfinite(startOffset)) return Status::error("the back half never starts cracking");
  TimingBuilder(graph, islands, impacts, startOffset, params, out).run();
  return Status::success();
}

}  // namespace crackfx
