// A thin C++ face on an OFX property set: typed setters and getters with defaults, so action
// code reads as what it sets rather than as status plumbing.
#pragma once

#include <initializer_list>
#include <string>

#include "ofxCore.h"
#include "ofxProperty.h"

namespace crackfx::ofx {

class Properties {
 public:
  explicit Properties(OfxPropertySetHandle handle) : handle_(handle) {}
  OfxPropertySetHandle handle() const { return handle_; }

  // Setters return the host's status; most callers may ignore it (optional properties).
  OfxStatus set(const char* name, const char* value, int index = 0) const;
  OfxStatus set(const char* name, const std::string& value, int index = 0) const {
    return set(name, value.c_str(), index);
  }
  OfxStatus set(const char* name, int value, int index = 0) const;
  OfxStatus set(const char* name, double value, int index = 0) const;
  OfxStatus set(const char* name, void* value, int index = 0) const;
  OfxStatus setStrings(const char* name, std::initializer_list<const char*> values) const;
  OfxStatus setDoubles(const char* name, const double* values, int count) const;
  OfxStatus setInts(const char* name, const int* values, int count) const;

  // Getters return `fallback` when the property is missing or unreadable.
  std::string getString(const char* name, const char* fallback = "", int index = 0) const;
  int getInt(const char* name, int fallback = 0, int index = 0) const;
  double getDouble(const char* name, double fallback = 0.0, int index = 0) const;
  void* getPointer(const char* name, int index = 0) const;
  // False when the host does not have all `count` values.
  bool getDoubles(const char* name, double* values, int count) const;
  bool getInts(const char* name, int* values, int count) const;

 private:
  OfxPropertySetHandle handle_;
};

}  // namespace crackfx::ofx
