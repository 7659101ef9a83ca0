// Pinholes: a keyer leaves specks of the background's level inside an object's matte. The
// outline drops holes smaller than Minimum Island Area, so the pieces cover them, but a piece's
// colours are the plate times its matte: each pinhole would show through the piece as a dot of
// whatever lies behind it, and its pixels would be kept as background. They are filled.
#pragma once

#include "crackfx/image.h"

namespace crackfx::detail {

// Fills the pinholes of `matte` (1 channel coverage): each region of pixels under `threshold`
// (8-connected) that does not reach the frame's edge and has fewer than `maxPixels` pixels is
// set to 1, with the pixels beside it (8-connected: its antialiased rim). Regions that reach the
// frame's edge, or are as large, are left as they are. Returns the number of pinholes filled.
// Deterministic; single threaded (a flood over the box of the pixels at `threshold` and over).
int fillPinholes(Image& matte, float threshold, double maxPixels);

}  // namespace crackfx::detail
