// Horizon From Plate: the horizon painted in the plate, where the sky meets the ground. Found
// only when the plate shows it plainly, since a false horizon is worse than the default one:
//   - a level colour edge of the background (a step between two bands, each one colour across
//     the frame, an antialiased row or a thin ink line between them), seen on both sides of the
//     frame (its left and right thirds) outside the object;
//   - above the floor line (the object stands below its horizon), and under it no blue as
//     light as the sky over it (that is a band of the sky, lighter towards the horizon);
//   - with a sky above it: the band reaching the frame's top is sky blue (hue 180-250 degrees,
//     saturation at least 0.15, in sRGB), and every other step between it and the edge is
//     between two blue bands (a sky painted in bands). A wall over a floor, a grey or a sunset
//     sky, a vignette, a pattern: no horizon.
// The lowest such edge is the horizon, rounded to a 400th of the frame's height, so that the
// same art at any resolution or proxy scale finds the same one.
#pragma once

#include <optional>
#include <vector>

#include "crackfx/image.h"

namespace crackfx::detail {

constexpr double kHorizonStep = 1.0 / 400;  // frame heights: the found horizon's rounding

// What hides the background: every pixel above 0 in any of `masks` (1 channel, frame-sized
// or smaller), grown by a hundredth of the frame's height.
struct HorizonSearch {
  const Image* plate = nullptr;     // premultiplied RGBA, image pixels
  std::vector<const Image*> masks;  // the mattes with the ink outline, the painted shadow
  double scale = 1.0;               // image pixels per canonical pixel
  double frameHeight = 0.0;         // canonical pixels (Layers::frameHeight); 0: plate's / scale
  double floorRow = 0.0;            // canonical pixels, y up: the horizon must be above it
  int threads = 1;
};

// Every edge that passes for a horizon but the floor line, lowest first: canonical pixels
// (y up). Pure; the same for any `threads`.
std::vector<double> paintedHorizonCandidates(const HorizonSearch& search);
// The lowest of them above `floorRow` (canonical pixels), or nothing.
std::optional<double> horizonAbove(const std::vector<double>& candidates, double floorRow);
// Both in one.
std::optional<double> findPaintedHorizon(const HorizonSearch& search);

}  // namespace crackfx::detail
