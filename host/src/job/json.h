// A small JSON reader and writer for --params files and `describe --json`. Objects keep their
// keys in file order, so what is read back and written out is deterministic.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "crackfx/status.h"

namespace crackfx::job {

struct JsonValue {
  enum class Kind { Null, Bool, Number, String, Array, Object };
  Kind kind = Kind::Null;
  bool boolean = false;
  double number = 0.0;
  std::string text;              // String; also the number exactly as written (keeps "1" vs "1.0")
  std::vector<JsonValue> items;  // Array
  std::vector<std::pair<std::string, JsonValue>> members;  // Object, in file order

  bool isNumber() const { return kind == Kind::Number; }
  bool isObject() const { return kind == Kind::Object; }
  bool isArray() const { return kind == Kind::Array; }
};

// Parses a whole JSON document; errors name the line and column.
Status parseJson(const std::string& text, JsonValue* value);

// Writes `text` as a JSON string literal, quotes included.
std::string jsonQuote(const std::string& text);
// Writes a double so that it reads back as the same double (shortest form that round-trips).
std::string jsonNumber(double value);

}  // namespace crackfx::job
