/* Test plug-in "Checkerboard" (org.crackfx.test.Checkerboard): a Generator written on the raw
 * OpenFX C API. Draws a checkerboard or a horizontal ramp in a colour, from an origin
 * (Double2D, canonical coordinates) with a square size, at pixel centres in canonical
 * coordinates (x = (pixel x + 0.5) * the image's pixel aspect ratio / the render scale, y =
 * (pixel y + 0.5) / the render scale). Answers
 * kOfxStatReplyDefault to the region of definition, so the host's default (the project) is what
 * it fills, unless "extent" (canonical x) is set: then the region is x in [0, extent). Opaque
 * output. "centre" has a normalised default (the project's middle) for host tests. */
#include <math.h>
#include <string.h>

#include "testplugin_util.h"

static TestSuites gSuites;

static void setHost(OfxHost* host) {
  gSuites.host = host;
}

static OfxStatus describe(OfxImageEffectHandle effect) {
  OfxPropertySetHandle props = NULL;
  gSuites.effect->getPropertySet(effect, &props);
  gSuites.prop->propSetString(props, kOfxPropLabel, 0, "Checkerboard");
  gSuites.prop->propSetString(props, kOfxPropPluginDescription, 0,
                              "Test generator: a checkerboard or a ramp.");
  gSuites.prop->propSetString(props, kOfxImageEffectPluginPropGrouping, 0, "crackfx tests");
  gSuites.prop->propSetString(props, kOfxImageEffectPropSupportedContexts, 0,
                              kOfxImageEffectContextGenerator);
  gSuites.prop->propSetString(props, kOfxImageEffectPropSupportedPixelDepths, 0, kOfxBitDepthFloat);
  gSuites.prop->propSetInt(props, kOfxImageEffectPropSupportsTiles, 0, 1);
  gSuites.prop->propSetString(props, kOfxImageEffectPluginRenderThreadSafety, 0,
                              kOfxImageEffectRenderFullySafe);
  return kOfxStatOK;
}

static OfxStatus describeInContext(OfxImageEffectHandle effect) {
  OfxPropertySetHandle clip = NULL;
  gSuites.effect->clipDefine(effect, kOfxImageEffectOutputClipName, &clip);
  gSuites.prop->propSetString(clip, kOfxImageEffectPropSupportedComponents, 0,
                              kOfxImageComponentRGBA);

  OfxParamSetHandle params = NULL;
  gSuites.effect->getParamSet(effect, &params);
  OfxPropertySetHandle p = testDefineParam(&gSuites, params, kOfxParamTypeChoice, "pattern",
                                           "Pattern", "Checker: squares; Ramp: dark to light.");
  gSuites.prop->propSetString(p, kOfxParamPropChoiceOption, 0, "Checker");
  gSuites.prop->propSetString(p, kOfxParamPropChoiceOption, 1, "Ramp");
  gSuites.prop->propSetInt(p, kOfxParamPropDefault, 0, 0);
  p = testDefineParam(&gSuites, params, kOfxParamTypeDouble, "size", "Square Size",
                      "Side of a square, in pixels.");
  gSuites.prop->propSetDouble(p, kOfxParamPropDefault, 0, 16.0);
  gSuites.prop->propSetDouble(p, kOfxParamPropMin, 0, 1.0);
  gSuites.prop->propSetDouble(p, kOfxParamPropMax, 0, 4096.0);
  p = testDefineParam(&gSuites, params, kOfxParamTypeDouble2D, "origin", "Origin",
                      "Where a square starts, in pixels (x right, y up).");
  gSuites.prop->propSetString(p, kOfxParamPropDoubleType, 0, kOfxParamDoubleTypeXYAbsolute);
  gSuites.prop->propSetDouble(p, kOfxParamPropDefault, 0, 0.0);
  gSuites.prop->propSetDouble(p, kOfxParamPropDefault, 1, 0.0);
  p = testDefineParam(&gSuites, params, kOfxParamTypeDouble, "extent", "Extent",
                      "Right edge of the region of definition (canonical x); 0: the project.");
  gSuites.prop->propSetString(p, kOfxParamPropDoubleType, 0, kOfxParamDoubleTypeXAbsolute);
  gSuites.prop->propSetDouble(p, kOfxParamPropMin, 0, 0.0);
  gSuites.prop->propSetInt(p, kOfxParamPropSecret, 0, 1);
  p = testDefineParam(&gSuites, params, kOfxParamTypeDouble2D, "centre", "Centre",
                      "Unused; its default is the middle of the project (for host tests).");
  gSuites.prop->propSetString(p, kOfxParamPropDoubleType, 0, kOfxParamDoubleTypeXYAbsolute);
  gSuites.prop->propSetString(p, kOfxParamPropDefaultCoordinateSystem, 0,
                              kOfxParamCoordinatesNormalised);
  gSuites.prop->propSetDouble(p, kOfxParamPropDefault, 0, 0.5);
  gSuites.prop->propSetDouble(p, kOfxParamPropDefault, 1, 0.5);
  gSuites.prop->propSetInt(p, kOfxParamPropSecret, 0, 1);
  p = testDefineParam(&gSuites, params, kOfxParamTypeRGB, "colour", "Colour",
                      "Colour of the light squares (scene-linear).");
  gSuites.prop->propSetDouble(p, kOfxParamPropDefault, 0, 1.0);
  gSuites.prop->propSetDouble(p, kOfxParamPropDefault, 1, 1.0);
  gSuites.prop->propSetDouble(p, kOfxParamPropDefault, 2, 1.0);
  return kOfxStatOK;
}

