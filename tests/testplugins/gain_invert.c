/* Test plug-in "Gain Invert" (org.crackfx.test.GainInvert): a Filter written on the raw OpenFX C
 * API. Output = Source x gain, optionally inverted (alpha - colour, premultiplied). Renders tiles
 * and splits its render window across the host's threads (multithread suite). Identity when
 * gain is 1 and invert off. Parameter failAtFrame makes Render fail at that frame, with a
 * persistent message, delay makes each Render sleep, and leakSource keeps the source image
 * unreleased, so that tests can check what a host does with failing, interrupted and leaky
 * renders. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "testplugin_util.h"

static TestSuites gSuites;

static void setHost(OfxHost* host) {
  gSuites.host = host;
}

static OfxStatus describe(OfxImageEffectHandle effect) {
  OfxPropertySetHandle props = NULL;
  gSuites.effect->getPropertySet(effect, &props);
  gSuites.prop->propSetString(props, kOfxPropLabel, 0, "Gain Invert");
  gSuites.prop->propSetString(props, kOfxPropPluginDescription, 0,
                              "Test filter: multiplies by a gain and optionally inverts.");
  gSuites.prop->propSetString(props, kOfxImageEffectPluginPropGrouping, 0, "crackfx tests");
  gSuites.prop->propSetString(props, kOfxImageEffectPropSupportedContexts, 0,
                              kOfxImageEffectContextFilter);
  gSuites.prop->propSetString(props, kOfxImageEffectPropSupportedContexts, 1,
                              kOfxImageEffectContextGeneral);
  gSuites.prop->propSetString(props, kOfxImageEffectPropSupportedPixelDepths, 0, kOfxBitDepthFloat);
  gSuites.prop->propSetInt(props, kOfxImageEffectPropSupportsTiles, 0, 1);
  gSuites.prop->propSetInt(props, kOfxImageEffectPropSupportsMultiResolution, 0, 1);
  gSuites.prop->propSetString(props, kOfxImageEffectPluginRenderThreadSafety, 0,
                              kOfxImageEffectRenderFullySafe);
  gSuites.prop->propSetInt(props, kOfxImageEffectPluginPropHostFrameThreading, 0, 0);
  return kOfxStatOK;
}

static OfxStatus describeInContext(OfxImageEffectHandle effect) {
  OfxPropertySetHandle clip = NULL;
  gSuites.effect->clipDefine(effect, kOfxImageEffectSimpleSourceClipName, &clip);
  gSuites.prop->propSetString(clip, kOfxImageEffectPropSupportedComponents, 0,
                              kOfxImageComponentRGBA);
  gSuites.prop->propSetString(clip, kOfxImageEffectPropSupportedComponents, 1,
                              kOfxImageComponentAlpha);
  gSuites.effect->clipDefine(effect, kOfxImageEffectOutputClipName, &clip);
  gSuites.prop->propSetString(clip, kOfxImageEffectPropSupportedComponents, 0,
                              kOfxImageComponentRGBA);
  gSuites.prop->propSetString(clip, kOfxImageEffectPropSupportedComponents, 1,
                              kOfxImageComponentAlpha);

  OfxParamSetHandle params = NULL;
  gSuites.effect->getParamSet(effect, &params);
  OfxPropertySetHandle p = testDefineParam(&gSuites, params, kOfxParamTypeDouble, "gain", "Gain",
                                           "Multiplies the colour.");
  gSuites.prop->propSetDouble(p, kOfxParamPropDefault, 0, 1.0);
  gSuites.prop->propSetDouble(p, kOfxParamPropMin, 0, 0.0);
  gSuites.prop->propSetDouble(p, kOfxParamPropMax, 0, 10.0);
  gSuites.prop->propSetDouble(p, kOfxParamPropDisplayMin, 0, 0.0);
  gSuites.prop->propSetDouble(p, kOfxParamPropDisplayMax, 0, 4.0);
  p = testDefineParam(&gSuites, params, kOfxParamTypeBoolean, "invert", "Invert",
                      "Inverts the colour (alpha minus colour).");
  gSuites.prop->propSetInt(p, kOfxParamPropDefault, 0, 0);
  /* Booleans do not animate unless the plug-in asks (the host supports it). */
  gSuites.prop->propSetInt(p, kOfxParamPropAnimates, 0, 1);
  p = testDefineParam(&gSuites, params, kOfxParamTypeInteger, "failAtFrame", "Fail At Frame",
                      "Render fails at this frame (for host tests); -1 never.");
  gSuites.prop->propSetInt(p, kOfxParamPropDefault, 0, -1);
  gSuites.prop->propSetInt(p, kOfxParamPropMin, 0, -1);
  gSuites.prop->propSetInt(p, kOfxParamPropSecret, 0, 1);
  p = testDefineParam(&gSuites, params, kOfxParamTypeDouble, "delay", "Delay",
                      "Seconds each render waits first (for host tests).");
  gSuites.prop->propSetDouble(p, kOfxParamPropMin, 0, 0.0);
  gSuites.prop->propSetInt(p, kOfxParamPropSecret, 0, 1);
  p = testDefineParam(&gSuites, params, kOfxParamTypeBoolean, "leakSource", "Leak Source",
                      "Never releases the source image (for host tests).");
  gSuites.prop->propSetInt(p, kOfxParamPropSecret, 0, 1);
  return kOfxStatOK;
}

