// Stage 1 (paper §3): the plate cut into a front half (FH) and a back half (BH), and a clean
// background. Everything at the resolution of the inputs (image pixels); `scale` converts to
// canonical pixels.
#pragma once

#include "crackfx/image.h"
#include "crackfx/status.h"

namespace crackfx {

enum LayerIndex : int { kFrontLayer = 0, kBackLayer = 1, kLayerCount = 2 };
const char* layerName(int layer);  // "front half", "back half"

struct LayerInputs {
  const Image* plate = nullptr;        // RGBA, premultiplied; required
  const Image* frontMatte = nullptr;   // any channels (alpha if 4, else the first); required
  const Image* backMatte = nullptr;    // optional: without it the object has one layer
  const Image* backTexture = nullptr;  // optional RGBA: BH colour where FH hides it
  const Image* background = nullptr;   // optional RGBA: the clean background
  const Image* shadowMatte = nullptr;  // optional: the painted shadow, any channels
  double scale = 1.0;                  // image pixels per canonical pixel (OFX render scale)
  int threads = 1;                     // worker threads; the result never depends on it
  bool withTextures = true;  // false: mattes and backVisible only, all the crack phase needs
};

struct Layers {
  int width = 0, height = 0;  // image pixels, the same for every image below
  double scale = 1.0;         // image pixels per canonical pixel
  Image matte[kLayerCount];   // 1 channel coverage in [0, 1]; matte[kBackLayer] empty if no BH
  Image backVisible;          // 1 channel: BH where FH does not hide it (BH x (1 - FH))
  // Premultiplied RGBA of each layer: the plate times the layer's matte (alpha = matte x plate
  // alpha); the back half's hidden part is filled (push-pull from its visible part, or
  // BackTexture).
  Image texture[kLayerCount];
  // Image pixels holding every sample of texture[l] that is not +0: outside it the texture is
  // transparent black to the bit (a window a copy of the texture needs no more than).
  PixelRect textureSupport[kLayerCount];
  // RGBA, clean: the Background clip, else the plate with the object and its painted shadow
  // filled row by row from either side (detail::rowFill).
  Image background;
  // RGBA: the plate with only the object filled, its painted shadow kept: what the background
  // looks like until the painted shadow fades out. Empty when it would equal `background` (no
  // Background clip and no ShadowMatte).
  Image paintedBackground;
  Image shadowMatte;  // 1 channel, empty without a ShadowMatte

  bool hasBack() const { return !matte[kBackLayer].empty(); }
  bool hasTextures() const { return !texture[kFrontLayer].empty(); }
};

// Validates sizes and contents (names the clip that is wrong: other size, NaN/inf, empty matte)
// and builds every layer image. Deterministic; pure per-pixel work, so `threads` changes no bit.
Status buildLayers(const LayerInputs& inputs, Layers& out);

// Adds textures and background to layers built with `withTextures = false` (the same
// inputs). Costs a few full-size images: the 3D phase needs them, the crack phase does not.
Status buildLayerTextures(const LayerInputs& inputs, Layers& layers);

}  // namespace crackfx
