// A matte handed over inverted (the object black on white, as a Roto's alpha with its Invert
// ticked) covers the frame's border and leaves the object a hole: the render would shatter the
// frame around the object. Said in a warning naming the clip and the fix; the render goes on,
// since an object may fill the frame around a hole (a broken window seen from inside).
#pragma once

#include <string>

#include "crackfx/image.h"
#include "crackfx/status.h"
#include "scene/scene.h"

namespace crackfx {

// The warning for `matte` (a coverage image of the frame, 0 to 1) named `clip`, or empty: when
// at least 90% of the frame's border pixels are covered (0.5 and over) and at least 0.1% of the
// frame is not.
std::string invertedMatteWarning(const Image& matte, const std::string& clip);

// invertedMatteWarning for the scene's FrontMatte and BackMatte, into `diagnostics` (may be
// null); `frontClip` names where the front matte came from (the Filter context: "Source's
// alpha").
void warnInvertedMattes(const scene::Scene& scene, Diagnostics* diagnostics,
                        const std::string& frontClip = "FrontMatte");

}  // namespace crackfx
