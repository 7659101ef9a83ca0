#include "suites.h"

namespace crackfx::ofx {

HostSuites& suites() {
  static HostSuites instance;
  return instance;
}

namespace {

template <class Suite>
const Suite* fetch(OfxHost* host, const char* name, int version) {
  return static_cast<const Suite*>(host->fetchSuite(host->host, name, version));
}

}  // namespace

bool loadSuites() {
  HostSuites& s = suites();
  OfxHost* host = s.host;
  if (host == nullptr || host->fetchSuite == nullptr) return false;
  s.property = fetch<OfxPropertySuiteV1>(host, kOfxPropertySuite, 1);
  s.imageEffect = fetch<OfxImageEffectSuiteV1>(host, kOfxImageEffectSuite, 1);
  s.parameter = fetch<OfxParameterSuiteV1>(host, kOfxParameterSuite, 1);
  s.multiThread = fetch<OfxMultiThreadSuiteV1>(host, kOfxMultiThreadSuite, 1);
  s.messageV1 = fetch<OfxMessageSuiteV1>(host, kOfxMessageSuite, 1);
  s.messageV2 = fetch<OfxMessageSuiteV2>(host, kOfxMessageSuite, 2);
  s.progress = fetch<OfxProgressSuiteV1>(host, kOfxProgressSuite, 1);
  if (s.property == nullptr || s.imageEffect == nullptr || s.parameter == nullptr) return false;
  int pages = 0;
  if (s.property->propGetInt(host->host, kOfxParamHostPropMaxPages, 0, &pages) == kOfxStatOK) {
    s.maxPages = pages;
  }
  return true;
}

void unloadSuites() {
  OfxHost* host = suites().host;
  suites() = HostSuites{};
  suites().host = host;  // setHost is not called again before the next Load
}

}  // namespace crackfx::ofx
