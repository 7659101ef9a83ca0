// The property suite: C entry points over PropertySet.
#include "ofx/property_set.h"
#include "ofx/suites.h"

namespace crackfx::host {
namespace {

template <typename Fn>
OfxStatus with(OfxPropertySetHandle handle, Fn fn) {
  PropertySet* set = PropertySet::fromHandle(handle);
  return set ? fn(*set) : kOfxStatErrBadHandle;
}

OfxStatus propSetPointer(OfxPropertySetHandle h, const char* p, int i, void* v) {
  return with(h, [&](PropertySet& s) { return s.setPointer(p, i, v); });
}
OfxStatus propSetString(OfxPropertySetHandle h, const char* p, int i, const char* v) {
  return with(h, [&](PropertySet& s) { return s.setString(p, i, v); });
}
OfxStatus propSetDouble(OfxPropertySetHandle h, const char* p, int i, double v) {
  return with(h, [&](PropertySet& s) { return s.setDouble(p, i, v); });
}
OfxStatus propSetInt(OfxPropertySetHandle h, const char* p, int i, int v) {
  return with(h, [&](PropertySet& s) { return s.setInt(p, i, v); });
}

// The N forms set or get elements 0..count-1 one by one: the first failure is the answer.
template <typename T, typename Fn>
OfxStatus forEach(int count, const T* values, Fn fn) {
  if (count < 0 || (count > 0 && !values)) return kOfxStatErrBadIndex;
  for (int i = 0; i < count; ++i) {
    OfxStatus status = fn(i, values[i]);
    if (status != kOfxStatOK) return status;
  }
  return kOfxStatOK;
}

OfxStatus propSetPointerN(OfxPropertySetHandle h, const char* p, int n, void* const* v) {
  return with(h, [&](PropertySet& s) {
    return forEach(n, v, [&](int i, void* x) { return s.setPointer(p, i, x); });
  });
}
OfxStatus propSetStringN(OfxPropertySetHandle h, const char* p, int n, const char* const* v) {
  return with(h, [&](PropertySet& s) {
    return forEach(n, v, [&](int i, const char* x) { return s.setString(p, i, x); });
  });
}
OfxStatus propSetDoubleN(OfxPropertySetHandle h, const char* p, int n, const double* v) {
  return with(h, [&](PropertySet& s) {
    return forEach(n, v, [&](int i, double x) { return s.setDouble(p, i, x); });
  });
}
OfxStatus propSetIntN(OfxPropertySetHandle h, const char* p, int n, const int* v) {
  return with(h, [&](PropertySet& s) {
    return forEach(n, v, [&](int i, int x) { return s.setInt(p, i, x); });
  });
}

OfxStatus propGetPointer(OfxPropertySetHandle h, const char* p, int i, void** v) {
  if (!v) return kOfxStatErrBadHandle;
  return with(h, [&](PropertySet& s) { return s.getPointer(p, i, v); });
}
OfxStatus propGetString(OfxPropertySetHandle h, const char* p, int i, char** v) {
  if (!v) return kOfxStatErrBadHandle;
  return with(h, [&](PropertySet& s) { return s.getString(p, i, v); });
}
OfxStatus propGetDouble(OfxPropertySetHandle h, const char* p, int i, double* v) {
  if (!v) return kOfxStatErrBadHandle;
  return with(h, [&](PropertySet& s) { return s.getDouble(p, i, v); });
}
OfxStatus propGetInt(OfxPropertySetHandle h, const char* p, int i, int* v) {
  if (!v) return kOfxStatErrBadHandle;
  return with(h, [&](PropertySet& s) { return s.getInt(p, i, v); });
}

template <typename T, typename Fn>
OfxStatus getEach(int count, T* values, Fn fn) {
  if (count < 0 || (count > 0 && !values)) return kOfxStatErrBadIndex;
  for (int i = 0; i < count; ++i) {
    OfxStatus status = fn(i, &values[i]);
    if (status != kOfxStatOK) return status;
  }
  return kOfxStatOK;
}

OfxStatus propGetPointerN(OfxPropertySetHandle h, const char* p, int n, void** v) {
  return with(h, [&](PropertySet& s) {
    return getEach(n, v, [&](int i, void** x) { return s.getPointer(p, i, x); });
  });
}
OfxStatus propGetStringN(OfxPropertySetHandle h, const char* p, int n, char** v) {
  return with(h, [&](PropertySet& s) {
    return getEach(n, v, [&](int i, char** x) { return s.getString(p, i, x); });
  });
}
OfxStatus propGetDoubleN(OfxPropertySetHandle h, const char* p, int n, double* v) {
  return with(h, [&](PropertySet& s) {
    return getEach(n, v, [&](int i, double* x) { return s.getDouble(p, i, x); });
  });
}
OfxStatus propGetIntN(OfxPropertySetHandle h, const char* p, int n, int* v) {
  return with(h, [&](PropertySet& s) {
    return getEach(n, v, [&](int i, int* x) { return s.getInt(p, i, x); });
  });
}

OfxStatus propReset(OfxPropertySetHandle h, const char* p) {
  return with(h, [&](PropertySet& s) { return s.reset(p); });
}
OfxStatus propGetDimension(OfxPropertySetHandle h, const char* p, int* count) {
  if (!count) return kOfxStatErrBadHandle;
  return with(h, [&](PropertySet& s) { return s.dimension(p, count); });
}

const OfxPropertySuiteV1 kSuite = {
    propSetPointer, propSetString,  propSetDouble,    propSetInt,     propSetPointerN,
    propSetStringN, propSetDoubleN, propSetIntN,      propGetPointer, propGetString,
    propGetDouble,  propGetInt,     propGetPointerN,  propGetStringN, propGetDoubleN,
    propGetIntN,    propReset,      propGetDimension,
};

}  // namespace

const OfxPropertySuiteV1* propertySuiteV1() {
  return &kSuite;
}

}  // namespace crackfx::host
