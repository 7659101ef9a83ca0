// Command-line options: --name VALUE or --name=VALUE, flags without a value, and positional
// arguments. Unknown options fail with the closest known one.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "crackfx/status.h"
#include "io/executable_dir.h"

namespace crackfx::cli {

struct OptionSpec {
  std::string name;  // without the dashes
  bool takesValue = true;
  bool repeatable = false;
  // --name alone, or with the next argument as its value when that is not an option
  // (--name=VALUE also works); `takesValue` is then ignored.
  bool optionalValue = false;
};

struct Args {
  std::map<std::string, std::vector<std::string>> options;
  std::vector<std::string> positional;

  bool has(const std::string& name) const { return options.count(name) != 0; }
  std::string value(const std::string& name, const std::string& fallback = "") const;
  std::vector<std::string> values(const std::string& name) const;
};

// Parses argv[first..argc).
Status parseArgs(int argc, char** argv, int first, const std::vector<OptionSpec>& specs,
                 Args* args);

// Parses a whole number option (e.g. --threads) within [minimum, maximum].
Status intOption(const Args& args, const std::string& name, int fallback, int minimum, int maximum,
                 int* value);
Status doubleOption(const Args& args, const std::string& name, double fallback, double minimum,
                    double maximum, double* value);

using io::executableDir;

}  // namespace crackfx::cli
