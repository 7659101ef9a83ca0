/* Test plug-in "Passes" (org.crackfx.test.Passes): a Filter on the raw OpenFX C API with an
 * "output" choice like Cartoon Crack & Shatter's (Beauty, Fragments, Shadow, Crack Matte,
 * Fragment ID, Depth, Motion) plus "Edge Glow", a label the host has no standard channels for,
 * and a second choice "look" (Warm, Cool Blue). Each output is a different function of the
 * source, the pixel and the time, with different values in R, G, B and A, so that a test can
 * tell which channel of which pass a file holds; Depth and Motion need 32-bit floats. */
#include <math.h>
#include <string.h>

#include "testplugin_util.h"

static TestSuites gSuites;

static const char* const kOutputs[] = {"Beauty",      "Fragments", "Shadow", "Crack Matte",
                                       "Fragment ID", "Depth",     "Motion", "Edge Glow"};
enum { kOutputCount = sizeof kOutputs / sizeof kOutputs[0] };

static void setHost(OfxHost* host) {
  gSuites.host = host;
}

static OfxStatus describe(OfxImageEffectHandle effect) {
  OfxPropertySetHandle props = NULL;
  gSuites.effect->getPropertySet(effect, &props);
  gSuites.prop->propSetString(props, kOfxPropLabel, 0, "Passes");
  gSuites.prop->propSetString(props, kOfxPropPluginDescription, 0,
                              "Test filter: one pass of several per render.");
  gSuites.prop->propSetString(props, kOfxImageEffectPluginPropGrouping, 0, "crackfx tests");
  gSuites.prop->propSetString(props, kOfxImageEffectPropSupportedContexts, 0,
                              kOfxImageEffectContextFilter);
  gSuites.prop->propSetString(props, kOfxImageEffectPropSupportedPixelDepths, 0, kOfxBitDepthFloat);
  gSuites.prop->propSetInt(props, kOfxImageEffectPropSupportsTiles, 0, 1);
  gSuites.prop->propSetString(props, kOfxImageEffectPluginRenderThreadSafety, 0,
                              kOfxImageEffectRenderInstanceSafe);
  return kOfxStatOK;
}

static OfxStatus describeInContext(OfxImageEffectHandle effect) {
  OfxPropertySetHandle clip = NULL;
  gSuites.effect->clipDefine(effect, kOfxImageEffectSimpleSourceClipName, &clip);
  gSuites.prop->propSetString(clip, kOfxImageEffectPropSupportedComponents, 0,
                              kOfxImageComponentRGBA);
  gSuites.effect->clipDefine(effect, kOfxImageEffectOutputClipName, &clip);
  gSuites.prop->propSetString(clip, kOfxImageEffectPropSupportedComponents, 0,
                              kOfxImageComponentRGBA);

  OfxParamSetHandle params = NULL;
  gSuites.effect->getParamSet(effect, &params);
  OfxPropertySetHandle p = testDefineParam(&gSuites, params, kOfxParamTypeChoice, "output",
                                           "Output", "Which pass the render outputs.");
  for (int i = 0; i < kOutputCount; ++i) {
    gSuites.prop->propSetString(p, kOfxParamPropChoiceOption, i, kOutputs[i]);
  }
  p = testDefineParam(&gSuites, params, kOfxParamTypeChoice, "look", "Look",
                      "Warm or cool tint on every pass.");
  gSuites.prop->propSetString(p, kOfxParamPropChoiceOption, 0, "Warm");
  gSuites.prop->propSetString(p, kOfxParamPropChoiceOption, 1, "Cool Blue");
  p = testDefineParam(&gSuites, params, kOfxParamTypeDouble, "amount", "Amount",
                      "Scales the beauty pass.");
  gSuites.prop->propSetDouble(p, kOfxParamPropDefault, 0, 0.5);
  return kOfxStatOK;
}

static int choiceAt(OfxImageEffectHandle effect, const char* name, double time) {
  OfxParamSetHandle params = NULL;
  OfxParamHandle param = NULL;
  int value = 0;
  gSuites.effect->getParamSet(effect, &params);
  gSuites.param->paramGetHandle(params, name, &param, NULL);
  gSuites.param->paramGetValueAtTime(param, time, &value);
  return value;
}

static void set4(double* d, double r, double g, double b, double a) {
  d[0] = r;
  d[1] = g;
  d[2] = b;
  d[3] = a;
}

