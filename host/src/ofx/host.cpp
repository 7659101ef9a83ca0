#include "ofx/host.h"

#include <cstring>

#include "ofx/standard_props.h"
#include "ofx/suites.h"

namespace crackfx::host {
namespace {

HostRuntime* gCurrent = nullptr;

const void* fetchSuiteC(OfxPropertySetHandle host, const char* name, int version) {
  if (!gCurrent || !name) return nullptr;
  (void)host;  // one host per process: the handle is always ours
  return gCurrent->fetchSuite(name, version);
}

}  // namespace

HostRuntime::HostRuntime(HostUi* ui, int threads)
    : ui_(ui), props_("host properties"), pool_(threads < 1 ? 1 : threads) {
  defineHostProps(props_);
  ofxHost_.host = props_.handle();
  ofxHost_.fetchSuite = fetchSuiteC;
  gCurrent = this;
}

HostRuntime::~HostRuntime() {
  if (gCurrent == this) gCurrent = nullptr;
}

HostRuntime* HostRuntime::current() {
  return gCurrent;
}

const void* HostRuntime::fetchSuite(const char* name, int version) const {
  auto is = [&](const char* suite) { return std::strcmp(name, suite) == 0; };
  if (is(kOfxPropertySuite) && version == 1) return propertySuiteV1();
  if (is(kOfxImageEffectSuite) && version == 1) return imageEffectSuiteV1();
  if (is(kOfxParameterSuite) && version == 1) return parameterSuiteV1();
  if (is(kOfxMemorySuite) && version == 1) return memorySuiteV1();
  if (is(kOfxMultiThreadSuite) && version == 1) return multiThreadSuiteV1();
  if (is(kOfxMessageSuite) && version == 1) return messageSuiteV1();
  if (is(kOfxMessageSuite) && version == 2) return messageSuiteV2();
  if (is(kOfxProgressSuite) && version == 1) return progressSuiteV1();
  if (is(kOfxProgressSuite) && version == 2) return progressSuiteV2();
  if (is(kOfxTimeLineSuite) && version == 1) return timeLineSuiteV1();
  return nullptr;
}

void HostRuntime::noteError(const std::string& text) {
  std::lock_guard<std::mutex> lock(errorMutex_);
  lastError_ = text;
}

std::string HostRuntime::takeLastError() {
  std::lock_guard<std::mutex> lock(errorMutex_);
  std::string out;
  out.swap(lastError_);
  return out;
}

}  // namespace crackfx::host
