/* crackfx's rendition of the OpenFX C API: the host time line (optional suite). Names and
 * layouts follow the OpenFX 1.4 specification; see ofxCore.h. */
#ifndef CRACKFX_OPENFX_OFXTIMELINE_H
#define CRACKFX_OPENFX_OFXTIMELINE_H

#include "ofxCore.h"

#ifdef __cplusplus
extern "C" {
#endif

#define kOfxTimeLineSuite "OfxTimeLineSuite"

/* The time line that drives an effect instance, in the effect's time (frames). Member order is
 * ABI. */
typedef struct OfxTimeLineSuiteV1 {
  /* Current time. */
  OfxStatus (*getTime)(void* instance, double* time);
  /* Moves the time line; returns after every consequence (renders, changed actions). */
  OfxStatus (*gotoTime)(void* instance, double time);
  /* First and last time of the time line. */
  OfxStatus (*getTimeBounds)(void* instance, double* firstTime, double* lastTime);
} OfxTimeLineSuiteV1;

#ifdef __cplusplus
}
#endif

#endif /* CRACKFX_OPENFX_OFXTIMELINE_H */
