#include "ofx/effect.h"

#include <algorithm>

#include "ofx/plugin.h"
#include "ofx/standard_props.h"

namespace crackfx::host {
namespace {
const char* const kContexts[] = {kOfxImageEffectContextFilter,    kOfxImageEffectContextGeneral,
                                 kOfxImageEffectContextGenerator, kOfxImageEffectContextTransition,
                                 kOfxImageEffectContextRetimer,   kOfxImageEffectContextPaint};
constexpr const char* kContextPrefix = "OfxImageEffectContext";
}  // namespace

std::string contextLabel(const std::string& context) {
  std::string prefix = kContextPrefix;
  return context.compare(0, prefix.size(), prefix) == 0 ? context.substr(prefix.size()) : context;
}

std::string contextFromLabel(const std::string& label) {
  std::string lower = label;
  std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
  for (const char* context : kContexts) {
    std::string name = contextLabel(context);
    std::transform(name.begin(), name.end(), name.begin(), ::tolower);
    if (lower == name || label == context) return context;
  }
  return "";
}

Effect::Effect(Plugin* plugin, const Effect* base)
    : plugin_(plugin), props_("effect descriptor"), params_(std::make_unique<ParamSet>()) {
  if (base) {
    props_ = base->props_;
    params_->inherit(*base->params_);
  } else {
    defineEffectDescriptorProps(props_, plugin ? plugin->bundlePath() : "");
  }
}

Effect::Effect(Plugin* plugin, const Effect& descriptor, bool instance)
    : plugin_(plugin),
      props_(descriptor.props_),
      params_(std::make_unique<ParamSet>(*descriptor.params_, instance)),
      context_(descriptor.context_) {
  props_.setWhat("effect instance");
}

Effect::~Effect() {
  magic_ = 0;
}

Effect* Effect::fromHandle(OfxImageEffectHandle handle) {
  auto* effect = reinterpret_cast<Effect*>(handle);
  return effect && effect->magic_ == kMagic ? effect : nullptr;
}

void Effect::setContext(const std::string& context) {
  context_ = context;
}

Clip* Effect::clip(const std::string& name) const {
  for (const auto& clip : clips_) {
    if (clip->name() == name) return clip.get();
  }
  return nullptr;
}

OfxStatus Effect::defineClip(const std::string& name, Clip** clip) {
  if (this->clip(name)) return kOfxStatErrExists;
  clips_.push_back(std::make_unique<Clip>(this, name));
  *clip = clips_.back().get();
  return kOfxStatOK;
}

bool Effect::supportsTiles() const {
  if (props_.intAt(kOfxImageEffectPropSupportsTiles, 0, 1) == 0) return false;
  for (const auto& clip : clips_) {
    if (clip->props().intAt(kOfxImageEffectPropSupportsTiles, 0, 1) == 0) return false;
  }
  return true;
}

bool Effect::supportsMultipleClipDepths() const {
  return props_.intAt(kOfxImageEffectPropSupportsMultipleClipDepths) != 0;
}

std::vector<std::string> Effect::supportedPixelDepths() const {
  return props_.strings(kOfxImageEffectPropSupportedPixelDepths);
}

}  // namespace crackfx::host
