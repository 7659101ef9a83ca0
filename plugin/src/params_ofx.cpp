#include "params_ofx.h"

#include <algorithm>
#include <cfloat>
#include <climits>
#include <cmath>
#include <string>

#include "bake.h"
#include "properties.h"
#include "suites.h"

namespace crackfx::ofx {

namespace {

constexpr const char* kPageName = "controlsPage";
constexpr const char* kPageLabel = "Controls";

const char* ofxType(ParamKind kind) {
  switch (kind) {
    case ParamKind::Real:
      return kOfxParamTypeDouble;
    case ParamKind::Integer:
    case ParamKind::Seed:
      return kOfxParamTypeInteger;
    case ParamKind::Flag:
      return kOfxParamTypeBoolean;
    case ParamKind::Choice:
      return kOfxParamTypeChoice;
    case ParamKind::Point:
    case ParamKind::PointY:
      return kOfxParamTypeDouble2D;
    case ParamKind::Colour:
      return kOfxParamTypeRGB;
    case ParamKind::Folder:
      return kOfxParamTypeString;
  }
  return kOfxParamTypeDouble;
}

// Hosts keep ranges in the parameter's own type: clamp the table's doubles to it.
double finiteOr(double v, double limit) {
  return std::fabs(v) < limit ? v : (v < 0 ? -limit : limit);
}
int toIntRange(double v) {
  return int(finiteOr(v, double(INT_MAX)));
}

void describeRealRange(const Properties& p, const ParamDef& def) {
  const ParamRange& r = def.range;
  p.set(kOfxParamPropMin, finiteOr(r.min, DBL_MAX));
  p.set(kOfxParamPropMax, finiteOr(r.max, DBL_MAX));
  p.set(kOfxParamPropDisplayMin, finiteOr(r.displayMin, DBL_MAX));
  p.set(kOfxParamPropDisplayMax, finiteOr(r.displayMax, DBL_MAX));
  if (std::fabs(r.displayMax - r.displayMin) < 1e100) {
    p.set(kOfxParamPropIncrement, (r.displayMax - r.displayMin) / 100.0);
  }
  p.set(kOfxParamPropDigits, def.digits);
}

void describeIntRange(const Properties& p, const ParamRange& r) {
  p.set(kOfxParamPropMin, toIntRange(r.min));
  p.set(kOfxParamPropMax, toIntRange(r.max));
  p.set(kOfxParamPropDisplayMin, toIntRange(r.displayMin));
  p.set(kOfxParamPropDisplayMax, toIntRange(r.displayMax));
}

// A draggable position: canonical values, default given normalised so it scales with the frame.
void describePoint(const Properties& p, const ParamDef& def, const ParamValue& value) {
  p.set(kOfxParamPropDoubleType, kOfxParamDoubleTypeXYAbsolute);
  p.set(kOfxParamPropDigits, def.digits);
  p.set(kOfxParamPropIncrement, 1.0);
  Vec2 normalised{value.v[0] / kReferenceWidth, value.v[1] / kReferenceHeight};
  if (def.kind == ParamKind::PointY) normalised.x = 0.5;  // x is unused: centre the handle
  if (def.normalisedSpot) normalised = *def.normalisedSpot;
  double xy[2] = {normalised.x, normalised.y};
  if (p.set(kOfxParamPropDefaultCoordinateSystem, kOfxParamCoordinatesNormalised) != kOfxStatOK) {
    // A host from before OFX 1.2 takes defaults in canonical pixels: use the reference frame.
    xy[0] *= kReferenceWidth;
    xy[1] *= kReferenceHeight;
  }
  p.setDoubles(kOfxParamPropDefault, xy, 2);
  if (p.getInt(kOfxParamPropHasHostOverlayHandle, 0) != 0) {
    p.set(kOfxParamPropUseHostOverlayHandle, 1);
  }
}

void describeValue(const Properties& p, const ParamDef& def, const ParamValue& value) {
  switch (def.kind) {
    case ParamKind::Real:
      p.set(kOfxParamPropDoubleType, kOfxParamDoubleTypePlain);
      p.set(kOfxParamPropDefault, value.v[0]);
      describeRealRange(p, def);
      break;
    case ParamKind::Integer:
    case ParamKind::Seed:
      p.set(kOfxParamPropDefault, toIntRange(value.v[0]));
      describeIntRange(p, def.range);
      break;
    case ParamKind::Flag:
      p.set(kOfxParamPropDefault, value.v[0] != 0 ? 1 : 0);
      break;
    case ParamKind::Choice:
      for (std::size_t i = 0; i < def.options.size(); ++i) {
        p.set(kOfxParamPropChoiceOption, def.options[i], int(i));
      }
      p.set(kOfxParamPropDefault, toIntRange(value.v[0]));
      break;
    case ParamKind::Point:
    case ParamKind::PointY:
      describePoint(p, def, value);
      break;
    case ParamKind::Colour:
      p.setDoubles(kOfxParamPropDefault, value.v, 3);
      for (int i = 0; i < 3; ++i) {
        p.set(kOfxParamPropMin, def.range.min, i);
        p.set(kOfxParamPropMax, def.range.max, i);
        p.set(kOfxParamPropDisplayMin, def.range.displayMin, i);
        p.set(kOfxParamPropDisplayMax, def.range.displayMax, i);
      }
      break;
    case ParamKind::Folder:
      p.set(kOfxParamPropDefault, value.text);
      p.set(kOfxParamPropStringMode, kOfxParamStringIsDirectoryPath);
      p.set(kOfxParamPropStringFilePathExists, 0);
      break;
  }
}

// A host that cannot make some parameter type (a group, a string) still gets the effect: the
// parameter is left out and keeps its default. Only running out of memory stops the describe.
OfxStatus defineGroups(OfxParamSetHandle paramSet, std::vector<std::string>& defined) {
  for (const GroupDef& group : paramGroups()) {
    OfxPropertySetHandle handle = nullptr;
    OfxStatus status =
        suites().parameter->paramDefine(paramSet, kOfxParamTypeGroup, group.name, &handle);
    if (status == kOfxStatErrMemory) return status;
    if (status != kOfxStatOK) continue;
    Properties p(handle);
    p.set(kOfxPropLabel, group.label);
    p.set(kOfxParamPropGroupOpen, group.open ? 1 : 0);
    defined.push_back(group.name);
  }
  return kOfxStatOK;
}

// Hosts with paged layouts (kOfxParamHostPropMaxPages != 0) show only what pages list.
void definePage(OfxParamSetHandle paramSet) {
  if (suites().maxPages == 0) return;
  OfxPropertySetHandle handle = nullptr;
  if (suites().parameter->paramDefine(paramSet, kOfxParamTypePage, kPageName, &handle) !=
      kOfxStatOK) {
    return;  // the layout is a nicety; the parameters exist without it
  }
  Properties page(handle);
  page.set(kOfxPropLabel, kPageLabel);
  int index = 0;
  for (const ParamDef& def : paramTable()) page.set(kOfxParamPropPageChild, def.name, index++);
  page.set(kOfxParamPropPageChild, kBakeButton, index);
}

}  // namespace

OfxStatus describeParams(OfxImageEffectHandle descriptor) {
  OfxParamSetHandle paramSet = nullptr;
  if (OfxStatus s = suites().imageEffect->getParamSet(descriptor, &paramSet); s != kOfxStatOK) {
    return s;
  }
  std::vector<std::string> groups;
  if (OfxStatus s = defineGroups(paramSet, groups); s != kOfxStatOK) return s;
  Settings defaults = defaultSettings(kReferenceWidth, kReferenceHeight);
  for (const ParamDef& def : paramTable()) {
    OfxPropertySetHandle handle = nullptr;
    OfxStatus status =
        suites().parameter->paramDefine(paramSet, ofxType(def.kind), def.name, &handle);
    if (status == kOfxStatErrMemory) return status;
    if (status != kOfxStatOK) continue;
    Properties p(handle);
    p.set(kOfxPropLabel, def.label);
    p.set(kOfxParamPropHint, def.hint);
    if (std::find(groups.begin(), groups.end(), def.group) != groups.end()) {
      p.set(kOfxParamPropParent, def.group);
    }
    p.set(kOfxParamPropAnimates, def.animates ? 1 : 0);
    describeValue(p, def, readField(def, defaults));
  }
  if (OfxStatus s = describeBakeButton(paramSet, groups); s != kOfxStatOK) return s;
  definePage(paramSet);
  return kOfxStatOK;
}

OfxStatus fetchParamHandles(OfxImageEffectHandle instance, ParamHandles& out) {
  OfxParamSetHandle paramSet = nullptr;
  if (OfxStatus s = suites().imageEffect->getParamSet(instance, &paramSet); s != kOfxStatOK) {
    return s;
  }
  out.handles.clear();
  for (const ParamDef& def : paramTable()) {
    OfxParamHandle handle = nullptr;
    if (suites().parameter->paramGetHandle(paramSet, def.name, &handle, nullptr) != kOfxStatOK) {
      handle = nullptr;  // the host could not make it: the entry keeps its default
    }
    out.handles.push_back(handle);
  }
  return kOfxStatOK;
}

namespace {

OfxStatus readValue(OfxParamHandle h, const ParamDef& def, OfxTime t, ParamValue& value) {
  const OfxParameterSuiteV1& param = *suites().parameter;
  switch (def.kind) {
    case ParamKind::Real:
      return param.paramGetValueAtTime(h, t, &value.v[0]);
    case ParamKind::Integer:
    case ParamKind::Seed:
    case ParamKind::Flag:
    case ParamKind::Choice: {
      int i = 0;
      OfxStatus s = param.paramGetValueAtTime(h, t, &i);
      value.v[0] = i;
      return s;
    }
    case ParamKind::Point:
    case ParamKind::PointY:
      return param.paramGetValueAtTime(h, t, &value.v[0], &value.v[1]);
    case ParamKind::Colour:
      return param.paramGetValueAtTime(h, t, &value.v[0], &value.v[1], &value.v[2]);
    case ParamKind::Folder: {
      char* text = nullptr;
      OfxStatus s = param.paramGetValueAtTime(h, t, &text);
      value.text = text != nullptr ? text : "";
      return s;
    }
  }
  return kOfxStatErrUnknown;
}

}  // namespace

// Hard limits of numeric entries (a host should clamp; not every host does).
void clampToRange(const ParamDef& def, ParamValue& value) {
  if (def.kind != ParamKind::Real && def.kind != ParamKind::Integer) return;
  if (!(value.v[0] == value.v[0])) return;  // NaN: core's validate() names it
  value.v[0] = std::clamp(value.v[0], def.range.min, def.range.max);
}

Status readSettings(const ParamHandles& params, OfxTime time, int frameWidth, int frameHeight,
                    double pixelAspect, Settings& out, Diagnostics& diagnostics) {
  const std::vector<ParamDef>& table = paramTable();
  if (params.handles.size() != table.size()) {
    return Status::error("the effect's parameters were not set up; recreate the node");
  }
  if (!(pixelAspect > 0) || !std::isfinite(pixelAspect)) pixelAspect = 1.0;
  out = defaultSettings(frameWidth, frameHeight);
  std::string unreadable;
  for (std::size_t i = 0; i < table.size(); ++i) {
    ParamValue value;
    if (params.handles[i] == nullptr ||
        readValue(params.handles[i], table[i], time, value) != kOfxStatOK) {
      unreadable += std::string(unreadable.empty() ? "" : ", ") + table[i].label;
      continue;
    }
    clampToRange(table[i], value);
    if (table[i].kind == ParamKind::Point) value.v[0] /= pixelAspect;
    value.v[0] = toCanonical(table[i].unit, value.v[0], frameHeight);
    writeField(table[i], value, out);
  }
  if (!unreadable.empty()) {
    diagnostics.warn("the host did not provide these parameters, their defaults are used: " +
                     unreadable);
  }
  return Status::success();
}

}  // namespace crackfx::ofx
