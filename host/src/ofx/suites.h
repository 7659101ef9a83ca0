// The C suites the host serves through fetchSuite (one file each: *_suite.cpp).
#pragma once

#include "ofxImageEffect.h"
#include "ofxMemory.h"
#include "ofxMessage.h"
#include "ofxMultiThread.h"
#include "ofxParam.h"
#include "ofxProgress.h"
#include "ofxProperty.h"
#include "ofxTimeLine.h"

namespace crackfx::host {

const OfxPropertySuiteV1* propertySuiteV1();
const OfxImageEffectSuiteV1* imageEffectSuiteV1();
const OfxParameterSuiteV1* parameterSuiteV1();
const OfxMemorySuiteV1* memorySuiteV1();
const OfxMultiThreadSuiteV1* multiThreadSuiteV1();
const OfxMessageSuiteV1* messageSuiteV1();
const OfxMessageSuiteV2* messageSuiteV2();
const OfxProgressSuiteV1* progressSuiteV1();
const OfxProgressSuiteV2* progressSuiteV2();
const OfxTimeLineSuiteV1* timeLineSuiteV1();

}  // namespace crackfx::host
