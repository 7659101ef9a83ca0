// Telling the user: persistent messages on the effect instance (message suite v2), falling back
// to a transient message (v1) on hosts without v2.
#pragma once

#include <string>

#include "ofxImageEffect.h"

namespace crackfx::ofx {

void postError(OfxImageEffectHandle instance, const std::string& text);
void postWarning(OfxImageEffectHandle instance, const std::string& text);
// A message that needs no answer (the outcome of an action the user asked for).
void postMessage(OfxImageEffectHandle instance, const std::string& text);
// A line for the host's log (kOfxMessageLog: a host shows it when asked to, e.g. crackfx
// --verbose).
void postLog(OfxImageEffectHandle instance, const std::string& text);
// The host keeps messages on the instance (message suite v2); false: each message is a
// transient one (v1), a dialog in most hosts.
bool persistentMessages();
// Clears a persistent message posted earlier (no-op on hosts without v2).
void clearMessage(OfxImageEffectHandle instance);

}  // namespace crackfx::ofx
