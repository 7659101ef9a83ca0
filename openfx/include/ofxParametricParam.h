/* crackfx's rendition of the OpenFX C API: parametric parameters, user-drawn curves a plug-in
 * evaluates at any position (look-up tables). Optional suite. Names, values and layouts follow
 * the OpenFX 1.4 specification; see ofxCore.h. */
#ifndef CRACKFX_OPENFX_OFXPARAMETRICPARAM_H
#define CRACKFX_OPENFX_OFXPARAMETRICPARAM_H

#include "ofxParam.h"

#ifndef __cplusplus
#include <stdbool.h> /* the suite passes C99 bool (one byte, as C++ bool) */
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define kOfxParametricParameterSuite "OfxParametricParameterSuite"

/* The parameter type, for paramDefine. */
#define kOfxParamTypeParametric "OfxParamTypeParametric"

/* int x 1, default 1: number of curves. */
#define kOfxParamPropParametricDimension "OfxParamPropParametricDimension"
/* double x 3N: RGB of each curve in the user interface. */
#define kOfxParamPropParametricUIColour "OfxParamPropParametricUIColour"
/* pointer x 1: interact drawing the curve editor's background (x: position, y: value). */
#define kOfxParamPropParametricInteractBackground "OfxParamPropParametricInteractBackground"
/* int x 1: the host can animate parametric parameters. Host. */
#define kOfxParamHostPropSupportsParametricAnimation "OfxParamHostPropSupportsParametricAnimation"
/* double x 2, default (0, 1): range of the curve's input position. */
#define kOfxParamPropParametricRange "OfxParamPropParametricRange"

/* curveIndex picks the curve; times are frames; control points are (key, value) pairs. Calls
 * on a descriptor set the default curves. Member order is ABI. */
typedef struct OfxParametricParameterSuiteV1 {
  OfxStatus (*parametricParamGetValue)(OfxParamHandle param, int curveIndex, OfxTime time,
                                       double parametricPosition, double* returnValue);
  OfxStatus (*parametricParamGetNControlPoints)(OfxParamHandle param, int curveIndex, double time,
                                                int* returnValue);
  OfxStatus (*parametricParamGetNthControlPoint)(OfxParamHandle param, int curveIndex, double time,
                                                 int nthCtl, double* key, double* value);
  /* addAnimationKey: also set an animation key (else only if the curve already animates). */
  OfxStatus (*parametricParamSetNthControlPoint)(OfxParamHandle param, int curveIndex, double time,
                                                 int nthCtl, double key, double value,
                                                 bool addAnimationKey);
  OfxStatus (*parametricParamAddControlPoint)(OfxParamHandle param, int curveIndex, double time,
                                              double key, double value, bool addAnimationKey);
  OfxStatus (*parametricParamDeleteControlPoint)(OfxParamHandle param, int curveIndex, int nthCtl);
  OfxStatus (*parametricParamDeleteAllControlPoints)(OfxParamHandle param, int curveIndex);
} OfxParametricParameterSuiteV1;

#ifdef __cplusplus
}
#endif

#endif /* CRACKFX_OPENFX_OFXPARAMETRICPARAM_H */
