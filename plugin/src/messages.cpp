#include "messages.h"

#include "suites.h"

namespace crackfx::ofx {

namespace {

void post(OfxImageEffectHandle instance, const char* type, const std::string& text) {
  const HostSuites& s = suites();
  // The text is an argument, never the format: it may contain '%'.
  if (s.messageV2 != nullptr && instance != nullptr) {
    s.messageV2->setPersistentMessage(instance, type, "", "%s", text.c_str());
  } else if (s.messageV1 != nullptr) {
    s.messageV1->message(instance, type, "", "%s", text.c_str());
  }
}

}  // namespace

void postError(OfxImageEffectHandle instance, const std::string& text) {
  post(instance, kOfxMessageError, text);
}

void postWarning(OfxImageEffectHandle instance, const std::string& text) {
  post(instance, kOfxMessageWarning, text);
}

void postMessage(OfxImageEffectHandle instance, const std::string& text) {
  const HostSuites& s = suites();
  if (s.messageV1 != nullptr)
    s.messageV1->message(instance, kOfxMessageMessage, "", "%s", text.c_str());
}

void postLog(OfxImageEffectHandle instance, const std::string& text) {
  const HostSuites& s = suites();
  if (s.messageV1 != nullptr)
    s.messageV1->message(instance, kOfxMessageLog, "", "%s", text.c_str());
}

bool persistentMessages() {
  return suites().messageV2 != nullptr;
}

void clearMessage(OfxImageEffectHandle instance) {
  const HostSuites& s = suites();
  if (s.messageV2 != nullptr && instance != nullptr) s.messageV2->clearPersistentMessage(instance);
}

}  // namespace crackfx::ofx
