// OFX property sets: named, typed, multi-valued properties behind every OfxPropertySetHandle
// (host, descriptors, instances, clips, images, action arguments). The C property suite
// (property_suite.cpp) calls the typed get/set below; host code uses the same calls.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "ofxCore.h"

namespace crackfx::host {

enum class PropType { Pointer, String, Double, Int };
const char* propTypeName(PropType type);

// Property values as the C API sees them.
struct PropValues {
  std::vector<void*> pointers;
  std::vector<std::string> strings;
  std::vector<double> doubles;
  std::vector<int> ints;
};

class PropertySet {
 public:
  // `what` names the set in debug messages ("clip Source", "render arguments").
  explicit PropertySet(std::string what = "properties");
  PropertySet(const PropertySet& other) = default;
  PropertySet& operator=(const PropertySet& other) = default;
  // Not virtual: a handle is checked by reading its tag, which must not depend on a vtable.
  ~PropertySet();

  OfxPropertySetHandle handle() { return reinterpret_cast<OfxPropertySetHandle>(this); }
  // The set behind a handle, or nullptr for null or foreign pointers.
  static PropertySet* fromHandle(OfxPropertySetHandle handle);

  const std::string& what() const { return what_; }
  void setWhat(std::string what) { what_ = std::move(what); }

  // Definitions (host side). `dimension` 0 means variable (starts empty unless defaults are
  // given); a fixed dimension N always holds N values, initially the defaults (or zeros).
  // Redefining a property replaces it.
  void defineString(const std::string& name, int dimension, std::vector<std::string> defaults = {});
  void defineInt(const std::string& name, int dimension, std::vector<int> defaults = {});
  void defineDouble(const std::string& name, int dimension, std::vector<double> defaults = {});
  void definePointer(const std::string& name, int dimension = 1);
  bool has(const std::string& name) const { return props_.count(name) != 0; }
  void remove(const std::string& name) { props_.erase(name); }

  // The C API contract: kOfxStatOK, kOfxStatErrUnknown (no such property), kOfxStatErrValue
  // (wrong type), kOfxStatErrBadIndex (index outside the values). Int and double properties
  // take and give either number type: an int as the exact double, a double as the nearest int
  // (kOfxStatErrValue when there is none: NaN, infinite or outside the int range).
  OfxStatus setPointer(const char* name, int index, void* value);
  OfxStatus setString(const char* name, int index, const char* value);
  OfxStatus setDouble(const char* name, int index, double value);
  OfxStatus setInt(const char* name, int index, int value);
  OfxStatus getPointer(const char* name, int index, void** value) const;
  OfxStatus getString(const char* name, int index, char** value) const;
  OfxStatus getDouble(const char* name, int index, double* value) const;
  OfxStatus getInt(const char* name, int index, int* value) const;
  OfxStatus reset(const char* name);
  OfxStatus dimension(const char* name, int* count) const;

  // Host-side conveniences: set the whole value list (defining the property if absent), or
  // read one value with a fallback for absent properties.
  void set(const std::string& name, const std::string& value) { setStrings(name, {value}); }
  void set(const std::string& name, int value) { setInts(name, {value}); }
  void set(const std::string& name, double value) { setDoubles(name, {value}); }
  void setStrings(const std::string& name, std::vector<std::string> values);
  void setInts(const std::string& name, std::vector<int> values);
  void setDoubles(const std::string& name, std::vector<double> values);
  void setPointerValue(const std::string& name, void* value);
  std::string stringAt(const std::string& name, int index = 0, std::string fallback = "") const;
  int intAt(const std::string& name, int index = 0, int fallback = 0) const;
  double doubleAt(const std::string& name, int index = 0, double fallback = 0.0) const;
  void* pointerAt(const std::string& name, int index = 0) const;
  std::vector<std::string> strings(const std::string& name) const;
  std::vector<int> ints(const std::string& name) const;
  std::vector<double> doubles(const std::string& name) const;
  int count(const std::string& name) const;  // 0 when absent

  // Every property name, sorted (for describe output and tests).
  std::vector<std::string> names() const;

 private:
  struct Property {
    PropType type = PropType::Int;
    int dimension = 0;  // 0: variable
    PropValues values;
    PropValues defaults;
  };

  template <typename T>
  OfxStatus setValue(const char* name, PropType type, int index, T value);
  template <typename T>
  OfxStatus getValue(const char* name, PropType type, int index, T* value) const;
  Property* find(const char* name);
  const Property* find(const char* name) const;
  void define(const std::string& name, PropType type, int dimension, PropValues defaults);

  static constexpr std::uint32_t kMagic = 0x0f5e7a11;
  std::uint32_t magic_ = kMagic;
  std::string what_;
  std::map<std::string, Property> props_;
};

}  // namespace crackfx::host
