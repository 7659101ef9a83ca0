// The halves handed over swapped. BackMatte is the whole object as seen from behind the front
// half (the inside of a bowl, a vase's mouth), so it holds FrontMatte or equals it. Connected
// the other way round, FrontMatte holds a smaller BackMatte: the back half shows nowhere, its
// pieces are a second copy of part of the front's, and what only the back half should show (the
// dark inside of a mouth) breaks with the front. Said in a warning naming both clips and the fix;
// the render goes on, since a back half wholly hidden may be meant.
#pragma once

#include <string>

#include "crackfx/image.h"
#include "crackfx/status.h"
#include "scene/scene.h"

namespace crackfx {

// The warning for the given mattes' overlap (Layers::overlap), or empty: when the back matte
// beyond the front one (back - front, where over 0) covers no more than 0.1% of the back matte's
// area and the front matte beyond the back one at least 1% of the front's.
std::string swappedHalvesWarning(const Layers::Overlap& overlap);

// swappedHalvesWarning for the scene's mattes, into `diagnostics` (may be null); nothing
// without a back half.
void warnSwappedHalves(const scene::Scene& scene, Diagnostics* diagnostics);

}  // namespace crackfx
