#include "job/params_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "io/file_problem.h"
#include "job/json.h"

namespace crackfx::job {
namespace {

// Keeps the members in file order, as they are applied.
using Json = nlohmann::ordered_json;

// "syntax error while parsing object separator - unexpected number literal; expected ':' at
// line 3, column 7": the library's description, and the line and column (from 1) of the last
// character it read before the error that is not white space (the library's own count may
// point past a line break).
std::string syntaxError(const std::string& text, const Json::parse_error& error) {
  std::string what = error.what();
  const std::size_t column = what.find(", column ");
  const std::size_t colon = what.find(": ", column == std::string::npos ? 0 : column);
  if (colon != std::string::npos) what.erase(0, colon + 2);
  std::size_t at = std::min(error.byte, text.size());
  at = at > 0 ? at - 1 : 0;
  while (at > 0 && std::isspace(static_cast<unsigned char>(text[at]))) --at;
  int line = 1, col = 1;
  for (std::size_t i = 0; i < at; ++i) {
    col = text[i] == '\n' ? 1 : col + 1;
    line += text[i] == '\n' ? 1 : 0;
  }
  return what + " at line " + std::to_string(line) + ", column " + std::to_string(col);
}

// A parser callback that keeps every value and puts in `*repeated` the first name an object
// holds twice (the library keeps one of them, silently).
Json::parser_callback_t repeatedNameFinder(std::string* repeated) {
  auto names = std::make_shared<std::vector<std::set<std::string>>>();
  return [names, repeated](int, Json::parse_event_t event, Json& parsed) {
    if (event == Json::parse_event_t::object_start) names->emplace_back();
    if (event == Json::parse_event_t::object_end && !names->empty()) names->pop_back();
    if (event == Json::parse_event_t::key && !names->empty() && parsed.is_string()) {
      const bool added = names->back().insert(parsed.get<std::string>()).second;
      if (!added && repeated->empty()) *repeated = parsed.get<std::string>();
    }
    return true;
  };
}

// A JSON value as --set would take it; false for a kind no parameter takes.
bool valueText(const Json& v, std::string* text) {
  if (v.is_number_unsigned()) {
    *text = std::to_string(v.get<std::uint64_t>());
  } else if (v.is_number_integer()) {
    *text = std::to_string(v.get<std::int64_t>());
  } else if (v.is_number_float()) {
    if (!std::isfinite(v.get<double>())) return false;
    *text = jsonNumber(v.get<double>());  // the shortest text of the same double
  } else if (v.is_boolean()) {
    *text = v.get<bool>() ? "true" : "false";
  } else if (v.is_string()) {
    *text = v.get<std::string>();
  } else if (v.is_array()) {
    std::string items;
    for (const Json& item : v) {
      std::string one;
      if (!item.is_number() || !valueText(item, &one)) return false;
      items += (items.empty() ? "" : ",") + one;
    }
    *text = items;
  } else {
    return false;
  }
  return true;
}

Status keysOf(const std::string& path, const std::string& name, const Json& keys,
              std::vector<ParamSetting>* settings) {
  // No key would set nothing, and would pass a misspelt name unchecked.
  if (keys.empty()) {
    return Status::error("parameters file '" + path + "': " + name +
                         " has no keys ({}); give a value, or keys by frame as {\"" + name +
                         "\": {\"1\": 0, \"24\": 1}}");
  }
  for (const auto& [frameText, value] : keys.items()) {
    ParamSetting key;
    key.name = name;
    key.origin = path;
    key.keyed = true;
    char* end = nullptr;
    key.frame = std::strtod(frameText.c_str(), &end);
    if (frameText.empty() || *end != '\0' || !std::isfinite(key.frame)) {
      return Status::error("parameters file '" + path + "': key '" + frameText + "' of " + name +
                           " is not a frame number; write {\"" + name +
                           "\": {\"1\": 0, \"24\": 1}}");
    }
    if (!valueText(value, &key.text)) {
      return Status::error("parameters file '" + path + "': the value of " + name + " at frame " +
                           frameText + " must be a number, boolean, string or list of numbers");
    }
    settings->push_back(key);
  }
  return Status::success();
}

}  // namespace

Status parseParamsJson(const std::string& text, const std::string& path,
                       std::vector<ParamSetting>* settings) {
  Json root;
  std::string repeated;  // the first name given twice in one object
  try {
    root = Json::parse(text, repeatedNameFinder(&repeated));
  } catch (const Json::parse_error& error) {
    return Status::error("parameters file '" + path +
                         "' is not valid JSON: " + syntaxError(text, error));
  } catch (const Json::exception& error) {  // a number out of range: the message names it
    std::string what = error.what();
    const std::size_t bracket = what.find("] ");
    return Status::error("parameters file '" + path + "' is not valid JSON: " +
                         (bracket == std::string::npos ? what : what.substr(bracket + 2)));
  }
  if (!root.is_object()) {
    return Status::error("parameters file '" + path +
                         "' must hold one JSON object of name: value, e.g. {\"gain\": 1.5}");
  }
  if (!repeated.empty()) {
    return Status::error("parameters file '" + path + "': '" + repeated +
                         "' is given twice; give each parameter, and each frame of its keys, once");
  }
  for (const auto& [name, value] : root.items()) {
    if (name.empty()) {
      return Status::error("parameters file '" + path +
                           "': a value has an empty name; give each value a parameter's script "
                           "name (crackfx describe lists them)");
    }
    if (value.is_object()) {
      Status status = keysOf(path, name, value, settings);
      if (!status.ok()) return status;
      continue;
    }
    ParamSetting setting;
    setting.name = name;
    setting.origin = path;
    if (!valueText(value, &setting.text)) {
      return Status::error("parameters file '" + path + "': the value of " + name +
                           " must be a number, boolean, string, list of numbers, or an object "
                           "of keys by frame");
    }
    settings->push_back(setting);
  }
  return Status::success();
}

Status loadParamsFile(const std::string& path, std::vector<ParamSetting>* settings) {
  if (Status problem = io::fileProblem("the parameters file", path, "a JSON file"); !problem) {
    return problem;
  }
  std::ifstream file(path);
  if (!file) {
    return Status::error("cannot read the parameters file '" + path + "'; check the path");
  }
  std::stringstream buffer;
  buffer << file.rdbuf();
  return parseParamsJson(buffer.str(), path, settings);
}

}  // namespace crackfx::job
