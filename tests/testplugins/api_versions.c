/* Test bundle "ApiVersions": two plug-ins on the raw OpenFX C API. org.crackfx.test.Grey (image
 * effect API version 1) is a Generator that fills its output with 0.25 grey, opaque;
 * org.crackfx.test.FutureApi says it is written for API version 2, which this host does not
 * run: the host must skip it with a note, never load it. Were it loaded, every action fails. */
#include <string.h>

#include "testplugin_util.h"

static TestSuites gSuites;

static void setHost(OfxHost* host) {
  gSuites.host = host;
}

static OfxStatus describe(OfxImageEffectHandle effect) {
  OfxPropertySetHandle props = NULL;
  gSuites.effect->getPropertySet(effect, &props);
  gSuites.prop->propSetString(props, kOfxPropLabel, 0, "Grey");
  gSuites.prop->propSetString(props, kOfxImageEffectPropSupportedContexts, 0,
                              kOfxImageEffectContextGenerator);
  gSuites.prop->propSetString(props, kOfxImageEffectPropSupportedPixelDepths, 0, kOfxBitDepthFloat);
  return kOfxStatOK;
}

static OfxStatus describeInContext(OfxImageEffectHandle effect) {
  OfxPropertySetHandle clip = NULL;
  gSuites.effect->clipDefine(effect, kOfxImageEffectOutputClipName, &clip);
  gSuites.prop->propSetString(clip, kOfxImageEffectPropSupportedComponents, 0,
                              kOfxImageComponentRGBA);
  return kOfxStatOK;
}

static OfxStatus render(OfxImageEffectHandle effect, OfxPropertySetHandle in) {
  double time = 0;
  OfxRectI window;
  gSuites.prop->propGetDouble(in, kOfxPropTime, 0, &time);
  gSuites.prop->propGetIntN(in, kOfxImageEffectPropRenderWindow, 4, &window.x1);
  OfxImageClipHandle outputClip = NULL;
  gSuites.effect->clipGetHandle(effect, kOfxImageEffectOutputClipName, &outputClip, NULL);
  TestImage output;
  OfxStatus status = testGetImage(&gSuites, outputClip, time, &output);
  if (status != kOfxStatOK) return status;
  for (int y = window.y1; y < window.y2; ++y) {
    for (int x = window.x1; x < window.x2; ++x) {
      float* dst = testPixel(&output, x, y);
      if (!dst) continue;
      dst[0] = dst[1] = dst[2] = 0.25f;
      dst[3] = 1.0f;
    }
  }
  testReleaseImage(&gSuites, &output);
  return kOfxStatOK;
}

static OfxStatus greyEntry(const char* action, const void* handle, OfxPropertySetHandle in,
                           OfxPropertySetHandle out) {
  OfxImageEffectHandle effect = (OfxImageEffectHandle)handle;
  (void)out;
  if (strcmp(action, kOfxActionLoad) == 0) return testFetchSuites(&gSuites);
  if (strcmp(action, kOfxActionDescribe) == 0) return describe(effect);
  if (strcmp(action, kOfxImageEffectActionDescribeInContext) == 0) return describeInContext(effect);
  if (strcmp(action, kOfxImageEffectActionRender) == 0) return render(effect, in);
  return kOfxStatReplyDefault;
}

static OfxStatus futureEntry(const char* action, const void* handle, OfxPropertySetHandle in,
                             OfxPropertySetHandle out) {
  (void)action;
  (void)handle;
  (void)in;
  (void)out;
  return kOfxStatErrUnsupported;
}

static OfxPlugin gGrey = {
    kOfxImageEffectPluginApi, 1, "org.crackfx.test.Grey", 1, 0, setHost, greyEntry};
static OfxPlugin gFuture = {
    kOfxImageEffectPluginApi, 2, "org.crackfx.test.FutureApi", 1, 0, setHost, futureEntry};

OfxExport int OfxGetNumberOfPlugins(void) {
  return 2;
}
OfxExport OfxPlugin* OfxGetPlugin(int nth) {
  return nth == 0 ? &gGrey : nth == 1 ? &gFuture : NULL;
}
