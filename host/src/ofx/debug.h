// Diagnostics for plug-in developers: with CRACKFX_OFX_DEBUG=1 in the environment the host logs
// API misuse (unknown properties, unreleased images) to stderr. Silent otherwise.
#pragma once

namespace crackfx::host {

bool debugEnabled();
void debugLog(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace crackfx::host
