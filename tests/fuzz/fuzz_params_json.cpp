// --params files: parseParamsJson (nlohmann::json underneath) on any text. It either gives the
// settings or one message naming the file; every setting it gives has a parameter name and an
// origin naming the file. Never a crash, a hang or an exception.
#include <string>
#include <vector>

#include "fuzz_check.h"
#include "job/params_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return -1;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string path = "fuzz.json";
  std::vector<crackfx::job::ParamSetting> settings;
  const crackfx::Status status = crackfx::job::parseParamsJson(text, path, &settings);
  if (!status.ok()) {
    FUZZ_CHECK(status.message().find(path) != std::string::npos, status.message());
    return 0;
  }
  for (const crackfx::job::ParamSetting& s : settings) {
    FUZZ_CHECK(!s.name.empty(), "a setting without a name from '" + text + "'");
    FUZZ_CHECK(s.origin.find(path) != std::string::npos, "origin '" + s.origin + "'");
  }
  return 0;
}
