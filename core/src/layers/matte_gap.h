// The seam between the two halves: hand-traced mattes never meet exactly, and the pixels of the
// object they leave between them (in neither matte) would stay on the plate after the pieces
// fall. A gap up to a few pixels wide is closed into the back half.
#pragma once

#include "crackfx/image.h"

namespace crackfx::detail {

// Gaps of at most this many pixels of the full-size plate between the halves are closed (on a
// plate taller than 1080 lines, this many pixels at 1080 lines): a hand-traced seam, not two
// objects standing apart.
constexpr double kMaxMatteGap = 3.0;

// The widest gap closed in image pixels, for an image `height` pixels tall at `scale` (image
// pixels per canonical pixel): at least one.
int matteGapPixels(double scale, int height);

// Closes the gaps between `front` and `back` (1 channel coverage, the same size) of at most
// `maxGap` pixels: a pixel lies in a gap when, along a row, a column or a diagonal, a pixel at
// least half in the front matte alone lies on one side of it and a pixel at least half in the
// back matte alone on the other side (where the back half is the whole object, no pixel outside
// it is the object's), the pixels between them (this one included) at most `maxGap` uncovered in
// all (the shares neither matte covers, summed; `maxGap` + 1 pixels at most). Its coverage is
// raised to the lesser coverage of the two (front + back, at most 1; of an antialiased edge
// pixel, the greater of its own and the next one's beyond it), the rise going to `back`,
// which lies behind (front over back, f + b (1 - f), covers it): so a gap closes whole, and where
// the seam meets the outline the silhouette keeps its antialiased edge. Overlaps and pixels outside
// both mattes elsewhere are untouched. Returns the number of pixels changed. Deterministic;
// `threads` changes no bit.
int closeMatteGaps(const Image& front, Image& back, int maxGap, int threads);

}  // namespace crackfx::detail
