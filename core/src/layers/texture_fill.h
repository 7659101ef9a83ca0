// The clean background's fill over a textured background: a wallpaper, a fence, a brick wall
// repeats, so the plate shifted by the pattern's step shows what the object hides. The step is
// the offset that best predicts the known pixels around the hole from the known pixels it
// points at (searched on a coarse level, refined to the pixel, then to a fraction of one); each
// hole pixel is then copied from the nearest known pixel a whole number of steps away. A background
// of bands and gradients (layers/row_fill.h) does not repeat that way, and keeps the row fill,
// which is exact on it.
#pragma once

#include "crackfx/image.h"

namespace crackfx::detail {

// What the texture search found for a hole. Errors are means over the known pixels around the
// hole of the summed absolute difference of RGBA.
struct TextureStep {
  bool found = false;     // the plate repeats by (dx, dy): the fill copies along it
  double dx = 0, dy = 0;  // pixels, the step of the pattern (whole, or to a fraction)
  double rowError = 0;    // predicting a pixel from its row (what the row fill can do)
  double stepError = 0;   // predicting a pixel from the one a step away
};

// The step of the background around the pixels of weight below 1 inside `hole` (rowFill's
// arguments), searched from the whole frame: the result does not depend on `threads`.
TextureStep findTextureStep(const Image& colour, const Image& weight, const PixelRect& hole,
                            int threads);

// rowFill's contract (same arguments, same result outside the hole and on backgrounds that do
// not repeat), with a repeating background continued into the hole: each pixel of weight below
// 1 takes the nearest pixel k steps away (k = 1, -1, 2, -2...) that lies two pixels or more
// from any unknown one (for a step that changes rows, the nearest the other way instead when
// that is much nearer the row fill: slanted stripes on a wall copy no floor into it), so the
// object, its outline and its shadow are never copied (bilinear
// between four such pixels for a step of a fraction of a pixel). A pixel no
// step reaches keeps the row fill. Every value depends on the frame's inputs alone: not on
// `threads`, and not on `roi`.
void backgroundFill(Image& dst, const Image& colour, const Image& weight, const PixelRect& roi,
                    int threads);

}  // namespace crackfx::detail
