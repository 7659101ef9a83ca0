#include "cli/args.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "job/param_text.h"

namespace crackfx::cli {

std::string Args::value(const std::string& name, const std::string& fallback) const {
  auto it = options.find(name);
  return it == options.end() || it->second.empty() ? fallback : it->second.back();
}

std::vector<std::string> Args::values(const std::string& name) const {
  auto it = options.find(name);
  return it == options.end() ? std::vector<std::string>() : it->second;
}

Status parseArgs(int argc, char** argv, int first, const std::vector<OptionSpec>& specs,
                 Args* args) {
  *args = Args();
  for (int i = first; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.size() < 2 || arg.compare(0, 2, "--") != 0 || arg == "--") {
      if (arg == "-h") {
        args->options["help"].push_back("");
        continue;
      }
      args->positional.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::string value;
    bool inlineValue = false;
    auto equals = name.find('=');
    if (equals != std::string::npos) {
      value = name.substr(equals + 1);
      name = name.substr(0, equals);
      inlineValue = true;
    }
    const OptionSpec* spec = nullptr;
    for (const auto& s : specs) {
      if (s.name == name) spec = &s;
    }
    if (!spec) {
      std::vector<std::string> names;
      for (const auto& s : specs) names.push_back(s.name);
      std::string close = job::closestName(name, names);
      return Status::error("unknown option --" + name +
                           (close.empty() ? std::string("") : "; did you mean --" + close + "?") +
                           " (--help lists the options)");
    }
    if (spec->optionalValue) {
      if (!inlineValue && i + 1 < argc && std::string(argv[i + 1]).compare(0, 2, "--") != 0) {
        value = argv[++i];
      }
    } else if (spec->takesValue && !inlineValue) {
      if (i + 1 >= argc) return Status::error("option --" + name + " needs a value");
      value = argv[++i];
    } else if (!spec->takesValue && inlineValue) {
      return Status::error("option --" + name + " takes no value");
    }
    auto& slot = args->options[name];
    if (!spec->repeatable && !slot.empty()) {
      return Status::error("option --" + name + " is given twice; give it once");
    }
    slot.push_back(value);
  }
  return Status::success();
}

Status intOption(const Args& args, const std::string& name, int fallback, int minimum, int maximum,
                 int* value) {
  *value = fallback;
  if (!args.has(name)) return Status::success();
  std::string text = args.value(name);
  char* end = nullptr;
  errno = 0;
  long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || v < minimum || v > maximum) {
    return Status::error("--" + name + " '" + text + "' must be a whole number from " +
                         std::to_string(minimum) + " to " + std::to_string(maximum));
  }
  *value = int(v);
  return Status::success();
}

Status doubleOption(const Args& args, const std::string& name, double fallback, double minimum,
                    double maximum, double* value) {
  *value = fallback;
  if (!args.has(name)) return Status::success();
  std::string text = args.value(name);
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v < minimum || v > maximum) {
    char range[64];
    std::snprintf(range, sizeof range, "%g to %g", minimum, maximum);
    return Status::error("--" + name + " '" + text + "' must be a number from " + range);
  }
  *value = v;
  return Status::success();
}

}  // namespace crackfx::cli
