/* crackfx's rendition of the OpenFX C API: interacts, the OpenGL-drawn overlays and custom
 * parameter widgets a plug-in may provide. Names, values and layouts follow the OpenFX 1.4
 * specification; see ofxCore.h. */
#ifndef CRACKFX_OPENFX_OFXINTERACT_H
#define CRACKFX_OPENFX_OFXINTERACT_H

#include "ofxCore.h"

#ifdef __cplusplus
extern "C" {
#endif

#define kOfxInteractSuite "OfxInteractSuite"

typedef struct OfxInteract* OfxInteractHandle;

/* ---- Interact properties ----------------------------------------------------------------- */

/* string x N: parameters whose change redraws the interact. Instance. */
#define kOfxInteractPropSlaveToParam "OfxInteractPropSlaveToParam"
/* double x 2: size of one screen pixel in the interact's canonical coordinates. */
#define kOfxInteractPropPixelScale "OfxInteractPropPixelScale"
/* double x 3: RGB in [0, 1] behind the interact. */
#define kOfxInteractPropBackgroundColour "OfxInteractPropBackgroundColour"
/* double x 3: the user's preferred overlay colour (a host without one replies default). */
#define kOfxInteractPropSuggestedColour "OfxInteractPropSuggestedColour"
/* double x 2: pen position, canonical coordinates; pen actions. */
#define kOfxInteractPropPenPosition "OfxInteractPropPenPosition"
/* int x 2: pen position in OpenGL viewport pixels, origin bottom-left; pen actions. */
#define kOfxInteractPropPenViewportPosition "OfxInteractPropPenViewportPosition"
/* double x 1: pen pressure in [0, 1] (a mouse button is 0 or 1); pen actions. */
#define kOfxInteractPropPenPressure "OfxInteractPropPenPressure"
/* int x 1: bits per component of the interact's frame buffer. */
#define kOfxInteractPropBitDepth "OfxInteractPropBitDepth"
/* int x 1, 0 or 1: the frame buffer has alpha. */
#define kOfxInteractPropHasAlpha "OfxInteractPropHasAlpha"
/* Removed in 1.4; listed because older plug-ins ask for it. Note the value. */
#define kOfxInteractPropViewportSize "OfxInteractPropViewport"

/* Keyboard arguments of the key actions (the standard keeps these in ofxKeySyms.h, whose values
 * carry a leading 'k'). int x 1 key symbol; UTF-8 string x 1 typed text ("" if none). */
#ifndef kOfxPropKeySym
#define kOfxPropKeySym "kOfxPropKeySym"
#endif
#ifndef kOfxPropKeyString
#define kOfxPropKeyString "kOfxPropKeyString"
#endif

/* ---- Interact actions -------------------------------------------------------------------- */

/* The life-cycle actions of an interact are the generic ones. */
#define kOfxActionDescribeInteract kOfxActionDescribe
#define kOfxActionCreateInstanceInteract kOfxActionCreateInstance
#define kOfxActionDestroyInstanceInteract kOfxActionDestroyInstance

/* Draw now (OpenGL context current, canonical projection set). inArgs: kOfxPropEffectInstance,
 * kOfxInteractPropPixelScale, kOfxInteractPropBackgroundColour, kOfxPropTime,
 * kOfxImageEffectPropRenderScale. */
#define kOfxInteractActionDraw "OfxInteractActionDraw"
/* Pen events; inArgs as Draw plus the pen properties. kOfxStatOK consumes the event. */
#define kOfxInteractActionPenMotion "OfxInteractActionPenMotion"
#define kOfxInteractActionPenDown "OfxInteractActionPenDown"
#define kOfxInteractActionPenUp "OfxInteractActionPenUp"
/* Key events; inArgs: kOfxPropEffectInstance, kOfxPropKeySym, kOfxPropKeyString, kOfxPropTime,
 * kOfxImageEffectPropRenderScale. */
#define kOfxInteractActionKeyDown "OfxInteractActionKeyDown"
#define kOfxInteractActionKeyUp "OfxInteractActionKeyUp"
#define kOfxInteractActionKeyRepeat "OfxInteractActionKeyRepeat"
/* Input focus gained / lost. */
#define kOfxInteractActionGainFocus "OfxInteractActionGainFocus"
#define kOfxInteractActionLoseFocus "OfxInteractActionLoseFocus"

/* ---- The suite --------------------------------------------------------------------------- */

/* Member order is ABI. */
typedef struct OfxInteractSuiteV1 {
  OfxStatus (*interactSwapBuffers)(OfxInteractHandle interactInstance);
  OfxStatus (*interactRedraw)(OfxInteractHandle interactInstance);
  OfxStatus (*interactGetPropertySet)(OfxInteractHandle interactInstance,
                                      OfxPropertySetHandle* property);
} OfxInteractSuiteV1;

#ifdef __cplusplus
}
#endif

#endif /* CRACKFX_OPENFX_OFXINTERACT_H */
