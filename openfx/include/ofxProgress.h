/* crackfx's rendition of the OpenFX C API: progress bars (optional suite, versions 1 and 2).
 * Names and layouts follow the OpenFX 1.4 specification; see ofxCore.h. */
#ifndef CRACKFX_OPENFX_OFXPROGRESS_H
#define CRACKFX_OPENFX_OFXPROGRESS_H

#include "ofxCore.h"

#ifdef __cplusplus
extern "C" {
#endif

#define kOfxProgressSuite "OfxProgressSuite"

/* One progress display per effect instance (never NULL). progressUpdate takes a fraction in
 * [0, 1] and returns kOfxStatReplyNo when the user asked to cancel. Member order is ABI. */
typedef struct OfxProgressSuiteV1 {
  OfxStatus (*progressStart)(void* effectInstance, const char* label);
  OfxStatus (*progressUpdate)(void* effectInstance, double progress);
  OfxStatus (*progressEnd)(void* effectInstance);
} OfxProgressSuiteV1;

/* Version 2 adds an id to the start message (for translation overrides; may be NULL or ""). */
typedef struct OfxProgressSuiteV2 {
  OfxStatus (*progressStart)(void* effectInstance, const char* message, const char* messageid);
  OfxStatus (*progressUpdate)(void* effectInstance, double progress);
  OfxStatus (*progressEnd)(void* effectInstance);
} OfxProgressSuiteV2;

#ifdef __cplusplus
}
#endif

#endif /* CRACKFX_OPENFX_OFXPROGRESS_H */
