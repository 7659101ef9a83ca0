// The progress suite, versions 1 and 2, and the time line suite.
#include "ofx/effect.h"
#include "ofx/host.h"
#include "ofx/instance.h"
#include "ofx/suites.h"

namespace crackfx::host {
namespace {

Instance* instanceOf(void* handle) {
  Effect* effect = Effect::fromHandle(handle);
  return effect ? effect->asInstance() : nullptr;
}

OfxStatus progressStart(void* handle, const char* label) {
  HostRuntime* host = HostRuntime::current();
  if (!host || !instanceOf(handle)) return kOfxStatErrBadHandle;
  host->ui().progressStart(label ? label : "");
  return kOfxStatOK;
}

OfxStatus progressStartV2(void* handle, const char* message, const char*) {
  return progressStart(handle, message);
}

OfxStatus progressUpdate(void* handle, double progress) {
  HostRuntime* host = HostRuntime::current();
  if (!host || !instanceOf(handle)) return kOfxStatErrBadHandle;
  return host->ui().progressUpdate(progress) ? kOfxStatOK : kOfxStatReplyNo;
}

OfxStatus progressEnd(void* handle) {
  HostRuntime* host = HostRuntime::current();
  if (!host || !instanceOf(handle)) return kOfxStatErrBadHandle;
  host->ui().progressEnd();
  return kOfxStatOK;
}

OfxStatus getTime(void* handle, double* time) {
  Instance* instance = instanceOf(handle);
  if (!instance || !time) return kOfxStatErrBadHandle;
  *time = instance->currentTime();
  return kOfxStatOK;
}

// A batch render has no time line to move: the time only changes what getTime answers.
OfxStatus gotoTime(void* handle, double time) {
  Instance* instance = instanceOf(handle);
  if (!instance) return kOfxStatErrBadHandle;
  instance->setCurrentTime(time);
  return kOfxStatOK;
}

OfxStatus getTimeBounds(void* handle, double* first, double* last) {
  Instance* instance = instanceOf(handle);
  if (!instance || !first || !last) return kOfxStatErrBadHandle;
  *first = instance->project().firstFrame;
  *last = instance->project().lastFrame;
  return kOfxStatOK;
}

const OfxProgressSuiteV1 kProgressV1 = {progressStart, progressUpdate, progressEnd};
const OfxProgressSuiteV2 kProgressV2 = {progressStartV2, progressUpdate, progressEnd};
const OfxTimeLineSuiteV1 kTimeLine = {getTime, gotoTime, getTimeBounds};

}  // namespace

const OfxProgressSuiteV1* progressSuiteV1() {
  return &kProgressV1;
}
const OfxProgressSuiteV2* progressSuiteV2() {
  return &kProgressV2;
}
const OfxTimeLineSuiteV1* timeLineSuiteV1() {
  return &kTimeLine;
}

}  // namespace crackfx::host
