// --params FILE.json: parameter values and keys from a file, read with nlohmann::json (Debian's
// nlohmann-json3-dev). One JSON object whose members are parameter names, each a value or an
// object of keys by frame:
//   { "gain": 1.5, "invert": true, "center": [960, 540], "mode": "Checker",
//     "size": { "1": 10, "24": 50 } }
// Numbers, booleans, strings and arrays of numbers become the text --set would take (numbers in
// a form that reads back as the same value); members in file order; a name given twice counts
// with its last value. Errors name the file and where: the line and column of a syntax error,
// the parameter (and frame) of a value of the wrong kind, and what was expected.
#pragma once

#include <string>
#include <vector>

#include "crackfx/status.h"
#include "job/param_text.h"

namespace crackfx::job {

Status loadParamsFile(const std::string& path, std::vector<ParamSetting>* settings);

// The same from the file's text; `path` names it in messages and settings' origins.
Status parseParamsJson(const std::string& text, const std::string& path,
                       std::vector<ParamSetting>* settings);

}  // namespace crackfx::job
