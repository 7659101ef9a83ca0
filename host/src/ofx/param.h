// OFX parameters and parameter sets: the objects behind OfxParamHandle and OfxParamSetHandle.
// A descriptor parameter holds properties only; an instance parameter also holds its value,
// static or keyframed (animation.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ofx/animation.h"
#include "ofx/property_set.h"
#include "ofxParam.h"

namespace crackfx::host {

enum class ValueKind { None, Int, Double, Text };

// The shape of a parameter type's value; `known` false for types the host does not provide.
struct ParamTypeInfo {
  bool known = false;
  ValueKind kind = ValueKind::None;
  int components = 0;
};
ParamTypeInfo paramTypeInfo(const std::string& type);

class Param {
 public:
  Param(std::string type, std::string name);
  Param(const Param& descriptor, bool instance);  // an instance copies its descriptor

  OfxParamHandle handle() { return reinterpret_cast<OfxParamHandle>(this); }
  static Param* fromHandle(OfxParamHandle handle);

  const std::string& type() const { return type_; }
  const std::string& name() const { return name_; }
  PropertySet& props() { return props_; }
  const PropertySet& props() const { return props_; }
  ParamTypeInfo info() const { return paramTypeInfo(type_); }
  Interpolation interpolation() const;
  bool isInstance() const { return instance_; }

  // The default as a value (kOfxParamPropDefault), after coordinate conversion.
  ParamValue defaultValue() const;
  // The value at `time`: the keys when there are any, else the static value.
  ParamValue valueAt(double time) const;
  // A reference that stays valid until the parameter changes (string values handed to C).
  const std::string& textAt(double time) const;

  void setStaticValue(ParamValue value);
  void setKey(double time, ParamValue value);
  AnimationCurve& curve() { return curve_; }
  const AnimationCurve& curve() const { return curve_; }
  // Keeps kOfxParamPropIsAnimating in step with the keys.
  void keysChanged();

  // The time paramGetValue and paramSetValue act at: the owning instance's current time.
  void setClock(const double* time) { clock_ = time; }
  double now() const { return clock_ ? *clock_ : 1.0; }

 private:
  static constexpr unsigned kMagic = 0x0f5e9a7a;
  unsigned magic_ = kMagic;
  std::string type_;
  std::string name_;
  bool instance_ = false;
  PropertySet props_;
  ParamValue static_;
  AnimationCurve curve_;
  const double* clock_ = nullptr;

 public:
  ~Param() { magic_ = 0; }
};

class ParamSet {
 public:
  ParamSet();
  ParamSet(const ParamSet& descriptor, bool instance);  // copies every parameter
  ~ParamSet() { magic_ = 0; }

  OfxParamSetHandle handle() { return reinterpret_cast<OfxParamSetHandle>(this); }
  static ParamSet* fromHandle(OfxParamSetHandle handle);

  PropertySet& props() { return props_; }
  // kOfxStatOK, kOfxStatErrExists (name taken), kOfxStatErrUnknown (unknown type).
  OfxStatus define(const std::string& type, const std::string& name, Param** param);
  Param* find(const std::string& name) const;
  // In definition order (the order describe output shows them).
  const std::vector<std::unique_ptr<Param>>& params() const { return params_; }
  // Adds every parameter of `other` that this set lacks (context descriptors inherit the
  // parameters defined in kOfxActionDescribe).
  void inherit(const ParamSet& other);

 private:
  static constexpr unsigned kMagic = 0x0f5e95e7;
  unsigned magic_ = kMagic;
  PropertySet props_;
  std::vector<std::unique_ptr<Param>> params_;
};

}  // namespace crackfx::host
