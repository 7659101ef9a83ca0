// Telling the user: persistent messages on the effect instance (message suite v2), falling back
// to a transient message (v1) on hosts without v2.
#pragma once

#include <string>

#include "ofxImageEffect.h"

namespace crackfx::ofx {

void postError(OfxImageEffectHandle instance, const std::string& text);
void postWarning(OfxImageEffectHandle instance, const std::string& text);
// Clears a persistent message posted earlier (no-op on hosts without v2).
void clearMessage(OfxImageEffectHandle instance);

}  // namespace crackfx::ofx
