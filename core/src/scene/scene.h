// The time-independent scene of the crack model (layers, contours, sites, cells, crack graph),
// built once per distinct input and cached, and the crack state (timing, paths), shared by the
// frames of a scene and its parameters.
// What the fracture stages need from the crack model is here: the layers and their textures,
// the cells and graphs, the timing per layer, the release time, and each layer's texture with
// its cracks drawn at time t.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "crackfx/cells.h"
#include "crackfx/crack_draw.h"
#include "crackfx/crack_timing.h"
#include "crackfx/effect.h"
#include "crackfx/layers.h"

namespace crackfx::scene {

struct LayerGeometry {
  std::vector<Polygon> islands;  // canonical pixels
  LayerCells cells;              // sites, cells (global ids), crack graph
};

struct Scene {
  std::shared_ptr<const Layers> layers;  // mattes and backVisible (no textures: see below)
  int layerCount = 1;                    // 2 with a BackMatte
  LayerGeometry layer[kLayerCount];
  int frameWidth = 0, frameHeight = 0;  // canonical pixels
  double scale = 1;                     // image pixels per canonical pixel
  Box2 objectBounds;                    // canonical pixels, every island of every layer
  std::uint64_t key = 0;                // what the scene was built from
  std::uint64_t mattesKey = 0;

  // Every cell of every layer in id order (front cells first): the fragments to be.
  std::vector<Cell> allCells() const;
};

// The crack state for one set of impact and timing parameters: a pure function of the scene and
// the parameters (2-3 ms for 300 pieces), computed once for the frames that share them.
struct Cracks {
  CrackTiming timing[kLayerCount];
  std::vector<CrackPath> paths[kLayerCount];
  double start = kNever;    // seconds: the first crack anywhere; before it the frame is the plate
  double release = kNever;  // seconds: when the cracks have crossed the whole object (both halves)
};

// The scene for these inputs and parameters, from the cache or built (once, even when several
// renders ask at the same time). Thread safe.
Status acquireScene(const EffectInputs& inputs, const EffectParams& params, int threads,
                    std::shared_ptr<const Scene>& scene);

// Timing and zig paths; warns (when `diagnostics` is given) about impacts outside the object.
Status computeCracks(const Scene& scene, const EffectParams& params, Cracks& cracks,
                     Diagnostics* diagnostics);
// The same, shared by the frames of a scene and parameters: from the cache or computed (once;
// every time for a scene not from acquireScene, whose key is 0). Thread safe.
Status acquireCracks(const Scene& scene, const EffectParams& params,
                     std::shared_ptr<const Cracks>& cracks, Diagnostics* diagnostics);

// The layers with textures and clean background (built on first use and cached). `key`
// (optional): the key of what they were built from (the mattes, the plate, BackTexture and
// Background), for the caches of what is built from them. Thread safe.
Status acquireTextures(const Scene& scene, const EffectInputs& inputs, int threads,
                       std::shared_ptr<const Layers>& layers, std::uint64_t* key = nullptr);

// The 2D crack frame: the plate with each layer's cracks inked where that layer shows (FH, and
// BH x (1 - FH)). Pixels without ink are the plate's bits; pixels of `window` outside the plate
// are transparent black. `plate` and `out` in image pixels. `crackMatte` (when its data is not
// null; 4 channels): the ink's share of each pixel of `out`, in every channel.
void renderCrackFrame(const Scene& scene, const Cracks& cracks, const CrackDrawParams& style,
                      const Image& plate, double t, const PixelRect& window, int threads,
                      const ImageView& out, const ImageView& crackMatte = {});

// The crack phase's Fragments output: each layer's texture with its cracks (as crackedTexture),
// the front half over the back half, premultiplied over transparent; 0 outside the layers.
void renderLayerStack(const Scene& scene, const Cracks& cracks, const Layers& textures,
                      const CrackDrawParams& style, double t, const PixelRect& window, int threads,
                      const ImageView& out);

// `layer`'s texture (from `textures`) with its cracks at time t, hidden part included, as the
// fracture renderer samples it: `out` then covers the texture's rectangle of the frame; outside
// it the layer is transparent black. Reuses `out`'s buffer when it has the size.
void crackedTexture(const Scene& scene, const Cracks& cracks, const Layers& textures,
                    const CrackDrawParams& style, int layer, double t, int threads, Image& out);

// The same layer's crack ink as a texture over the same rectangle: RGB the ink's premultiplied
// coverage (white ink on black), alpha the texture's; for the fracture phase's Crack Matte
// output.
void crackCoverageTexture(const Scene& scene, const Cracks& cracks, const Layers& textures,
                          const CrackDrawParams& style, int layer, double t, int threads,
                          Image& out);

// Content hash of an image (fixed chunks, combined in order: the same for any `threads`); a
// null image hashes to a marker distinct from any image.
std::uint64_t hashInput(const Image* image, int threads);

// Ink over a premultiplied pixel within its own coverage ("atop"): `a` is the ink's share of the
// pixel (clamped to the pixel's alpha); alpha is unchanged, a = 0 leaves every bit.
inline void inkAtop(float* px, const float ink[3], float a) {
  const float alpha = px[3];
  if (!(a > 0) || !(alpha > 0)) return;
  a = a < alpha ? a : alpha;
  const float keep = 1.0f - a / alpha;
  for (int k = 0; k < 3; ++k) px[k] = px[k] * keep + ink[k] * a;
}

// Drops every cached scene, layer set, texture set and crack state.
void purge();
// Drops the crack states acquireCracks keeps.
void purgeCracks();

// Number of scenes built so far in this process (to check that caching works).
int sceneBuilds();

}  // namespace crackfx::scene
