// The message suite, versions 1 and 2. Messages go to the HostUi; errors are also kept on the
// instance so that a failing action can say why. A background host answers questions "no".
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <string>

#include "ofx/effect.h"
#include "ofx/host.h"
#include "ofx/instance.h"
#include "ofx/plugin.h"
#include "ofx/suites.h"

namespace crackfx::host {
namespace {

std::string format(const char* fmt, std::va_list args) {
  if (!fmt) return "";
  std::va_list copy;
  va_copy(copy, args);
  int n = std::vsnprintf(nullptr, 0, fmt, copy);
  va_end(copy);
  if (n <= 0) return "";
  std::string out(std::size_t(n) + 1, '\0');
  std::vsnprintf(out.data(), out.size(), fmt, args);
  out.resize(std::size_t(n));
  return out;
}

std::string sourceOf(Effect* effect) {
  return effect && effect->plugin() ? effect->plugin()->id() : "plug-in";
}

OfxStatus deliver(void* handle, const char* type, const std::string& text) {
  HostRuntime* host = HostRuntime::current();
  if (!host || !type) return kOfxStatFailed;
  Effect* effect = Effect::fromHandle(handle);
  bool error = std::strcmp(type, kOfxMessageError) == 0 || std::strcmp(type, kOfxMessageFatal) == 0;
  if (error) {  // shown with the action's result (Instance::flushMessages, Plugin::describe)
    if (effect && effect->asInstance()) {
      effect->asInstance()->postMessage(type, text);
    } else {
      host->noteError(text);
    }
  } else {
    host->ui().message(sourceOf(effect), type, text);
  }
  if (std::strcmp(type, kOfxMessageQuestion) == 0) return kOfxStatReplyNo;
  return kOfxStatOK;
}

OfxStatus message(void* handle, const char* type, const char* id, const char* fmt, ...) {
  std::va_list args;
  va_start(args, fmt);
  std::string text = format(fmt, args);
  va_end(args);
  return deliver(handle, type, text);
}

OfxStatus setPersistentMessage(void* handle, const char* type, const char* id, const char* fmt,
                               ...) {
  Effect* effect = Effect::fromHandle(handle);
  if (!effect || !effect->asInstance() || !type) return kOfxStatErrBadHandle;
  std::va_list args;
  va_start(args, fmt);
  std::string text = format(fmt, args);
  va_end(args);
  effect->asInstance()->setPersistentMessage(type, text);
  return kOfxStatOK;
}

OfxStatus clearPersistentMessage(void* handle) {
  Effect* effect = Effect::fromHandle(handle);
  if (!effect || !effect->asInstance()) return kOfxStatErrBadHandle;
  effect->asInstance()->clearPersistentMessage();
  return kOfxStatOK;
}

const OfxMessageSuiteV1 kSuiteV1 = {message};
const OfxMessageSuiteV2 kSuiteV2 = {message, setPersistentMessage, clearPersistentMessage};

}  // namespace

const OfxMessageSuiteV1* messageSuiteV1() {
  return &kSuiteV1;
}
const OfxMessageSuiteV2* messageSuiteV2() {
  return &kSuiteV2;
}

}  // namespace crackfx::host
