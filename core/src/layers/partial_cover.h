// How much of a matte lies on a plateau of partial cover: a keyer's glass or smoke, a body at
// one half with only its rim at 1 (effect/see_through.h says it). Measured once, with the layers.
#pragma once

#include "crackfx/image.h"

namespace crackfx::detail {

// The share of the pixels of `matte` (1 channel coverage) of 0.1 and over that lie on a plateau
// of partial cover: between 0.1 and 0.9, each of their four neighbours within 0.01 of them (an
// antialiased or feathered edge changes faster than that). 0 for an empty matte, one of another
// channel count, or one with no pixel of 0.1 and over.
double partialCoverShare(const Image& matte);

}  // namespace crackfx::detail
