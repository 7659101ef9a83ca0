// The host and the suites the plug-in fetched from it at kOfxActionLoad. Set once per load,
// read-only afterwards, so render threads may use them freely.
#pragma once

#include "ofxImageEffect.h"
#include "ofxMessage.h"
#include "ofxMultiThread.h"
#include "ofxParam.h"
#include "ofxProgress.h"
#include "ofxProperty.h"

namespace crackfx::ofx {

struct HostSuites {
  OfxHost* host = nullptr;
  // Required: Load fails without them.
  const OfxPropertySuiteV1* property = nullptr;
  const OfxImageEffectSuiteV1* imageEffect = nullptr;
  const OfxParameterSuiteV1* parameter = nullptr;
  // Optional: without them renders use one thread and errors go out as statuses only.
  const OfxMultiThreadSuiteV1* multiThread = nullptr;
  const OfxMessageSuiteV1* messageV1 = nullptr;
  const OfxMessageSuiteV2* messageV2 = nullptr;
  const OfxProgressSuiteV1* progress = nullptr;  // without it a bake shows no progress
  // Host capabilities read at Load.
  int maxPages = 0;  // 0: the host has no paged layout
};

HostSuites& suites();

// Fetches every suite from the host given to setHost. False when a required one is missing.
bool loadSuites();
void unloadSuites();

}  // namespace crackfx::ofx