static int leaks(OfxImageEffectHandle effect, OfxTime time) {
  OfxParamSetHandle params = NULL;
  OfxParamHandle param = NULL;
  int leak = 0;
  gSuites.effect->getParamSet(effect, &params);
  gSuites.param->paramGetHandle(params, "leakSource", &param, NULL);
  gSuites.param->paramGetValueAtTime(param, time, &leak);
  return leak;
}

static double delaySeconds(OfxImageEffectHandle effect, OfxTime time) {
  OfxParamSetHandle params = NULL;
  OfxParamHandle param = NULL;
  double delay = 0.0;
  gSuites.effect->getParamSet(effect, &params);
  gSuites.param->paramGetHandle(params, "delay", &param, NULL);
  gSuites.param->paramGetValueAtTime(param, time, &delay);
  return delay;
}

static void paramValues(OfxImageEffectHandle effect, OfxTime time, double* gain, int* invert,
                        int* failAt) {
  OfxParamSetHandle params = NULL;
  OfxParamHandle param = NULL;
  gSuites.effect->getParamSet(effect, &params);
  gSuites.param->paramGetHandle(params, "gain", &param, NULL);
  gSuites.param->paramGetValueAtTime(param, time, gain);
  gSuites.param->paramGetHandle(params, "invert", &param, NULL);
  gSuites.param->paramGetValueAtTime(param, time, invert);
  gSuites.param->paramGetHandle(params, "failAtFrame", &param, NULL);
  gSuites.param->paramGetValueAtTime(param, time, failAt);
}

static OfxStatus isIdentity(OfxImageEffectHandle effect, OfxPropertySetHandle in,
                            OfxPropertySetHandle out) {
  double time = 0, gain = 1;
  int invert = 0, failAt = -1;
  gSuites.prop->propGetDouble(in, kOfxPropTime, 0, &time);
  paramValues(effect, time, &gain, &invert, &failAt);
  if (gain == 1.0 && !invert && (int)time != failAt && delaySeconds(effect, time) == 0.0 &&
      !leaks(effect, time)) {
    gSuites.prop->propSetString(out, kOfxPropName, 0, kOfxImageEffectSimpleSourceClipName);
    return kOfxStatOK;
  }
  return kOfxStatReplyDefault;
}

typedef struct RenderJob {
  TestImage source, output;
  OfxRectI window;
  double gain;
  int invert;
} RenderJob;

