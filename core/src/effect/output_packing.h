// The fracture phase's outputs that are packed from the renderer's own: Depth and Motion from
// their one- and two-channel images, the Shadow's crossfade from the painted matte, the Crack
// Matte's coverage in every channel.
#pragma once

#include "crackfx/image.h"

namespace crackfx::fracture {

// An image over `window` (at least one pixel), for a render target of its own.
Image imageOver(const PixelRect& window, int channels);

// Depth output: R depth, G fragment id, B 0, A 1.
void packDepth(const Image& depth, const Image& id, const PixelRect& window, const ImageView& out);

// Motion output: R, G pixels per frame of the image rendered (`motion` in canonical pixels,
// times the render scale), B 0, A 1.
void packMotion(const Image& motion, double renderScale, const PixelRect& window,
                const ImageView& out);

// Shadow output: the painted matte faded out, the computed one (already in `out`) faded in.
void fadeShadow(const Image& painted, float fade, const PixelRect& window, const ImageView& out);

// Crack Matte output: the coverage render's R in every channel.
void copyRedToAllChannels(const PixelRect& window, const ImageView& out);

}  // namespace crackfx::fracture
