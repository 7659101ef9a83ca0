// The measures of what the effect leaves and how it moves, on the test plates (README.md):
// plain functions of images, so the tests can check them on images of known answer.
#pragma once

#include <optional>
#include <vector>

#include "plane.h"

namespace crackfx::art {

// Pixels a matte covers (any value above 0) in either plane, grown by `radius` pixels: every
// pixel whose centre lies within `radius` of a covered pixel's centre. 1 or 0, one channel.
// `extra` (optional): pixels above 0 there are added after the growing (a painted shadow).
Plane holeMask(const Plane& front, const Plane& back, double radius, const Plane* extra = nullptr);

// The radius the measures grow the mattes by: 6 pixels at 512 lines, in proportion elsewhere.
double holeRadius(int height);

// Of the hole's pixels, those that count (not covered by a piece, alpha of the Fragments pass
// above 0, nor by a computed shadow, the Shadow pass above 0) and of them those whose colour
// differs from the clean background by more than `threshold` in summed linear RGB.
struct HoleShare {
  long long hole = 0;       // pixels in the hole
  long long counted = 0;    // of them, not left out
  long long differing = 0;  // of the counted, those off by more than the threshold
  double share() const { return counted > 0 ? double(differing) / double(counted) : 0.0; }
  double leftOut() const { return hole > 0 ? double(hole - counted) / double(hole) : 0.0; }
};
constexpr double kVisibleDifference = 0.06;  // summed linear RGB
// `beauty` and `clean` RGB(A) (the first three channels are read); `fragmentsAlpha` and
// `shadow` one channel, or empty planes (nothing left out for that reason).
HoleShare holeShare(const Plane& hole, const Plane& beauty, const Plane& clean,
                    const Plane& fragmentsAlpha, const Plane& shadow,
                    double threshold = kVisibleDifference);

// The crack phase of a sequence of frames (one entry per frame, in frame order): the first
// frame whose Beauty differs from the plate in any sample, and the first whose Motion pass is
// not 0 anywhere: the effect's Motion is 0 through the crack phase and the pieces' velocity from
// the first release on, so that frame is the first in which pieces have let go. Either is -1
// when no frame of the sequence shows it.
bool differs(const Plane& a, const Plane& b);  // any sample of the first min(channels) differs
float largestMotion(const Plane& motion);      // largest |(x, y)|, pixels per frame
struct CrackPhase {
  int firstCracked = -1, firstMoving = -1;  // frame numbers
  // Frames must be seen in rising order.
  void see(int frame, bool differsFromPlate, bool moving) {
    if (differsFromPlate && firstCracked < 0) firstCracked = frame;
    if (moving && firstMoving < 0) firstMoving = frame;
  }
  bool complete() const { return firstCracked >= 0 && firstMoving >= 0; }
  int length() const { return firstMoving - firstCracked; }  // frames
};

// Half the size: each pixel the mean of a 2 x 2 block (an odd last column or row is dropped).
Plane boxDownsize2(const Plane& p);

// The bottom-left `width` x `height` pixels (a plate drawn at H and 2H lines may be one column
// narrower than twice as wide: the drawings share their bottom-left corner).
Plane crop(const Plane& p, int width, int height);

// Two pictures of the same size, RGB: the mean absolute difference over pixels and channels,
// and the share of pixels off by more than `threshold` in summed RGB.
struct PictureDifference {
  double meanAbsolute = 0;
  double shareOver = 0;
};
PictureDifference comparePictures(const Plane& a, const Plane& b,
                                  double threshold = kVisibleDifference);

// Piece ids (the Depth output's piece.id: an integer, -1 where no piece) of the same art at
// a height and at twice it (the larger at least twice the smaller's size). Each pixel of the
// smaller is compared with the 2 x 2 block of the larger at its place, where that block holds one
// id (blocks on a cell's border are skipped): `sameIds` is the share of those whose ids are equal,
// over pixels where either side has a piece; `matched` the same after giving each small id the
// large id it overlaps most (the same cells under other numbers count as agreeing).
struct CellAgreement {
  long long compared = 0;
  double sameIds = 0;
  double matched = 0;
};
CellAgreement compareCells(const Plane& smallIds, const Plane& largeIds);

}  // namespace crackfx::art