static OfxStatus render(OfxImageEffectHandle effect, OfxPropertySetHandle in) {
  double time = 0;
  OfxRectI window;
  gSuites.prop->propGetDouble(in, kOfxPropTime, 0, &time);
  gSuites.prop->propGetIntN(in, kOfxImageEffectPropRenderWindow, 4, &window.x1);
  double scale[2] = {1.0, 1.0};
  gSuites.prop->propGetDoubleN(in, kOfxImageEffectPropRenderScale, 2, scale);

  OfxParamSetHandle params = NULL;
  OfxParamHandle param = NULL;
  int pattern = 0;
  double size = 16, ox = 0, oy = 0, r = 1, g = 1, b = 1;
  gSuites.effect->getParamSet(effect, &params);
  gSuites.param->paramGetHandle(params, "pattern", &param, NULL);
  gSuites.param->paramGetValueAtTime(param, time, &pattern);
  gSuites.param->paramGetHandle(params, "size", &param, NULL);
  gSuites.param->paramGetValueAtTime(param, time, &size);
  gSuites.param->paramGetHandle(params, "origin", &param, NULL);
  gSuites.param->paramGetValueAtTime(param, time, &ox, &oy);
  gSuites.param->paramGetHandle(params, "colour", &param, NULL);
  gSuites.param->paramGetValueAtTime(param, time, &r, &g, &b);

  OfxImageClipHandle outputClip = NULL;
  gSuites.effect->clipGetHandle(effect, kOfxImageEffectOutputClipName, &outputClip, NULL);
  OfxRectD rod;
  gSuites.effect->clipGetRegionOfDefinition(outputClip, time, &rod);
  TestImage output;
  OfxStatus status = testGetImage(&gSuites, outputClip, time, &output);
  if (status != kOfxStatOK) return status;
  double par = 1.0;
  gSuites.prop->propGetDouble(output.handle, kOfxImagePropPixelAspectRatio, 0, &par);
  double width = rod.x2 - rod.x1 > 0 ? rod.x2 - rod.x1 : 1.0;
  for (int y = window.y1; y < window.y2; ++y) {
    for (int x = window.x1; x < window.x2; ++x) {
      float* dst = testPixel(&output, x, y);
      if (!dst) continue;
      double v;
      double canonicalX = (x + 0.5) * par / scale[0];
      double canonicalY = (y + 0.5) / scale[1];
      if (pattern == 0) {
        long cx = (long)floor((canonicalX - ox) / size);
        long cy = (long)floor((canonicalY - oy) / size);
        v = ((cx + cy) & 1) == 0 ? 1.0 : 0.0;
      } else {
        v = (canonicalX - rod.x1) / width;
      }
      dst[0] = (float)(r * v);
      dst[1] = (float)(g * v);
      dst[2] = (float)(b * v);
      dst[3] = 1.0f;
    }
  }
  testReleaseImage(&gSuites, &output);
  return kOfxStatOK;
}

static OfxStatus regionOfDefinition(OfxImageEffectHandle effect, OfxPropertySetHandle in,
                                    OfxPropertySetHandle out) {
  double time = 0, extent = 0;
  OfxParamSetHandle params = NULL;
  OfxParamHandle param = NULL;
  gSuites.prop->propGetDouble(in, kOfxPropTime, 0, &time);
  gSuites.effect->getParamSet(effect, &params);
  gSuites.param->paramGetHandle(params, "extent", &param, NULL);
  gSuites.param->paramGetValueAtTime(param, time, &extent);
  if (extent <= 0.0) return kOfxStatReplyDefault;
  OfxPropertySetHandle props = NULL;
  double size[2] = {0, 0};
  gSuites.effect->getPropertySet(effect, &props);
  gSuites.prop->propGetDoubleN(props, kOfxImageEffectPropProjectSize, 2, size);
  double rod[4] = {0.0, 0.0, extent, size[1]};
  gSuites.prop->propSetDoubleN(out, kOfxImageEffectPropRegionOfDefinition, 4, rod);
  return kOfxStatOK;
}

static OfxStatus clipPreferences(OfxPropertySetHandle out) {
  gSuites.prop->propSetString(out, kOfxImageEffectPropPreMultiplication, 0, kOfxImageOpaque);
  return kOfxStatOK;
}

static OfxStatus mainEntry(const char* action, const void* handle, OfxPropertySetHandle in,
                           OfxPropertySetHandle out) {
  OfxImageEffectHandle effect = (OfxImageEffectHandle)handle;
  if (strcmp(action, kOfxActionLoad) == 0) return testFetchSuites(&gSuites);
  if (strcmp(action, kOfxActionDescribe) == 0) return describe(effect);
  if (strcmp(action, kOfxImageEffectActionDescribeInContext) == 0) return describeInContext(effect);
  if (strcmp(action, kOfxImageEffectActionGetClipPreferences) == 0) return clipPreferences(out);
  if (strcmp(action, kOfxImageEffectActionRender) == 0) return render(effect, in);
  if (strcmp(action, kOfxImageEffectActionGetRegionOfDefinition) == 0) {
    return regionOfDefinition(effect, in, out);
  }
  return kOfxStatReplyDefault;
}

static OfxPlugin gPlugin = {
    kOfxImageEffectPluginApi, 1, "org.crackfx.test.Checkerboard", 1, 0, setHost, mainEntry};

OfxExport int OfxGetNumberOfPlugins(void) {
  return 1;
}
OfxExport OfxPlugin* OfxGetPlugin(int nth) {
  return nth == 0 ? &gPlugin : NULL;
}
