/* Run-time half of the header test: the string values whose spelling departs from the pattern
 * of their macro names (easy to "fix" by mistake) and those every host and plug-in exchange.
 * Each expected literal below was read in the OpenFX specification. Returns the number of
 * mismatches and prints each one. */
#ifndef CRACKFX_TESTS_OFX_STRING_CHECKS_H
#define CRACKFX_TESTS_OFX_STRING_CHECKS_H

#include <stdio.h>
#include <string.h>

#include "ofx_abi_checks.h"

struct OfxStringCheck {
  const char* name;
  const char* actual;
  const char* expected;
};

#define OFX_STRING(macro, value) \
  { #macro, macro, value }

static const struct OfxStringCheck kOfxStringChecks[] = {
    OFX_STRING(kOfxImageEffectPluginApi, "OfxImageEffectPluginAPI"),
    OFX_STRING(kOfxImageEffectPropSupportsMultipleClipDepths,
               "OfxImageEffectPropMultipleClipDepths"),
    OFX_STRING(kOfxImageEffectPropProjectPixelAspectRatio, "OfxImageEffectPropPixelAspectRatio"),
    OFX_STRING(kOfxImagePreMultiplied, "OfxImageAlphaPremultiplied"),
    OFX_STRING(kOfxImageUnPreMultiplied, "OfxImageAlphaUnPremultiplied"),
    OFX_STRING(kOfxImageFieldNone, "OfxFieldNone"),
    OFX_STRING(kOfxParamPropUseHostOverlayHandle, "kOfxParamPropUseHostOverlayHandle"),
    OFX_STRING(kOfxParamPropCustomInterpCallbackV1, "OfxParamPropCustomCallbackV1"),
    OFX_STRING(kOfxParamPropInteractPreferedSize, "OfxParamPropInteractPreferedSize"),
    OFX_STRING(kOfxParamPropPersistant, "OfxParamPropPersistant"),
    OFX_STRING(kOfxHostNativeOriginBottomLeft, "kOfxImageEffectHostPropNativeOriginBottomLeft"),
    OFX_STRING(kOfxActionOpenGLContextDetached, "kOfxActionOpenGLContextDetached"),
    OFX_STRING(kOfxOpenGLRenderSuite, "OfxImageEffectOpenGLRenderSuite"),
    OFX_STRING(kOfxPropKeySym, "kOfxPropKeySym"),
    OFX_STRING(kOfxInteractPropViewportSize, "OfxInteractPropViewport"),
    OFX_STRING(kOfxActionDescribeInteract, "OfxActionDescribe"),
    OFX_STRING(kOfxParameterSuite, "OfxParameterSuite"),
    OFX_STRING(kOfxParametricParameterSuite, "OfxParametricParameterSuite"),
    OFX_STRING(kOfxImageEffectActionGetRegionsOfInterest,
               "OfxImageEffectActionGetRegionsOfInterest"),
    OFX_STRING(kOfxImageEffectPropRenderWindow, "OfxImageEffectPropRenderWindow"),
    OFX_STRING(kOfxParamPropDefaultCoordinateSystem, "OfxParamPropDefaultCoordinateSystem"),
    OFX_STRING(kOfxParamCoordinatesNormalised, "OfxParamCoordinatesNormalised"),
    OFX_STRING(kOfxParamDoubleTypeXYAbsolute, "OfxParamDoubleTypeXYAbsolute"),
    OFX_STRING(kOfxImageEffectRenderFullySafe, "OfxImageEffectRenderFullySafe"),
    OFX_STRING(kOfxImageEffectOutputClipName, "Output"),
    OFX_STRING(kOfxImageEffectSimpleSourceClipName, "Source"),
};

static int ofxStringMismatches(void) {
  int failures = 0;
  size_t i;
  for (i = 0; i < sizeof(kOfxStringChecks) / sizeof(kOfxStringChecks[0]); ++i) {
    const struct OfxStringCheck* c = &kOfxStringChecks[i];
    if (strcmp(c->actual, c->expected) != 0) {
      printf("%s is \"%s\", the specification says \"%s\"\n", c->name, c->actual, c->expected);
      ++failures;
    }
  }
  return failures;
}

#endif /* CRACKFX_TESTS_OFX_STRING_CHECKS_H */
