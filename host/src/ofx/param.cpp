#include "ofx/param.h"

#include <cfloat>
#include <climits>

#include "ofx/standard_props.h"

namespace crackfx::host {

ParamTypeInfo paramTypeInfo(const std::string& type) {
  struct Row {
    const char* type;
    ValueKind kind;
    int components;
  };
  static const Row rows[] = {
      {kOfxParamTypeInteger, ValueKind::Int, 1},     {kOfxParamTypeDouble, ValueKind::Double, 1},
      {kOfxParamTypeBoolean, ValueKind::Int, 1},     {kOfxParamTypeChoice, ValueKind::Int, 1},
      {kOfxParamTypeRGBA, ValueKind::Double, 4},     {kOfxParamTypeRGB, ValueKind::Double, 3},
      {kOfxParamTypeDouble2D, ValueKind::Double, 2}, {kOfxParamTypeInteger2D, ValueKind::Int, 2},
      {kOfxParamTypeDouble3D, ValueKind::Double, 3}, {kOfxParamTypeInteger3D, ValueKind::Int, 3},
      {kOfxParamTypeString, ValueKind::Text, 1},     {kOfxParamTypeCustom, ValueKind::Text, 1},
      {kOfxParamTypeGroup, ValueKind::None, 0},      {kOfxParamTypePage, ValueKind::None, 0},
      {kOfxParamTypePushButton, ValueKind::None, 0},
  };
  for (const Row& row : rows) {
    if (type == row.type) return {true, row.kind, row.components};
  }
  return {};
}

Param::Param(std::string type, std::string name)
    : type_(std::move(type)), name_(std::move(name)), props_("parameter " + name_) {
  defineParamDescriptorProps(props_, type_, name_);
  static_ = defaultValue();
}

Param::Param(const Param& descriptor, bool instance)
    : type_(descriptor.type_),
      name_(descriptor.name_),
      instance_(instance),
      props_(descriptor.props_),
      static_(descriptor.defaultValue()) {
  if (instance) props_.set(kOfxPropType, std::string(kOfxTypeParameterInstance));
}

Param* Param::fromHandle(OfxParamHandle handle) {
  auto* param = reinterpret_cast<Param*>(handle);
  return param && param->magic_ == kMagic ? param : nullptr;
}

Interpolation Param::interpolation() const {
  if (type_ == kOfxParamTypeDouble || type_ == kOfxParamTypeDouble2D ||
      type_ == kOfxParamTypeDouble3D || type_ == kOfxParamTypeRGB || type_ == kOfxParamTypeRGBA) {
    return Interpolation::Linear;
  }
  if (type_ == kOfxParamTypeInteger || type_ == kOfxParamTypeInteger2D ||
      type_ == kOfxParamTypeInteger3D) {
    return Interpolation::LinearRounded;
  }
  return Interpolation::Step;  // booleans, choices, strings, custom
}

ParamValue Param::defaultValue() const {
  ParamValue value;
  ParamTypeInfo type = info();
  if (type.kind == ValueKind::Text) {
    value.text = props_.stringAt(kOfxParamPropDefault);
  } else if (type.kind == ValueKind::Int) {
    for (int v : props_.ints(kOfxParamPropDefault)) value.numbers.push_back(v);
  } else if (type.kind == ValueKind::Double) {
    value.numbers = props_.doubles(kOfxParamPropDefault);
  }
  if (type.kind != ValueKind::Text) value.numbers.resize(std::size_t(type.components), 0.0);
  return value;
}

ParamValue Param::valueAt(double time) const {
  return curve_.empty() ? static_ : curve_.valueAt(time, interpolation());
}

const std::string& Param::textAt(double time) const {
  return curve_.empty() ? static_.text : curve_.stepValueAt(time).text;
}

void Param::setStaticValue(ParamValue value) {
  static_ = std::move(value);
}

void Param::setKey(double time, ParamValue value) {
  curve_.setKey(time, std::move(value));
  keysChanged();
}

void Param::keysChanged() {
  if (props_.has(kOfxParamPropIsAnimating)) {
    props_.set(kOfxParamPropIsAnimating, curve_.empty() ? 0 : 1);
  }
}

ParamSet::ParamSet() : props_("parameter set") {
  props_.defineInt(kOfxPropParamSetNeedsSyncing, 1, {0});
}

ParamSet::ParamSet(const ParamSet& descriptor, bool instance) : props_(descriptor.props_) {
  for (const auto& param : descriptor.params_) {
    params_.push_back(std::make_unique<Param>(*param, instance));
  }
}

ParamSet* ParamSet::fromHandle(OfxParamSetHandle handle) {
  auto* set = reinterpret_cast<ParamSet*>(handle);
  return set && set->magic_ == kMagic ? set : nullptr;
}

OfxStatus ParamSet::define(const std::string& type, const std::string& name, Param** param) {
  if (find(name)) return kOfxStatErrExists;
  if (!paramTypeInfo(type).known) return kOfxStatErrUnknown;
  params_.push_back(std::make_unique<Param>(type, name));
  *param = params_.back().get();
  return kOfxStatOK;
}

Param* ParamSet::find(const std::string& name) const {
  for (const auto& param : params_) {
    if (param->name() == name) return param.get();
  }
  return nullptr;
}

void ParamSet::inherit(const ParamSet& other) {
  for (const auto& param : other.params_) {
    if (!find(param->name())) params_.push_back(std::make_unique<Param>(*param, false));
  }
}

}  // namespace crackfx::host
