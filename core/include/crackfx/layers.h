// Stage 1 (paper §3): the plate cut into a front half (FH) and a back half (BH), and a clean
// background. Everything at the resolution of the inputs (image pixels); `scale` converts to
// canonical pixels.
#pragma once

#include "crackfx/image.h"
#include "crackfx/key.h"
#include "crackfx/site_grid.h"
#include "crackfx/status.h"

namespace crackfx {

enum LayerIndex : int { kFrontLayer = 0, kBackLayer = 1, kLayerCount = 2 };
const char* layerName(int layer);  // "front half", "back half"

// The ink outline drawn around the object (outline_band): it belongs to the object, so it is
// added to the mattes (the pieces carry it, the hole left behind includes it).
enum class OutlineMode {
  Auto,   // find the ink outside the mattes, up to `width` from their edge
  Off,    // the mattes as given
  Fixed,  // every pixel within `width` of the mattes' edge
};
struct InkOutlineParams {
  OutlineMode mode = OutlineMode::Auto;
  double width = 10.0;  // canonical pixels (the plug-in's value in pixels at 1080 lines)
};
Status validate(const InkOutlineParams& params);
inline void hashFields(KeyBuilder& key, const InkOutlineParams& p) {
  key.add(p.mode).add(p.width);
}

struct LayerInputs {
  const Image* plate = nullptr;        // RGBA, premultiplied; required
  const Image* frontMatte = nullptr;   // any channels (alpha if 4, else the first); required
  const Image* backMatte = nullptr;    // optional: without it the object has one layer
  const Image* backTexture = nullptr;  // optional RGBA: BH colour where FH hides it
  const Image* background = nullptr;   // optional RGBA: the clean background
  const Image* shadowMatte = nullptr;  // optional: the painted shadow, any channels
  double scale = 1.0;                  // image pixels per canonical pixel (OFX render scale)
  // The frame in canonical pixels (EffectInputs::frameWidth, frameHeight); 0: the plate's size
  // over `scale`.
  double frameWidth = 0.0, frameHeight = 0.0;
  int threads = 1;           // worker threads; the result never depends on it
  bool withTextures = true;  // false: mattes and backVisible only, all the crack phase needs
  InkOutlineParams outline;  // the plate's drawn outline added to the mattes
  // Holes of the mattes under `pinholeThreshold` (the outline's Matte Threshold) smaller than
  // `pinholeArea` (canonical pixels^2: Minimum Island Area, which the outline drops too) are
  // filled (layers/pinholes.h): a bad key's pinholes; so are the faint dips under full cover
  // (under 1) of that size enclosed by full cover. 0: none are.
  double pinholeArea = 0.0;
  float pinholeThreshold = 0.5f;
};

struct Layers {
  int width = 0, height = 0;                   // image pixels, the same for every image below
  double scale = 1.0;                          // image pixels per canonical pixel
  double frameWidth = 0.0, frameHeight = 0.0;  // canonical pixels (LayerInputs', resolved)
  // 1 channel coverage in [0, 1], the given mattes with the outline band, the back half with
  // the gaps of up to 3 pixels between the halves (layers/matte_gap.h); matte[kBackLayer]
  // empty if no BH.
  Image matte[kLayerCount];
  Image outline;  // 1 channel: the outline band added to them; empty if none
  // The given mattes' covers of the site grid, before the outline band (whose sub-pixel shape
  // follows the resolution): where the cells' sites go. siteCover[kBackLayer] empty if no BH.
  BlockCover siteCover[kLayerCount];
  Image backVisible;  // 1 channel: BH where FH does not hide it (BH x (1 - FH))
  // Premultiplied RGBA of each layer: the plate times the layer's matte (alpha = matte x plate
  // alpha); the back half's hidden part is filled (push-pull from its visible part, or
  // BackTexture). texture[l] covers the box of the pixels its matte covers; outside it the
  // layer is transparent black.
  Image texture[kLayerCount];
  // RGBA, clean: the plate with the object and its painted shadow filled: a repeating
  // background copied from a step of its pattern away, any other row by row from either side
  // (detail::backgroundFill). It covers the box of the filled pixels, outside which the clean
  // background is the plate itself (the frame with an RGB plate). With a Background clip it is
  // that clip: empty for an RGBA one, read in place (backgroundBase), an RGBA copy of an RGB one.
  Image background;
  // RGBA: the plate with only the object filled, its painted shadow kept: what the background
  // looks like until the painted shadow fades out; outside its rectangle it is the plate itself.
  // Empty when it would equal the clean background (no Background clip and no ShadowMatte).
  Image paintedBackground;
  Image shadowMatte;  // 1 channel, empty without a ShadowMatte
  // The given mattes' areas and the part of each beyond the other (pixels, coverage summed; a
  // pixel's part beyond is its coverage over the other's),
  // before the outline band and the gaps closed: all 0 without a back half.
  struct Overlap {
    double front = 0, back = 0, frontAlone = 0, backAlone = 0;
  } overlap;
  // Per layer, the share of matte[layer]'s pixels of 0.1 and over on a plateau of partial cover
  // (a keyer's glass or smoke: detail::partialCoverShare), said by effect/see_through.h.
  double partialCover[kLayerCount] = {0, 0};

  bool hasBack() const { return !matte[kBackLayer].empty(); }
  bool hasTextures() const { return !texture[kFrontLayer].empty(); }
  // The clean background at frame pixel (x, y); `base`: backgroundBase of the inputs these
  // layers were built from.
  const float* backgroundAt(const Image& base, int x, int y) const {
    return background.covers(x, y) ? background.atFrame(x, y) : base.at(x, y);
  }
  // Layer `layer`'s texture at frame pixel (x, y), or null where the layer is transparent black.
  const float* texel(int layer, int x, int y) const {
    return texture[layer].covers(x, y) ? texture[layer].atFrame(x, y) : nullptr;
  }
};

// The clean background outside Layers::background: the Background clip when one is connected
// (the layers keep no copy of an RGBA one), else the plate (`plate`: the Source).
inline const Image& backgroundBase(const Image& plate, const Image* backgroundClip) {
  return backgroundClip != nullptr ? *backgroundClip : plate;
}

// Validates sizes and contents (names the clip that is wrong: other size, NaN/inf, empty matte)
// and builds every layer image. Deterministic; pure per-pixel work, so `threads` changes no bit.
Status buildLayers(const LayerInputs& inputs, Layers& out);

// Adds textures and background to layers built with `withTextures = false` (the same
// inputs). Costs a few full-size images: the 3D phase needs them, the crack phase does not.
Status buildLayerTextures(const LayerInputs& inputs, Layers& layers);

// Layers whose mattes, backVisible and shadow matte read those of `layers` in place (borrowed:
// `layers` must outlive them), without textures: for buildLayerTextures without copying them.
Layers borrowMattes(const Layers& layers);

}  // namespace crackfx
