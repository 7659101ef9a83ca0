/* Shared by the test plug-ins: suite fetching and image access, plain C over the OpenFX C API
 * (no C++ support library), so that the host is tested against what any raw plug-in does. */
#ifndef CRACKFX_TESTPLUGIN_UTIL_H
#define CRACKFX_TESTPLUGIN_UTIL_H

#include <string.h>

#include "ofxImageEffect.h"
#include "ofxMemory.h"
#include "ofxMessage.h"
#include "ofxMultiThread.h"
#include "ofxParam.h"
#include "ofxProperty.h"

typedef struct TestSuites {
  OfxHost* host;
  const OfxPropertySuiteV1* prop;
  const OfxImageEffectSuiteV1* effect;
  const OfxParameterSuiteV1* param;
  const OfxMultiThreadSuiteV1* thread;
  const OfxMessageSuiteV2* message;
  const OfxMemorySuiteV1* memory;
} TestSuites;

/* kOfxActionLoad: every suite these plug-ins need, or kOfxStatErrMissingHostFeature. */
static inline OfxStatus testFetchSuites(TestSuites* s) {
  if (!s->host) return kOfxStatErrMissingHostFeature;
  s->prop = (const OfxPropertySuiteV1*)s->host->fetchSuite(s->host->host, kOfxPropertySuite, 1);
  s->effect =
      (const OfxImageEffectSuiteV1*)s->host->fetchSuite(s->host->host, kOfxImageEffectSuite, 1);
  s->param = (const OfxParameterSuiteV1*)s->host->fetchSuite(s->host->host, kOfxParameterSuite, 1);
  s->thread =
      (const OfxMultiThreadSuiteV1*)s->host->fetchSuite(s->host->host, kOfxMultiThreadSuite, 1);
  s->message = (const OfxMessageSuiteV2*)s->host->fetchSuite(s->host->host, kOfxMessageSuite, 2);
  s->memory = (const OfxMemorySuiteV1*)s->host->fetchSuite(s->host->host, kOfxMemorySuite, 1);
  if (!s->prop || !s->effect || !s->param || !s->thread || !s->message || !s->memory) {
    return kOfxStatErrMissingHostFeature;
  }
  return kOfxStatOK;
}

/* A float RGBA or Alpha image fetched from a clip. */
typedef struct TestImage {
  OfxPropertySetHandle handle;
  char* data;
  OfxRectI bounds;
  int rowBytes;
  int components; /* 4 (RGBA) or 1 (Alpha) */
} TestImage;

static inline OfxStatus testGetImage(const TestSuites* s, OfxImageClipHandle clip, OfxTime time,
                                     TestImage* image) {
  memset(image, 0, sizeof *image);
  OfxStatus status = s->effect->clipGetImage(clip, time, NULL, &image->handle);
  if (status != kOfxStatOK) return status;
  void* data = NULL;
  char* components = NULL;
  char* depth = NULL;
  s->prop->propGetPointer(image->handle, kOfxImagePropData, 0, &data);
  s->prop->propGetIntN(image->handle, kOfxImagePropBounds, 4, &image->bounds.x1);
  s->prop->propGetInt(image->handle, kOfxImagePropRowBytes, 0, &image->rowBytes);
  s->prop->propGetString(image->handle, kOfxImageEffectPropComponents, 0, &components);
  s->prop->propGetString(image->handle, kOfxImageEffectPropPixelDepth, 0, &depth);
  image->data = (char*)data;
  image->components = components && strcmp(components, kOfxImageComponentAlpha) == 0 ? 1 : 4;
  if (!data || !depth || strcmp(depth, kOfxBitDepthFloat) != 0) {
    s->effect->clipReleaseImage(image->handle);
    image->handle = NULL;
    return kOfxStatErrImageFormat;
  }
  return kOfxStatOK;
}

static inline float* testPixel(const TestImage* image, int x, int y) {
  if (x < image->bounds.x1 || x >= image->bounds.x2 || y < image->bounds.y1 ||
      y >= image->bounds.y2) {
    return NULL;
  }
  return (float*)(image->data + (ptrdiff_t)(y - image->bounds.y1) * image->rowBytes) +
         (ptrdiff_t)(x - image->bounds.x1) * image->components;
}

static inline void testReleaseImage(const TestSuites* s, TestImage* image) {
  if (image->handle) s->effect->clipReleaseImage(image->handle);
  image->handle = NULL;
}

/* Defines a parameter and returns its property set (labels and hint set). */
static inline OfxPropertySetHandle testDefineParam(const TestSuites* s, OfxParamSetHandle params,
                                                   const char* type, const char* name,
                                                   const char* label, const char* hint) {
  OfxPropertySetHandle props = NULL;
  if (s->param->paramDefine(params, type, name, &props) != kOfxStatOK) return NULL;
  s->prop->propSetString(props, kOfxPropLabel, 0, label);
  s->prop->propSetString(props, kOfxParamPropHint, 0, hint);
  return props;
}

#endif /* CRACKFX_TESTPLUGIN_UTIL_H */
