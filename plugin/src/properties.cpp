#include "properties.h"

#include "suites.h"

namespace crackfx::ofx {

namespace {
const OfxPropertySuiteV1& prop() {
  return *suites().property;
}
}  // namespace

OfxStatus Properties::set(const char* name, const char* value, int index) const {
  return prop().propSetString(handle_, name, index, value);
}
OfxStatus Properties::set(const char* name, int value, int index) const {
  return prop().propSetInt(handle_, name, index, value);
}
OfxStatus Properties::set(const char* name, double value, int index) const {
  return prop().propSetDouble(handle_, name, index, value);
}
OfxStatus Properties::set(const char* name, void* value, int index) const {
  return prop().propSetPointer(handle_, name, index, value);
}

OfxStatus Properties::setStrings(const char* name,
                                 std::initializer_list<const char*> values) const {
  int index = 0;
  for (const char* value : values) {
    if (OfxStatus s = set(name, value, index++); s != kOfxStatOK) return s;
  }
  return kOfxStatOK;
}

OfxStatus Properties::setDoubles(const char* name, const double* values, int count) const {
  return prop().propSetDoubleN(handle_, name, count, values);
}
OfxStatus Properties::setInts(const char* name, const int* values, int count) const {
  return prop().propSetIntN(handle_, name, count, values);
}

std::string Properties::getString(const char* name, const char* fallback, int index) const {
  char* value = nullptr;
  if (prop().propGetString(handle_, name, index, &value) != kOfxStatOK || value == nullptr) {
    return fallback;
  }
  return value;
}

int Properties::getInt(const char* name, int fallback, int index) const {
  int value = fallback;
  return prop().propGetInt(handle_, name, index, &value) == kOfxStatOK ? value : fallback;
}

double Properties::getDouble(const char* name, double fallback, int index) const {
  double value = fallback;
  return prop().propGetDouble(handle_, name, index, &value) == kOfxStatOK ? value : fallback;
}

void* Properties::getPointer(const char* name, int index) const {
  void* value = nullptr;
  return prop().propGetPointer(handle_, name, index, &value) == kOfxStatOK ? value : nullptr;
}

bool Properties::getDoubles(const char* name, double* values, int count) const {
  return prop().propGetDoubleN(handle_, name, count, values) == kOfxStatOK;
}
bool Properties::getInts(const char* name, int* values, int count) const {
  return prop().propGetIntN(handle_, name, count, values) == kOfxStatOK;
}

}  // namespace crackfx::ofx
