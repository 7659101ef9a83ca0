// The clean background's fill: the plate with the object (and its painted shadow) taken out.
// A cartoon background behind an object on a ground plane is bands of flat colour (sky, hills,
// horizon, ground) running across the frame, so each row of the hole continues the row itself:
// the colour just left of the hole meets the colour just right of it. A smooth fill (push-pull)
// would blur those bands into one smudge where the object stood.
#pragma once

#include "crackfx/image.h"

namespace crackfx::detail {

// Fills the region `roi` of the frame into `dst`, which then covers `roi` (like an image
// operation of OpenImageIO: op(dst, src, roi, threads)). `colour`: RGBA; `weight`: 1 channel,
// same size, the share of each pixel that is background (clamped to [0, 1]); both cover the
// frame from pixel (0, 0). `roi` lies in the frame and holds every pixel of weight below 1
// (unknownBox; colour.rect() fills the whole frame): outside it the fill is `colour` itself.
// Pixels of weight 1 keep their colour exactly. In each row, a run of pixels below weight 1 is
// filled from the known pixels on either side of it (each side the median by luma of its
// nearest known pixels, so a thin outline at the hole's edge does not streak across): alike
// sides are blended across the run (along the cubic that keeps the way the row runs at either
// side, where it changes smoothly there: a vignette or a curved gradient bulges across the
// hole as around it; a straight ramp where the sides are flat), unlike ones meet halfway with
// a one-pixel edge; a run at the
// frame's edge takes its one side. A pixel of weight w is colour x w + fill x (1 - w). Rows
// without any known pixel (an object across the whole frame) are filled down their columns the
// same way, a run with one side there going on along the column's trend (a wall graded darker
// downwards continues up behind a banner hung from the frame's top); pixels of columns without
// any known pixel either take the push-pull fill. Each row and column is computed alone: the
// result does not depend on `threads`, and a pixel's value not on `roi`.
void rowFill(Image& dst, const Image& colour, const Image& weight, const PixelRect& roi,
             int threads);

// The box of the pixels of weight below 1 (rowFill's hole), or a 1x1 box at the origin when
// there is none.
PixelRect unknownBox(const Image& weight, int threads = 1);

}  // namespace crackfx::detail
