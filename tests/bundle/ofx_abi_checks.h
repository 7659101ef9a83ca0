/* Compile-time checks of the OpenFX headers in openfx/include against the layout the OpenFX
 * specification fixes: every header included at once (from C and from C++, see the two
 * test_ofx_headers_* files), struct sizes and member offsets, and the number of functions of
 * each suite (a missing or extra member shifts every later one and breaks the ABI). Offsets are
 * those of the LP64 ABI (Linux x86-64), the platform the bundle is built for. */
#ifndef CRACKFX_TESTS_OFX_ABI_CHECKS_H
#define CRACKFX_TESTS_OFX_ABI_CHECKS_H

#include <stddef.h>

#include "ofxCore.h"
#include "ofxImageEffect.h"
#include "ofxInteract.h"
#include "ofxMemory.h"
#include "ofxMessage.h"
#include "ofxMultiThread.h"
#include "ofxOpenGLRender.h"
#include "ofxParam.h"
#include "ofxParametricParam.h"
#include "ofxPixels.h"
#include "ofxProgress.h"
#include "ofxProperty.h"
#include "ofxTimeLine.h"

#ifdef __cplusplus
#define OFX_ABI_CHECK(cond, what) static_assert(cond, what)
#else
#define OFX_ABI_CHECK(cond, what) _Static_assert(cond, what)
#endif

