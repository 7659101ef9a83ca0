// Image effects: the descriptors a plug-in fills in (kOfxActionDescribe, DescribeInContext)
// and the objects behind OfxImageEffectHandle. Instances live in instance.h.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ofx/clip.h"
#include "ofx/param.h"
#include "ofx/property_set.h"
#include "ofxImageEffect.h"

namespace crackfx::host {

class Instance;
class Plugin;

// "Filter" for kOfxImageEffectContextFilter (the context's name without the prefix).
std::string contextLabel(const std::string& context);
// The context constant for a label ("filter", "General"...); empty when unknown.
std::string contextFromLabel(const std::string& label);

class Effect {
 public:
  // A descriptor: the plug-in's (base == nullptr), or one per context copying `base`.
  Effect(Plugin* plugin, const Effect* base);
  virtual ~Effect();
  Effect(const Effect&) = delete;
  Effect& operator=(const Effect&) = delete;

  OfxImageEffectHandle handle() { return reinterpret_cast<OfxImageEffectHandle>(this); }
  static Effect* fromHandle(OfxImageEffectHandle handle);
  static Effect* fromHandle(const void* handle) {
    return fromHandle(reinterpret_cast<OfxImageEffectHandle>(const_cast<void*>(handle)));
  }

  Plugin* plugin() const { return plugin_; }
  PropertySet& props() { return props_; }
  const PropertySet& props() const { return props_; }
  ParamSet& params() { return *params_; }
  const ParamSet& params() const { return *params_; }
  const std::string& context() const { return context_; }
  void setContext(const std::string& context);

  // Clips in definition order.
  const std::vector<std::unique_ptr<Clip>>& clips() const { return clips_; }
  Clip* clip(const std::string& name) const;
  // kOfxStatOK, or kOfxStatErrExists when the name is taken.
  OfxStatus defineClip(const std::string& name, Clip** clip);

  virtual Instance* asInstance() { return nullptr; }

  // Effect-level capabilities read from the properties.
  bool supportsTiles() const;
  bool supportsMultipleClipDepths() const;
  std::vector<std::string> supportedPixelDepths() const;

 protected:
  Effect(Plugin* plugin, const Effect& descriptor, bool instance);  // for Instance

  std::vector<std::unique_ptr<Clip>> clips_;

 private:
  static constexpr unsigned kMagic = 0x0f5eeff3;
  unsigned magic_ = kMagic;
  Plugin* plugin_;
  PropertySet props_;
  std::unique_ptr<ParamSet> params_;
  std::string context_;
};

}  // namespace crackfx::host
