// Parameter values as people type them (--set, --params files) and as crackfx prints them
// (describe, EXR metadata). Choices accept their option label or index; booleans accept
// true/false/1/0 (also yes/no, on/off); 2D/3D/colour values are comma-separated numbers.
#pragma once

#include <string>
#include <vector>

#include "crackfx/status.h"
#include "ofx/param.h"

namespace crackfx::job {

// Parses `text` for `param`, checking the type and the range (kOfxParamPropMin/Max).
Status parseParamValue(const host::Param& param, const std::string& text, host::ParamValue* value);

// The value as text: numbers in their shortest exact form, booleans true/false, choices by
// label, several components comma-separated.
std::string formatParamValue(const host::Param& param, const host::ParamValue& value);

// Short names of parameter types for people ("double", "2D double", "choice"...).
// ASCII lower case; `s` without leading and trailing spaces and tabs.
std::string lower(std::string s);
std::string trim(const std::string& s);

std::string paramTypeLabel(const std::string& ofxType);
// The label with its article, as a sentence says it: "an integer", "an RGB colour", "a double".
std::string aParamType(const std::string& ofxType);

// The closest of `candidates` to `name` (edit distance), or "" when nothing is close.
std::string closestName(const std::string& name, const std::vector<std::string>& candidates);

// One --set or --params entry: `name=value` or `name@frame=value` (a key at that frame).
struct ParamSetting {
  std::string name;
  std::string text;
  bool keyed = false;
  double frame = 0.0;
  std::string origin;  // where it came from, for messages ("--set gain=2", "params.json")
};

// Parses "name=value" or "name@frame=value".
Status parseSetting(const std::string& arg, ParamSetting* setting);

}  // namespace crackfx::job