/* A suite is a struct of function pointers only: its size says how many it has. */
#define OFX_FUNCTION_SIZE sizeof(void (*)(void))
#define OFX_SUITE_HAS(type, count) \
  OFX_ABI_CHECK(sizeof(type) == (count)*OFX_FUNCTION_SIZE, #type " function count")
/* The member at position `index` (0-based) of a suite. */
#define OFX_SUITE_MEMBER_AT(type, member, index)                            \
  OFX_ABI_CHECK(offsetof(type, member) == (index) * sizeof(void (*)(void)), \
                #type "::" #member " is function " #index)

#if defined(__LP64__)
/* OfxPlugin: pointer, int (+4 padding), pointer, two unsigned, two pointers. */
OFX_ABI_CHECK(sizeof(OfxPlugin) == 48, "OfxPlugin is 48 bytes");
OFX_ABI_CHECK(offsetof(OfxPlugin, pluginApi) == 0, "OfxPlugin::pluginApi");
OFX_ABI_CHECK(offsetof(OfxPlugin, apiVersion) == 8, "OfxPlugin::apiVersion");
OFX_ABI_CHECK(offsetof(OfxPlugin, pluginIdentifier) == 16, "OfxPlugin::pluginIdentifier");
OFX_ABI_CHECK(offsetof(OfxPlugin, pluginVersionMajor) == 24, "OfxPlugin::pluginVersionMajor");
OFX_ABI_CHECK(offsetof(OfxPlugin, pluginVersionMinor) == 28, "OfxPlugin::pluginVersionMinor");
OFX_ABI_CHECK(offsetof(OfxPlugin, setHost) == 32, "OfxPlugin::setHost");
OFX_ABI_CHECK(offsetof(OfxPlugin, mainEntry) == 40, "OfxPlugin::mainEntry");
OFX_ABI_CHECK(sizeof(OfxHost) == 16, "OfxHost is a handle and a function");
OFX_ABI_CHECK(offsetof(OfxHost, fetchSuite) == 8, "OfxHost::fetchSuite");
#endif

OFX_ABI_CHECK(sizeof(OfxRectD) == 4 * sizeof(double), "OfxRectD is x1, y1, x2, y2 doubles");
OFX_ABI_CHECK(offsetof(OfxRectD, y2) == 3 * sizeof(double), "OfxRectD::y2 is last");
OFX_ABI_CHECK(sizeof(OfxRectI) == 4 * sizeof(int), "OfxRectI is x1, y1, x2, y2 ints");
OFX_ABI_CHECK(offsetof(OfxRectI, x2) == 2 * sizeof(int), "OfxRectI::x2 is third");
OFX_ABI_CHECK(sizeof(OfxPointD) == 2 * sizeof(double), "OfxPointD");
OFX_ABI_CHECK(sizeof(OfxPointI) == 2 * sizeof(int), "OfxPointI");
OFX_ABI_CHECK(sizeof(OfxRangeD) == 2 * sizeof(double), "OfxRangeD");
OFX_ABI_CHECK(sizeof(OfxRangeI) == 2 * sizeof(int), "OfxRangeI");
OFX_ABI_CHECK(sizeof(OfxTime) == sizeof(double), "OfxTime is a double");
OFX_ABI_CHECK(sizeof(OfxStatus) == sizeof(int), "OfxStatus is an int");
OFX_ABI_CHECK(sizeof(OfxRGBAColourF) == 16, "OfxRGBAColourF is 4 floats");
OFX_ABI_CHECK(sizeof(OfxRGBColourB) == 3, "OfxRGBColourB is 3 bytes");
OFX_ABI_CHECK(sizeof(OfxRGBAColourS) == 8, "OfxRGBAColourS is 4 shorts");

OFX_SUITE_HAS(OfxImageEffectSuiteV1, 13);
OFX_SUITE_MEMBER_AT(OfxImageEffectSuiteV1, clipGetImage, 5);
OFX_SUITE_MEMBER_AT(OfxImageEffectSuiteV1, clipGetRegionOfDefinition, 7);
OFX_SUITE_MEMBER_AT(OfxImageEffectSuiteV1, abort, 8);
OFX_SUITE_MEMBER_AT(OfxImageEffectSuiteV1, imageMemoryUnlock, 12);
OFX_SUITE_HAS(OfxPropertySuiteV1, 18);
OFX_SUITE_MEMBER_AT(OfxPropertySuiteV1, propSetPointerN, 4);
OFX_SUITE_MEMBER_AT(OfxPropertySuiteV1, propGetPointer, 8);
OFX_SUITE_MEMBER_AT(OfxPropertySuiteV1, propGetIntN, 15);
OFX_SUITE_MEMBER_AT(OfxPropertySuiteV1, propGetDimension, 17);
OFX_SUITE_HAS(OfxParameterSuiteV1, 18);
OFX_SUITE_MEMBER_AT(OfxParameterSuiteV1, paramGetValue, 4);
OFX_SUITE_MEMBER_AT(OfxParameterSuiteV1, paramGetValueAtTime, 5);
OFX_SUITE_MEMBER_AT(OfxParameterSuiteV1, paramSetValue, 8);
OFX_SUITE_MEMBER_AT(OfxParameterSuiteV1, paramCopy, 15);
OFX_SUITE_MEMBER_AT(OfxParameterSuiteV1, paramEditEnd, 17);
OFX_SUITE_HAS(OfxMemorySuiteV1, 2);
OFX_SUITE_HAS(OfxMultiThreadSuiteV1, 9);
OFX_SUITE_MEMBER_AT(OfxMultiThreadSuiteV1, multiThreadNumCPUs, 1);
OFX_SUITE_MEMBER_AT(OfxMultiThreadSuiteV1, mutexCreate, 4);
OFX_SUITE_MEMBER_AT(OfxMultiThreadSuiteV1, mutexTryLock, 8);
OFX_SUITE_HAS(OfxMessageSuiteV1, 1);
OFX_SUITE_HAS(OfxMessageSuiteV2, 3);
OFX_SUITE_MEMBER_AT(OfxMessageSuiteV2, setPersistentMessage, 1);
OFX_SUITE_MEMBER_AT(OfxMessageSuiteV2, clearPersistentMessage, 2);
OFX_SUITE_HAS(OfxProgressSuiteV1, 3);
OFX_SUITE_HAS(OfxProgressSuiteV2, 3);
OFX_SUITE_HAS(OfxTimeLineSuiteV1, 3);
OFX_SUITE_HAS(OfxInteractSuiteV1, 3);
OFX_SUITE_HAS(OfxParametricParameterSuiteV1, 7);
OFX_SUITE_MEMBER_AT(OfxParametricParameterSuiteV1, parametricParamAddControlPoint, 4);
OFX_SUITE_HAS(OfxImageEffectOpenGLRenderSuiteV1, 3);

/* Status codes are numbers fixed by the standard. */
OFX_ABI_CHECK(kOfxStatOK == 0 && kOfxStatFailed == 1 && kOfxStatErrFatal == 2, "status 0-2");
OFX_ABI_CHECK(kOfxStatErrUnknown == 3 && kOfxStatErrMissingHostFeature == 4, "status 3-4");
OFX_ABI_CHECK(kOfxStatErrUnsupported == 5 && kOfxStatErrExists == 6, "status 5-6");
OFX_ABI_CHECK(kOfxStatErrFormat == 7 && kOfxStatErrMemory == 8, "status 7-8");
OFX_ABI_CHECK(kOfxStatErrBadHandle == 9 && kOfxStatErrBadIndex == 10, "status 9-10");
OFX_ABI_CHECK(kOfxStatErrValue == 11 && kOfxStatReplyYes == 12, "status 11-12");
OFX_ABI_CHECK(kOfxStatReplyNo == 13 && kOfxStatReplyDefault == 14, "status 13-14");
OFX_ABI_CHECK(kOfxStatErrImageFormat == 1000, "image format status");
OFX_ABI_CHECK(kOfxStatGLOutOfMemory == 1001 && kOfxStatGLRenderFailed == 1002, "GL statuses");
OFX_ABI_CHECK(kOfxImageEffectPluginApiVersion == 1, "image effect API version");

#endif /* CRACKFX_TESTS_OFX_ABI_CHECKS_H */
