// Pieces the crack ink covers: a crack line runs along every edge of a cell, so a cell no wider
// than about twice the widest line keeps little of its colour (a coin 30 px high cut into 40
// cells turns into a black dot). Said in a warning naming the half, its count and the fix; the
// render goes on as asked (a fine mosaic of thin lines is a look of its own).
#pragma once

#include <string>

#include "crackfx/effect.h"
#include "crackfx/status.h"
#include "scene/scene.h"

namespace crackfx {

// The warning for a half (`half`: "front", "back") whose `sites` pieces cover `area` (canonical
// pixels^2) under a widest crack line of `widestLine` canonical pixels, on a frame
// `frameHeight` canonical pixels high; `countParam` names its cell count. Empty when the pieces
// are over twice the line wide.
std::string smallPiecesWarning(const std::string& half, const std::string& countParam, int sites,
                               double area, double widestLine, int frameHeight);

// smallPiecesWarning for each layer of the scene, with the parameters' widest line, into
// `diagnostics` (may be null).
void warnSmallPieces(const scene::Scene& scene, const EffectParams& params,
                     Diagnostics* diagnostics);

}  // namespace crackfx
