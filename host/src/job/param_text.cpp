#include "job/param_text.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdlib>

#include "job/json.h"
#include "ofxImageEffect.h"

namespace crackfx::job {
namespace {

bool parseDouble(const std::string& text, double* out) {
  std::string t = trim(text);
  if (t.empty()) return false;
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(t.c_str(), &end);
  if (*end != '\0' || errno == ERANGE || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

bool parseInt(const std::string& text, double* out) {
  std::string t = trim(text);
  if (t.empty()) return false;
  char* end = nullptr;
  errno = 0;
  long v = std::strtol(t.c_str(), &end, 10);
  // A whole number beyond an int's range is still one: checkRange refuses it with the range.
  if (*end != '\0' || errno == ERANGE) return false;
  *out = double(v);
  return true;
}

std::vector<std::string> splitComponents(const std::string& text) {
  std::vector<std::string> parts;
  std::string current;
  for (char c : text) {
    if (c == ',' || c == ' ' || c == '\t') {
      if (!current.empty()) parts.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) parts.push_back(current);
  return parts;
}

std::string formatNumber(double v, bool integer) {
  if (integer) return std::to_string(long(std::llround(v)));
  return jsonNumber(v);
}

Status checkRange(const host::Param& param, const host::ParamValue& value) {
  const host::PropertySet& p = param.props();
  bool integer = param.info().kind == host::ValueKind::Int;
  for (std::size_t i = 0; i < value.numbers.size(); ++i) {
    double lo = integer ? double(p.intAt(kOfxParamPropMin, int(i), INT_MIN))
                        : p.doubleAt(kOfxParamPropMin, int(i), -DBL_MAX);
    double hi = integer ? double(p.intAt(kOfxParamPropMax, int(i), INT_MAX))
                        : p.doubleAt(kOfxParamPropMax, int(i), DBL_MAX);
    double v = value.numbers[i];
    if (v < lo || v > hi) {
      // An integer's bounds are an int's at most; a double's are only its own.
      std::string range =
          (!integer && lo <= -DBL_MAX ? std::string("-inf") : formatNumber(lo, integer)) + " to " +
          (!integer && hi >= DBL_MAX ? std::string("inf") : formatNumber(hi, integer));
      return Status::error("value " + formatNumber(v, integer) + " for parameter " + param.name() +
                           " is out of range; give a value from " + range);
    }
  }
  return Status::success();
}

Status parseChoice(const host::Param& param, const std::string& text, host::ParamValue* value) {
  std::vector<std::string> options = param.props().strings(kOfxParamPropChoiceOption);
  std::string t = trim(text);
  for (std::size_t i = 0; i < options.size(); ++i) {
    if (lower(options[i]) == lower(t)) {
      value->numbers = {double(i)};
      return Status::success();
    }
  }
  double index = 0;
  if (parseInt(t, &index) && index >= 0 && index < double(options.size())) {
    value->numbers = {index};
    return Status::success();
  }
  std::string list;
  for (std::size_t i = 0; i < options.size(); ++i) {
    list += (i ? ", " : "") + std::string("'") + options[i] + "' (" + std::to_string(i) + ")";
  }
  return Status::error("'" + t + "' is not an option of parameter " + param.name() +
                       "; give one of " + (list.empty() ? std::string("(none)") : list));
}

Status parseBool(const host::Param& param, const std::string& text, host::ParamValue* value) {
  std::string t = lower(trim(text));
  if (t == "true" || t == "1" || t == "yes" || t == "on") {
    value->numbers = {1.0};
  } else if (t == "false" || t == "0" || t == "no" || t == "off") {
    value->numbers = {0.0};
  } else {
    return Status::error("'" + trim(text) + "' is not a boolean for parameter " + param.name() +
                         "; give true or false (or 1 or 0)");
  }
  return Status::success();
}

}  // namespace

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  std::size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  std::size_t e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::string paramTypeLabel(const std::string& type) {
  struct Row {
    const char* type;
    const char* label;
  };
  static const Row rows[] = {
      {kOfxParamTypeInteger, "integer"},
      {kOfxParamTypeDouble, "double"},
      {kOfxParamTypeBoolean, "boolean"},
      {kOfxParamTypeChoice, "choice"},
      {kOfxParamTypeRGBA, "RGBA colour"},
      {kOfxParamTypeRGB, "RGB colour"},
      {kOfxParamTypeDouble2D, "2D double"},
      {kOfxParamTypeInteger2D, "2D integer"},
      {kOfxParamTypeDouble3D, "3D double"},
      {kOfxParamTypeInteger3D, "3D integer"},
      {kOfxParamTypeString, "string"},
      {kOfxParamTypeCustom, "custom"},
      {kOfxParamTypeGroup, "group"},
      {kOfxParamTypePage, "page"},
      {kOfxParamTypePushButton, "push button"},
  };
  for (const Row& row : rows) {
    if (type == row.type) return row.label;
  }
  return type;
}

std::string aParamType(const std::string& type) {
  const std::string label = paramTypeLabel(type);
  const bool an = !label.empty() && std::string("aeiouR").find(label[0]) != std::string::npos;
  return (an ? "an " : "a ") + label;
}

Status parseParamValue(const host::Param& param, const std::string& text, host::ParamValue* value) {
  *value = host::ParamValue();
  host::ParamTypeInfo info = param.info();
  const std::string& type = param.type();
  if (info.kind == host::ValueKind::None) {
    return Status::error("parameter " + param.name() + " is " + aParamType(type) +
                         " and has no value to set");
  }
  if (info.kind == host::ValueKind::Text) {
    value->text = text;
    return Status::success();
  }
  if (type == kOfxParamTypeChoice) return parseChoice(param, text, value);
  if (type == kOfxParamTypeBoolean) return parseBool(param, text, value);

  std::vector<std::string> parts = splitComponents(text);
  bool integer = info.kind == host::ValueKind::Int;
  if (int(parts.size()) != info.components) {
    std::string example = info.components == 1   ? (integer ? "3" : "0.5")
                          : info.components == 2 ? "0.5,0.25"
                          : info.components == 3 ? "0.1,0.2,0.3"
                                                 : "0.1,0.2,0.3,1";
    return Status::error("parameter " + param.name() + " is " + aParamType(type) + " and needs " +
                         std::to_string(info.components) + " number" +
                         (info.components > 1 ? "s" : "") + ", got '" + text + "'; e.g. " +
                         param.name() + "=" + example);
  }
  for (const auto& part : parts) {
    double v = 0.0;
    bool ok = integer ? parseInt(part, &v) : parseDouble(part, &v);
    if (!ok) {
      return Status::error("'" + part + "' is not " + (integer ? "a whole number" : "a number") +
                           " for parameter " + param.name() + " (" + paramTypeLabel(type) + ")");
    }
    value->numbers.push_back(v);
  }
  return checkRange(param, *value);
}

std::string formatParamValue(const host::Param& param, const host::ParamValue& value) {
  host::ParamTypeInfo info = param.info();
  if (info.kind == host::ValueKind::Text) return value.text;
  if (info.kind == host::ValueKind::None || value.numbers.empty()) return "";
  if (param.type() == kOfxParamTypeBoolean) return value.numbers[0] != 0.0 ? "true" : "false";
  if (param.type() == kOfxParamTypeChoice) {
    std::vector<std::string> options = param.props().strings(kOfxParamPropChoiceOption);
    long index = std::lround(value.numbers[0]);
    if (index < 0 || index >= long(options.size())) return std::to_string(index);
    // By label when the label reads back as this option (an earlier one may differ only in
    // case or spaces, or the label may be a number); else by index.
    const std::string& label = options[std::size_t(index)];
    host::ParamValue again;
    if (parseChoice(param, label, &again).ok() && again.numbers == value.numbers) return label;
    return std::to_string(index);
  }
  std::string out;
  for (std::size_t i = 0; i < value.numbers.size(); ++i) {
    out += (i ? "," : "") + formatNumber(value.numbers[i], info.kind == host::ValueKind::Int);
  }
  return out;
}

std::string closestName(const std::string& name, const std::vector<std::string>& candidates) {
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diagonal = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        std::size_t up = row[j];
        bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                    std::tolower(static_cast<unsigned char>(b[j - 1]));
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
        diagonal = up;
      }
    }
    return row[b.size()];
  };
  std::string best;
  std::size_t bestDistance = SIZE_MAX;
  for (const auto& candidate : candidates) {
    std::size_t d = distance(name, candidate);
    if (d < bestDistance) {
      bestDistance = d;
      best = candidate;
    }
  }
  // Close means at most a third of the letters differ (typos, not other words).
  if (best.empty() || bestDistance > std::max<std::size_t>(2, name.size() / 3)) return "";
  return best;
}

Status parseSetting(const std::string& arg, ParamSetting* setting) {
  *setting = ParamSetting();
  setting->origin = "--set " + arg;
  std::size_t equals = arg.find('=');
  if (equals == std::string::npos || equals == 0) {
    return Status::error("--set '" + arg + "' needs the form name=value or name@frame=value");
  }
  std::string left = trim(arg.substr(0, equals));
  setting->text = arg.substr(equals + 1);
  std::size_t at = left.find('@');
  if (at != std::string::npos) {
    double frame = 0.0;
    if (!parseDouble(left.substr(at + 1), &frame)) {
      return Status::error("--set '" + arg + "': '" + left.substr(at + 1) +
                           "' is not a frame number; write name@12=value");
    }
    setting->keyed = true;
    setting->frame = frame;
    left = trim(left.substr(0, at));
  }
  if (left.empty()) return Status::error("--set '" + arg + "' has no parameter name before '='");
  setting->name = left;
  return Status::success();
}

}  // namespace crackfx::job
