#include "effect/cracked_texture_cache.h"

#include <algorithm>

#include "crackfx/key.h"

namespace crackfx::fracture {
namespace {

// What a cracked texture is drawn from besides the textures (compared by identity): the cells
// (scene key), the crack parameters, the render scale and the ink's time.
std::uint64_t crackedTextureKey(const scene::Scene& sc, const EffectParams& p, int layer,
                                double inkTime) {
  KeyBuilder k(0x637261636b6564);
  k.add(sc.key).add(layer).add(p.drawing).add(p.timing).add(p.impacts).add(sc.scale).add(inkTime);
  return k.value();
}

// A cracked texture kept by the thread that drew it. From inkSettledAt on, a layer's ink is
// the same at every time, so a later frame with the same key and textures is served as is.
struct CrackedTexture {
  Image image;  // over the layer's texture's rectangle
  std::uint64_t key = 0;
  std::weak_ptr<const Layers> textures;  // identity only: an expired one never matches
};

// What draws a kept texture: scene::crackedTexture or scene::crackCoverageTexture.
using Draw = void (*)(const scene::Scene&, const scene::Cracks&, const Layers&,
                      const CrackDrawParams&, int, double, int, Image&);

const Image& keptTexture(CrackedTexture& c, std::uint64_t domain, Draw draw, const scene::Scene& sc,
                         const scene::Cracks& cracks, const EffectParams& p,
                         const FractureModel& model, int layer, double t, int threads) {
  // The ink at any time past the settling time is the ink at that time, bit for bit.
  const double inkTime = std::min(t, inkSettledAt(cracks.timing[layer], p.drawing));
  const std::uint64_t key =
      KeyBuilder(domain).add(crackedTextureKey(sc, p, layer, inkTime)).value();
  if (c.key == key && !c.image.empty() && c.textures.lock() == model.textures) return c.image;
  c.key = 0;
  draw(sc, cracks, *model.textures, p.drawing, layer, inkTime, threads, c.image);
  c.textures = model.textures;
  c.key = key;
  return c.image;
}

}  // namespace

const Image& crackedTextureAt(const scene::Scene& sc, const scene::Cracks& cracks,
                              const EffectParams& p, const FractureModel& model, int layer,
                              double t, int threads) {
  thread_local CrackedTexture kept[kLayerCount];
  return keptTexture(kept[layer], 1, scene::crackedTexture, sc, cracks, p, model, layer, t,
                     threads);
}

const Image& crackCoverageAt(const scene::Scene& sc, const scene::Cracks& cracks,
                             const EffectParams& p, const FractureModel& model, int layer, double t,
                             int threads) {
  // Per thread: a fresh full-frame buffer costs more in page faults than drawing into it.
  thread_local CrackedTexture kept[kLayerCount];
  return keptTexture(kept[layer], 2, scene::crackCoverageTexture, sc, cracks, p, model, layer, t,
                     threads);
}

}  // namespace crackfx::fracture
