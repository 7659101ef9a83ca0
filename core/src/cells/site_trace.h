// What site placement decided on the way to its sites (sites.cpp), for the tools that find out
// why two resolutions of one drawing get different sites. Not part of the effect's interface.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "crackfx/cells.h"

namespace crackfx::detail {

struct CandidateTrace {
  int blockI = 0, blockJ = 0, index = 0;  // global block, candidate index in it: its identity
  std::uint64_t key = 0;                  // Site::key
  Vec2 position;                          // canonical pixels
  double edge = 0;                        // its edge score, canonical pixels
};

struct IslandSiteTrace {
  int count = 0;         // sites asked of the island
  double area = 0;       // canonical pixels^2
  double heldArea = 0;   // of the blocks (Blocks::held, the count's share), canonical pixels^2
  double radius = 0;     // of the disks at density 1, canonical pixels
  double blockSize = 0;  // canonical pixels
  std::vector<std::array<int, 2>> insideBlocks;  // global (i, j), rows then columns
  std::vector<double> cover;  // per inside-or-crossed block in `crossedBlocks`: its cover
  std::vector<std::array<int, 2>> crossedBlocks;  // blocks the outline crosses, global (i, j)
  std::vector<CandidateTrace> candidates;
  std::vector<int> picks;  // candidate indices in the order farthest-point picked them
};

// placeSites, telling what it decided per island.
std::vector<Site> placeSitesTraced(const std::vector<Polygon>& islands, double frameHeight,
                                   int layer, const SiteParams& params,
                                   const std::vector<Vec2>& impacts, const BlockCover* cover,
                                   std::vector<IslandSiteTrace>* trace);

}  // namespace crackfx::detail
