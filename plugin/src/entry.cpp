// The two symbols CrackFX.ofx exports, and the barrier that keeps C++ exceptions out of the
// host: whatever happens inside an action comes back as an OfxStatus.
#include <exception>
#include <new>
#include <string>

#include "actions.h"
#include "messages.h"
#include "ofxImageEffect.h"
#include "plugin_info.h"
#include "suites.h"

namespace {

using namespace crackfx::ofx;

void setHost(OfxHost* host) {
  suites().host = host;
}

// Tells the user about an unexpected failure, when there is an effect to attach it to.
void reportException(const char* action, const void* handle, const char* what) {
  if (suites().property == nullptr) return;
  auto* effect = static_cast<OfxImageEffectHandle>(const_cast<void*>(handle));
  const bool hasInstance = handle != nullptr && std::string(action) != kOfxActionDescribe &&
                           std::string(action) != kOfxImageEffectActionDescribeInContext;
  postError(hasInstance ? effect : nullptr,
            std::string(kPluginLabel) + ": internal error in " + action + ": " + what);
}

OfxStatus mainEntry(const char* action, const void* handle, OfxPropertySetHandle inArgs,
                    OfxPropertySetHandle outArgs) {
  try {
    return dispatchAction(action, handle, inArgs, outArgs);
  } catch (const std::bad_alloc&) {
    return kOfxStatErrMemory;
  } catch (const std::exception& e) {
    try {
      reportException(action, handle, e.what());
    } catch (...) {
    }
    return kOfxStatFailed;
  } catch (...) {
    try {
      reportException(action, handle, "unknown exception");
    } catch (...) {
    }
    return kOfxStatFailed;
  }
}

OfxPlugin gPlugin = {kOfxImageEffectPluginApi,
                     kOfxImageEffectPluginApiVersion,
                     kPluginIdentifier,
                     kPluginVersionMajor,
                     kPluginVersionMinor,
                     setHost,
                     mainEntry};

}  // namespace

extern "C" {

OfxExport int OfxGetNumberOfPlugins(void) {
  return 1;
}

OfxExport OfxPlugin* OfxGetPlugin(int nth) {
  return nth == 0 ? &gPlugin : nullptr;
}
}
