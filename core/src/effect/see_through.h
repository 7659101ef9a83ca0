// A matte partly transparent over the object (glass or smoke as a keyer gives it: the body at
// 0.5, only its rim at 1). The object is traced where its matte is over one half, so a body at
// one half is cut at random or left out of the pieces, and the background fill shows through
// it. Said in a warning naming the clip and the fix; the render goes on.
#pragma once

#include <string>

#include "crackfx/image.h"
#include "crackfx/status.h"
#include "scene/scene.h"

namespace crackfx {

// The warning for `matte` (a coverage image of the frame, 0 to 1) named `clip`, or empty: when
// at least 5% of its pixels of 0.1 and over lie on a plateau of partial cover, between 0.1 and
// 0.9 with each of their four neighbours within 0.01 of them (an antialiased or feathered edge
// changes faster than that).
std::string seeThroughWarning(const Image& matte, const std::string& clip);

// seeThroughWarning for the scene's FrontMatte and BackMatte, into `diagnostics` (may be null);
// `frontClip` names where the front matte came from.
void warnSeeThroughMattes(const scene::Scene& scene, Diagnostics* diagnostics,
                          const std::string& frontClip = "FrontMatte");

}  // namespace crackfx
