#include "scene/scene_build.h"

#include <atomic>
#include <cmath>
#include <string>

#include "common/number_text.h"
#include "crackfx/contours.h"
#include "crackfx/parallel.h"

namespace crackfx::scene {
namespace {

Status noIsland(int layer, const ContourParams& c) {
  const std::string clip = layer == kFrontLayer ? "FrontMatte" : "BackMatte";
  return Status::error(clip + " has nothing to crack: no part of it above Matte Threshold " +
                       numberText(c.threshold) + " covers Minimum Island Area (" +
                       numberText(c.minArea) + " square pixels); lower those or fix the matte");
}

std::atomic<int> builtScenes{0};

// One layer's outline, sites, cells and crack graph, its cell ids from 0.
Status buildLayerGeometry(const Image& matte, const BlockCover& cover, double scale,
                          double frameHeight, int l, const EffectParams& p,
                          const std::vector<Vec2>& impacts, LayerGeometry& g) {
  g.islands = traceContours(matte, scale, p.contours);
  if (g.islands.empty()) return noIsland(l, p.contours);
  if (g.islands.size() > std::size_t(kMaxSitesPerLayer)) {  // each island needs a cell
    return Status::error(std::string(l == kFrontLayer ? "FrontMatte" : "BackMatte") + " has " +
                         std::to_string(g.islands.size()) +
                         " separate specks: raise Minimum Island Area or clean the matte");
  }
  const std::vector<Site> sites =
      placeSites(g.islands, frameHeight, l, p.sites[l], impacts, &cover);
  return buildCells(g.islands, sites, l, 0, g.cells);
}

// Renumbers a layer's cells (and the graph's references to them) to start at `firstId`.
void offsetCellIds(int firstId, LayerCells& cells) {
  for (Cell& c : cells.cells) c.id += firstId;
  for (CrackEdge& e : cells.graph.edges) {
    if (e.cellLeft >= 0) e.cellLeft += firstId;
    if (e.cellRight >= 0) e.cellRight += firstId;
  }
}

}  // namespace

std::vector<Vec2> impactPositions(const EffectParams& p) {
  std::vector<Vec2> out;
  for (const ImpactPoint& i : p.impacts) {
    if (i.enabled) out.push_back(i.position);
  }
  return out;
}

Status buildScene(const std::shared_ptr<const Layers>& layers, const EffectParams& p,
                  std::uint64_t key, std::uint64_t mattesKey, int threads,
                  std::shared_ptr<const Scene>& out) {
  ++builtScenes;
  auto s = std::make_shared<Scene>();
  s->layers = layers;
  s->layerCount = layers->hasBack() ? 2 : 1;
  s->scale = layers->scale;
  s->frameWidth = int(std::lround(layers->frameWidth));
  s->frameHeight = int(std::lround(layers->frameHeight));
  s->key = key;
  s->mattesKey = mattesKey;
  const std::vector<Vec2> impacts = impactPositions(p);
  // The layers are independent (exact geometry, one thread each); the back layer's cell ids
  // follow the front's, and the first failure in layer order is the one reported.
  std::vector<Status> built(std::size_t(s->layerCount), Status::success());
  parallelFor(s->layerCount, threads, [&](int l) {
    built[std::size_t(l)] =
        buildLayerGeometry(layers->matte[l], layers->siteCover[l], layers->scale,
                           layers->frameHeight, l, p, impacts, s->layer[l]);
  });
  for (const Status& st : built) {
    if (!st) return st;
  }
  int firstCellId = 0;
  std::vector<std::vector<Cell>*> cells;
  for (int l = 0; l < s->layerCount; ++l) {
    LayerGeometry& g = s->layer[l];
    cells.push_back(&g.cells.cells);
    offsetCellIds(firstCellId, g.cells);
    firstCellId += int(g.cells.cells.size());
    for (const Polygon& island : g.islands) {
      const Box2 b = bounds(island);
      s->objectBounds.extend(b.min);
      s->objectBounds.extend(b.max);
    }
  }
  makePieceIdsUnique(cells);
  out = std::move(s);
  return Status::success();
}

std::vector<Cell> Scene::allCells() const {
  std::vector<Cell> cells;
  for (int l = 0; l < layerCount; ++l) {
    cells.insert(cells.end(), layer[l].cells.cells.begin(), layer[l].cells.cells.end());
  }
  return cells;
}

int sceneBuilds() {
  return builtScenes.load();
}

}  // namespace crackfx::scene
