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

// The warning for a matte named `clip` of which `share` of the pixels of 0.1 and over lie on a
// plateau of partial cover (detail::partialCoverShare), or empty: when it is 5% or more.
std::string seeThroughWarning(double share, const std::string& clip);
// The same for `matte` (a coverage image of the frame, 0 to 1).
std::string seeThroughWarning(const Image& matte, const std::string& clip);

// seeThroughWarning for the scene's FrontMatte and BackMatte (their shares measured with the
// layers), into `diagnostics` (may be null);
// `frontClip` names where the front matte came from.
void warnSeeThroughMattes(const scene::Scene& scene, Diagnostics* diagnostics,
                          const std::string& frontClip = "FrontMatte");

}  // namespace crackfx
