// Bake Simulation: a push button in the Cache Folder's group. Pressed (kOfxActionInstanceChanged,
// reason kOfxChangeUserEdited: the one action besides Render in which OFX lets a plug-in fetch
// images), it simulates the shot's fall to rest once and writes it into Cache Folder, with
// progress (Progress suite), and says what it wrote and the simulation's key (Message suite).
// A host or a farm presses it the same way: `crackfx bake` runs this action.
#pragma once

#include <string>
#include <vector>

#include "instance.h"
#include "ofxImageEffect.h"
#include "properties.h"

namespace crackfx::ofx {

inline constexpr const char* kBakeButton = "bakeSimulation";

// Describes the button (kOfxImageEffectActionDescribeInContext), in the Cache Folder's group when
// the host made `groups`.
OfxStatus describeBakeButton(OfxParamSetHandle paramSet, const std::vector<std::string>& groups);

// kOfxActionInstanceChanged: a press of Bake Simulation bakes; other changes need nothing.
OfxStatus instanceChanged(Instance& instance, const Properties& inArgs);

}  // namespace crackfx::ofx
