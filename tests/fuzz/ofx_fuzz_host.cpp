#include "ofx_fuzz_host.h"

#include <climits>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <limits>
#include <mutex>
#include <thread>

#include "ofxMessage.h"
#include "ofxMultiThread.h"
#include "ofxParam.h"
#include "ofxProgress.h"

namespace crackfx::fuzz {

int Property::size() const {
  switch (type) {
    case 'i':
      return int(ints.size());
    case 'd':
      return int(doubles.size());
    case 's':
      return int(strings.size());
    default:
      return int(pointers.size());
  }
}

Property intProperty(std::vector<int> values) {
  Property p;
  p.type = 'i';
  p.ints = std::move(values);
  return p;
}

Property doubleProperty(std::vector<double> values) {
  Property p;
  p.type = 'd';
  p.doubles = std::move(values);
  return p;
}

Property stringProperty(std::vector<std::string> values) {
  Property p;
  p.type = 's';
  p.strings = std::move(values);
  return p;
}

namespace {

FuzzHost* gHost = nullptr;

// Held through every suite call: a plug-in that renders on several threads at once calls the
// host from all of them (the host's state is then changed by one call at a time).
std::recursive_mutex& hostMutex() {
  static std::recursive_mutex mutex;
  return mutex;
}
struct HostLock {
  std::lock_guard<std::recursive_mutex> guard{hostMutex()};
};

// What one suite call answers, from one byte of the input.
enum class Fault { None, Status, Null, Short, Odd };

struct Answer {
  Fault kind = Fault::None;
  int which = 0;  // picks the status or the odd value
};

Answer answer() {
  const FuzzHost::Fault* f = FuzzHost::current().nextFault();
  if (f == nullptr) return {};
  return {Fault(1 + f->kind % 4), f->value};
}

OfxStatus errorStatus(int which) {
  static const OfxStatus statuses[] = {
      kOfxStatErrUnknown,   kOfxStatErrBadIndex, kOfxStatErrValue,       kOfxStatFailed,
      kOfxStatErrBadHandle, kOfxStatErrMemory,   kOfxStatErrUnsupported, kOfxStatErrFatal};
  return statuses[which % 8];
}

int oddInt(int which) {
  static const int values[] = {INT_MIN, INT_MAX, -1, 0, 1 << 30, -7, 2};
  if (which % 8 == 7) return int(0x9E3779B9u * unsigned(which));
  return values[which % 8];
}

double oddDouble(int which) {
  static const double values[] = {std::numeric_limits<double>::quiet_NaN(),
                                  std::numeric_limits<double>::infinity(),
                                  -std::numeric_limits<double>::infinity(),
                                  1e300,
                                  -1e300,
                                  0.0,
                                  -1.0,
                                  5e-324};
  return values[which % 8];
}

const char* oddString(int which) {
  switch (which % 4) {
    case 0:
      return nullptr;
    case 1:
      return "";
    case 2:
      return "\xff\xfe not a value";
    default:
      return FuzzHost::current().keep("odd text " + std::to_string(which));
  }
}

// ---- Property suite ------------------------------------------------------------------------

Property* findProperty(OfxPropertySetHandle handle, const char* name, const char* call) {
  PropertySet* set = FuzzHost::current().propertySet(handle, call);
  if (set == nullptr || name == nullptr) return nullptr;
  auto it = set->props.find(name);
  return it == set->props.end() ? nullptr : &it->second;
}

// Setting grows the property; a property keeps the type it was first set with.
Property* propertyToSet(OfxPropertySetHandle handle, const char* name, char type, int index,
                        OfxStatus& status, const char* call) {
  PropertySet* set = FuzzHost::current().propertySet(handle, call);
  if (set == nullptr || name == nullptr) {
    status = kOfxStatErrBadHandle;
    return nullptr;
  }
  if (index < 0 || index > 64) {
    status = kOfxStatErrBadIndex;
    return nullptr;
  }
  const Answer a = answer();
  if (a.kind != Fault::None) {
    status = errorStatus(a.which);
    return nullptr;
  }
  Property& p = set->props[name];
  if (p.size() == 0) p.type = type;
  if (p.type != type) {
    status = kOfxStatErrValue;
    return nullptr;
  }
  status = kOfxStatOK;
  return &p;
}

template <class T>
void putAt(std::vector<T>& values, int index, const T& value) {
  if (int(values.size()) <= index) values.resize(std::size_t(index) + 1);
  values[std::size_t(index)] = value;
}

OfxStatus propSetPointer(OfxPropertySetHandle h, const char* name, int index, void* value) {
  const HostLock lock;
  OfxStatus s;
  if (Property* p = propertyToSet(h, name, 'p', index, s, "propSetPointer")) {
    putAt(p->pointers, index, value);
  }
  return s;
}
OfxStatus propSetString(OfxPropertySetHandle h, const char* name, int index, const char* value) {
  const HostLock lock;
  if (value == nullptr) {
    FuzzHost::current().broken.push_back(std::string("propSetString of a null string: ") +
                                         (name ? name : "(null)"));
    return kOfxStatErrValue;
  }
  OfxStatus s;
  if (Property* p = propertyToSet(h, name, 's', index, s, "propSetString")) {
    putAt(p->strings, index, std::string(value));
  }
  return s;
}
OfxStatus propSetDouble(OfxPropertySetHandle h, const char* name, int index, double value) {
  const HostLock lock;
  OfxStatus s;
  if (Property* p = propertyToSet(h, name, 'd', index, s, "propSetDouble")) {
    putAt(p->doubles, index, value);
  }
  return s;
}
OfxStatus propSetInt(OfxPropertySetHandle h, const char* name, int index, int value) {
  const HostLock lock;
  OfxStatus s;
  if (Property* p = propertyToSet(h, name, 'i', index, s, "propSetInt")) {
    putAt(p->ints, index, value);
  }
  return s;
}
OfxStatus propSetPointerN(OfxPropertySetHandle h, const char* name, int count, void* const* v) {
  const HostLock lock;
  for (int i = 0; i < count; ++i) {
    if (OfxStatus s = propSetPointer(h, name, i, v[i]); s != kOfxStatOK) return s;
  }
  return kOfxStatOK;
}
OfxStatus propSetStringN(OfxPropertySetHandle h, const char* name, int count,
                         const char* const* v) {
  for (int i = 0; i < count; ++i) {
    if (OfxStatus s = propSetString(h, name, i, v[i]); s != kOfxStatOK) return s;
  }
  return kOfxStatOK;
}
OfxStatus propSetDoubleN(OfxPropertySetHandle h, const char* name, int count, const double* v) {
  const HostLock lock;
  for (int i = 0; i < count; ++i) {
    if (OfxStatus s = propSetDouble(h, name, i, v[i]); s != kOfxStatOK) return s;
  }
  return kOfxStatOK;
}
OfxStatus propSetIntN(OfxPropertySetHandle h, const char* name, int count, const int* v) {
  const HostLock lock;
  for (int i = 0; i < count; ++i) {
    if (OfxStatus s = propSetInt(h, name, i, v[i]); s != kOfxStatOK) return s;
  }
  return kOfxStatOK;
}

// The honest answer's status: the property exists, has this type and this element.
OfxStatus readable(const Property* p, char type, int index) {
  const HostLock lock;
  if (p == nullptr) return kOfxStatErrUnknown;
  if (p->type != type) return kOfxStatErrValue;
  if (index < 0 || index >= p->size()) return kOfxStatErrBadIndex;
  return kOfxStatOK;
}

// Getters: the fault first (status, nothing written; null; an odd value), else the honest answer.
template <class T, class Honest, class Odd>
OfxStatus get(OfxPropertySetHandle h, const char* name, int index, T* value, char type,
              const char* call, Honest honest, Odd odd) {
  if (value == nullptr) {
    FuzzHost::current().broken.push_back(std::string(call) + " into a null pointer");
    return kOfxStatErrBadHandle;
  }
  const Property* p = findProperty(h, name, call);
  const Answer a = answer();
  if (a.kind == Fault::Status) return errorStatus(a.which);
  if (a.kind == Fault::Short) return kOfxStatOK;  // OK, and nothing written
  if (a.kind == Fault::Null || a.kind == Fault::Odd) {
    *value = odd(a.kind == Fault::Null ? 0 : a.which);
    return kOfxStatOK;
  }
  if (OfxStatus s = readable(p, type, index); s != kOfxStatOK) return s;
  *value = honest(*p, std::size_t(index));
  return kOfxStatOK;
}

OfxStatus propGetPointer(OfxPropertySetHandle h, const char* name, int index, void** value) {
  const HostLock lock;
  return get(
      h, name, index, value, 'p', "propGetPointer",
      [](const Property& p, std::size_t i) { return p.pointers[i]; },
      [](int) -> void* { return nullptr; });
}
OfxStatus propGetString(OfxPropertySetHandle h, const char* name, int index, char** value) {
  const HostLock lock;
  return get(
      h, name, index, value, 's', "propGetString",
      [](const Property& p, std::size_t i) { return const_cast<char*>(p.strings[i].c_str()); },
      [](int which) { return const_cast<char*>(oddString(which)); });
}
OfxStatus propGetDouble(OfxPropertySetHandle h, const char* name, int index, double* value) {
  const HostLock lock;
  return get(
      h, name, index, value, 'd', "propGetDouble",
      [](const Property& p, std::size_t i) { return p.doubles[i]; }, oddDouble);
}
OfxStatus propGetInt(OfxPropertySetHandle h, const char* name, int index, int* value) {
  const HostLock lock;
  return get(
      h, name, index, value, 'i', "propGetInt",
      [](const Property& p, std::size_t i) { return p.ints[i]; }, oddInt);
}

// N getters: element by element, so a fault may leave the array half written (a short answer).
template <class T, class One>
OfxStatus getN(OfxPropertySetHandle h, const char* name, int count, T* values, One one) {
  const HostLock lock;
  for (int i = 0; i < count; ++i) {
    if (OfxStatus s = one(h, name, i, values + i); s != kOfxStatOK) return s;
  }
  return kOfxStatOK;
}
OfxStatus propGetPointerN(OfxPropertySetHandle h, const char* name, int count, void** v) {
  const HostLock lock;
  return getN(h, name, count, v, propGetPointer);
}
OfxStatus propGetStringN(OfxPropertySetHandle h, const char* name, int count, char** v) {
  const HostLock lock;
  return getN(h, name, count, v, propGetString);
}
OfxStatus propGetDoubleN(OfxPropertySetHandle h, const char* name, int count, double* v) {
  const HostLock lock;
  return getN(h, name, count, v, propGetDouble);
}
OfxStatus propGetIntN(OfxPropertySetHandle h, const char* name, int count, int* v) {
  const HostLock lock;
  return getN(h, name, count, v, propGetInt);
}

OfxStatus propReset(OfxPropertySetHandle h, const char* name) {
  const HostLock lock;
  Property* p = findProperty(h, name, "propReset");
  if (p == nullptr) return kOfxStatErrUnknown;
  Property reset;
  reset.type = p->type;
  *p = reset;
  return kOfxStatOK;
}

OfxStatus propGetDimension(OfxPropertySetHandle h, const char* name, int* count) {
  const HostLock lock;
  const Property* p = findProperty(h, name, "propGetDimension");
  const Answer a = answer();
  if (a.kind == Fault::Status) return errorStatus(a.which);
  if (a.kind == Fault::Odd) {
    *count = oddInt(a.which);
    return kOfxStatOK;
  }
  if (p == nullptr) return kOfxStatErrUnknown;
  *count = p->size();
  return kOfxStatOK;
}

OfxPropertySuiteV1 makePropertySuite() {
  OfxPropertySuiteV1 s{};
  s.propSetPointer = propSetPointer;
  s.propSetString = propSetString;
  s.propSetDouble = propSetDouble;
  s.propSetInt = propSetInt;
  s.propSetPointerN = propSetPointerN;
  s.propSetStringN = propSetStringN;
  s.propSetDoubleN = propSetDoubleN;
  s.propSetIntN = propSetIntN;
  s.propGetPointer = propGetPointer;
  s.propGetString = propGetString;
  s.propGetDouble = propGetDouble;
  s.propGetInt = propGetInt;
  s.propGetPointerN = propGetPointerN;
  s.propGetStringN = propGetStringN;
  s.propGetDoubleN = propGetDoubleN;
  s.propGetIntN = propGetIntN;
  s.propReset = propReset;
  s.propGetDimension = propGetDimension;
  return s;
}

// ---- Handles out: the fault decides between the handle, an error and a null with OK --------

template <class H>
OfxStatus handOut(H* out, H value) {
  const HostLock lock;
  if (out == nullptr) return kOfxStatErrBadHandle;
  const Answer a = answer();
  if (a.kind == Fault::Status) {
    *out = nullptr;
    return errorStatus(a.which);
  }
  *out = a.kind == Fault::Null ? nullptr : value;
  return kOfxStatOK;
}

OfxPropertySetHandle propsHandle(PropertySet& set) {
  return reinterpret_cast<OfxPropertySetHandle>(&set);
}

// ---- Image effect suite --------------------------------------------------------------------

OfxStatus getPropertySet(OfxImageEffectHandle h, OfxPropertySetHandle* out) {
  const HostLock lock;
  Effect* e = FuzzHost::current().effect(h, "getPropertySet");
  if (e == nullptr) return kOfxStatErrBadHandle;
  return handOut(out, propsHandle(e->props));
}

// A parameter set is the effect itself here (its parameters are the effect's).
OfxStatus getParamSet(OfxImageEffectHandle h, OfxParamSetHandle* out) {
  const HostLock lock;
  Effect* e = FuzzHost::current().effect(h, "getParamSet");
  if (e == nullptr) return kOfxStatErrBadHandle;
  return handOut(out, reinterpret_cast<OfxParamSetHandle>(e));
}

OfxStatus clipDefine(OfxImageEffectHandle h, const char* name, OfxPropertySetHandle* out) {
  const HostLock lock;
  Effect* e = FuzzHost::current().effect(h, "clipDefine");
  if (e == nullptr || name == nullptr) return kOfxStatErrBadHandle;
  HostClip& clip = e->clips[name];
  clip.name = name;
  return handOut(out, propsHandle(clip.props));
}

OfxStatus clipGetHandle(OfxImageEffectHandle h, const char* name, OfxImageClipHandle* clip,
                        OfxPropertySetHandle* props) {
  const HostLock lock;
  Effect* e = FuzzHost::current().effect(h, "clipGetHandle");
  if (e == nullptr || name == nullptr || clip == nullptr) return kOfxStatErrBadHandle;
  auto it = e->clips.find(name);
  if (it == e->clips.end()) return kOfxStatErrUnknown;
  if (props != nullptr) *props = propsHandle(it->second.props);
  return handOut(clip, reinterpret_cast<OfxImageClipHandle>(&it->second));
}

OfxStatus clipGetPropertySet(OfxImageClipHandle h, OfxPropertySetHandle* out) {
  const HostLock lock;
  HostClip* clip = FuzzHost::current().clip(h, "clipGetPropertySet");
  if (clip == nullptr) return kOfxStatErrBadHandle;
  return handOut(out, propsHandle(clip->props));
}

OfxStatus clipGetImage(OfxImageClipHandle h, OfxTime time, const OfxRectD*,
                       OfxPropertySetHandle* out) {
  const HostLock lock;
  FuzzHost& host = FuzzHost::current();
  HostClip* clip = host.clip(h, "clipGetImage");
  if (clip == nullptr || out == nullptr) return kOfxStatErrBadHandle;
  *out = nullptr;
  const Answer a = answer();
  if (a.kind == Fault::Status) return errorStatus(a.which);
  if (a.kind == Fault::Null) return kOfxStatOK;
  if (!clip->spec.connected) return kOfxStatFailed;
  *out = host.makeImage(*clip, time);
  return kOfxStatOK;
}

OfxStatus clipReleaseImage(OfxPropertySetHandle h) {
  const HostLock lock;
  return FuzzHost::current().releaseImage(h);
}

OfxStatus clipGetRegionOfDefinition(OfxImageClipHandle h, OfxTime, OfxRectD* bounds) {
  const HostLock lock;
  HostClip* clip = FuzzHost::current().clip(h, "clipGetRegionOfDefinition");
  if (clip == nullptr || bounds == nullptr) return kOfxStatErrBadHandle;
  const Answer a = answer();
  if (a.kind == Fault::Status) return errorStatus(a.which);
  const OfxRectI& r = clip->spec.rod;
  *bounds = {double(r.x1), double(r.y1), double(r.x2), double(r.y2)};
  if (a.kind == Fault::Odd) {
    bounds->x2 = oddDouble(a.which);
    bounds->y1 = oddDouble(a.which + 3);
  } else if (a.kind == Fault::Short) {
    *bounds = {r.x2 * 1.0, r.y2 * 1.0, r.x1 * 1.0, r.y1 * 1.0};  // inverted
  }
  return kOfxStatOK;
}

int abortRender(OfxImageEffectHandle) {
  const HostLock lock;
  const bool fault = answer().kind == Fault::Status;
  FuzzHost& host = FuzzHost::current();
  ++host.abortCalls;
  return fault || (host.abortRender && host.abortRender(host.abortCalls)) ? 1 : 0;
}

OfxStatus imageMemoryAlloc(OfxImageEffectHandle, size_t, OfxImageMemoryHandle*) {
  const HostLock lock;
  return kOfxStatErrMemory;
}
OfxStatus imageMemoryOther(OfxImageMemoryHandle) {
  const HostLock lock;
  return kOfxStatErrBadHandle;
}
OfxStatus imageMemoryLock(OfxImageMemoryHandle, void**) {
  const HostLock lock;
  return kOfxStatErrBadHandle;
}

OfxImageEffectSuiteV1 makeImageEffectSuite() {
  OfxImageEffectSuiteV1 s{};
  s.getPropertySet = getPropertySet;
  s.getParamSet = getParamSet;
  s.clipDefine = clipDefine;
  s.clipGetHandle = clipGetHandle;
  s.clipGetPropertySet = clipGetPropertySet;
  s.clipGetImage = clipGetImage;
  s.clipReleaseImage = clipReleaseImage;
  s.clipGetRegionOfDefinition = clipGetRegionOfDefinition;
  s.abort = abortRender;
  s.imageMemoryAlloc = imageMemoryAlloc;
  s.imageMemoryFree = imageMemoryOther;
  s.imageMemoryLock = imageMemoryLock;
  s.imageMemoryUnlock = imageMemoryOther;
  return s;
}

// ---- Parameter suite -----------------------------------------------------------------------

Effect* effectOfParamSet(OfxParamSetHandle h, const char* call) {
  return FuzzHost::current().effect(reinterpret_cast<OfxImageEffectHandle>(h), call);
}

OfxStatus paramDefine(OfxParamSetHandle h, const char* type, const char* name,
                      OfxPropertySetHandle* props) {
  const HostLock lock;
  Effect* e = effectOfParamSet(h, "paramDefine");
  if (e == nullptr || type == nullptr || name == nullptr) return kOfxStatErrBadHandle;
  if (e->params.count(name) != 0) return kOfxStatErrExists;
  const Answer a = answer();
  if (a.kind == Fault::Status) return errorStatus(a.which);
  HostParam& p = e->params[name];
  p.type = type;
  if (props != nullptr) *props = a.kind == Fault::Null ? nullptr : propsHandle(p.props);
  return kOfxStatOK;
}

OfxStatus paramGetHandle(OfxParamSetHandle h, const char* name, OfxParamHandle* param,
                         OfxPropertySetHandle* props) {
  const HostLock lock;
  Effect* e = effectOfParamSet(h, "paramGetHandle");
  if (e == nullptr || name == nullptr || param == nullptr) return kOfxStatErrBadHandle;
  auto it = e->params.find(name);
  if (it == e->params.end()) return kOfxStatErrUnknown;
  if (props != nullptr) *props = propsHandle(it->second.props);
  return handOut(param, reinterpret_cast<OfxParamHandle>(&it->second));
}

OfxStatus paramSetGetPropertySet(OfxParamSetHandle h, OfxPropertySetHandle* out) {
  const HostLock lock;
  Effect* e = effectOfParamSet(h, "paramSetGetPropertySet");
  if (e == nullptr) return kOfxStatErrBadHandle;
  return handOut(out, propsHandle(e->props));
}

OfxStatus paramGetPropertySet(OfxParamHandle h, OfxPropertySetHandle* out) {
  const HostLock lock;
  HostParam* p = FuzzHost::current().param(h, "paramGetPropertySet");
  if (p == nullptr) return kOfxStatErrBadHandle;
  return handOut(out, propsHandle(p->props));
}

bool normalisedDefault(const HostParam& p) {
  auto it = p.props.props.find(kOfxParamPropDefaultCoordinateSystem);
  return it != p.props.props.end() && it->second.type == 's' && !it->second.strings.empty() &&
         it->second.strings[0] == kOfxParamCoordinatesNormalised;
}

// The parameter's default as the plug-in described it, element `i`, in canonical coordinates.
double defaultElement(const HostParam& p, int i) {
  auto it = p.props.props.find(kOfxParamPropDefault);
  if (it == p.props.props.end()) return 0.0;
  const Property& d = it->second;
  double v = 0.0;
  if (d.type == 'i' && i < int(d.ints.size())) v = d.ints[std::size_t(i)];
  if (d.type == 'd' && i < int(d.doubles.size())) v = d.doubles[std::size_t(i)];
  if (normalisedDefault(p) && i < 2) v *= FuzzHost::current().projectSize(i);
  return v;
}

int dimensionOf(const std::string& type) {
  if (type == kOfxParamTypeDouble2D || type == kOfxParamTypeInteger2D) return 2;
  if (type == kOfxParamTypeRGB || type == kOfxParamTypeDouble3D) return 3;
  if (type == kOfxParamTypeRGBA) return 4;
  return 1;
}

bool holdsInts(const std::string& type) {
  return type == kOfxParamTypeInteger || type == kOfxParamTypeBoolean ||
         type == kOfxParamTypeChoice || type == kOfxParamTypeInteger2D;
}

bool holdsDoubles(const std::string& type) {
  return type == kOfxParamTypeDouble || type == kOfxParamTypeDouble2D || type == kOfxParamTypeRGB ||
         type == kOfxParamTypeRGBA || type == kOfxParamTypeDouble3D;
}

// A value the fuzz input picks for a numeric element: mostly in a plausible span, some odd.
double fuzzElement(const HostParam& p, int i, const Answer& a) {
  if (a.kind == Fault::Odd) return holdsInts(p.type) ? oddInt(a.which) : oddDouble(a.which);
  // Fault::Short: a value of the input near the default (the host's user at work).
  const double base = defaultElement(p, i);
  const int step = (a.which + 37 * i) % 256 - 128;
  return holdsInts(p.type) ? base + step % 8 : base * (1.0 + step / 64.0) + step / 16.0;
}

// The value a user keyed (linear between keys, held before the first and after the last), or
// the default the plug-in described.
double keyedElement(const HostParam& p, int i, OfxTime time) {
  if (p.keys.empty()) return defaultElement(p, i);
  auto after = p.keys.lower_bound(time);
  if (after == p.keys.begin()) return after->second.at(std::size_t(i));
  if (after == p.keys.end()) return std::prev(after)->second.at(std::size_t(i));
  const auto before = std::prev(after);
  const double u = (time - before->first) / (after->first - before->first);
  const double a = before->second.at(std::size_t(i)), b = after->second.at(std::size_t(i));
  return a + (b - a) * u;
}

OfxStatus writeValue(const HostParam& p, OfxTime time, va_list args) {
  const HostLock lock;
  const Answer a = answer();
  if (a.kind == Fault::Status) return errorStatus(a.which);
  const bool odd = a.kind == Fault::Odd || a.kind == Fault::Short;
  if (p.type == kOfxParamTypeString) {
    char** out = va_arg(args, char**);
    if (out == nullptr) return kOfxStatErrBadHandle;
    // Never a folder the plug-in could fill: empty (memory only), null, or one no one can make.
    static const char* kTexts[] = {"", nullptr, "/proc/crackfx-no-such-folder", ""};
    *out = const_cast<char*>(odd || a.kind == Fault::Null ? kTexts[a.which % 4] : "");
    return kOfxStatOK;
  }
  if (!holdsInts(p.type) && !holdsDoubles(p.type)) return kOfxStatErrUnsupported;
  for (int i = 0; i < dimensionOf(p.type); ++i) {
    const double v = odd ? fuzzElement(p, i, a) : keyedElement(p, i, time);
    if (holdsInts(p.type)) {
      int* out = va_arg(args, int*);
      if (out == nullptr) return kOfxStatErrBadHandle;
      *out = std::isfinite(v) && std::fabs(v) < 2e9 ? int(v) : INT_MIN;
    } else {
      double* out = va_arg(args, double*);
      if (out == nullptr) return kOfxStatErrBadHandle;
      *out = v;
    }
  }
  return kOfxStatOK;
}

OfxStatus paramGetValue(OfxParamHandle h, ...) {
  const HostLock lock;
  HostParam* p = FuzzHost::current().param(h, "paramGetValue");
  if (p == nullptr) return kOfxStatErrBadHandle;
  va_list args;
  va_start(args, h);
  const OfxStatus s = writeValue(*p, 0.0, args);
  va_end(args);
  return s;
}

OfxStatus paramGetValueAtTime(OfxParamHandle h, OfxTime time, ...) {
  const HostLock lock;
  HostParam* p = FuzzHost::current().param(h, "paramGetValueAtTime");
  if (p == nullptr) return kOfxStatErrBadHandle;
  va_list args;
  va_start(args, time);
  const OfxStatus s = writeValue(*p, time, args);
  va_end(args);
  return s;
}

OfxStatus paramUnsupported(OfxParamHandle, OfxTime, ...) {
  const HostLock lock;
  return kOfxStatErrUnsupported;
}
OfxStatus paramIntegralUnsupported(OfxParamHandle, OfxTime, OfxTime, ...) {
  const HostLock lock;
  return kOfxStatErrUnsupported;
}
OfxStatus paramSetUnsupported(OfxParamHandle, ...) {
  const HostLock lock;
  return kOfxStatErrUnsupported;
}
OfxStatus paramGetNumKeys(OfxParamHandle, unsigned int* n) {
  const HostLock lock;
  if (n != nullptr) *n = 0;
  return kOfxStatOK;
}
OfxStatus paramGetKeyTime(OfxParamHandle, unsigned int, OfxTime*) {
  const HostLock lock;
  return kOfxStatErrBadIndex;
}
OfxStatus paramGetKeyIndex(OfxParamHandle, OfxTime, int, int* index) {
  const HostLock lock;
  if (index != nullptr) *index = -1;
  return kOfxStatFailed;
}
OfxStatus paramDeleteKey(OfxParamHandle, OfxTime) {
  const HostLock lock;
  return kOfxStatErrBadIndex;
}
OfxStatus paramDeleteAllKeys(OfxParamHandle) {
  const HostLock lock;
  return kOfxStatOK;
}
OfxStatus paramCopy(OfxParamHandle, OfxParamHandle, OfxTime, const OfxRangeD*) {
  const HostLock lock;
  return kOfxStatErrUnsupported;
}
OfxStatus paramEditBegin(OfxParamSetHandle, const char*) {
  const HostLock lock;
  return kOfxStatOK;
}
OfxStatus paramEditEnd(OfxParamSetHandle) {
  const HostLock lock;
  return kOfxStatOK;
}

OfxParameterSuiteV1 makeParameterSuite() {
  OfxParameterSuiteV1 s{};
  s.paramDefine = paramDefine;
  s.paramGetHandle = paramGetHandle;
  s.paramSetGetPropertySet = paramSetGetPropertySet;
  s.paramGetPropertySet = paramGetPropertySet;
  s.paramGetValue = paramGetValue;
  s.paramGetValueAtTime = paramGetValueAtTime;
  s.paramGetDerivative = paramUnsupported;
  s.paramGetIntegral = paramIntegralUnsupported;
  s.paramSetValue = paramSetUnsupported;
  s.paramSetValueAtTime = paramUnsupported;
  s.paramGetNumKeys = paramGetNumKeys;
  s.paramGetKeyTime = paramGetKeyTime;
  s.paramGetKeyIndex = paramGetKeyIndex;
  s.paramDeleteKey = paramDeleteKey;
  s.paramDeleteAllKeys = paramDeleteAllKeys;
  s.paramCopy = paramCopy;
  s.paramEditBegin = paramEditBegin;
  s.paramEditEnd = paramEditEnd;
  return s;
}

// ---- Message, multi-thread and progress suites ---------------------------------------------

OfxStatus record(const char* type, const char* format, va_list args) {
  const HostLock lock;
  FuzzHost& host = FuzzHost::current();
  if (format == nullptr) {
    host.broken.push_back("a message with a null format");
    return kOfxStatErrValue;
  }
  char text[2048];
  std::vsnprintf(text, sizeof text, format, args);
  host.messages.push_back({type != nullptr ? type : "", text});
  const Answer a = answer();
  return a.kind == Fault::Status ? errorStatus(a.which) : kOfxStatOK;
}

OfxStatus message(void*, const char* type, const char*, const char* format, ...) {
  const HostLock lock;
  va_list args;
  va_start(args, format);
  const OfxStatus s = record(type, format, args);
  va_end(args);
  return s;
}

OfxStatus clearPersistentMessage(void*) {
  const HostLock lock;
  return kOfxStatOK;
}

OfxStatus numCpus(unsigned int* n) {
  const HostLock lock;
  const Answer a = answer();
  if (a.kind == Fault::Status) return errorStatus(a.which);
  *n = a.kind == Fault::Odd ? unsigned(oddInt(a.which)) : a.kind == Fault::Null ? 0u : 1u;
  return kOfxStatOK;
}

OfxStatus runSerially(OfxThreadFunctionV1 func, unsigned int n, void* arg) {
  for (unsigned int i = 0; i < n && i < 64; ++i) func(i, n, arg);
  return kOfxStatOK;
}
OfxStatus threadIndex(unsigned int* i) {
  const HostLock lock;
  *i = 0;
  return kOfxStatOK;
}
int isSpawnedThread() {
  const HostLock lock;
  return 0;
}
OfxStatus mutexCreate(OfxMutexHandle* m, int) {
  const HostLock lock;
  *m = nullptr;
  return kOfxStatErrUnsupported;
}
OfxStatus mutexOther(const OfxMutexHandle) {
  const HostLock lock;
  return kOfxStatErrBadHandle;
}

OfxStatus progressStart(void*, const char*) {
  const HostLock lock;
  return answer().kind == Fault::Status ? kOfxStatFailed : kOfxStatOK;
}
OfxStatus progressUpdate(void*, double) {
  const HostLock lock;
  const Answer a = answer();
  return a.kind == Fault::None  ? kOfxStatOK
         : a.kind == Fault::Odd ? kOfxStatReplyNo
                                : kOfxStatFailed;
}
OfxStatus progressEnd(void*) {
  const HostLock lock;
  return kOfxStatOK;
}

struct Suites {
  OfxPropertySuiteV1 property = makePropertySuite();
  OfxImageEffectSuiteV1 imageEffect = makeImageEffectSuite();
  OfxParameterSuiteV1 parameter = makeParameterSuite();
  OfxMessageSuiteV1 messageV1{message};
  OfxMessageSuiteV2 messageV2{message, message, clearPersistentMessage};
  OfxMultiThreadSuiteV1 multiThread{runSerially,     numCpus,     threadIndex,
                                    isSpawnedThread, mutexCreate, mutexOther,
                                    mutexOther,      mutexOther,  mutexOther};
  OfxProgressSuiteV1 progress{progressStart, progressUpdate, progressEnd};
};

const Suites& allSuites() {
  static const Suites suites;
  return suites;
}

const void* fetchSuite(OfxPropertySetHandle, const char* name, int version) {
  const HostLock lock;
  const Suites& s = allSuites();
  const void* suite = nullptr;
  const std::string n = name != nullptr ? name : "";
  if (n == kOfxPropertySuite && version == 1) suite = &s.property;
  if (n == kOfxImageEffectSuite && version == 1) suite = &s.imageEffect;
  if (n == kOfxParameterSuite && version == 1) suite = &s.parameter;
  if (n == kOfxMessageSuite && version == 1) suite = &s.messageV1;
  if (n == kOfxMessageSuite && version == 2) suite = &s.messageV2;
  if (n == kOfxMultiThreadSuite && version == 1) suite = &s.multiThread;
  if (n == kOfxProgressSuite && version == 1) suite = &s.progress;
  if (suite == nullptr || answer().kind != Fault::None) return nullptr;
  if (FuzzHost::current().withholds(n, version)) return nullptr;
  FuzzHost::current().noteSuiteFetched(name);
  return suite;
}

}  // namespace

// ---- The host ------------------------------------------------------------------------------

FuzzHost::FuzzHost() {
  gHost = this;
  host_.host = propsHandle(hostProps_);
  host_.fetchSuite = fetchSuite;
  hostProps_.props[kOfxPropName] = stringProperty({"org.crackfx.fuzzhost"});
  hostProps_.props[kOfxImageEffectPropSupportsMultiResolution] = intProperty({0});
  hostProps_.props[kOfxImageEffectPropSupportsTiles] = intProperty({0});
  hostProps_.props[kOfxParamHostPropMaxPages] = intProperty({0});
}

FuzzHost::~FuzzHost() {
  gHost = nullptr;
}

FuzzHost& FuzzHost::current() {
  return *gHost;
}

const FuzzHost::Fault* FuzzHost::nextFault() {
  auto it = faults_.find({action_, call_++});
  return it == faults_.end() ? nullptr : &it->second;
}

void FuzzHost::noteSuiteFetched(const char* name) {
  if (std::strcmp(name, kOfxMessageSuite) == 0) messageSuiteGiven_ = true;
}

const char* FuzzHost::keep(std::string text) {
  texts_.push_back(std::make_unique<std::string>(std::move(text)));
  return texts_.back()->c_str();
}

void FuzzHost::instantiate(const std::string& context,
                           const std::map<std::string, ImageSpec>& specs) {
  instance_.params = descriptor_.params;
  for (const auto& [name, described] : descriptor_.clips) {
    HostClip& clip = instance_.clips[name];
    clip.name = name;
    clip.props = described.props;
    const auto spec = specs.find(name);
    if (spec != specs.end()) {
      clip.spec = spec->second;
    } else {
      clip.spec.connected = false;
    }
    clip.props.props[kOfxImageClipPropConnected] = intProperty({clip.spec.connected});
    clip.props.props[kOfxImageClipPropUnmappedComponents] = stringProperty({clip.spec.components});
    clip.props.props[kOfxImageEffectPropFrameRate] = doubleProperty({24.0});
  }
  instance_.props.props[kOfxImageEffectPropContext] = stringProperty({context});
  instance_.props.props[kOfxImageEffectPropFrameRate] = doubleProperty({24.0});
  // The project: its extent from the origin, as big as the project's size.
  const Property size = doubleProperty({double(projectWidth_), double(projectHeight_)});
  instance_.props.props[kOfxImageEffectPropProjectSize] = size;
  instance_.props.props[kOfxImageEffectPropProjectExtent] = size;
  instance_.props.props[kOfxImageEffectPropProjectOffset] = doubleProperty({0.0, 0.0});
  instance_.props.props[kOfxPropType] = stringProperty({kOfxTypeImageEffectInstance});
}

OfxPropertySetHandle FuzzHost::arguments(PropertySet& set) {
  argumentSets_.push_back(std::make_unique<PropertySet>(set));
  OfxPropertySetHandle handle = propsHandle(*argumentSets_.back());
  released_.erase(handle);  // it may sit where a released image was
  return handle;
}

namespace {

template <class T>
bool isIn(const std::map<std::string, T>& m, const void* p,
          const PropertySet* (*propsOf)(const T&)) {
  for (const auto& entry : m) {
    if (propsOf(entry.second) == p) return true;
  }
  return false;
}

}  // namespace

PropertySet* FuzzHost::propertySet(OfxPropertySetHandle handle, const char* call) {
  if (handle == nullptr) return nullptr;  // a null handle is the plug-in's to pass: an error
  auto* set = reinterpret_cast<PropertySet*>(handle);
  if (released_.count(handle) != 0 && images_.count(handle) == 0) {
    broken.push_back(std::string(call) + " on a released image");
    return nullptr;
  }
  if (set == &hostProps_ || set == &descriptor_.props || set == &instance_.props ||
      images_.count(handle) != 0) {
    return set;
  }
  for (const auto& a : argumentSets_) {
    if (a.get() == set) return set;
  }
  for (Effect* e : {&descriptor_, &instance_}) {
    auto paramProps = [](const HostParam& p) { return &p.props; };
    auto clipProps = [](const HostClip& c) { return &c.props; };
    if (isIn<HostParam>(e->params, set, +paramProps) || isIn<HostClip>(e->clips, set, +clipProps)) {
      return set;
    }
  }
  broken.push_back(std::string(call) + " on a property set the host never gave");
  return nullptr;
}

Effect* FuzzHost::effect(OfxImageEffectHandle handle, const char* call) {
  auto* e = reinterpret_cast<Effect*>(handle);
  if (handle == nullptr) return nullptr;
  if (e == &descriptor_ || e == &instance_) return e;
  broken.push_back(std::string(call) + " on an effect the host never gave");
  return nullptr;
}

HostClip* FuzzHost::clip(OfxImageClipHandle handle, const char* call) {
  if (handle == nullptr) return nullptr;
  for (Effect* e : {&descriptor_, &instance_}) {
    for (auto& entry : e->clips) {
      if (reinterpret_cast<OfxImageClipHandle>(&entry.second) == handle) return &entry.second;
    }
  }
  broken.push_back(std::string(call) + " on a clip the host never gave");
  return nullptr;
}

HostParam* FuzzHost::param(OfxParamHandle handle, const char* call) {
  if (handle == nullptr) return nullptr;
  for (auto& entry : instance_.params) {
    if (reinterpret_cast<OfxParamHandle>(&entry.second) == handle) return &entry.second;
  }
  broken.push_back(std::string(call) + " on a parameter the host never gave");
  return nullptr;
}

OfxPropertySetHandle FuzzHost::makeImage(HostClip& clip, OfxTime time) {
  const ImageSpec& spec = clip.spec;
  auto image = std::make_unique<HostImage>();
  image->clip = clip.name;
  ++imagesMade[clip.name];
  const OfxRectI& b = spec.bounds;
  const std::int64_t width = std::max(0, b.x2 - b.x1), height = std::max(0, b.y2 - b.y1);
  const std::int64_t pixelBytes = std::int64_t(spec.componentsCount) * spec.bytesPerSample;
  const std::int64_t rowBytes = width * pixelBytes + spec.rowPadding;
  const std::int64_t declaredRowBytes = spec.shortRows ? rowBytes / 2 : rowBytes;
  image->bytes = std::size_t(std::max<std::int64_t>(1, height * rowBytes));
  image->memory = std::make_unique<unsigned char[]>(image->bytes);
  unsigned char* first = image->memory.get();
  if (spec.bottomUp && height > 0) first += (height - 1) * rowBytes;
  const std::ptrdiff_t signedRowBytes = spec.bottomUp ? -declaredRowBytes : declaredRowBytes;
  image->spec = spec;
  image->firstRow = first;
  image->rowBytes = spec.bottomUp ? -rowBytes : rowBytes;
  ImageSpec at = spec;  // the picture at `time`
  if (spec.shiftPerFrame != 0) {
    const OfxRectI& p = spec.picture;
    at.picture = p.x2 <= p.x1 || p.y2 <= p.y1 ? spec.rod : p;
    const int dx = spec.shiftPerFrame * int(std::floor(time));
    at.picture.x1 += dx;
    at.picture.x2 += dx;
  }
  paintImage(at, first, image->rowBytes);
  auto& p = image->props.props;
  p[kOfxImagePropData] = Property{'p', {}, {}, {}, {first}};
  p[kOfxImagePropBounds] = intProperty({b.x1, b.y1, b.x2, b.y2});
  const OfxRectI& r = spec.rod;
  p[kOfxImagePropRegionOfDefinition] = intProperty({r.x1, r.y1, r.x2, r.y2});
  p[kOfxImagePropRowBytes] = intProperty({int(signedRowBytes)});
  p[kOfxImageEffectPropPixelDepth] = stringProperty({spec.depth});
  p[kOfxImageEffectPropComponents] = stringProperty({spec.components});
  p[kOfxImagePropPixelAspectRatio] = doubleProperty({spec.pixelAspect});
  p[kOfxImageEffectPropPreMultiplication] = stringProperty({spec.premultiplication});
  p[kOfxImageEffectPropRenderScale] = doubleProperty({1.0, 1.0});
  p[kOfxImagePropField] = stringProperty({kOfxImageFieldNone});
  if (!spec.uniqueIdentifier.empty()) {
    p[kOfxImagePropUniqueIdentifier] = stringProperty({spec.uniqueIdentifier});
  }
  auto handle = reinterpret_cast<OfxPropertySetHandle>(&image->props);
  images_[handle] = std::move(image);
  released_.erase(handle);
  return handle;
}

OfxStatus FuzzHost::releaseImage(OfxPropertySetHandle handle) {
  auto it = images_.find(handle);
  if (it == images_.end()) {
    broken.push_back(released_.count(handle) != 0 ? "an image released twice"
                                                  : "a release of an image the host never gave");
    return kOfxStatErrBadHandle;
  }
  if (it->second->clip == kOfxImageEffectOutputClipName) {
    lastOutputs_[std::this_thread::get_id()] = std::move(it->second);
  }
  images_.erase(it);
  released_.insert(handle);
  return kOfxStatOK;
}

namespace {

bool emptyRect(const OfxRectI& r) {
  return r.x2 <= r.x1 || r.y2 <= r.y1;
}

bool inRect(const OfxRectI& r, int x, int y) {
  return x >= r.x1 && x < r.x2 && y >= r.y1 && y < r.y2;
}

bool paintedAt(const ImageSpec& spec, int x, int y) {
  const OfxRectI& p = spec.painted;
  return emptyRect(p) || (x >= p.x1 && x < p.x2 && y >= p.y1 && y < p.y2);
}

}  // namespace

void paintImage(const ImageSpec& spec, void* firstRow, std::ptrdiff_t rowBytes) {
  const OfxRectI& b = spec.bounds;
  const OfxRectI& r = emptyRect(spec.picture) ? spec.rod : spec.picture;
  const double cx = (r.x1 + r.x2) / 2.0, cy = (r.y1 + r.y2) / 2.0;
  const double radius = std::max(1, std::min(r.x2 - r.x1, r.y2 - r.y1)) / 3.0;
  for (int y = b.y1; y < b.y2; ++y) {
    auto* row = static_cast<unsigned char*>(firstRow) + std::ptrdiff_t(y - b.y1) * rowBytes;
    for (int x = b.x1; x < b.x2; ++x) {
      const bool inside = (x - cx) * (x - cx) + (y - cy) * (y - cy) < radius * radius;
      // Multiples of 51/255: the same values in float, 16 and 8 bits.
      const double rgba[4] = {inside ? 0.8 : 0.2, inside ? 0.4 : (y < cy ? 0.6 : 1.0),
                              inside ? 0.6 : 0.4, inside ? 1.0 : 0.0};
      const bool painted = paintedAt(spec, x, y);
      const bool nan = inRect(spec.nanPixels, x, y);
      for (int c = 0; c < spec.componentsCount; ++c) {
        double v = !painted ? 0.0 : spec.componentsCount == 1 ? rgba[3] : rgba[c];
        if (spec.premultipliedPixels && c < 3 && spec.componentsCount == 4) v *= rgba[3];
        if (nan) v = std::numeric_limits<double>::quiet_NaN();
        unsigned char* sample =
            row + (std::ptrdiff_t(x - b.x1) * spec.componentsCount + c) * spec.bytesPerSample;
        if (spec.bytesPerSample == 4) {
          const float f = float(v);
          std::memcpy(sample, &f, 4);
        } else if (spec.bytesPerSample == 2) {
          const auto s = std::uint16_t(std::lround(v * 65535.0));
          std::memcpy(sample, &s, 2);
        } else {
          *sample = static_cast<unsigned char>(std::lround(v * 255.0));
        }
      }
    }
  }
}

OfxStatus callPlugin(FuzzHost& host, OfxPlugin& plugin, const char* action,
                     OfxImageEffectHandle handle, PropertySet* in, PropertySet* out) {
  OfxPropertySetHandle inArgs = nullptr, outArgs = nullptr;
  {
    const HostLock lock;
    host.beginAction();
    inArgs = in != nullptr ? host.arguments(*in) : nullptr;
    outArgs = out != nullptr ? host.arguments(*out) : nullptr;
  }
  const OfxStatus status = plugin.mainEntry(action, handle, inArgs, outArgs);
  if (out != nullptr) {
    const HostLock lock;
    *out = *host.propertySet(outArgs, action);  // what the plug-in answered
  }
  return status;
}

const HostImage* FuzzHost::lastOutput() const {
  const HostLock lock;
  auto it = lastOutputs_.find(std::this_thread::get_id());
  return it == lastOutputs_.end() ? nullptr : it->second.get();
}

bool FuzzHost::withholds(const std::string& suite, int version) const {
  return withheld_.count({suite, version}) != 0;
}

double sampleAt(const HostImage& image, int x, int y, int c) {
  const ImageSpec& spec = image.spec;
  const unsigned char* sample =
      image.firstRow + std::ptrdiff_t(y - spec.bounds.y1) * image.rowBytes +
      (std::ptrdiff_t(x - spec.bounds.x1) * spec.componentsCount + c) * spec.bytesPerSample;
  if (spec.bytesPerSample == 4) {
    float f;
    std::memcpy(&f, sample, 4);
    return f;
  }
  if (spec.bytesPerSample == 2) {
    std::uint16_t s;
    std::memcpy(&s, sample, 2);
    return s;
  }
  return *sample;
}

}  // namespace crackfx::fuzz
