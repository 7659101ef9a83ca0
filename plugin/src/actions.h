// Routes each OFX action to its handler. May throw; entry.cpp keeps exceptions from crossing
// into the host.
#pragma once

#include "ofxCore.h"

namespace crackfx::ofx {

OfxStatus dispatchAction(const char* action, const void* handle, OfxPropertySetHandle inArgs,
                         OfxPropertySetHandle outArgs);

}  // namespace crackfx::ofx
