// kOfxImageEffectActionRender: fetch images and parameter values at the render time, call
// crackfx::renderFrame, report its status to the user.
#pragma once

#include "instance.h"
#include "properties.h"

namespace crackfx::ofx {

OfxStatus render(Instance& instance, const Properties& inArgs);

}  // namespace crackfx::ofx
