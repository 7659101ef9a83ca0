// The parameter suite. Values travel through C varargs whose types depend on the parameter
// type: int / int* for integers, booleans and choices; double / double* for doubles and
// colours (one per component); const char* / const char** for strings and custom values.
#include <cmath>
#include <cstdarg>
#include <cstring>

#include "ofx/effect.h"
#include "ofx/instance.h"
#include "ofx/param.h"
#include "ofx/suites.h"
#include "ofxParametricParam.h"

namespace crackfx::host {
namespace {

// Writes `value` through the caller's pointers.
OfxStatus writeValue(const Param& param, const ParamValue& value, const std::string* text,
                     std::va_list args) {
  ParamTypeInfo info = param.info();
  switch (info.kind) {
    case ValueKind::None:
      return kOfxStatErrBadHandle;
    case ValueKind::Text: {
      auto** out = va_arg(args, const char**);
      if (!out) return kOfxStatErrBadHandle;
      *out = text ? text->c_str() : value.text.c_str();
      return kOfxStatOK;
    }
    case ValueKind::Int:
      for (int i = 0; i < info.components; ++i) {
        int* out = va_arg(args, int*);
        if (!out) return kOfxStatErrBadHandle;
        *out = int(std::lround(value.numbers[std::size_t(i)]));
      }
      return kOfxStatOK;
    case ValueKind::Double:
      for (int i = 0; i < info.components; ++i) {
        double* out = va_arg(args, double*);
        if (!out) return kOfxStatErrBadHandle;
        *out = value.numbers[std::size_t(i)];
      }
      return kOfxStatOK;
  }
  return kOfxStatErrBadHandle;
}

// Reads a value passed by value.
bool readValue(const Param& param, std::va_list args, ParamValue* value) {
  ParamTypeInfo info = param.info();
  switch (info.kind) {
    case ValueKind::None:
      return false;
    case ValueKind::Text: {
      const char* text = va_arg(args, const char*);
      value->text = text ? text : "";
      return true;
    }
    case ValueKind::Int:
      for (int i = 0; i < info.components; ++i) value->numbers.push_back(va_arg(args, int));
      return true;
    case ValueKind::Double:
      for (int i = 0; i < info.components; ++i) value->numbers.push_back(va_arg(args, double));
      return true;
  }
  return false;
}

OfxStatus paramDefine(OfxParamSetHandle handle, const char* type, const char* name,
                      OfxPropertySetHandle* props) {
  ParamSet* set = ParamSet::fromHandle(handle);
  if (!set || !type || !name) return kOfxStatErrBadHandle;
  if (std::strcmp(type, kOfxParamTypeParametric) == 0) return kOfxStatErrUnsupported;
  Param* param = nullptr;
  OfxStatus status = set->define(type, name, &param);
  if (status != kOfxStatOK) return status;
  if (props) *props = param->props().handle();
  return kOfxStatOK;
}

OfxStatus paramGetHandle(OfxParamSetHandle handle, const char* name, OfxParamHandle* param,
                         OfxPropertySetHandle* props) {
  ParamSet* set = ParamSet::fromHandle(handle);
  if (!set || !name || !param) return kOfxStatErrBadHandle;
  Param* found = set->find(name);
  if (!found) return kOfxStatErrUnknown;
  *param = found->handle();
  if (props) *props = found->props().handle();
  return kOfxStatOK;
}

OfxStatus paramSetGetPropertySet(OfxParamSetHandle handle, OfxPropertySetHandle* props) {
  ParamSet* set = ParamSet::fromHandle(handle);
  if (!set || !props) return kOfxStatErrBadHandle;
  *props = set->props().handle();
  return kOfxStatOK;
}

OfxStatus paramGetPropertySet(OfxParamHandle handle, OfxPropertySetHandle* props) {
  Param* param = Param::fromHandle(handle);
  if (!param || !props) return kOfxStatErrBadHandle;
  *props = param->props().handle();
  return kOfxStatOK;
}

OfxStatus getAt(Param* param, double time, std::va_list args) {
  if (param->info().kind == ValueKind::Text) {
    return writeValue(*param, ParamValue(), &param->textAt(time), args);
  }
  return writeValue(*param, param->valueAt(time), nullptr, args);
}

OfxStatus paramGetValue(OfxParamHandle handle, ...) {
  Param* param = Param::fromHandle(handle);
  if (!param) return kOfxStatErrBadHandle;
  std::va_list args;
  va_start(args, handle);
  OfxStatus status = getAt(param, param->now(), args);
  va_end(args);
  return status;
}

OfxStatus paramGetValueAtTime(OfxParamHandle handle, OfxTime time, ...) {
  Param* param = Param::fromHandle(handle);
  if (!param) return kOfxStatErrBadHandle;
  std::va_list args;
  va_start(args, time);
  OfxStatus status = getAt(param, time, args);
  va_end(args);
  return status;
}

bool isDoubleValued(const Param& param) {
  return param.info().kind == ValueKind::Double;
}

OfxStatus writeNumbers(const Param& param, const std::vector<double>& numbers, std::va_list args) {
  ParamValue value;
  value.numbers = numbers;
  value.numbers.resize(std::size_t(param.info().components), 0.0);
  return writeValue(param, value, nullptr, args);
}

OfxStatus paramGetDerivative(OfxParamHandle handle, OfxTime time, ...) {
  Param* param = Param::fromHandle(handle);
  if (!param || !isDoubleValued(*param)) return kOfxStatErrBadHandle;
  std::vector<double> slope = param->curve().empty()
                                  ? std::vector<double>()
                                  : param->curve().derivativeAt(time, param->interpolation());
  std::va_list args;
  va_start(args, time);
  OfxStatus status = writeNumbers(*param, slope, args);
  va_end(args);
  return status;
}

OfxStatus paramGetIntegral(OfxParamHandle handle, OfxTime time1, OfxTime time2, ...) {
  Param* param = Param::fromHandle(handle);
  if (!param || !isDoubleValued(*param)) return kOfxStatErrBadHandle;
  std::vector<double> sum;
  if (param->curve().empty()) {
    for (double v : param->valueAt(time1).numbers) sum.push_back(v * (time2 - time1));
  } else {
    sum = param->curve().integral(time1, time2, param->interpolation());
  }
  std::va_list args;
  va_start(args, time2);
  OfxStatus status = writeNumbers(*param, sum, args);
  va_end(args);
  return status;
}

OfxStatus paramSetValue(OfxParamHandle handle, ...) {
  Param* param = Param::fromHandle(handle);
  if (!param) return kOfxStatErrBadHandle;
  std::va_list args;
  va_start(args, handle);
  ParamValue value;
  bool ok = readValue(*param, args, &value);
  va_end(args);
  if (!ok) return kOfxStatErrBadHandle;
  // An animated parameter changes at the current time, as a key; otherwise the value changes.
  if (param->curve().empty()) {
    param->setStaticValue(std::move(value));
  } else {
    param->setKey(param->now(), std::move(value));
  }
  return kOfxStatOK;
}

OfxStatus paramSetValueAtTime(OfxParamHandle handle, OfxTime time, ...) {
  Param* param = Param::fromHandle(handle);
  if (!param) return kOfxStatErrBadHandle;
  std::va_list args;
  va_start(args, time);
  ParamValue value;
  bool ok = readValue(*param, args, &value);
  va_end(args);
  if (!ok) return kOfxStatErrBadHandle;
  param->setKey(time, std::move(value));
  return kOfxStatOK;
}

OfxStatus paramGetNumKeys(OfxParamHandle handle, unsigned int* count) {
  Param* param = Param::fromHandle(handle);
  if (!param || !count) return kOfxStatErrBadHandle;
  *count = unsigned(param->curve().numKeys());
  return kOfxStatOK;
}

OfxStatus paramGetKeyTime(OfxParamHandle handle, unsigned int nth, OfxTime* time) {
  Param* param = Param::fromHandle(handle);
  if (!param || !time) return kOfxStatErrBadHandle;
  return param->curve().keyTime(int(nth), time) ? kOfxStatOK : kOfxStatErrBadIndex;
}

OfxStatus paramGetKeyIndex(OfxParamHandle handle, OfxTime time, int direction, int* index) {
  Param* param = Param::fromHandle(handle);
  if (!param || !index) return kOfxStatErrBadHandle;
  if (param->curve().keyIndex(time, direction, index)) return kOfxStatOK;
  *index = -1;
  return kOfxStatFailed;
}

OfxStatus paramDeleteKey(OfxParamHandle handle, OfxTime time) {
  Param* param = Param::fromHandle(handle);
  if (!param) return kOfxStatErrBadHandle;
  // The value at that key becomes the static value when the last key goes.
  ParamValue held = param->valueAt(time);
  if (!param->curve().deleteKey(time)) return kOfxStatErrBadIndex;
  if (param->curve().empty()) param->setStaticValue(held);
  param->keysChanged();
  return kOfxStatOK;
}

OfxStatus paramDeleteAllKeys(OfxParamHandle handle) {
  Param* param = Param::fromHandle(handle);
  if (!param) return kOfxStatErrBadHandle;
  if (!param->curve().empty()) param->setStaticValue(param->valueAt(param->now()));
  param->curve().clear();
  param->keysChanged();
  return kOfxStatOK;
}

OfxStatus paramCopy(OfxParamHandle to, OfxParamHandle from, OfxTime offset,
                    const OfxRangeD* range) {
  Param* dst = Param::fromHandle(to);
  Param* src = Param::fromHandle(from);
  if (!dst || !src) return kOfxStatErrBadHandle;
  if (dst->type() != src->type()) return kOfxStatErrValue;
  if (dst == src && offset == 0.0) return kOfxStatOK;
  AnimationCurve keys;
  for (int i = 0; i < src->curve().numKeys(); ++i) {
    double t = 0.0;
    src->curve().keyTime(i, &t);
    if (range && (t < range->min || t > range->max)) continue;
    keys.setKey(t + offset, src->curve().stepValueAt(t));
  }
  dst->setStaticValue(src->valueAt(src->now()));
  dst->curve() = keys;
  dst->keysChanged();
  return kOfxStatOK;
}

OfxStatus paramEditBegin(OfxParamSetHandle handle, const char*) {
  return ParamSet::fromHandle(handle) ? kOfxStatOK : kOfxStatErrBadHandle;
}

OfxStatus paramEditEnd(OfxParamSetHandle handle) {
  return ParamSet::fromHandle(handle) ? kOfxStatOK : kOfxStatErrBadHandle;
}

const OfxParameterSuiteV1 kSuite = {
    paramDefine,      paramGetHandle,      paramSetGetPropertySet, paramGetPropertySet,
    paramGetValue,    paramGetValueAtTime, paramGetDerivative,     paramGetIntegral,
    paramSetValue,    paramSetValueAtTime, paramGetNumKeys,        paramGetKeyTime,
    paramGetKeyIndex, paramDeleteKey,      paramDeleteAllKeys,     paramCopy,
    paramEditBegin,   paramEditEnd,
};

}  // namespace

const OfxParameterSuiteV1* parameterSuiteV1() {
  return &kSuite;
}

}  // namespace crackfx::host
