// The clean background's fill: the plate with the object (and its painted shadow) taken out.
// A cartoon background behind an object on a ground plane is bands of flat colour (sky, hills,
// horizon, ground) running across the frame, so each row of the hole continues the row itself:
// the colour just left of the hole meets the colour just right of it. A smooth fill (push-pull)
// would blur those bands into one smudge where the object stood.
#pragma once

#include "crackfx/image.h"

namespace crackfx::detail {

// `colour`: RGBA; `weight`: 1 channel, same size, the share of each pixel that is background
// (clamped to [0, 1]). Pixels of weight 1 keep their colour exactly. In each row, a run of
// pixels below weight 1 is filled from the known pixels on either side of it (each side the
// median by luma of its nearest known pixels, so a thin outline at the hole's edge does not
// streak across): alike sides are blended across the run, unlike ones meet halfway with a
// one-pixel edge; a run at the frame's edge takes its one side. A pixel of weight w is
// colour x w + fill x (1 - w). Rows without any known pixel take the push-pull fill. Each row
// is computed alone: the result does not depend on `threads`.
Image rowFill(const Image& colour, const Image& weight, int threads);

// The same fill over `window` alone (rowFill's pixels there; the window must hold every pixel
// of weight below 1, outside which rowFill is `colour` itself): the image pixel (0, 0) is the
// window's corner.
Image rowFillWindow(const Image& colour, const Image& weight, const PixelRect& window, int threads);

// The box of the pixels of weight below 1 (rowFill's hole), or a 1x1 box at the origin when
// there is none.
PixelRect unknownBox(const Image& weight, int threads = 1);

}  // namespace crackfx::detail
