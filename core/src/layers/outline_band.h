// The drawn ink outline around the object: cartoon outlines straddle the matte's edge, so the
// half of the line outside the mattes would stay in the air after the pieces fall (and the fill
// would carry its colour into the hole). The band of those ink pixels is found here and added
// to the mattes, so the pieces carry the whole outline and the hole includes it.
#pragma once

#include <vector>

#include "crackfx/image.h"
#include "crackfx/layers.h"

namespace crackfx::detail {

// The outline band of the union U = max(front, back) of the mattes (1 channel coverage, the
// plate's size; `back` may be empty, `shadow` the painted shadow or empty; `params.width` in
// the plate's own pixels), as coverage in
// [0, 1] of the plate's pixels (0 off the band). Auto: pixels outside U (U < 0.5), within the
// width of its edge, darker than both the background just beyond them and the object just
// inside (sampled along the edge's normal; a pixel under the painted shadow is compared with
// the shadow beyond it, so the shadow itself is not ink), or lighter than both (light ink on a
// dark ground), or of the colour of a line drawn along the matte's edge inside that is neither
// (a blue line round a dark plum on a pale wall: unlike both the background and the fill, and
// not a mix of them), connected to U's edge through such pixels of the same kind; the antialiased
// outer rim gets the share of ink its colour holds (c = a x ink + (1 - a) x background);
// antialiased matte pixels (0.5 <= U < 1) beside the band that are as dark (as light) are taken
// whole; a pocket the line fills between two parts of the object (no background reaches it)
// is taken whole where it is darker than the object; a matte traced inside the line leaves a
// strip of the object's fill outside it (the colour at the matte's edge inside, unlike the
// background beyond), then the line: the ink beside such a strip joined to U's edge is ink too,
// and the strip (with the line's antialiased inner edge, its mix of fill and ink, and the
// antialiased matte pixels beside it) is taken whole where ink (or, between two parts of the
// object, the object again) lies beyond it, a strip with no ink beyond being left out; where
// no line is drawn (no ink beside, none
// along the matte's edge inside) a soft edge wider than a pixel (airbrushed, blurred) gets the
// object's share of each pixel whose colour lies on the way from the background beyond to the
// object inside, connected to U's edge through such pixels fading outward. Fixed: every pixel
// outside U within the width, its last pixel soft. Off: an empty image. Deterministic: rows and
// columns are computed alone and the connected band is a set, so `threads` changes no bit.
struct OutlineBand {
  Image coverage;                    // 1 channel, the plate's size; empty: no band
  std::vector<unsigned char> front;  // per pixel, row by row: 1 where the band is the front's
};
OutlineBand findOutlineBand(const Image& plate, const Image& front, const Image& back,
                            const Image& shadow, const InkOutlineParams& params, int threads);

// Adds `band` to the mattes: the back matte (the whole object) takes all of it, the front
// matte the band pixels whose nearest matte pixel is the front half's (all of it without a
// back matte). `band` empty: the mattes are left as they are.
void addOutlineBand(const OutlineBand& band, Image& front, Image& back, int threads);

}  // namespace crackfx::detail