/* The pass `output` at pixel (x, y), time t, from the source pixel s. */
static void pass(int output, int x, int y, double t, double amount, const float* s, double* d) {
  switch (output) {
    case 0: /* Beauty */
      set4(d, s[0] * amount + 0.01 * t, s[1] * amount, s[2] * amount, s[3]);
      break;
    case 1: /* Fragments */
      set4(d, s[1], s[2], s[0], s[3] * 0.5);
      break;
    case 2: /* Shadow: the matte in red only, so a test sees which channel was taken */
      set4(d, 0.3 + 0.01 * x + 0.001 * t, 0.77, 0.66, 0.55);
      break;
    case 3: /* Crack Matte: coverage in alpha only */
      set4(d, 0.11, 0.22, 0.33, 0.1 + 0.05 * y + 0.001 * t);
      break;
    case 4: /* Fragment ID */
      set4(d, (x % 3) / 3.0, (y % 2) / 2.0, 0.5, 1.0);
      break;
    case 5: /* Depth: metres that half cannot hold */
      set4(d, 1000.123 + x + 0.001 * y + t, 7.0, 8.0, 1.0);
      break;
    case 6: /* Motion: pixels per frame in red and green */
      set4(d, 0.0001 + 0.5 * x - 0.25 * t, -0.3333 * y, 9.0, 1.0);
      break;
    default: /* Edge Glow */
      set4(d, s[0], 0.0, s[2], 0.25);
      break;
  }
}

static OfxStatus render(OfxImageEffectHandle effect, OfxPropertySetHandle in) {
  double time = 0, amount = 0.5;
  OfxRectI window;
  gSuites.prop->propGetDouble(in, kOfxPropTime, 0, &time);
  gSuites.prop->propGetIntN(in, kOfxImageEffectPropRenderWindow, 4, &window.x1);
  int output = choiceAt(effect, "output", time);
  int look = choiceAt(effect, "look", time);
  OfxParamSetHandle params = NULL;
  OfxParamHandle param = NULL;
  gSuites.effect->getParamSet(effect, &params);
  gSuites.param->paramGetHandle(params, "amount", &param, NULL);
  gSuites.param->paramGetValueAtTime(param, time, &amount);
  static const double kTints[2][3] = {{1.0, 0.8, 0.6}, {0.6, 0.8, 1.0}};
  const double* tint = kTints[look == 1 ? 1 : 0];

  OfxImageClipHandle sourceClip = NULL, outputClip = NULL;
  gSuites.effect->clipGetHandle(effect, kOfxImageEffectSimpleSourceClipName, &sourceClip, NULL);
  gSuites.effect->clipGetHandle(effect, kOfxImageEffectOutputClipName, &outputClip, NULL);
  TestImage source, dest;
  OfxStatus status = testGetImage(&gSuites, outputClip, time, &dest);
  if (status != kOfxStatOK) return status;
  status = testGetImage(&gSuites, sourceClip, time, &source);
  if (status != kOfxStatOK) {
    testReleaseImage(&gSuites, &dest);
    return kOfxStatFailed;
  }
  for (int y = window.y1; y < window.y2; ++y) {
    for (int x = window.x1; x < window.x2; ++x) {
      float* d = testPixel(&dest, x, y);
      const float* s = testPixel(&source, x, y);
      if (!d) continue;
      static const float kNone[4] = {0, 0, 0, 0};
      double v[4];
      pass(output, x, y, time, amount, s ? s : kNone, v);
      for (int c = 0; c < 3; ++c) d[c] = (float)(v[c] * tint[c]);
      d[3] = (float)v[3];
    }
  }
  testReleaseImage(&gSuites, &source);
  testReleaseImage(&gSuites, &dest);
  return kOfxStatOK;
}

static OfxStatus mainEntry(const char* action, const void* handle, OfxPropertySetHandle in,
                           OfxPropertySetHandle out) {
  OfxImageEffectHandle effect = (OfxImageEffectHandle)handle;
  if (strcmp(action, kOfxActionLoad) == 0) return testFetchSuites(&gSuites);
  if (strcmp(action, kOfxActionDescribe) == 0) return describe(effect);
  if (strcmp(action, kOfxImageEffectActionDescribeInContext) == 0) return describeInContext(effect);
  if (strcmp(action, kOfxImageEffectActionRender) == 0) return render(effect, in);
  return kOfxStatReplyDefault;
}

static OfxPlugin gPlugin = {
    kOfxImageEffectPluginApi, 1, "org.crackfx.test.Passes", 1, 0, setHost, mainEntry};

OfxExport int OfxGetNumberOfPlugins(void) {
  return 1;
}
OfxExport OfxPlugin* OfxGetPlugin(int nth) {
  return nth == 0 ? &gPlugin : NULL;
}
