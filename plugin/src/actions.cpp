#include "actions.h"

#include <cstring>
#include <mutex>

#include "bake.h"
#include "crackfx/effect.h"
#include "describe.h"
#include "instance.h"
#include "render.h"
#include "suites.h"

namespace crackfx::ofx {

namespace {

bool is(const char* action, const char* name) {
  return std::strcmp(action, name) == 0;
}

// Actions on a live instance.
OfxStatus instanceAction(const char* action, OfxImageEffectHandle effect, const Properties& in,
                         const Properties& out) {
  const std::shared_ptr<Instance> held = instanceOf(effect);  // to the action's end
  if (held == nullptr) return kOfxStatErrBadHandle;
  Instance* instance = held.get();
  if (is(action, kOfxImageEffectActionRender)) return render(*instance, in);
  if (is(action, kOfxImageEffectActionGetRegionOfDefinition)) {
    return getRegionOfDefinition(*instance, in, out);
  }
  if (is(action, kOfxImageEffectActionGetRegionsOfInterest)) {
    return getRegionsOfInterest(*instance, in, out);
  }
  if (is(action, kOfxImageEffectActionGetClipPreferences)) {
    return getClipPreferences(*instance, out);
  }
  if (is(action, kOfxActionPurgeCaches)) {
    instance->outputs.clear();
    purgeCaches();
    return kOfxStatOK;
  }
  if (is(action, kOfxActionInstanceChanged)) return instanceChanged(*instance, in);
  // Every frame is independent of the others: a sequence checks that its frames fit, and its
  // range lets the simulation run ahead while the frames before the release render.
  if (is(action, kOfxImageEffectActionBeginSequenceRender)) {
    return beginSequenceRender(*instance, in);
  }
  if (is(action, kOfxImageEffectActionEndSequenceRender)) return endSequenceRender(*instance, in);
  // IsIdentity is not answered, so the host always renders: core does not promise any frame
  // equals its input. Unknown actions: the host's default.
  return kOfxStatReplyDefault;
}

// Describe and DescribeInContext may answer only OK, MissingHostFeature, Memory, Failed or
// Fatal: an error status of the host's suites inside them (a clip it cannot define, a property
// set it does not give) becomes Failed.
OfxStatus describeAnswer(OfxStatus s) {
  switch (s) {
    case kOfxStatOK:
    case kOfxStatErrMissingHostFeature:
    case kOfxStatErrMemory:
    case kOfxStatFailed:
    case kOfxStatErrFatal:
      return s;
    default:
      return kOfxStatFailed;
  }
}

// A host may load the binary more than once (one file reached through two bundles' paths, or
// loaded again while loaded): its loads are counted, and only the last Unload frees the
// instances and forgets the suites; the suites are fetched at its first Load, so that render
// threads never see them change. A Load after setHost gave another host starts afresh.
struct Loads {
  std::mutex mutex;
  int count = 0;
  const OfxHost* host = nullptr;  // the host the suites came from
};

Loads& loads() {
  static Loads l;
  return l;
}

OfxStatus load() {
  Loads& l = loads();
  std::lock_guard<std::mutex> lock(l.mutex);
  if (l.count > 0 && l.host == suites().host) {
    ++l.count;
    return kOfxStatOK;
  }
  l.count = 0;
  if (!loadSuites()) return kOfxStatFailed;
  l.host = suites().host;
  l.count = 1;
  return kOfxStatOK;
}

OfxStatus unload() {
  Loads& l = loads();
  std::lock_guard<std::mutex> lock(l.mutex);
  if (l.count > 1) {
    --l.count;
    return kOfxStatOK;
  }
  l.count = 0;
  destroyAllInstances();
  unloadSuites();
  return kOfxStatOK;
}

}  // namespace

OfxStatus dispatchAction(const char* action, const void* handle, OfxPropertySetHandle inArgs,
                         OfxPropertySetHandle outArgs) {
  if (action == nullptr) return kOfxStatErrUnknown;
  if (is(action, kOfxActionLoad)) return load();
  if (is(action, kOfxActionUnload)) return unload();
  if (suites().property == nullptr) return kOfxStatFailed;  // not loaded, or Load failed
  auto* effect = static_cast<OfxImageEffectHandle>(const_cast<void*>(handle));
  if (is(action, kOfxActionDescribe)) return describeAnswer(describe(effect));
  if (is(action, kOfxImageEffectActionDescribeInContext)) {
    return describeAnswer(describeInContext(effect, Properties(inArgs)));
  }
  if (is(action, kOfxActionCreateInstance)) return createInstance(effect);
  if (is(action, kOfxActionDestroyInstance)) return destroyInstance(effect);
  if (effect == nullptr) return kOfxStatReplyDefault;  // an action of no object we know
  return instanceAction(action, effect, Properties(inArgs), Properties(outArgs));
}

}  // namespace crackfx::ofx