/* Rows [y1 + h*i/n, y1 + h*(i+1)/n) of the window: each thread writes its own rows. */
static void renderRows(unsigned int index, unsigned int count, void* arg) {
  RenderJob* job = (RenderJob*)arg;
  int height = job->window.y2 - job->window.y1;
  int y1 = job->window.y1 + (int)((long long)height * index / count);
  int y2 = job->window.y1 + (int)((long long)height * (index + 1) / count);
  for (int y = y1; y < y2; ++y) {
    for (int x = job->window.x1; x < job->window.x2; ++x) {
      float* dst = testPixel(&job->output, x, y);
      float* src = testPixel(&job->source, x, y);
      if (!dst) continue;
      float in[4] = {0.0f, 0.0f, 0.0f, 0.0f};
      if (src && job->source.components == 4) memcpy(in, src, sizeof in);
      if (src && job->source.components == 1) in[0] = in[1] = in[2] = in[3] = src[0];
      float out[4];
      for (int c = 0; c < 3; ++c) {
        float v = (float)(in[c] * job->gain);
        out[c] = job->invert ? in[3] - v : v;
      }
      out[3] = in[3];
      if (job->output.components == 4) {
        memcpy(dst, out, sizeof out);
      } else {
        dst[0] = out[3];
      }
    }
  }
}

static OfxStatus render(OfxImageEffectHandle effect, OfxPropertySetHandle in) {
  RenderJob job;
  memset(&job, 0, sizeof job);
  double time = 0;
  int failAt = -1;
  gSuites.prop->propGetDouble(in, kOfxPropTime, 0, &time);
  gSuites.prop->propGetIntN(in, kOfxImageEffectPropRenderWindow, 4, &job.window.x1);
  paramValues(effect, time, &job.gain, &job.invert, &failAt);
  double delay = delaySeconds(effect, time);
  if (delay > 0.0) {
    struct timespec wait = {(time_t)delay, (long)((delay - floor(delay)) * 1e9)};
    nanosleep(&wait, NULL);
  }
  if ((int)time == failAt) {
    gSuites.message->setPersistentMessage(effect, kOfxMessageError, "",
                                          "Gain Invert was asked to fail at frame %d", failAt);
    return kOfxStatFailed;
  }
  OfxImageClipHandle sourceClip = NULL, outputClip = NULL;
  gSuites.effect->clipGetHandle(effect, kOfxImageEffectSimpleSourceClipName, &sourceClip, NULL);
  gSuites.effect->clipGetHandle(effect, kOfxImageEffectOutputClipName, &outputClip, NULL);
  OfxStatus status = testGetImage(&gSuites, outputClip, time, &job.output);
  if (status != kOfxStatOK) return status;
  status = testGetImage(&gSuites, sourceClip, time, &job.source);
  if (status != kOfxStatOK) {
    testReleaseImage(&gSuites, &job.output);
    gSuites.message->message(effect, kOfxMessageError, "", "Gain Invert has no source image");
    return kOfxStatFailed;
  }
  unsigned int threads = 1;
  gSuites.thread->multiThreadNumCPUs(&threads);
  status = gSuites.thread->multiThread(renderRows, threads, &job);
  if (!leaks(effect, time)) testReleaseImage(&gSuites, &job.source);
  testReleaseImage(&gSuites, &job.output);
  return status;
}

static OfxStatus mainEntry(const char* action, const void* handle, OfxPropertySetHandle in,
                           OfxPropertySetHandle out) {
  OfxImageEffectHandle effect = (OfxImageEffectHandle)handle;
  if (strcmp(action, kOfxActionLoad) == 0) return testFetchSuites(&gSuites);
  if (strcmp(action, kOfxActionDescribe) == 0) return describe(effect);
  if (strcmp(action, kOfxImageEffectActionDescribeInContext) == 0) return describeInContext(effect);
  if (strcmp(action, kOfxImageEffectActionIsIdentity) == 0) return isIdentity(effect, in, out);
  if (strcmp(action, kOfxImageEffectActionRender) == 0) return render(effect, in);
  return kOfxStatReplyDefault;
}

static OfxPlugin gPlugin = {
    kOfxImageEffectPluginApi, 1, "org.crackfx.test.GainInvert", 1, 0, setHost, mainEntry};

OfxExport int OfxGetNumberOfPlugins(void) {
  return 1;
}
OfxExport OfxPlugin* OfxGetPlugin(int nth) {
  return nth == 0 ? &gPlugin : NULL;
}
