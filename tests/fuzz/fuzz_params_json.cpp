// --params files: parseJson on any text, then the file's settings as loadParamsFile makes them.
// It either gives a value or a message naming the line and column; a value it gives is written
// back by jsonQuote and jsonNumber as JSON it reads again. Never a crash, and never deeper
// than the nesting limit.
#include <unistd.h>

#include <fstream>

#include "fuzz_check.h"
#include "job/json.h"
#include "job/render_job.h"

namespace {

using crackfx::job::JsonValue;

std::string written(const JsonValue& v) {
  switch (v.kind) {
    case JsonValue::Kind::Null:
      return "null";
    case JsonValue::Kind::Bool:
      return v.boolean ? "true" : "false";
    case JsonValue::Kind::Number:
      return crackfx::job::jsonNumber(v.number);
    case JsonValue::Kind::String:
      return crackfx::job::jsonQuote(v.text);
    case JsonValue::Kind::Array: {
      std::string out = "[";
      for (const JsonValue& item : v.items) out += (out.size() > 1 ? "," : "") + written(item);
      return out + "]";
    }
    case JsonValue::Kind::Object: {
      std::string out = "{";
      for (const auto& [name, value] : v.members) {
        out += (out.size() > 1 ? "," : "") + crackfx::job::jsonQuote(name) + ":" + written(value);
      }
      return out + "}";
    }
  }
  return "";
}

bool same(const JsonValue& a, const JsonValue& b) {
  if (a.kind != b.kind || a.boolean != b.boolean || a.items.size() != b.items.size() ||
      a.members.size() != b.members.size()) {
    return false;
  }
  if (a.kind == JsonValue::Kind::Number && a.number != b.number) return false;
  if (a.kind == JsonValue::Kind::String && a.text != b.text) return false;
  for (std::size_t i = 0; i < a.items.size(); ++i) {
    if (!same(a.items[i], b.items[i])) return false;
  }
  for (std::size_t i = 0; i < a.members.size(); ++i) {
    if (a.members[i].first != b.members[i].first || !same(a.members[i].second, b.members[i].second))
      return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return -1;
  const std::string text(reinterpret_cast<const char*>(data), size);
  JsonValue value;
  const crackfx::Status status = crackfx::job::parseJson(text, &value);
  if (!status.ok()) {
    FUZZ_CHECK(status.message().find(" at line ") != std::string::npos, status.message());
    return 0;
  }
  JsonValue again;
  const std::string out = written(value);
  const crackfx::Status reread = crackfx::job::parseJson(out, &again);
  FUZZ_CHECK(reread.ok(), "'" + out + "': " + reread.message());
  FUZZ_CHECK(same(value, again), "'" + text + "' written as '" + out + "' reads differently");

  static const std::string path = "/tmp/crackfx_fuzz_params_" + std::to_string(::getpid());
  std::ofstream(path, std::ios::binary) << text;
  std::vector<crackfx::job::ParamSetting> settings;
  const crackfx::Status loaded = crackfx::job::loadParamsFile(path, &settings);
  std::remove(path.c_str());
  FUZZ_CHECK(loaded.ok() || loaded.message().find(path) != std::string::npos, loaded.message());
  return 0;
}
