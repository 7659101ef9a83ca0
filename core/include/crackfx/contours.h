// Stage 2: mattes to polygons with holes (marching squares at the threshold, sub-pixel,
// simplified). Each island of a matte is one object.
#pragma once

#include <vector>

#include "crackfx/geometry.h"
#include "crackfx/image.h"
#include "crackfx/key.h"
#include "crackfx/status.h"

namespace crackfx {

struct ContourParams {
  double threshold = 0.5;           // matte level of the outline
  double simplifyTolerance = 0.25;  // canonical pixels: largest deviation of the simplified outline
  double minArea = 25.0;            // canonical pixels^2: smaller islands and holes are dropped
};
ContourParams defaultContourParams();
Status validate(const ContourParams& params);
inline void hashFields(KeyBuilder& key, const ContourParams& p) {
  key.add(p.threshold).add(p.simplifyTolerance).add(p.minArea);
}

// Islands of `matte` (1 channel, image pixels at `scale` image px per canonical px) in canonical
// coordinates, sorted by (bottom, left) of their bounds so island ids are stable.
std::vector<Polygon> traceContours(const Image& matte, double scale, const ContourParams& params);

}  // namespace crackfx
