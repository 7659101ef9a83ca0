#include "common/build_cache.h"
#include "crackfx/profile.h"
#include "scene/scene.h"
#include "scene/scene_build.h"
#include "scene/scene_keys.h"

namespace crackfx::scene {
namespace {

// A 1080p layer set is ~40 MB (mattes), with textures ~150 MB; scenes are small besides.
detail::BuildCache<const Layers>& matteCache() {
  static detail::BuildCache<const Layers> cache("the layers", 4);
  return cache;
}
detail::BuildCache<const Layers>& textureCache() {
  static detail::BuildCache<const Layers> cache("the layer textures", 2);
  return cache;
}
detail::BuildCache<const Scene>& sceneCache() {
  static detail::BuildCache<const Scene> cache("the scene", 8);
  return cache;
}

LayerInputs layerInputs(const EffectInputs& in, int threads, bool textures,
                        const MatteParams& mattes = {}) {
  LayerInputs l;
  l.outline = mattes.outline;
  l.pinholeArea = mattes.pinholeArea;
  l.pinholeThreshold = mattes.pinholeThreshold;
  l.plate = in.source;
  l.frontMatte = in.frontMatte;
  l.backMatte = in.backMatte;
  l.backTexture = in.backTexture;
  l.background = in.background;
  l.shadowMatte = in.shadowMatte;
  l.scale = in.renderScale;
  l.frameWidth = in.frameWidth;
  l.frameHeight = in.frameHeight;
  l.threads = threads;
  l.withTextures = textures;
  return l;
}

}  // namespace

Status acquireScene(const EffectInputs& inputs, const EffectParams& params, int threads,
                    std::shared_ptr<const Scene>& scene) {
  std::uint64_t mattesKey = 0;
  {
    const profile::Scope timer("hash mattes");
    mattesKey = mattesKeyOf(inputs, matteParamsOf(params), threads);
  }
  std::shared_ptr<const Layers> layers;
  Status s = matteCache().get(
      mattesKey,
      [&](std::shared_ptr<const Layers>& out) {
        const profile::Scope timer("mattes (layers)");
        auto l = std::make_shared<Layers>();
        Status st = buildLayers(layerInputs(inputs, threads, false, matteParamsOf(params)), *l);
        out = std::move(l);
        return st;
      },
      layers);
  if (!s) return s;
  const std::uint64_t key = sceneKeyOf(mattesKey, params);
  return sceneCache().get(
      key,
      [&](std::shared_ptr<const Scene>& out) {
        const profile::Scope timer("contours and cells");
        return buildScene(layers, params, key, mattesKey, threads, out);
      },
      scene);
}

Status acquireTextures(const Scene& scene, const EffectInputs& inputs, int threads,
                       std::shared_ptr<const Layers>& layers, std::uint64_t* key) {
  const std::uint64_t texturesKey = texturesKeyOf(scene, inputs, threads);
  if (key != nullptr) *key = texturesKey;
  return textureCache().get(
      texturesKey,
      [&](std::shared_ptr<const Layers>& out) {
        const profile::Scope timer("textures, background");
        // The scene's mattes, read in place (the textured layers keep the scene's alive).
        struct Textured {
          std::shared_ptr<const Layers> mattes;
          Layers layers;
        };
        auto t = std::make_shared<Textured>();
        t->mattes = scene.layers;
        t->layers = borrowMattes(*scene.layers);
        Status st = buildLayerTextures(layerInputs(inputs, threads, true), t->layers);
        out = std::shared_ptr<const Layers>(t, &t->layers);
        return st;
      },
      layers);
}

void purge() {
  purgeCracks();
  sceneCache().clear();
  textureCache().clear();
  matteCache().clear();
}

}  // namespace crackfx::scene
