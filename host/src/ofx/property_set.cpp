#include "ofx/property_set.h"

#include <climits>
#include <cmath>

#include "ofx/debug.h"

namespace crackfx::host {
namespace {

template <typename T>
std::vector<T>& valuesOf(PropValues& v);
template <>
std::vector<void*>& valuesOf<void*>(PropValues& v) {
  return v.pointers;
}
template <>
std::vector<std::string>& valuesOf<std::string>(PropValues& v) {
  return v.strings;
}
template <>
std::vector<double>& valuesOf<double>(PropValues& v) {
  return v.doubles;
}
template <>
std::vector<int>& valuesOf<int>(PropValues& v) {
  return v.ints;
}

template <typename T>
const std::vector<T>& valuesOf(const PropValues& v) {
  return valuesOf<T>(const_cast<PropValues&>(v));
}

std::size_t sizeOf(const PropValues& v, PropType type) {
  switch (type) {
    case PropType::Pointer:
      return v.pointers.size();
    case PropType::String:
      return v.strings.size();
    case PropType::Double:
      return v.doubles.size();
    case PropType::Int:
      return v.ints.size();
  }
  return 0;
}

void resizeTo(PropValues& v, PropType type, std::size_t n) {
  switch (type) {
    case PropType::Pointer:
      v.pointers.resize(n, nullptr);
      break;
    case PropType::String:
      v.strings.resize(n);
      break;
    case PropType::Double:
      v.doubles.resize(n, 0.0);
      break;
    case PropType::Int:
      v.ints.resize(n, 0);
      break;
  }
}

// The nearest int to `v`; false when there is none (not a number, or outside the int range).
bool nearestInt(double v, int* out) {
  if (!std::isfinite(v) || v <= double(INT_MIN) - 0.5 || v >= double(INT_MAX) + 0.5) return false;
  *out = int(std::lround(v));
  return true;
}

}  // namespace

const char* propTypeName(PropType type) {
  switch (type) {
    case PropType::Pointer:
      return "pointer";
    case PropType::String:
      return "string";
    case PropType::Double:
      return "double";
    case PropType::Int:
      return "int";
  }
  return "?";
}

PropertySet::PropertySet(std::string what) : what_(std::move(what)) {}
PropertySet::~PropertySet() {
  magic_ = 0;
}

PropertySet* PropertySet::fromHandle(OfxPropertySetHandle handle) {
  auto* set = reinterpret_cast<PropertySet*>(handle);
  if (!set || set->magic_ != kMagic) return nullptr;
  return set;
}

PropertySet::Property* PropertySet::find(const char* name) {
  if (!name) return nullptr;
  auto it = props_.find(name);
  return it == props_.end() ? nullptr : &it->second;
}

const PropertySet::Property* PropertySet::find(const char* name) const {
  return const_cast<PropertySet*>(this)->find(name);
}

void PropertySet::define(const std::string& name, PropType type, int dimension,
                         PropValues defaults) {
  Property p;
  p.type = type;
  p.dimension = dimension;
  if (dimension > 0) resizeTo(defaults, type, std::size_t(dimension));
  p.defaults = defaults;
  p.values = std::move(defaults);
  props_[name] = std::move(p);
}

void PropertySet::defineString(const std::string& name, int dimension,
                               std::vector<std::string> defaults) {
  PropValues v;
  v.strings = std::move(defaults);
  define(name, PropType::String, dimension, std::move(v));
}
void PropertySet::defineInt(const std::string& name, int dimension, std::vector<int> defaults) {
  PropValues v;
  v.ints = std::move(defaults);
  define(name, PropType::Int, dimension, std::move(v));
}
void PropertySet::defineDouble(const std::string& name, int dimension,
                               std::vector<double> defaults) {
  PropValues v;
  v.doubles = std::move(defaults);
  define(name, PropType::Double, dimension, std::move(v));
}
void PropertySet::definePointer(const std::string& name, int dimension) {
  define(name, PropType::Pointer, dimension, PropValues());
}

template <typename T>
OfxStatus PropertySet::setValue(const char* name, PropType type, int index, T value) {
  Property* p = find(name);
  if (!p) {
    debugLog("set of unknown property %s on %s", name ? name : "(null)", what_.c_str());
    return kOfxStatErrUnknown;
  }
  if (p->type != type) {
    debugLog("set of %s property %s on %s as %s", propTypeName(p->type), name, what_.c_str(),
             propTypeName(type));
    return kOfxStatErrValue;
  }
  auto& values = valuesOf<T>(p->values);
  if (index < 0 || (p->dimension > 0 && index >= p->dimension) ||
      (p->dimension == 0 && std::size_t(index) > values.size())) {
    return kOfxStatErrBadIndex;
  }
  if (std::size_t(index) == values.size()) values.resize(std::size_t(index) + 1);
  values[std::size_t(index)] = std::move(value);
  return kOfxStatOK;
}

template <typename T>
OfxStatus PropertySet::getValue(const char* name, PropType type, int index, T* value) const {
  const Property* p = find(name);
  if (!p) {
    debugLog("get of unknown property %s on %s", name ? name : "(null)", what_.c_str());
    return kOfxStatErrUnknown;
  }
  if (p->type != type) return kOfxStatErrValue;
  const auto& values = valuesOf<T>(p->values);
  if (index < 0 || std::size_t(index) >= values.size()) return kOfxStatErrBadIndex;
  *value = values[std::size_t(index)];
  return kOfxStatOK;
}

OfxStatus PropertySet::setPointer(const char* name, int index, void* value) {
  return setValue<void*>(name, PropType::Pointer, index, value);
}
OfxStatus PropertySet::setString(const char* name, int index, const char* value) {
  return setValue<std::string>(name, PropType::String, index, value ? value : "");
}
// Numbers cross between int and double properties the way hosts built on other libraries let
// them (plug-ins disagree with each other about a few types, e.g. the interact sizes): an int
// becomes the exact double, a double the nearest int when it has one.
OfxStatus PropertySet::setDouble(const char* name, int index, double value) {
  const Property* p = find(name);
  if (p && p->type == PropType::Int) {
    int converted = 0;
    if (!nearestInt(value, &converted)) return kOfxStatErrValue;
    debugLog("set of int property %s on %s as double", name, what_.c_str());
    return setValue<int>(name, PropType::Int, index, converted);
  }
  return setValue<double>(name, PropType::Double, index, value);
}
OfxStatus PropertySet::setInt(const char* name, int index, int value) {
  const Property* p = find(name);
  if (p && p->type == PropType::Double) {
    debugLog("set of double property %s on %s as int", name, what_.c_str());
    return setValue<double>(name, PropType::Double, index, double(value));
  }
  return setValue<int>(name, PropType::Int, index, value);
}
OfxStatus PropertySet::getPointer(const char* name, int index, void** value) const {
  return getValue<void*>(name, PropType::Pointer, index, value);
}
OfxStatus PropertySet::getString(const char* name, int index, char** value) const {
  const Property* p = find(name);
  if (!p) {
    debugLog("get of unknown property %s on %s", name ? name : "(null)", what_.c_str());
    return kOfxStatErrUnknown;
  }
  if (p->type != PropType::String) return kOfxStatErrValue;
  if (index < 0 || std::size_t(index) >= p->values.strings.size()) return kOfxStatErrBadIndex;
  // The string stays valid until the property changes (the C API contract).
  *value = const_cast<char*>(p->values.strings[std::size_t(index)].c_str());
  return kOfxStatOK;
}
OfxStatus PropertySet::getDouble(const char* name, int index, double* value) const {
  const Property* p = find(name);
  if (p && p->type == PropType::Int) {
    int v = 0;
    OfxStatus status = getValue<int>(name, PropType::Int, index, &v);
    if (status == kOfxStatOK) *value = double(v);
    return status;
  }
  return getValue<double>(name, PropType::Double, index, value);
}
OfxStatus PropertySet::getInt(const char* name, int index, int* value) const {
  const Property* p = find(name);
  if (p && p->type == PropType::Double) {
    double v = 0.0;
    OfxStatus status = getValue<double>(name, PropType::Double, index, &v);
    if (status != kOfxStatOK) return status;
    return nearestInt(v, value) ? kOfxStatOK : kOfxStatErrValue;
  }
  return getValue<int>(name, PropType::Int, index, value);
}

OfxStatus PropertySet::reset(const char* name) {
  Property* p = find(name);
  if (!p) return kOfxStatErrUnknown;
  p->values = p->defaults;
  return kOfxStatOK;
}

OfxStatus PropertySet::dimension(const char* name, int* count) const {
  const Property* p = find(name);
  if (!p) {
    debugLog("dimension of unknown property %s on %s", name ? name : "(null)", what_.c_str());
    return kOfxStatErrUnknown;
  }
  *count = int(sizeOf(p->values, p->type));
  return kOfxStatOK;
}

void PropertySet::setStrings(const std::string& name, std::vector<std::string> values) {
  Property* p = find(name.c_str());
  if (!p || p->type != PropType::String) {
    defineString(name, 0);
    p = find(name.c_str());
  }
  if (p->dimension > 0) values.resize(std::size_t(p->dimension));
  p->values.strings = std::move(values);
}
void PropertySet::setInts(const std::string& name, std::vector<int> values) {
  Property* p = find(name.c_str());
  if (!p || p->type != PropType::Int) {
    defineInt(name, 0);
    p = find(name.c_str());
  }
  if (p->dimension > 0) values.resize(std::size_t(p->dimension), 0);
  p->values.ints = std::move(values);
}
void PropertySet::setDoubles(const std::string& name, std::vector<double> values) {
  Property* p = find(name.c_str());
  if (!p || p->type != PropType::Double) {
    defineDouble(name, 0);
    p = find(name.c_str());
  }
  if (p->dimension > 0) values.resize(std::size_t(p->dimension), 0.0);
  p->values.doubles = std::move(values);
}
void PropertySet::setPointerValue(const std::string& name, void* value) {
  Property* p = find(name.c_str());
  if (!p || p->type != PropType::Pointer) {
    definePointer(name, 1);
    p = find(name.c_str());
  }
  p->values.pointers.assign(std::size_t(p->dimension > 0 ? p->dimension : 1), nullptr);
  p->values.pointers[0] = value;
}

std::string PropertySet::stringAt(const std::string& name, int index, std::string fallback) const {
  const Property* p = find(name.c_str());
  if (!p || p->type != PropType::String || index < 0 ||
      std::size_t(index) >= p->values.strings.size()) {
    return fallback;
  }
  return p->values.strings[std::size_t(index)];
}
int PropertySet::intAt(const std::string& name, int index, int fallback) const {
  const Property* p = find(name.c_str());
  if (!p || p->type != PropType::Int || index < 0 || std::size_t(index) >= p->values.ints.size()) {
    return fallback;
  }
  return p->values.ints[std::size_t(index)];
}
double PropertySet::doubleAt(const std::string& name, int index, double fallback) const {
  const Property* p = find(name.c_str());
  if (!p || p->type != PropType::Double || index < 0 ||
      std::size_t(index) >= p->values.doubles.size()) {
    return fallback;
  }
  return p->values.doubles[std::size_t(index)];
}
void* PropertySet::pointerAt(const std::string& name, int index) const {
  const Property* p = find(name.c_str());
  if (!p || p->type != PropType::Pointer || index < 0 ||
      std::size_t(index) >= p->values.pointers.size()) {
    return nullptr;
  }
  return p->values.pointers[std::size_t(index)];
}
std::vector<std::string> PropertySet::strings(const std::string& name) const {
  const Property* p = find(name.c_str());
  return p && p->type == PropType::String ? p->values.strings : std::vector<std::string>();
}
std::vector<int> PropertySet::ints(const std::string& name) const {
  const Property* p = find(name.c_str());
  return p && p->type == PropType::Int ? p->values.ints : std::vector<int>();
}
std::vector<double> PropertySet::doubles(const std::string& name) const {
  const Property* p = find(name.c_str());
  return p && p->type == PropType::Double ? p->values.doubles : std::vector<double>();
}
int PropertySet::count(const std::string& name) const {
  const Property* p = find(name.c_str());
  return p ? int(sizeOf(p->values, p->type)) : 0;
}

std::vector<std::string> PropertySet::names() const {
  std::vector<std::string> out;
  for (const auto& entry : props_) out.push_back(entry.first);
  return out;
}

}  // namespace crackfx::host
